#pragma once
// One robot of a team as its own process: the counterpart of sim::run_scenario for a team of
// processes. It finds the world (which must be its team's), spawns its robot with the node
// actors, publishes its link on its port, meets its teammates (up to the join timeout), runs
// the task with the same driver as a team in one process (sim::run_driver: watchdog, stall
// reason, outcome), quarantines itself after a freeze, and on the end withdraws its claims,
// says bye and reports. `teamtree robot` parses options into this and prints what it says.

#include <caf/all.hpp>
#include <functional>
#include <string>
#include <vector>

#include "teamtree/actors/env_watch.hpp"
#include "teamtree/actors/trace_log.hpp"
#include "teamtree/behaviors/controller_hub.hpp"
#include "teamtree/behaviors/registry.hpp"
#include "teamtree/sim/run_report.hpp"
#include "teamtree/sim/world_actor.hpp"
#include "teamtree/task/scenario_spec.hpp"

namespace teamtree::net {

struct robot_process_config {
  task::scenario_spec team;              // the team file, loaded (the real clock)
  std::vector<task::robot_spec> robots;  // the team, by rank (sim::team_of)
  int me = 0;                            // this robot's rank
  const behaviors::registry* registry = nullptr;
  /// The endpoint's hub (docs/controller-protocol.md), if the robot serves one; it starts work
  /// once `wait_controllers` controllers are attached (or fails after controllers_timeout_s).
  behaviors::controller_hub* hub = nullptr;
  int wait_controllers = 0;
  double controllers_timeout_s = 30;
  double join_timeout_s = 3;    // wait this long for every teammate before starting
  double stall_timeout_s = 5;   // wall seconds without progress anywhere before "stalled"
  double loss_timeout_s = 1;    // a teammate silent this long is lost; half of it frozen is a freeze
  double world_timeout_s = 30;  // keep trying to reach the world this long
  /// Lines for the user as they happen, one call each; unset: silent. `info`: where it listens;
  /// `notice`: a teammate lost, a freeze; `warning`: a refusal (given or got), plain TCP.
  std::function<void(const std::string&)> info, notice, warning;
  /// Why it cannot run, when it cannot (also in the result), said at once.
  std::function<void(const std::string&)> error;
  /// Every trace event as it happens (the live lines).
  std::function<void(const actors::trace_event&)> on_event;
  /// Told of the run's env once it exists, and with nullptr before it goes: metrics read it.
  actors::env_watcher on_env;
  /// Looked at every watchdog period: a signal number (not 0) stops the run; `on_stop` is then
  /// called once, before the process winds down.
  std::function<int()> stop_requested;
  std::function<void()> on_stop;
};

enum class robot_process_status {
  ran,          // the run ended (see the report's outcome)
  bad_input,    // this robot cannot be of this team: not its world, its port taken, refused
  unreachable,  // the world cannot be reached or does not answer
  not_started,  // its own node actors did not start (within spawn_deadline)
  stopped       // stopped by a signal
};

struct robot_process_result {
  robot_process_status status = robot_process_status::ran;
  bool ran = false;   // the task ran: the report is the run's
  std::string error;  // why it did not run (told through `error` too), unless told as a refusal
  sim::run_report report;
  std::vector<task::leaf_block> blocks;  // a stall: what the team waits for, merged
};

/// Runs robot `c.me` of the team with the actor system configured by `cfg` (the middleman,
/// the team's message types, TLS or not, heartbeats).
robot_process_result run_robot_process(caf::actor_system_config& cfg, const robot_process_config& c);

struct world_found {
  std::optional<sim::world_actor_type> world;
  std::string refused;  // not empty: a process answered on the world's port but is not our world
};

/// Connects to the world actor of `team`, retrying until `deadline_s`; nothing if it cannot be
/// reached, `refused` if what answers refuses this process or is not the world (TLS, three
/// times in a row).
world_found connect_world(caf::scoped_actor& self, const task::scenario_spec& team, double deadline_s);

}  // namespace teamtree::net
