// What each robot's copy of each node sees (its team view, §2) and the activation it sends
// (§3), recomputed from the state after every act or event.
#include <algorithm>
#include <cmath>

#include "oracle_model.hpp"

namespace teamtree::oracle::detail {

bool model::holds(const std::string& p) const {
  auto it = world_.find(p);
  return it != world_.end() && it->second;
}

bool model::holds(const task::literal& l) const {
  return holds(l.predicate) == l.value;
}

void model::compute_views() {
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

status model::goal_status(int r, node_index n) const {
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

bool model::yields(int r, node_index n) const {
  if (tree_.at(n).collab != collaboration::exclusive) return false;
  for (int q = 0; q < R_; ++q)
    if (q != r && gclaim_[q][n] && (!gclaim_[r][n] || q < r)) return true;
  return false;
}

bool model::active_elsewhere(int r, node_index n) const {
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

void model::child_activations(int r, node_index n, double peers_add) {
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

double model::seen_level(int r, node_index n) const {
  double l = act_[r][n].a;
  if (!leaf_[n].joint || !(l > 0)) return l;
  for (int q = 0; q < R_; ++q)
    if (q != r && c_[q][n].running) l += act_[q][n].a;
  return l;
}

}  // namespace teamtree::oracle::detail
