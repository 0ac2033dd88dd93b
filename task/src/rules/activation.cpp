#include "teamtree/task/activation.hpp"

#include <algorithm>
#include <limits>

#include "teamtree/task/child_views.hpp"

namespace teamtree::task {

std::string to_string(node_status s) {
  switch (s) {
    case node_status::inactive:
      return "inactive";
    case node_status::active:
      return "active";
    case node_status::done:
      return "done";
    case node_status::failed:
      return "failed";
  }
  return "?";
}

namespace {

std::vector<activation> rule_of(node_kind k, activation in, const std::vector<child_view>& children,
                                const rule_params& p) {
  switch (k) {
    case node_kind::then_node:
      return rules::then_rule(in, children, p);
    case node_kind::or_node:
      return rules::or_rule(in, children, p);
    case node_kind::and_node:
      return rules::and_rule(in, children, p);
    case node_kind::while_node:
      return rules::while_rule(in, children, p);
    case node_kind::behavior:
      break;
  }
  return std::vector<activation>(children.size());
}

// A goal that may not run yet (a later THEN step, a WHILE's x while c does not hold) passes
// its level on, not enabled, to the children it would enable first, which see the task
// coming, and to those working here, which need it to suspend. The others get nothing:
// nothing under it may start, and their levels would change at every change above, all
// through each later subtree at each step of the task, read by nobody but the live view.
activation demoted(activation out, bool child_active_here) {
  return out.enabled || child_active_here ? activation{out.level, false} : activation{};
}

}  // namespace

std::vector<activation> child_activations(node_kind k, activation in, node_status self,
                                          const std::vector<child_view>& children, const rule_params& p) {
  // A node that is DONE or FAILED, or receives nothing, sends 0 to all its children.
  if (self == node_status::done || self == node_status::failed || in.level <= 0)
    return std::vector<activation>(children.size());
  // Each rule's levels do not depend on whether the goal is enabled, and it enables a child
  // only if the goal is: worked out once as if enabled, the children are then demoted here.
  auto out = rule_of(k, activation{in.level, true}, children, p);
  if (in.enabled) return out;
  for (size_t i = 0; i < out.size(); ++i) out[i] = demoted(out[i], children[i].active_here);
  return out;
}

bool activates_per_child(node_kind k) {
  return k == node_kind::then_node || k == node_kind::and_node;
}

activation child_activation(node_kind k, activation in, node_status self, const child_views& c, size_t i,
                            const rule_params& p) {
  if (self == node_status::done || self == node_status::failed || in.level <= 0 || !activates_per_child(k))
    return {};
  activation as_enabled{in.level, true};
  activation out = k == node_kind::then_node ? rules::then_step(as_enabled, c.first_open(), i, p)
                                             : rules::and_step(as_enabled, c[i], p);
  return in.enabled ? out : demoted(out, c[i].active_here);
}

node_status goal_status(node_kind k, const child_views& c) {
  switch (k) {
    case node_kind::then_node:
    case node_kind::and_node:
      if (c.failed()) return node_status::failed;
      if (c.done() == c.size()) return node_status::done;
      break;
    case node_kind::or_node:
      if (c.done()) return node_status::done;
      if (c.failed() == c.size()) return node_status::failed;
      break;
    case node_kind::while_node:
      // DONE when x is DONE while c held; FAILED when either is FAILED.
      if (c.failed()) return node_status::failed;
      if (c.size() == 2 && c[0].status == node_status::done) return node_status::done;
      break;
    case node_kind::behavior:
      break;
  }
  return c.busy() ? node_status::active : node_status::inactive;
}

node_status goal_status(node_kind k, const std::vector<child_view>& children) {
  return goal_status(k, child_views(children));
}

double remaining_work(node_kind k, const std::vector<child_view>& children) {
  if (k == node_kind::or_node) {
    double best = std::numeric_limits<double>::infinity();
    for (const auto& c : children) {
      if (c.status == node_status::done) return 0;
      if (c.status != node_status::failed) best = std::min(best, c.remaining);
    }
    return best;
  }
  double sum = 0;
  for (const auto& c : children)
    if (c.status != node_status::done) sum += c.remaining;
  return sum;
}

std::vector<double> initial_remaining(const task_tree& tree) {
  std::vector<double> out(tree.size());
  // Pre-order puts children after their parent: walk backwards.
  for (size_t i = tree.size(); i-- > 0;) {
    const tree_node& n = tree.at(static_cast<node_index>(i));
    if (n.is_leaf()) {
      out[i] = n.behavior.duration;
      continue;
    }
    std::vector<child_view> cs(n.children.size());
    for (size_t c = 0; c < cs.size(); ++c) cs[c].remaining = out[static_cast<size_t>(n.children[c])];
    out[i] = remaining_work(n.kind, cs);
  }
  return out;
}

}  // namespace teamtree::task
