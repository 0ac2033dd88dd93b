#pragma once
// A goal node (THEN, OR, AND, WHILE) of one robot's tree, as an actor.
//
//   receives: activation_msg from its parent (the robot for a root), status_msg from children,
//             peer_msg from its copies on the other robots
//   sends:    activation_msg to each child on change, status_msg to its parent on change,
//             peer_msg to its copies on change (§4)
// Peers: DONE or FAILED at a peer is adopted. ACTIVE joint peers add their level to ours.
// An exclusive goal claimed by a peer gets no activation here (its children get 0); if two
// robots claimed it at once, the lower robot id keeps it.
// The rules themselves are task::child_activations and task::goal_status: one place for them.

#include <caf/all.hpp>

#include "teamtree/actors/node_context.hpp"
#include "teamtree/actors/peer_view.hpp"

namespace teamtree::actors {

struct goal_state {
  static inline const char* name = "teamtree.goal";
  node_context_ptr ctx;
  task::node_index me = 0;
  task::activation input;
  std::vector<task::child_view> children;
  std::vector<task::activation> sent;
  std::vector<std::string> child_fail_paths;
  task::node_status status = task::node_status::inactive;
  bool claimed_here = false;  // exclusive goal: stays ACTIVE here between its children
  bool reported = false;
  task::child_view last_view;
  peer_view peers;
  peer_told told;
  bool remaining_matters = false;
  bool peers_care = true;  // whether its claims mean anything to its peer copies
  peer_links links;        // peer copies in other processes
};

caf::behavior goal_node(caf::stateful_actor<goal_state>* self, node_context_ptr ctx, task::node_index me);

}  // namespace teamtree::actors
