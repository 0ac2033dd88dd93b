#pragma once
// A behavior node (a leaf) of one robot's tree, as an actor. It runs its behavior when the
// robot's arbiter says so and reports every change to its parent, to its robot and to its peer
// copies (docs/semantics.md §3–§5).
//
//   activation 0 while running      → abort (a maintenance behavior is released instead)
//   not enabled while running       → suspend (WHILE's condition lost); enabled again → resume
//   behavior succeeded              → DONE, effects written to the world
//   behavior failed                 → retried (INACTIVE) up to max_retries, then FAILED
//   maintenance condition achieved  → told to the parent and to the peers (team knowledge)
// Peers (task/peers.hpp holds the rules):
//   a peer's DONE or FAILED         → adopted (a running behavior stops); never echoed
//   exclusive, a peer ACTIVE too    → the verdict (score, then robot id) keeps one; the other
//                                     aborts at once and counts a conflict
//   joint                           → progresses only while ≥ min_agents are engaged; over
//                                     max_agents, the lowest-ranked withdraw

#include <caf/all.hpp>

#include "node_context.hpp"

namespace teamtree::actors {

/// Spawns the behavior node of leaf `me`, linked to `robot` (its supervisor).
caf::actor spawn_behavior_node(caf::event_based_actor* robot, node_context_ptr ctx, task::node_index me,
                               world_api world);

}  // namespace teamtree::actors
