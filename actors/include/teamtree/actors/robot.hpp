#pragma once
// The robot actor: it spawns and supervises its copy of the tree (every node an actor), feeds
// the roots their activation, keeps its view of the world, owns its resources and capabilities,
// and arbitrates between eligible leaves (arbiter.hpp).
//
// Its driver hears ready_atom once every node actor is initialized (in its peer group): no robot
// of a team may start before, or its first claims would reach nobody.
// With the virtual clock it decides in rounds: decide_msg computes the choice at a quiescent
// point (nothing is sent), act_msg carries it out. With the real clock it decides at once after
// each change (after the messages already queued, so a burst is one decision).

#include <caf/all.hpp>
#include <map>
#include <memory>
#include <optional>

#include "teamtree/actors/arbiter.hpp"
#include "teamtree/actors/messages.hpp"
#include "teamtree/actors/node_context.hpp"
#include "teamtree/task/scenario_spec.hpp"

namespace teamtree::actors {

struct robot_config {
  run_env* env = nullptr;
  std::shared_ptr<const task::task_tree> tree;
  int index = 0;
  task::robot_spec spec;
  std::map<std::string, bool> world;                          // the initial world
  std::map<std::string, std::array<double, 2>> objects;       // for suitability by distance
  std::uint64_t seed = 1;
  const behaviors::registry* registry = nullptr;
  caf::actor world_actor;
  caf::actor driver;  // told when the task ends
  std::vector<task::robot_spec> team;  // every robot of the team, by index (this one included)
  /// Teammates in this process share a CAF group per node; false when they are in other
  /// processes and reached through team_link_msg instead.
  bool in_process_team = true;
};

struct robot_leaf {
  task::node_index node = 0;
  leaf_msg last;
  bool capable = true;
  std::vector<std::string> missing_capabilities;
  double suitability = 1;
  double urgency = 0;
  int able_in_team = 1;  // robots of the team with the capabilities (joint: need min_agents)
  std::unique_ptr<behaviors::behavior> probe;  // asked for preconditions_hold
};

struct robot_state {
  static inline const char* name = "teamtree.robot";
  robot_config cfg;
  std::shared_ptr<node_context> ctx;
  std::vector<robot_leaf> leaves;
  std::map<task::node_index, size_t> leaf_of;
  std::set<size_t> wanted;  // leaves enabled with a level, not finished, not claimed (by place)
  std::map<size_t, std::chrono::steady_clock::time_point> wanted_since;
  std::map<std::string, bool> world;
  std::set<std::string> busy_resources;
  std::map<task::node_index, std::vector<std::string>> held;  // running leaf → its resources
  std::vector<task::node_status> roots;
  std::vector<task::node_index> chosen;
  std::optional<std::chrono::steady_clock::time_point> last_end;
  bool decide_pending = false;
  std::optional<std::chrono::steady_clock::time_point> first_change;  // real clock: since when a decision waits
  size_t ready_nodes = 0;
  bool ended = false;
  team_view team;
  caf::group team_group;  // every robot: idle state on change
  bool told_idle = true;
  std::map<int, caf::actor> remote_robots;  // teammates in other processes, by index
};

using directory_atom = caf::atom_constant<caf::atom("tt_dir")>;
/// Driver → robot: stop working (the process ends): running behaviors are aborted, so their
/// claims are withdrawn, and nothing new starts.
using halt_atom = caf::atom_constant<caf::atom("tt_halt")>;

caf::behavior robot_actor(caf::stateful_actor<robot_state>* self, robot_config cfg);

/// Suitability of a behavior for a robot: the spec's (or the robot's override), divided by
/// 1 + the distance from the robot to the behavior's object when both are placed.
double suitability_for(const task::behavior_spec& b, const task::robot_spec& r,
                       const std::map<std::string, std::array<double, 2>>& objects);

}  // namespace teamtree::actors
