#pragma once
// A behavior node (a leaf) of one robot's tree, as an actor. It runs its behavior when the
// robot's arbiter says so and reports every change to its parent and to the robot.
//
//   activation 0 while running      → abort (a maintenance behavior is released instead)
//   not enabled while running       → suspend (WHILE's condition lost); enabled again → resume
//   behavior succeeded              → DONE, effects written to the world
//   behavior failed                 → retried (INACTIVE) up to max_retries, then FAILED
// Peers (§4, §5):
//   a peer's DONE or FAILED         → adopted (a running behavior stops); never echoed
//   exclusive, a peer ACTIVE too    → the higher (suitability, then lower robot id) keeps it,
//                                     the other aborts at once and counts a conflict
//   joint                           → progresses only while ≥ min_agents are engaged; over
//                                     max_agents, the lowest-ranked withdraw

#include <caf/all.hpp>
#include <map>
#include <memory>

#include "teamtree/actors/messages.hpp"
#include "teamtree/actors/node_context.hpp"
#include "teamtree/actors/peer_view.hpp"
#include "teamtree/behaviors/behavior.hpp"

namespace teamtree::actors {

class leaf_context;

struct leaf_state {
  static inline const char* name = "teamtree.behavior";
  node_context_ptr ctx;
  task::node_index me = 0;
  task::activation input;
  task::node_status status = task::node_status::inactive;
  bool running = false;
  bool suspended = false;       // WHILE's condition lost: not enabled
  bool waiting = false;         // joint: short of agents
  bool impl_paused = false;     // the behavior is paused (suspended or waiting)
  double suitability = 1;       // this robot's, from the arbiter
  bool achieved = false;
  int failures = 0;
  std::string fail_reason;
  int attempts = 0;
  double started_at = 0;
  std::unique_ptr<behaviors::behavior> impl;
  std::unique_ptr<leaf_context> run;  // the context of the current run
  std::map<std::string, bool> world;  // the robot's view, while running
  caf::actor world_actor;
  bool reported = false;
  task::child_view last_view;
  leaf_msg last_leaf;
  bool leaf_reported = false;
  peer_view peers;
  peer_told told;
  peer_links links;  // peer copies in other processes
  bool remaining_matters = false;
  ~leaf_state();
};

caf::behavior behavior_node(caf::stateful_actor<leaf_state>* self, node_context_ptr ctx, task::node_index me,
                            caf::actor world);

/// Spawns a behavior node linked to `robot` (its supervisor).
caf::actor spawn_behavior_node(caf::event_based_actor* robot, node_context_ptr ctx, task::node_index me,
                               caf::actor world);

}  // namespace teamtree::actors
