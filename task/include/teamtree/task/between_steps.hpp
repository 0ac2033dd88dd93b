#pragma once
// A shared goal between its steps (docs/semantics.md §2, "Between steps").
//
// §2 makes a shared goal ACTIVE here while one of its children is. Between one leaf's end and
// the robot's next start none is, so every goal above went to "not active" and back at each
// step: two reports a goal, up to the root, and an AND's boost and an OR's choice lost their
// hold for that moment. A child that becomes DONE through this robot's work is held instead:
// it keeps its parent ACTIVE here until the robot starts something else under that parent (the
// start supersedes it) or decides to go elsewhere and tells the goal to let go (let_go_target).

#include <optional>
#include <vector>

#include "teamtree/task/activation.hpp"
#include "teamtree/task/child_views.hpp"
#include "teamtree/task/task_tree.hpp"

namespace teamtree::task {

/// A goal's view of its child `i` after the child's report `r`. The child is held when the
/// report that makes it DONE says so; a later report may let go of it, never hold it again. A
/// child let go of while the robot went on next to it (INACTIVE, held, after it was active
/// here) is held too, unless a sibling is already active here. A child that becomes active
/// here supersedes what its siblings held.
void note_child_report(child_views& children, size_t i, const child_view& r);
void note_child_report(std::vector<child_view>& children, size_t i, const child_view& r);

/// The robot lets go of what it held under a goal: every held child is released. Returns the
/// children to pass it on to: those still active here and not DONE (a goal above a held one).
std::vector<size_t> let_go(child_views& children);
std::vector<size_t> let_go(std::vector<child_view>& children);

/// After `finished` ended DONE here and the robot decided, with `working` its leaves running or
/// just started: the node to tell to let go, or none when a working leaf goes on under
/// finished's parent (the start supersedes the hold there) or finished is a root. It is the
/// child, on finished's path, of the deepest goal shared with a working leaf (that goal and
/// those above stay active through it), or finished's root when none is shared.
std::optional<node_index> let_go_target(const task_tree& tree, node_index finished,
                                        const std::vector<node_index>& working);

}  // namespace teamtree::task
