#include "teamtree/task/between_steps.hpp"

namespace teamtree::task {

void note_child_report(child_views& children, size_t i, const child_view& r) {
  const child_view& c = children[i];
  bool was_done = c.status == node_status::done;
  bool was_active_here = c.active_here;
  bool held = false;
  if (r.status == node_status::done) {
    held = r.held_here && (!was_done || c.held_here);
  } else if (r.status == node_status::inactive && r.held_here && (was_active_here || c.held_here)) {
    // Let go of while the robot went on next to it: held until that start supersedes it, and
    // not at all when it already has (a sibling is active here).
    held = children.active_here() == (was_active_here ? 1u : 0u);
  }
  child_view v = r;
  v.held_here = held;
  children.set(i, v);
  if (r.active_here && !was_active_here) {
    auto superseded = children.held();  // a copy: releasing changes the list
    for (size_t j : superseded)
      if (j != i) {
        child_view h = children[j];
        h.held_here = false;
        children.set(j, h);
      }
  }
}

void note_child_report(std::vector<child_view>& children, size_t i, const child_view& r) {
  child_views views(std::move(children));
  note_child_report(views, i, r);
  children = std::move(views).release();
}

std::vector<size_t> let_go(child_views& children) {
  auto held = children.held();  // a copy: releasing changes the list
  for (size_t i : held) {
    child_view h = children[i];
    h.held_here = false;
    children.set(i, h);
  }
  std::vector<size_t> on;
  for (size_t i = 0; i < children.size(); ++i)
    if (children[i].active_here && children[i].status != node_status::done) on.push_back(i);
  return on;
}

std::vector<size_t> let_go(std::vector<child_view>& children) {
  child_views views(std::move(children));
  auto on = let_go(views);
  children = std::move(views).release();
  return on;
}

namespace {
// The ancestor of `n` at depth `d` (n's own depth or less).
node_index at_depth(const task_tree& tree, node_index n, int d) {
  while (tree.at(n).depth > d) n = tree.at(n).parent;
  return n;
}
}  // namespace

std::optional<node_index> let_go_target(const task_tree& tree, node_index finished,
                                        const std::vector<node_index>& working) {
  const tree_node& f = tree.at(finished);
  if (f.parent < 0) return std::nullopt;
  node_index target = at_depth(tree, finished, 0);  // its root: nothing shared
  int target_depth = 0;
  for (node_index k : working) {
    if (k == finished) continue;
    // The deepest common ancestor of finished and k.
    int d = std::min(f.depth, tree.at(k).depth);
    node_index a = at_depth(tree, finished, d), b = at_depth(tree, k, d);
    while (a != b && a >= 0 && b >= 0) {
      a = tree.at(a).parent;
      b = tree.at(b).parent;
    }
    if (a < 0 || b < 0 || a != b) continue;  // another root
    if (a == f.parent) return std::nullopt;  // k goes on next to finished
    int below = tree.at(a).depth + 1;        // the child of that goal on finished's path
    if (below > target_depth) {
      target_depth = below;
      target = at_depth(tree, finished, below);
    }
  }
  if (target == finished) return std::nullopt;
  return target;
}

}  // namespace teamtree::task
