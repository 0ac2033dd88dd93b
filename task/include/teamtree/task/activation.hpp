#pragma once
// The activation rules of docs/semantics.md §2–§3 as pure functions: what a goal node sends each child,
// and the status it reports upward, from what its children report. The node actors call these;
// they hold no rule of their own.

#include <cstdint>
#include <string_view>
#include <vector>

#include "teamtree/task/expr.hpp"
#include "teamtree/task/rule_params.hpp"
#include "teamtree/task/task_tree.hpp"

namespace teamtree::task {

enum class node_status : std::uint8_t { inactive, active, done, failed };

std::string to_string(node_status s);

/// An activation message: level a ≥ 0 and whether the receiver may run now.
struct activation {
  double level = 0;
  bool enabled = false;
  bool operator==(const activation& o) const { return level == o.level && enabled == o.enabled; }
  bool operator!=(const activation& o) const { return !(*this == o); }
};

/// What a goal knows of one child: its team view, as the child reports it.
struct child_view {
  node_status status = node_status::inactive;  // DONE if done here or at any peer
  bool active_here = false;                    // some robot-local work under it is ACTIVE
  bool active_elsewhere = false;               // a peer reports ACTIVE on it
  bool achieved = false;                       // a maintained condition holds (WHILE's c)
  double remaining = 0;                        // work still needed along its cheapest choices
  bool progressed = false;                     // part of it is DONE (team view): an OR keeps to it
  // DONE through this robot's work, which may go on next to it: keeps a goal ACTIVE here
  // between its steps (docs/semantics.md §2, "Between steps"; task/between_steps.hpp).
  bool held_here = false;
};

class child_views;

/// The activation for each child of a goal of kind `k` that receives `in`. A goal that is not
/// enabled passes its level only to the children it would enable first and to those active here
/// (docs/semantics.md §3); the others get 0.
std::vector<activation> child_activations(node_kind k, activation in, node_status self,
                                          const std::vector<child_view>& children, const rule_params& p = {});

/// Whether a goal of kind `k` activates each child from that child's view and the first child
/// not DONE alone (THEN, AND; an OR weighs its children against each other, a WHILE reads
/// both): a child's report then changes only its own activation and, for a THEN, those from
/// the first child not DONE to its lookahead.
bool activates_per_child(node_kind k);

/// Child i's entry of child_activations(k, in, self, c.all(), p), for a goal that
/// activates_per_child, in time independent of the number of children.
activation child_activation(node_kind k, activation in, node_status self, const child_views& c, size_t i,
                            const rule_params& p = {});

/// The children a THEN gives a level, as [first, last): from the first child not DONE through
/// the lookahead.
struct index_range {
  size_t first = 0, last = 0;
};
index_range then_window(size_t first_open, size_t children, const rule_params& p);

/// The goal's own status from its children (team view), before claims are considered.
node_status goal_status(node_kind k, const child_views& children);
node_status goal_status(node_kind k, const std::vector<child_view>& children);

/// Work still needed: THEN, AND, WHILE sum their children; OR takes its cheapest live child.
double remaining_work(node_kind k, const std::vector<child_view>& children);

/// Every node's remaining work before anything is done (leaves: their duration), by index:
/// what a goal assumes of a child until the child reports.
std::vector<double> initial_remaining(const task_tree& tree);

namespace rules {
std::vector<activation> then_rule(activation in, const std::vector<child_view>& c, const rule_params& p);
/// THEN's child i when `first_open` is its first child not DONE (then_rule's entry i).
activation then_step(activation in, size_t first_open, size_t i, const rule_params& p);
std::vector<activation> or_rule(activation in, const std::vector<child_view>& c, const rule_params& p);
std::vector<activation> and_rule(activation in, const std::vector<child_view>& c, const rule_params& p);
/// AND's child with view c (and_rule's entry for it).
activation and_step(activation in, const child_view& c, const rule_params& p);
std::vector<activation> while_rule(activation in, const std::vector<child_view>& c, const rule_params& p);
}  // namespace rules

}  // namespace teamtree::task
