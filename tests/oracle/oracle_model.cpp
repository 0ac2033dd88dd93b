// The model set up from a scenario, the loop over instants (§7), and the reactions of running
// leaves to every act or event until nothing changes: the runtime's quiescent point.
#include "oracle_model.hpp"

#include <algorithm>
#include <cmath>
#include <random>

namespace teamtree::oracle::detail {

model::model(const task::scenario_spec& s, const options& o)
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

result model::run() {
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

void model::trace(int r, node_index n, const std::string& ev, const std::string& detail) {
  res_.trace.push_back({now_, r, n, ev, detail});
}

void model::credit(int r, node_index n) {
  res_.robots[r].behaviors.push_back(tree_.at(n).name);
  res_.robots[r].nodes.push_back(tree_.at(n).id);
}

void model::stop_timer(int r, node_index n) {
  auto& c = c_[r][n];
  if (c.timer) queue_.erase({c.timer_at, r, n, c.timer});
  c.timer = 0;
  if (c.progressing) c.work_left -= (now_ - c.seg_start) * robots_[r].speed;
  c.progressing = false;
}

void model::end_run(int r, node_index n) {
  auto& c = c_[r][n];
  stop_timer(r, n);
  c.running = false;
  c.suspended = false;
  c.waiting = false;
  c.achieved = false;
  c.working = false;
}

void model::succeed(int r, node_index n) {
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

bool model::let_go(int r, const std::set<node_index>& started) {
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

void model::world_set(const std::string& p, bool v) {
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

void model::propagate() {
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

void model::update_progress() {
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

void model::deliver(const event_key& k) {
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

void model::check_end() {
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

void model::give_up(const std::string& why) {
  res_.gave_up = true;
  res_.result = outcome::stalled;
  res_.reason = "oracle gave up: " + why;
  res_.makespan = now_;
  ended_ = true;
}

}  // namespace teamtree::oracle::detail
