#pragma once
// The robot actor: it spawns and supervises its copy of the tree (every node an actor), feeds
// the roots their activation, keeps its view of the world, owns its resources and capabilities,
// and chooses which eligible leaves to start (task/choice.hpp holds the rule).
//
// Its driver hears ready_atom once every node actor is initialized (in its peer group): no robot
// of a team may start before, or its first claims would reach nobody.
// With the virtual clock it decides in rounds: decide_msg computes the choice at a quiescent
// point (nothing is sent), act_msg carries it out. With the real clock it decides after each
// change, once the messages already queued are handled and the run has no consequence in
// flight (told by the handler that makes it so, 2 ms at most), so that siblings activated
// together are weighed together.

#include <caf/all.hpp>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "teamtree/actors/run_env.hpp"
#include "teamtree/actors/team_directory.hpp"
#include "teamtree/behaviors/controller_hub.hpp"
#include "teamtree/behaviors/registry.hpp"
#include "teamtree/task/choice.hpp"
#include "teamtree/task/scenario_spec.hpp"
#include "teamtree/task/task_tree.hpp"

namespace teamtree::actors {

struct robot_config {
  run_env* env = nullptr;
  std::shared_ptr<const task::task_tree> tree;
  int index = 0;
  task::robot_spec spec;
  std::map<std::string, bool> world;                     // the initial world
  std::map<std::string, task::value> values;             // and its values
  std::map<std::string, std::array<double, 2>> objects;  // for suitability by distance
  std::uint64_t seed = 1;
  const behaviors::registry* registry = nullptr;
  /// The run's endpoint for controllers and people (docs/controller-protocol.md), if it has one.
  behaviors::controller_hub* hub = nullptr;
  world_api world_actor;
  caf::actor driver;  // told when the task ends
  /// Every robot of the team, by index (this one included): shared by the robots of a process
  /// (a copy each made a team's memory grow with the square of its size).
  std::shared_ptr<const std::vector<task::robot_spec>> team;
  /// By node index: how many robots of the team have a leaf's capabilities, counted once for
  /// the team (task::able_in_team); null: the robot counts them.
  std::shared_ptr<const std::vector<int>> able_in_team;
  /// Who is able and how well placed, per leaf, for spreading ties (task::rank_team of `team`
  /// and `objects`), shared likewise; null: the robot ranks them.
  std::shared_ptr<const task::team_ranking> ranking;
  /// Teammates in this process reach each other through `directory`; false when they are in
  /// other processes and reached through team_link_msg instead.
  bool in_process_team = true;
  /// A team of more than one robot in one process: every robot's actors, shared by the team;
  /// this robot fills its own row (team_directory.hpp).
  std::shared_ptr<team_directory> directory;
};

/// Spawns a robot with its tree of node actors.
caf::actor spawn_robot(caf::actor_system& sys, robot_config cfg);

/// Driver → robot (a team across processes): its courier, the actor its teammates' nodes send
/// their peer messages to (handed to teammates in the link's hello).
using courier_atom = caf::atom_constant<caf::atom("tt_courier")>;
/// Driver → robot: stop working (the process ends): running behaviors are aborted, so their
/// claims are withdrawn, and nothing new starts.
using halt_atom = caf::atom_constant<caf::atom("tt_halt")>;

}  // namespace teamtree::actors
