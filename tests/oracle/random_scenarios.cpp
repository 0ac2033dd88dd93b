#include "random_scenarios.hpp"

#include <algorithm>
#include <map>
#include <optional>
#include <random>
#include <set>
#include <sstream>
#include <vector>

namespace teamtree::oracle {

namespace {

std::string num(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

std::string list(const std::vector<std::string>& xs, bool quote = false) {
  std::string out = "[";
  for (size_t i = 0; i < xs.size(); ++i) {
    if (i) out += ", ";
    out += quote ? "\"" + xs[i] + "\"" : xs[i];
  }
  return out + "]";
}

struct robot {
  std::string id;
  std::vector<std::string> caps;
  std::optional<std::pair<int, int>> pos;
  double speed = 1;
  std::map<std::string, double> suit;
};

struct behavior {
  std::string name;
  std::string yaml;  // the flow map
  bool reusable = false;
  std::vector<std::string> sure_effects;
};

class generator {
 public:
  generator(std::uint64_t seed, const generator_options& opt)
      : rng_(seed * 7919 + 17), opt_(opt), seed_(seed) {}

  std::string make() {
    int n_robots = pick_int(1, opt_.max_robots);
    if (chance(0.3)) n_robots = pick_int(1, std::min(3, opt_.max_robots));
    if (opt_.dense) n_robots = pick_int(std::min(3, opt_.max_robots), opt_.max_robots);
    const std::vector<std::string> pool{"arm", "camera", "lift"};
    bool placed = chance(0.5);
    for (int i = 0; i < n_robots; ++i) {
      robot r;
      r.id = "r" + std::to_string(i + 1);
      for (auto& c : pool)
        if (chance(0.5)) r.caps.push_back(c);
      if (placed && chance(0.8)) r.pos = std::make_pair(pick_int(0, 6), pick_int(0, 6));
      r.speed = pick({1.0, 1.0, 1.0, 2.0, 0.5});
      robots_.push_back(r);
    }
    int n_objects = placed ? pick_int(0, 3) : 0;
    for (int i = 0; i < n_objects; ++i)
      objects_.push_back({"o" + std::to_string(i), {pick_int(0, 6), pick_int(0, 6)}});
    failures_ = !opt_.real_clock_safe && chance(dense(0.15, 0.6));

    std::vector<std::string> avail;
    int n_init = pick_int(0, 2);
    for (int i = 0; i < n_init; ++i) {
      std::string p = "i" + std::to_string(i);
      initial_[p] = true;
      avail.push_back(p);
    }
    int n_ev = pick_int(0, 2);
    for (int i = 0; i < n_ev; ++i) {
      std::string p = "e" + std::to_string(i);
      initial_[p] = false;
      events_.push_back({pick({0.5, 1.0, 2.0, 2.5, 3.0, 4.0, 5.0}), p, true});
      avail.push_back(p);
    }

    int target = pick_int(opt_.min_nodes, opt_.max_nodes);
    std::vector<std::string> roots;
    if (target >= 6 && chance(0.1)) {
      int a = pick_int(2, target - 2);
      roots.push_back(node(a, avail, "0").expr);
      roots.push_back(node(target - a, avail, "1").expr);
    } else {
      roots.push_back(node(target, avail, "0").expr);
    }

    for (auto& r : robots_)
      if (!behaviors_.empty() && chance(0.1))
        r.suit[behaviors_[pick_index(behaviors_.size())].name] = pick({2.0, 0.5});

    std::ostringstream y;
    y << "# random scenario, seed " << seed_ << (opt_.real_clock_safe ? " (real-clock safe)" : "") << "\n";
    y << "scenario: random_" << seed_ << "\n";
    y << "task:\n  task: random_" << seed_ << "\n";
    if (roots.size() == 1)
      y << "  tree: \"" << roots[0] << "\"\n";
    else {
      y << "  tree:\n";
      for (auto& r : roots) y << "    - \"" << r << "\"\n";
    }
    if (!special_goals_.empty()) {
      y << "  goals: {";
      for (size_t i = 0; i < special_goals_.size(); ++i)
        y << (i ? ", " : "") << "\"" << special_goals_[i].first << "\": {name: g" << i
          << ", collaboration: " << special_goals_[i].second << "}";
      y << "}\n";
    }
    y << "  behaviors:\n";
    for (auto& b : behaviors_) y << "    " << b.name << ": " << b.yaml << "\n";
    y << "robots:\n";
    for (auto& r : robots_) {
      y << "  - {id: " << r.id;
      if (!r.caps.empty()) y << ", capabilities: " << list(r.caps);
      if (r.pos) y << ", position: [" << r.pos->first << ", " << r.pos->second << "]";
      if (r.speed != 1) y << ", speed: " << num(r.speed);
      if (!r.suit.empty()) {
        y << ", suitability: {";
        bool first = true;
        for (auto& [k, v] : r.suit) {
          y << (first ? "" : ", ") << k << ": " << num(v);
          first = false;
        }
        y << "}";
      }
      y << "}\n";
    }
    if (!initial_.empty() || !objects_.empty()) {
      y << "world:\n";
      if (!initial_.empty()) {
        y << "  predicates: {";
        bool first = true;
        for (auto& [k, v] : initial_) {
          y << (first ? "" : ", ") << k << ": " << (v ? "true" : "false");
          first = false;
        }
        y << "}\n";
      }
      if (!objects_.empty()) {
        y << "  objects: {";
        for (size_t i = 0; i < objects_.size(); ++i)
          y << (i ? ", " : "") << objects_[i].first << ": [" << objects_[i].second.first << ", "
            << objects_[i].second.second << "]";
        y << "}\n";
      }
    }
    if (!events_.empty()) {
      std::stable_sort(events_.begin(), events_.end(), [](const ev& a, const ev& b) { return a.at < b.at; });
      y << "events:\n";
      for (auto& e : events_)
        y << "  - {at: " << num(e.at) << ", set: {" << e.pred << ": " << (e.value ? "true" : "false")
          << "}}\n";
    }
    y << "clock: {kind: virtual}\n";
    y << "seed: " << seed_ << "\n";
    return y.str();
  }

 private:
  struct result {
    std::string expr;
    std::vector<std::string> sure;  // predicates set on every way this subtree can complete
  };
  struct ev {
    double at;
    std::string pred;
    bool value;
  };

  double dense(double usual, double d) const { return opt_.dense ? d : usual; }
  bool chance(double p) { return std::uniform_real_distribution<double>(0, 1)(rng_) < p; }
  int pick_int(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng_); }
  size_t pick_index(size_t n) { return static_cast<size_t>(pick_int(0, static_cast<int>(n) - 1)); }
  template <class T>
  T pick(std::initializer_list<T> xs) {
    return *(xs.begin() + pick_index(xs.size()));
  }
  double duration() { return pick({0.5, 1.0, 1.5, 2.0, 3.0}); }

  /// Capabilities that at least `need` robots have all of (possibly none).
  std::vector<std::string> capabilities(int need) {
    if (!chance(0.35)) return {};
    const auto& r = robots_[pick_index(robots_.size())];
    if (r.caps.empty()) return {};
    std::vector<std::string> caps{r.caps[pick_index(r.caps.size())]};
    if (r.caps.size() > 1 && chance(0.25)) {
      auto c2 = r.caps[pick_index(r.caps.size())];
      if (c2 != caps[0]) caps.push_back(c2);
    }
    if (able(caps) < need) return {};
    return caps;
  }
  int able(const std::vector<std::string>& caps) const {
    int n = 0;
    for (auto& r : robots_) {
      bool ok = true;
      for (auto& c : caps) ok &= std::find(r.caps.begin(), r.caps.end(), c) != r.caps.end();
      n += ok;
    }
    return n;
  }

  void common(std::ostringstream& b, const std::vector<std::string>& caps) {
    if (!caps.empty()) b << ", capabilities: " << list(caps);
    if (chance(dense(0.2, 0.5))) b << ", suitability: " << num(pick({0.5, 2.0, 3.0}));
    if (!objects_.empty() && chance(0.35)) b << ", object: " << objects_[pick_index(objects_.size())].first;
  }

  std::string resources_timed() {
    if (chance(dense(0.65, 0.35))) return "";
    return pick<const char*>(
        {"[left_arm]", "[right_arm]", "[left_arm, right_arm]", "[body, left_arm]", "[body, right_arm]"});
  }

  result leaf(const std::vector<std::string>& avail) {
    // Reuse a behavior at a second place now and then (each place is its own node).
    std::vector<size_t> reusable;
    for (size_t i = 0; i < behaviors_.size(); ++i)
      if (behaviors_[i].reusable) reusable.push_back(i);
    if (!reusable.empty() && chance(0.05)) {
      const auto& b = behaviors_[reusable[pick_index(reusable.size())]];
      return {b.name, b.sure_effects};
    }
    std::ostringstream b;
    behavior spec;
    if (!avail.empty() && chance(dense(0.08, 0.2))) {  // a condition behavior
      spec.name = "w" + std::to_string(next_b_++);
      b << "{kind: condition, condition: " << avail[pick_index(avail.size())];
      if (chance(0.5)) b << ", resources: [sensor]";
      common(b, capabilities(1));
      b << "}";
      spec.yaml = b.str();
      behaviors_.push_back(spec);
      return {spec.name, {}};
    }
    spec.name = "b" + std::to_string(next_b_++);
    b << "{duration: " << num(duration());
    std::vector<std::string> pre, eff;
    if (!avail.empty() && chance(0.3)) pre.push_back(avail[pick_index(avail.size())]);
    if (chance(0.05)) pre.push_back("!z" + std::to_string(pick_int(0, 2)));  // never set
    if (!opt_.real_clock_safe && chance(0.02))
      pre.push_back("u" + std::to_string(next_p_++));  // never set: a stall
    if (chance(0.4)) eff.push_back("p" + std::to_string(next_p_++));
    if (!conds_.empty() && chance(0.1))
      eff.push_back("!" + conds_[pick_index(conds_.size())]);
    else if (!conds_.empty() && chance(0.04))
      eff.push_back(conds_[pick_index(conds_.size())]);  // another makes it
    if (!pre.empty()) b << ", preconditions: " << list(pre, true);
    if (!eff.empty()) b << ", effects: " << list(eff, true);
    auto res = resources_timed();
    if (!res.empty()) b << ", resources: " << res;
    bool joint = robots_.size() >= 2 && chance(dense(0.15, 0.35)) && (!opt_.real_clock_safe || joints_ < 1);
    std::vector<std::string> caps;
    if (joint) {
      int min = pick_int(2, std::min<int>(4, static_cast<int>(robots_.size())));
      caps = capabilities(min);
      int n_able = able(caps);
      if (n_able < min) min = n_able;
      if (min >= 2) {
        int max = min + (chance(0.4) ? 1 : 0);
        if (max > n_able) max = min;
        b << ", collaboration: joint, min_agents: " << min << ", max_agents: " << max;
        ++joints_;
      } else {
        joint = false;
      }
    } else {
      caps = capabilities(1);
    }
    common(b, caps);
    if (failures_ && chance(dense(0.25, 0.5)))
      b << ", failure_rate: " << num(pick({0.2, 0.4, 0.6})) << ", max_retries: " << pick_int(0, 2);
    b << "}";
    spec.yaml = b.str();
    spec.reusable = pre.empty();
    for (auto& e : eff)
      if (e[0] != '!') spec.sure_effects.push_back(e);
    behaviors_.push_back(spec);
    return {spec.name, spec.sure_effects};
  }

  std::string maintain() {
    std::string cond = "h" + std::to_string(conds_.size());
    conds_.push_back(cond);
    if (chance(0.15)) initial_[cond] = true;
    if (chance(0.3)) events_.push_back({pick({1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 8.0}), cond, false});
    // §6: a condition that comes true meanwhile (an event) is achieved at once.
    if (chance(0.08)) events_.push_back({pick({0.5, 1.5, 2.5, 4.5, 7.0}), cond, true});
    behavior spec;
    spec.name = "m" + std::to_string(conds_.size() - 1);
    std::ostringstream b;
    b << "{kind: maintain, condition: " << cond << ", duration: " << num(duration());
    double r = std::uniform_real_distribution<double>(0, 1)(rng_);
    // Real-clock safe: a resource of its own, so that whoever maintains it blocks nothing else
    // (which robot holds a condition for long depends on timing).
    if (opt_.real_clock_safe)
      b << ", resources: [hold_" << cond << "]";
    else if (r < 0.5)
      b << ", resources: [left_arm]";
    else if (r < 0.7)
      b << ", resources: [right_arm]";
    common(b, capabilities(1));
    b << "}";
    spec.yaml = b.str();
    behaviors_.push_back(spec);
    return spec.name;
  }

  result node(int budget, const std::vector<std::string>& avail, const std::string& id) {
    if (budget < 3 || chance(0.12)) return leaf(avail);
    // Now and then an exclusive goal (§2: one robot does the whole of it). Not for the real
    // clock: which robot claims it first depends on timing, and its capabilities with it.
    if (!opt_.real_clock_safe && chance(dense(0.06, 0.1)))
      special_goals_.push_back({id, "exclusive"});
    else if (!opt_.real_clock_safe && chance(dense(0.04, 0.1)))
      special_goals_.push_back({id, "joint"});
    double r = std::uniform_real_distribution<double>(0, 1)(rng_);
    if (r < 0.2) {  // WHILE(x, maintain), now and then WHILE(x, a timed behavior): held once DONE
      auto x = node(budget - 2, avail, id + ".0");
      if (chance(0.12)) {
        auto c = leaf(avail);
        return {"(WHILE " + x.expr + " " + c.expr + ")", x.sure};
      }
      auto c = maintain();
      return {"(WHILE " + x.expr + " " + c + ")", x.sure};
    }
    std::string op = r < 0.55 ? "THEN" : r < dense(0.8, 0.65) ? "AND" : "OR";
    int k = pick_int(2, std::min(4, budget - 1));
    std::vector<int> share(k, 1);
    for (int left = budget - 1 - k; left > 0; --left) ++share[pick_index(share.size())];
    std::vector<std::string> av = avail;
    std::string expr = "(" + op;
    std::vector<std::string> sure;
    std::vector<std::vector<std::string>> alt;
    for (int i = 0; i < k; ++i) {
      auto c = node(share[i], op == "THEN" ? av : avail, id + "." + std::to_string(i));
      expr += " " + c.expr;
      if (op == "THEN") av.insert(av.end(), c.sure.begin(), c.sure.end());
      if (op == "OR")
        alt.push_back(c.sure);
      else
        sure.insert(sure.end(), c.sure.begin(), c.sure.end());
    }
    return {expr + ")", sure};
  }

  std::mt19937_64 rng_;
  generator_options opt_;
  std::uint64_t seed_;
  std::vector<robot> robots_;
  std::vector<std::pair<std::string, std::pair<int, int>>> objects_;
  std::vector<behavior> behaviors_;
  std::vector<std::string> conds_;
  std::vector<std::pair<std::string, std::string>> special_goals_;  // id, collaboration
  std::map<std::string, bool> initial_;
  std::vector<ev> events_;
  bool failures_ = false;
  int next_b_ = 0, next_p_ = 0, joints_ = 0;
};

}  // namespace

std::string random_scenario(std::uint64_t seed, const generator_options& opt) {
  return generator(seed, opt).make();
}

}  // namespace teamtree::oracle
