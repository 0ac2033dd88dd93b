// The sequential model of docs/semantics.md. Section numbers below are that page's.
//
// State: per robot and leaf a copy (running, suspended, progress, attempts, maintain phase);
// the world's predicates; a queue of scheduled events. Everything a node's parent sees (its
// team view, §2) and every activation (§3) is recomputed from that state; after every act or
// event the reactions of running leaves (abort, release, suspend, resume, adopt DONE) are applied
// until nothing changes: that is the quiescent point of the runtime (§7).

#include "oracle.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <set>
#include <sstream>

namespace teamtree::oracle {

std::string_view to_string(outcome o) {
  switch (o) {
    case outcome::done:
      return "done";
    case outcome::failed:
      return "failed";
    case outcome::stalled:
      return "stalled";
  }
  return "?";
}

namespace {

using task::collaboration;
using task::node_index;
using task::node_kind;

enum class status { inactive, active, done, failed };
enum class leaf_kind { timed, condition, maintain };

struct activation {
  double a = 0;
  bool e = false;
};

/// One robot's copy of one leaf.
struct copy_state {
  bool running = false;
  bool suspended = false;    // not enabled (§3)
  bool progressing = false;  // a timer is pending
  bool waiting = false;      // joint, fewer than min_agents engaged (§5)
  bool done = false;         // own status DONE
  bool failed = false;       // own status FAILED
  double work_left = 0;      // world seconds of work at speed 1
  double seg_start = 0;
  std::uint64_t timer = 0;  // token of the pending timer, 0 for none
  double timer_at = 0;
  int starts = 0;
  int failures = 0;
  bool achieved = false;  // maintain: condition achieved and reported
  bool working = false;   // maintain: making or restoring its condition
};

struct leaf_info {
  leaf_kind kind = leaf_kind::timed;
  double duration = 1;
  std::vector<task::literal> pre, eff;
  std::set<std::string> res;
  bool joint = false;
  int min_agents = 1, max_agents = 1;
  double failure_rate = 0;
  int max_retries = 2;
  std::string cond;
  double urgency = 0;
  int able = 0;  // robots with its capabilities
};

struct event_key {
  double t;
  int robot;
  int node;
  std::uint64_t token;
  bool operator<(const event_key& o) const {
    if (t != o.t) return t < o.t;
    if (robot != o.robot) return robot < o.robot;
    if (node != o.node) return node < o.node;
    return token < o.token;
  }
};

struct choice_item {
  node_index n;
  double score;
};

class model {
 public:
  model(const task::scenario_spec& s, const options& o)
      : s_(s), opt_(o), tree_(task::task_tree::build(s.task)), robots_(team_in_order(s)) {
    R_ = static_cast<int>(robots_.size());
    N_ = static_cast<int>(tree_.size());
    seed_ = o.seed ? *o.seed : s.seed;
    leaf_.resize(N_);
    cp_.assign(N_, 0);
    for (int n = N_ - 1; n >= 0; --n) {
      const auto& nd = tree_.at(n);
      if (nd.is_leaf()) {
        cp_[n] = nd.behavior.duration;
        continue;
      }
      double sum = 0, mx = 0, mn = 1e300;
      for (auto c : nd.children) {
        sum += cp_[c];
        mx = std::max(mx, cp_[c]);
        mn = std::min(mn, cp_[c]);
      }
      cp_[n] = nd.kind == node_kind::then_node ? sum : nd.kind == node_kind::or_node ? mn : mx;
    }
    suit_.assign(R_, std::vector<double>(N_, 0));
    capable_.assign(R_, std::vector<char>(N_, 0));
    for (int n = 0; n < N_; ++n) {
      const auto& nd = tree_.at(n);
      if (!nd.is_leaf()) continue;
      const auto& b = nd.behavior;
      auto& li = leaf_[n];
      li.kind = b.kind == "condition"  ? leaf_kind::condition
                : b.kind == "maintain" ? leaf_kind::maintain
                                       : leaf_kind::timed;
      li.duration = b.duration;
      for (auto& p : b.preconditions) li.pre.push_back(task::parse_literal(p));
      for (auto& p : b.effects) li.eff.push_back(task::parse_literal(p));
      li.res.insert(b.resources.begin(), b.resources.end());
      li.joint = b.collab == collaboration::joint;
      li.min_agents = li.joint ? b.min_agents : 1;
      li.max_agents = li.joint ? b.max_agents : 1;
      li.failure_rate = b.failure_rate;
      li.max_retries = b.max_retries;
      li.cond = b.condition;
      // §1 urgency: its duration plus, for every THEN ancestor, the critical paths of the
      // children after the one that holds the leaf.
      double u = b.duration;
      for (node_index child = n, p = nd.parent; p >= 0; child = p, p = tree_.at(p).parent) {
        const auto& pn = tree_.at(p);
        if (pn.kind != node_kind::then_node) continue;
        bool after = false;
        for (auto c : pn.children) {
          if (after) u += cp_[c];
          if (c == child) after = true;
        }
      }
      li.urgency = u;
      for (int r = 0; r < R_; ++r) {
        const auto& rb = robots_[r];
        bool ok = true;
        for (auto& cap : b.capabilities)
          if (std::find(rb.capabilities.begin(), rb.capabilities.end(), cap) == rb.capabilities.end())
            ok = false;
        capable_[r][n] = ok;
        if (ok) ++li.able;
        auto it = rb.suitability.find(b.name);
        double sv = it != rb.suitability.end() ? it->second : b.suitability;
        if (rb.position && !b.object.empty()) {
          auto ob = s.objects.find(b.object);
          if (ob != s.objects.end()) {
            double dx = (*rb.position)[0] - ob->second[0], dy = (*rb.position)[1] - ob->second[1];
            sv = sv / (1.0 + std::sqrt(dx * dx + dy * dy));
          }
        }
        suit_[r][n] = sv;
      }
    }
    c_.assign(R_, std::vector<copy_state>(N_));
    status_.assign(R_, std::vector<status>(N_, status::inactive));
    gclaim_.assign(R_, std::vector<char>(N_, 0));
    held_.assign(R_, std::vector<char>(N_, 0));
    act_.assign(R_, std::vector<activation>(N_));
    remaining_.assign(N_, 0);
    progressed_.assign(N_, 0);
    any_done_.assign(N_, 0);
    any_failed_.assign(N_, 0);
    nrunning_.assign(N_, 0);
    achieved_.assign(N_, 0);
    world_ = s.predicates;
    res_.robots.resize(R_);
    for (int r = 0; r < R_; ++r) res_.robots[r].id = robots_[r].id;
  }

  result run() {
    for (size_t i = 0; i < s_.events.size(); ++i)
      queue_.insert({s_.events[i].at, -1, -1, static_cast<std::uint64_t>(i)});
    propagate();
    check_end();
    long events = 0;
    while (!ended_) {
      // §7.1: the events of this instant, one at a time, each followed by quiescence.
      while (!ended_ && !queue_.empty() && queue_.begin()->t <= now_) {
        event_key k = *queue_.begin();
        queue_.erase(queue_.begin());
        if (++events > opt_.max_events) {
          give_up("too many events");
          return res_;
        }
        deliver(k);
        propagate();
        check_end();
      }
      if (ended_) break;
      // §7.2: rounds until nobody chooses anything.
      rounds();
      if (ended_ || res_.gave_up) break;
      if (queue_.empty()) {
        res_.result = outcome::stalled;
        res_.reason = "nothing scheduled";
        res_.makespan = now_;
        break;
      }
      now_ = std::max(now_, queue_.begin()->t);
    }
    return res_;
  }

 private:
  // ---------------------------------------------------------------- views (§2, §3)

  bool holds(const std::string& p) const {
    auto it = world_.find(p);
    return it != world_.end() && it->second;
  }
  bool holds(const task::literal& l) const { return holds(l.predicate) == l.value; }

  void compute_views() {
    for (int n = 0; n < N_; ++n) {
      any_done_[n] = any_failed_[n] = achieved_[n] = 0;
      nrunning_[n] = 0;
      if (!tree_.at(n).is_leaf()) continue;
      for (int r = 0; r < R_; ++r) {
        const auto& c = c_[r][n];
        if (c.done) any_done_[n] = 1;
        if (c.failed) any_failed_[n] = 1;
        if (c.running) {
          ++nrunning_[n];
          if (c.achieved) achieved_[n] = 1;
        }
      }
    }
    // Statuses, bottom-up (children have higher pre-order indices than their parents).
    for (int r = 0; r < R_; ++r) {
      const std::vector<status> before = status_[r];
      for (int n = N_ - 1; n >= 0; --n) {
        const auto& nd = tree_.at(n);
        if (!nd.is_leaf()) {
          // §2 between steps: a child that has just become active here supersedes what its
          // siblings held.
          for (auto c : nd.children)
            if (status_[r][c] == status::active && before[c] != status::active)
              for (auto o : nd.children)
                if (o != c) held_[r][o] = 0;
        }
        if (nd.is_leaf()) {
          status_[r][n] = any_done_[n]       ? status::done
                          : any_failed_[n]   ? status::failed
                          : c_[r][n].running ? status::active
                                             : status::inactive;
          // §2 between steps: DONE while it ran here (a teammate's end of a joint run included).
          if (status_[r][n] == status::done && before[n] != status::done && c_[r][n].running) held_[r][n] = 1;
          continue;
        }
        status_[r][n] = goal_status(r, n);
        // §2 between steps: a goal that becomes DONE while a child is held is held by its parent.
        if (status_[r][n] == status::done && before[n] != status::done) {
          held_[r][n] = 0;
          for (auto c : nd.children)
            if (held_[r][c]) held_[r][n] = 1;
        }
        // §2 exclusive goal: once ACTIVE on a robot it stays ACTIVE there (claimed) until it is
        // DONE or FAILED.
        if (nd.collab == collaboration::exclusive) gclaim_[r][n] = status_[r][n] == status::active;
      }
    }
    // Remaining work (§1, §2) and progress (§3 OR: part of it DONE): equal on every robot.
    for (int n = N_ - 1; n >= 0; --n) {
      const auto& nd = tree_.at(n);
      progressed_[n] = 0;
      for (auto c : nd.children)
        if (status_[0][c] == status::done || progressed_[c]) progressed_[n] = 1;
      if (status_[0][n] == status::done) {
        remaining_[n] = 0;
        continue;
      }
      if (nd.is_leaf()) {
        remaining_[n] = nd.behavior.duration;
        continue;
      }
      if (nd.kind == node_kind::or_node) {
        double mn = 1e300, mn_all = 1e300;
        for (auto c : nd.children) {
          mn_all = std::min(mn_all, remaining_[c]);
          if (status_[0][c] != status::failed) mn = std::min(mn, remaining_[c]);
        }
        remaining_[n] = mn < 1e300 ? mn : mn_all;
      } else {
        double sum = 0;
        for (auto c : nd.children) sum += remaining_[c];
        remaining_[n] = sum;
      }
    }
    // Activations, top-down: node by node in pre-order, on every robot, so that a joint goal
    // sees its peers' inputs (decided by its ancestors, done before it).
    for (int r = 0; r < R_; ++r)
      for (auto root : tree_.roots()) act_[r][root] = {1.0, true};
    for (int n = 0; n < N_; ++n) {
      const auto& nd = tree_.at(n);
      if (nd.is_leaf()) continue;
      std::vector<double> peers_add(R_, 0);
      if (nd.collab == collaboration::joint) {
        // §3 levels of joint nodes: a joint goal adds its ACTIVE peers' levels (their input,
        // §4) to its own input before applying its rule (a positive input only: Q17).
        for (int r = 0; r < R_; ++r)
          for (int q = 0; q < R_; ++q)
            if (q != r && status_[q][n] == status::active) peers_add[r] += act_[q][n].a;
      }
      for (int r = 0; r < R_; ++r) child_activations(r, n, peers_add[r]);
    }
  }

  status goal_status(int r, node_index n) const {
    const auto& nd = tree_.at(n);
    auto st = [&](node_index c) { return status_[r][c]; };
    bool any_failed = false, all_done = true, any_done = false, all_failed = true, any_active = false;
    for (auto c : nd.children) {
      any_failed |= st(c) == status::failed;
      any_done |= st(c) == status::done;
      all_done &= st(c) == status::done;
      all_failed &= st(c) == status::failed;
      any_active |= st(c) == status::active || (st(c) == status::done && held_[r][c]);
    }
    switch (nd.kind) {
      case node_kind::then_node:
      case node_kind::and_node:
        if (any_failed) return status::failed;
        if (all_done) return status::done;
        break;
      case node_kind::or_node:
        if (any_done) return status::done;
        if (all_failed) return status::failed;
        break;
      case node_kind::while_node:
        if (any_failed) return status::failed;
        if (st(nd.children[0]) == status::done) return status::done;
        break;
      default:
        break;
    }
    if (nd.collab == collaboration::exclusive && gclaim_[r][n]) return status::active;
    return any_active ? status::active : status::inactive;
  }

  /// §2: an exclusive goal yields to any peer's claim while it holds none itself, and to the
  /// claim of a peer with a lower robot index while it holds one.
  bool yields(int r, node_index n) const {
    if (tree_.at(n).collab != collaboration::exclusive) return false;
    for (int q = 0; q < R_; ++q)
      if (q != r && gclaim_[q][n] && (!gclaim_[r][n] || q < r)) return true;
    return false;
  }

  bool active_elsewhere(int r, node_index n) const {
    for (int q = 0; q < R_; ++q) {
      if (q == r) continue;
      if (tree_.at(n).is_leaf()) {
        if (c_[q][n].running && !any_done_[n]) return true;
      } else if (status_[q][n] == status::active) {
        return true;
      }
    }
    return false;
  }

  void child_activations(int r, node_index n, double peers_add) {
    const auto& nd = tree_.at(n);
    const activation in = act_[r][n];
    const double a = in.a > 0 ? in.a + peers_add : in.a;
    const double d = 0.5, beta = 0.5, eps = 1e-9;
    auto give = [&](node_index c, double level, bool enabled) {
      act_[r][c] = {level, enabled && in.e && level > 0};
    };
    const status st = status_[r][n];
    if (st == status::done || st == status::failed || !(a > 0) || yields(r, n)) {
      for (auto c : nd.children) act_[r][c] = {0, false};
      return;
    }
    auto cst = [&](node_index c) { return status_[r][c]; };
    switch (nd.kind) {
      case node_kind::then_node: {
        size_t k = 0;
        while (k < nd.children.size() && cst(nd.children[k]) == status::done) ++k;
        for (size_t i = 0; i < nd.children.size(); ++i) {
          if (i == k)
            give(nd.children[i], a, true);
          else if (i == k + 1)
            give(nd.children[i], a * d, false);
          else
            act_[r][nd.children[i]] = {0, false};
        }
        break;
      }
      case node_kind::or_node: {
        int chosen = -1;
        // §3 OR: the first alternative with part of it DONE keeps it; else the first ACTIVE one.
        for (size_t i = 0; i < nd.children.size() && chosen < 0; ++i)
          if (cst(nd.children[i]) != status::failed && progressed_[nd.children[i]])
            chosen = static_cast<int>(i);
        for (size_t i = 0; i < nd.children.size() && chosen < 0; ++i) {
          auto c = nd.children[i];
          // §3 OR: a FAILED child's claims count for nothing (§4).
          if (cst(c) != status::failed && (cst(c) == status::active || active_elsewhere(r, c)))
            chosen = static_cast<int>(i);
        }
        if (chosen >= 0) {
          for (size_t i = 0; i < nd.children.size(); ++i) {
            if (static_cast<int>(i) == chosen)
              give(nd.children[i], a, true);
            else
              act_[r][nd.children[i]] = {0, false};
          }
        } else {
          double cmin = 1e300;
          for (auto c : nd.children)
            if (cst(c) != status::failed) cmin = std::min(cmin, remaining_[c]);
          for (auto c : nd.children) {
            if (cst(c) == status::failed)
              act_[r][c] = {0, false};
            else
              give(c, a * (cmin + eps) / (remaining_[c] + eps), true);
          }
        }
        break;
      }
      case node_kind::and_node:
        for (auto c : nd.children) {
          if (cst(c) == status::done)
            act_[r][c] = {0, false};
          else if (cst(c) == status::active)
            give(c, a * (1 + beta), true);
          else
            give(c, a, true);
        }
        break;
      case node_kind::while_node: {
        auto x = nd.children[0], c = nd.children[1];
        if (cst(x) == status::done) {
          act_[r][x] = act_[r][c] = {0, false};
          break;
        }
        give(c, a, true);
        bool held = cst(c) == status::done || (tree_.at(c).is_leaf() ? achieved_[c] != 0 : false);
        if (held)
          give(x, a, true);
        else
          give(x, a * d, false);
        break;
      }
      default:
        break;
    }
  }

  /// §3 levels of joint nodes: the input plus the levels its ACTIVE peers report. A leaf acts on
  /// the activation it receives (§3 "A leaf receives its activation ...: level 0: the run is
  /// aborted"): with input level 0 it is withdrawn, whatever its peers add.
  double seen_level(int r, node_index n) const {
    double l = act_[r][n].a;
    if (!leaf_[n].joint || !(l > 0)) return l;
    for (int q = 0; q < R_; ++q)
      if (q != r && c_[q][n].running) l += act_[q][n].a;
    return l;
  }

  // ---------------------------------------------------------------- reactions

  void trace(int r, node_index n, const std::string& ev, const std::string& detail = "") {
    res_.trace.push_back({now_, r, n, ev, detail});
  }

  void credit(int r, node_index n) {
    res_.robots[r].behaviors.push_back(tree_.at(n).name);
    res_.robots[r].nodes.push_back(tree_.at(n).id);
  }

  void stop_timer(int r, node_index n) {
    auto& c = c_[r][n];
    if (c.timer) queue_.erase({c.timer_at, r, n, c.timer});
    c.timer = 0;
    if (c.progressing) c.work_left -= (now_ - c.seg_start) * robots_[r].speed;
    c.progressing = false;
  }

  void end_run(int r, node_index n) {
    auto& c = c_[r][n];
    stop_timer(r, n);
    c.running = false;
    c.suspended = false;
    c.waiting = false;
    c.achieved = false;
    c.working = false;
  }

  void succeed(int r, node_index n) {
    auto& c = c_[r][n];
    if (!leaf_[n].joint) {
      for (int q = 0; q < R_; ++q)
        if (c_[q][n].done) ++res_.duplicates;
    }
    credit(r, n);
    if (leaf_[n].joint)
      for (int q = 0; q < R_; ++q)
        if (q != r && c_[q][n].running) credit(q, n);
    end_run(r, n);
    c.done = true;
    held_[r][n] = 1;  // §2 between steps: done through this robot's work
    trace(r, n, "end");
  }

  /// §2 between steps: robot r has decided; every goal under which it runs nothing, and has
  /// started nothing in this decision (`started`: a start that ended at once counts), lets go of
  /// what its children held.
  bool let_go(int r, const std::set<node_index>& started = {}) {
    bool released = false;
    std::vector<char> runs(N_, 0);
    for (int n = N_ - 1; n >= 0; --n) {
      const auto& nd = tree_.at(n);
      if (nd.is_leaf()) {
        runs[n] = c_[r][n].running || started.count(n);
        continue;
      }
      for (auto c : nd.children) runs[n] |= runs[c];
      if (!runs[n])
        for (auto c : nd.children) {
          released |= held_[r][c] && status_[r][n] != status::done;
          held_[r][c] = 0;
        }
    }
    return released;
  }

  void world_set(const std::string& p, bool v) {
    bool before = holds(p);
    world_[p] = v;
    if (before == v) return;
    res_.trace.push_back({now_, -1, -1, "world", p + (v ? "=true" : "=false")});
    for (int r = 0; r < R_; ++r) {
      for (int n = 0; n < N_; ++n) {
        auto& c = c_[r][n];
        if (!c.running || leaf_[n].cond != p) continue;
        if (leaf_[n].kind == leaf_kind::maintain) {
          if (!v && c.achieved) {
            c.achieved = false;
            c.working = true;
            c.work_left = leaf_[n].duration;
            trace(r, n, "lost");
          } else if (v && !c.achieved && c.working) {
            stop_timer(r, n);
            c.working = false;
            c.achieved = true;
            trace(r, n, "achieved");
          }
        } else if (leaf_[n].kind == leaf_kind::condition && v && !c.suspended) {
          succeed(r, n);
        }
      }
    }
  }

  void propagate() {
    for (int pass = 0; pass < 10000; ++pass) {
      compute_views();
      bool changed = false;
      for (int r = 0; r < R_; ++r) {
        for (int n = 0; n < N_; ++n) {
          auto& c = c_[r][n];
          if (!c.running) continue;
          if (any_done_[n]) {  // §4 DONE adopted: the run stops, cancelled
            end_run(r, n);
            trace(r, n, "done");
            changed = true;
            continue;
          }
          if (any_failed_[n]) {
            end_run(r, n);
            trace(r, n, "abort", "failed on a teammate");
            changed = true;
            continue;
          }
          const activation& a = act_[r][n];
          double level = seen_level(r, n);
          if (!(level > 0)) {
            if (leaf_[n].kind == leaf_kind::maintain && c.achieved) {
              end_run(r, n);
              c.done = true;
              held_[r][n] = 1;
              credit(r, n);
              trace(r, n, "released");
            } else {
              end_run(r, n);
              trace(r, n, "abort", "level 0");
            }
            changed = true;
          } else if (!a.e && !c.suspended) {
            c.suspended = true;
            trace(r, n, "suspend");
            changed = true;
          } else if (a.e && c.suspended) {
            c.suspended = false;
            trace(r, n, "resume");
            changed = true;
            if (leaf_[n].kind == leaf_kind::condition && holds(leaf_[n].cond)) succeed(r, n);
          }
        }
      }
      if (!changed) break;
    }
    update_progress();
  }

  void update_progress() {
    for (int r = 0; r < R_; ++r) {
      for (int n = 0; n < N_; ++n) {
        auto& c = c_[r][n];
        if (!c.running) continue;
        const auto& li = leaf_[n];
        bool waiting = li.joint && nrunning_[n] < li.min_agents;
        if (waiting != c.waiting) {
          c.waiting = waiting;
          trace(r, n, waiting ? "wait" : "join");
        }
        bool has_work = li.kind == leaf_kind::timed || (li.kind == leaf_kind::maintain && c.working);
        bool should = has_work && !c.suspended && !waiting;
        if (should && !c.progressing) {
          c.progressing = true;
          c.seg_start = now_;
          c.timer = next_token_++;
          c.timer_at = now_ + c.work_left / robots_[r].speed;
          queue_.insert({c.timer_at, r, n, c.timer});
        } else if (!should && c.progressing) {
          stop_timer(r, n);
          // §6 "Paused, it stops restoring": a paused maintenance behavior gives up the making
          // or restoring under way and starts it again, its whole duration, when resumed
          // (QUESTIONS.md Q5).
          if (li.kind == leaf_kind::maintain) c.work_left = li.duration;
        }
      }
    }
  }

  void deliver(const event_key& k) {
    if (k.robot < 0) {  // a world event
      for (auto& [p, v] : s_.events[k.token].set) world_set(p, v);
      return;
    }
    int r = k.robot;
    node_index n = k.node;
    auto& c = c_[r][n];
    if (!c.running || c.timer != k.token) return;
    c.timer = 0;
    c.progressing = false;
    c.work_left = 0;
    const auto& li = leaf_[n];
    if (li.kind == leaf_kind::maintain) {
      c.working = false;
      c.achieved = true;
      trace(r, n, "achieved");
      world_set(li.cond, true);
      return;
    }
    // §6 timed: one draw at the end of each run.
    std::uint64_t sd = seed_ * 0x9E3779B97F4A7C15ULL ^ (static_cast<std::uint64_t>(r) << 40) ^
                       (static_cast<std::uint64_t>(n) << 16) ^ static_cast<std::uint64_t>(c.starts);
    std::mt19937_64 rng(sd);
    double u = std::uniform_real_distribution<double>(0, 1)(rng);
    if (u < li.failure_rate) {
      end_run(r, n);
      ++c.failures;
      if (c.failures > li.max_retries) {
        c.failed = true;
        trace(r, n, "failed");
      } else {
        trace(r, n, "fail");
      }
      return;
    }
    succeed(r, n);
    for (auto& e : li.eff) world_set(e.predicate, e.value);
  }

  void check_end() {
    if (ended_) return;
    bool all_done = true, any_failed = false;
    for (auto root : tree_.roots()) {
      all_done &= status_[0][root] == status::done;
      any_failed |= status_[0][root] == status::failed;
    }
    if (any_failed) {
      ended_ = true;
      res_.result = outcome::failed;
      res_.reason = "a root failed";
      res_.makespan = now_;
    } else if (all_done) {
      ended_ = true;
      res_.result = outcome::done;
      res_.makespan = now_;
    }
  }

  void give_up(const std::string& why) {
    res_.gave_up = true;
    res_.result = outcome::stalled;
    res_.reason = "oracle gave up: " + why;
    res_.makespan = now_;
    ended_ = true;
  }

  // ---------------------------------------------------------------- choosing (§5)

  bool runs_nothing(int r) const {
    for (int n = 0; n < N_; ++n)
      if (c_[r][n].running) return false;
    return true;
  }

  bool claimed(int r, node_index n) const {
    int peers = 0;
    for (int q = 0; q < R_; ++q)
      if (q != r && c_[q][n].running) ++peers;
    return leaf_[n].joint ? peers >= leaf_[n].max_agents : peers > 0;
  }

  std::vector<choice_item> choose(int r) const {
    struct cand {
      node_index n;
      double score;
      double urgency;
    };
    std::vector<cand> el;
    for (int n = 0; n < N_; ++n) {
      if (!tree_.at(n).is_leaf()) continue;
      const auto& li = leaf_[n];
      if (!act_[r][n].e) continue;
      double level = seen_level(r, n);
      if (!(level > 0)) continue;
      if (any_done_[n] || any_failed_[n] || c_[r][n].running) continue;
      if (claimed(r, n)) continue;
      if (!capable_[r][n]) continue;
      if (li.joint && li.able < li.min_agents) continue;
      bool pre = true;
      for (auto& l : li.pre) pre &= holds(l);
      if (!pre) continue;
      el.push_back({n, level * suit_[r][n], li.urgency});
    }
    std::sort(el.begin(), el.end(), [](const cand& x, const cand& y) {
      if (x.score != y.score) return x.score > y.score;
      if (x.urgency != y.urgency) return x.urgency > y.urgency;
      return x.n < y.n;
    });
    if (el.empty()) return {};
    std::vector<char> left_out(el.size(), 0);  // others' spread leaves (§5 Spreading, 4)
    if (runs_nothing(r)) {
      // §5 Spreading. 1: the leaves tied with the best, in node order, but of alternatives of
      // one OR only the first.
      std::vector<size_t> tied;
      for (size_t i = 0; i < el.size() && el[i].score == el[0].score && el[i].urgency == el[0].urgency; ++i)
        tied.push_back(i);
      std::sort(tied.begin(), tied.end(), [&](size_t x, size_t y) { return el[x].n < el[y].n; });
      std::vector<size_t> spread;
      for (size_t i : tied) {
        bool alt = false;
        for (size_t j : spread) alt |= alternatives(el[i].n, el[j].n);
        if (!alt) spread.push_back(i);
      }
      // 2: places, one a leaf, or a joint leaf as many as it still needs agents.
      std::vector<int> begin(spread.size()), width(spread.size());
      int total = 0;
      for (size_t k = 0; k < spread.size(); ++k) {
        node_index n = el[spread[k]].n;
        int w = 1;
        if (leaf_[n].joint) {
          int engaged = 0;
          for (int q = 0; q < R_; ++q)
            if (q != r && c_[q][n].running) ++engaged;
          w = std::max(1, leaf_[n].min_agents - engaged);
        }
        begin[k] = total;
        width[k] = w;
        total += w;
      }
      // 3: this robot's place among the idle teammates able to do the first spread leaf.
      node_index first = el[spread[0]].n;
      int place = 0, idle = 1;
      for (int q = 0; q < R_; ++q) {
        if (q == r || !runs_nothing(q) || !capable_[q][first]) continue;
        ++idle;
        if (suit_[q][first] > suit_[r][first] || (suit_[q][first] == suit_[r][first] && q < r)) ++place;
      }
      if (place >= total) return {};
      size_t mine = 0;
      for (size_t k = 0; k < spread.size(); ++k)
        if (begin[k] <= place && place < begin[k] + width[k]) mine = k;
      // 4: the spread leaves whose places begin below the number of those robots are theirs.
      for (size_t k = 0; k < spread.size(); ++k)
        if (k != mine && begin[k] < idle) left_out[spread[k]] = 1;
      // The robot's own spread leaf first.
      size_t at = spread[mine];
      auto item = el[at];
      el.erase(el.begin() + static_cast<long>(at));
      el.insert(el.begin(), item);
      char lo = left_out[at];
      left_out.erase(left_out.begin() + static_cast<long>(at));
      left_out.insert(left_out.begin(), lo);
    }
    // §5 Starting: the walk takes each leaf whose resources are free, unless it is an
    // alternative of a leaf already taken in this walk.
    std::set<std::string> used;
    for (int n = 0; n < N_; ++n)
      if (c_[r][n].running) used.insert(leaf_[n].res.begin(), leaf_[n].res.end());
    std::vector<choice_item> out;
    for (size_t i = 0; i < el.size(); ++i) {
      const auto& e = el[i];
      if (left_out[i]) continue;
      bool free = true;
      for (auto& x : leaf_[e.n].res) free &= !used.count(x);
      if (!free) continue;
      bool alt = false;
      for (auto& o : out) alt |= alternatives(e.n, o.n);
      if (alt) continue;
      used.insert(leaf_[e.n].res.begin(), leaf_[e.n].res.end());
      out.push_back({e.n, e.score});
    }
    return out;
  }

  /// Two leaves under different children of one OR (their nearest common ancestor is an OR).
  bool alternatives(node_index a, node_index b) const {
    return a != b && tree_.at(common_ancestor(a, b)).kind == node_kind::or_node;
  }

  node_index common_ancestor(node_index a, node_index b) const {
    std::set<node_index> up;
    for (node_index x = a; x >= 0; x = tree_.at(x).parent) up.insert(x);
    for (node_index x = b; x >= 0; x = tree_.at(x).parent)
      if (up.count(x)) return x;
    return a;
  }

  bool start(int r, node_index n) {
    auto& c = c_[r][n];
    // §5 Starting: refused if running, DONE, FAILED, level 0 or claimed by the time it arrives.
    bool done = false, failed = false;
    for (int q = 0; q < R_; ++q) {
      done |= c_[q][n].done;
      failed |= c_[q][n].failed;
    }
    if (c.running || done || failed || !(seen_level(r, n) > 0) || claimed(r, n)) {
      trace(r, n, "refused");
      return false;
    }
    const auto& li = leaf_[n];
    c.running = true;
    c.suspended = false;
    c.waiting = false;
    c.progressing = false;
    ++c.starts;
    trace(r, n, "start");
    // §2: its goals are ACTIVE here from this start on, however soon it ends; an exclusive one
    // stays so (claimed) until it is DONE or FAILED, even when the leaf ends at once.
    for (node_index g = tree_.at(n).parent; g >= 0; g = tree_.at(g).parent)
      if (tree_.at(g).collab == collaboration::exclusive) gclaim_[r][g] = 1;
    // §6: a start that arrives when the leaf has a level but is not enabled (a stale choice) is
    // accepted, and the behavior is suspended at once.
    if (!act_[r][n].e) {
      c.suspended = true;
      trace(r, n, "suspend");
    }
    switch (li.kind) {
      case leaf_kind::timed:
        c.work_left = li.duration;
        break;
      case leaf_kind::condition:  // §6: at once if it holds at start; paused, it waits
        if (holds(li.cond) && !c.suspended) succeed(r, n);
        break;
      case leaf_kind::maintain:
        if (holds(li.cond)) {
          c.achieved = true;
          c.working = false;
          trace(r, n, "achieved");
        } else {
          c.achieved = false;
          c.working = true;
          c.work_left = li.duration;
        }
        break;
    }
    return true;
  }

  void rounds() {
    int count = 0;
    while (!ended_) {
      std::vector<std::vector<choice_item>> ch(R_);
      std::vector<int> order;
      for (int r = 0; r < R_; ++r) {
        ch[r] = choose(r);
        if (!ch[r].empty()) order.push_back(r);
      }
      ++res_.rounds;  // the round that chooses nothing counts too
      // §2 between steps: a robot that takes nothing this round lets go at once.
      // What that frees (an OR's other alternatives) is chosen from in another round.
      bool let = false;
      for (int r = 0; r < R_; ++r)
        if (ch[r].empty() && let_go(r)) let = true;
      if (let) propagate();
      if (order.empty() && !let) return;
      std::stable_sort(order.begin(), order.end(), [&](int x, int y) {
        if (ch[x][0].score != ch[y][0].score) return ch[x][0].score > ch[y][0].score;
        return x < y;
      });
      if (++count > opt_.max_rounds_per_instant) {
        give_up("too many rounds at one instant");
        return;
      }
      for (int r : order) {
        std::set<node_index> started;
        for (auto& item : ch[r])
          if (start(r, item.n)) started.insert(item.n);
        let_go(r, started);
        propagate();
        check_end();
        if (ended_) return;
      }
    }
  }

  const task::scenario_spec& s_;
  options opt_;
  task::task_tree tree_;
  std::vector<task::robot_spec> robots_;
  int R_ = 0, N_ = 0;
  std::uint64_t seed_ = 1;
  std::vector<leaf_info> leaf_;
  std::vector<double> cp_;
  std::vector<std::vector<double>> suit_;
  std::vector<std::vector<char>> capable_;
  std::vector<std::vector<copy_state>> c_;
  std::vector<std::vector<status>> status_;
  std::vector<std::vector<char>> gclaim_;  // exclusive goals: claimed on this robot (§2)
  std::vector<std::vector<char>> held_;    // DONE through this robot's work, held by its parent (§2)
  std::vector<std::vector<activation>> act_;
  std::vector<double> remaining_;
  std::vector<char> progressed_;  // part of it DONE (team view)
  std::vector<char> any_done_, any_failed_, achieved_;
  std::vector<int> nrunning_;
  std::map<std::string, bool> world_;
  std::set<event_key> queue_;
  double now_ = 0;
  std::uint64_t next_token_ = 1;
  bool ended_ = false;
  result res_;
};

}  // namespace

std::vector<task::robot_spec> team_in_order(const task::scenario_spec& scenario) {
  auto robots = scenario.robots;
  if (robots.empty()) {
    task::robot_spec r;
    r.id = "r1";
    robots.push_back(r);
  }
  std::stable_sort(robots.begin(), robots.end(), [](const task::robot_spec& a, const task::robot_spec& b) {
    return task::robot_id_less(a.id, b.id);
  });
  return robots;
}

result run(const task::scenario_spec& scenario, const options& opt) {
  return model(scenario, opt).run();
}

std::string format_trace(const result& r, const task::scenario_spec& scenario) {
  auto tree = task::task_tree::build(scenario.task);
  std::ostringstream out;
  out << "oracle: " << to_string(r.result) << " (" << r.reason << ") makespan " << r.makespan << "\n";
  for (const auto& e : r.trace) {
    char t[32];
    std::snprintf(t, sizeof t, "%8.3f", e.t);
    out << "[" << t << "] " << (e.robot >= 0 ? r.robots.at(static_cast<size_t>(e.robot)).id : "world") << " "
        << e.event;
    if (e.node >= 0) out << " " << tree.at(e.node).label() << " (" << tree.at(e.node).id << ")";
    if (!e.detail.empty()) out << " " << e.detail;
    out << "\n";
  }
  for (const auto& rb : r.robots) {
    out << "robot " << rb.id << ":";
    for (auto& b : rb.behaviors) out << " " << b;
    out << "\n";
  }
  return out.str();
}

}  // namespace teamtree::oracle
