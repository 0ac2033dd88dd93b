#pragma once
// A goal node (THEN, OR, AND, WHILE) of one robot's tree, as an actor.
//
//   receives: activation_msg from its parent (the robot for a root), status_msg from children,
//             peer_msg from its copies on the other robots
//   sends:    activation_msg to each child on change, status_msg to its parent on change,
//             peer_msg to its copies on change (docs/semantics.md §4)
// Peers: DONE or FAILED at a peer is adopted. ACTIVE joint peers add their level to ours.
// An exclusive goal claimed by a peer gets no activation here (its children get 0); if two
// robots claimed it at once, the lower robot id keeps it.
// The rules themselves are task::child_activations, task::goal_status and task/peers.hpp.

#include <caf/all.hpp>

#include "node_context.hpp"

namespace teamtree::actors {

/// Spawns the goal node `me`, linked to `robot` (its supervisor).
caf::actor spawn_goal_node(caf::event_based_actor* robot, node_context_ptr ctx, task::node_index me);

}  // namespace teamtree::actors
