#include "teamtree/task/activation.hpp"

#include <algorithm>
#include <limits>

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
  // A goal that may not run yet (a later THEN step, a WHILE's x while c does not hold) passes
  // its level on, not enabled, to the children it would enable first, which see the task
  // coming, and to those working here, which need it to suspend. The others get nothing:
  // nothing under it may start, and their levels would change at every change above, all
  // through each later subtree at each step of the task, read by nobody but the live view.
  for (size_t i = 0; i < out.size(); ++i)
    out[i] = out[i].enabled || children[i].active_here ? activation{out[i].level, false} : activation{};
  return out;
}

node_status goal_status(node_kind k, const std::vector<child_view>& children) {
  size_t done = 0, failed = 0;
  bool active = false;
  for (const auto& c : children) {
    done += c.status == node_status::done;
    failed += c.status == node_status::failed;
    active = active || c.active_here || c.held_here;
  }
  switch (k) {
    case node_kind::then_node:
    case node_kind::and_node:
      if (failed) return node_status::failed;
      if (done == children.size()) return node_status::done;
      break;
    case node_kind::or_node:
      if (done) return node_status::done;
      if (failed == children.size()) return node_status::failed;
      break;
    case node_kind::while_node:
      // DONE when x is DONE while c held; FAILED when either is FAILED.
      if (failed) return node_status::failed;
      if (children.size() == 2 && children[0].status == node_status::done) return node_status::done;
      break;
    case node_kind::behavior:
      break;
  }
  return active ? node_status::active : node_status::inactive;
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
