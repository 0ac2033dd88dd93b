#pragma once
// Running a scenario in one process: the world, the clock, and every robot with its tree of
// node actors, until the task is done, failed or stalled.

#include <functional>
#include <optional>

#include "teamtree/actors/env_watch.hpp"
#include "teamtree/actors/scheduler.hpp"
#include "teamtree/behaviors/controller_hub.hpp"
#include "teamtree/behaviors/registry.hpp"
#include "teamtree/sim/run_report.hpp"
#include "teamtree/task/scenario_spec.hpp"

namespace teamtree::sim {

struct run_options {
  std::optional<task::clock_kind> clock;  // default: the scenario's
  std::optional<double> speed;            // real clock
  std::optional<std::uint64_t> seed;
  std::optional<double> stall_timeout_s;  // real clock
  /// Real clock: wall seconds within which a claim may be contested by a better-placed robot
  /// (default actors::default_claim_window_s).
  std::optional<double> claim_window_s;
  int threads = 2;                                                          // CAF scheduler threads
  actors::scheduler_policy scheduler = actors::scheduler_policy::stealing;  // see actors/scheduler.hpp
  int robots = 0;  // > 0: that many identical robots instead of the scenario's
  /// The endpoint's hub (docs/controller-protocol.md), if the run serves one; the run starts
  /// once `wait_controllers` controllers are attached (or fails after controllers_timeout_s).
  behaviors::controller_hub* hub = nullptr;
  int wait_controllers = 0;
  double controllers_timeout_s = 30;
  /// Live: called for every trace event as it happens (e.g. to print start/end lines).
  std::function<void(const actors::trace_event&, const std::string& robot_id, const task::task_tree&)>
      on_event;
  /// Told of the run's env once it exists, and with nullptr before it goes (after every actor
  /// has stopped): metrics and the progress line read its counters meanwhile, from their threads.
  actors::env_watcher on_env;
};

/// The team that runs: the scenario's robots (or `count` identical ones, r01…), in robot-id
/// order (numbers in ids compare as numbers), which is also their rank.
std::vector<task::robot_spec> team_of(const task::scenario_spec& scenario, int count = 0);

/// Every behavior kind of the task must be registered before anything runs; throws
/// task::task_error naming each unknown one, where it is described, and the registered kinds.
void check_behavior_kinds(const task::scenario_spec& scenario, const behaviors::registry& registry);

/// Runs the scenario; throws task::task_error for a scenario that cannot run (unknown
/// behavior kind), with the place named.
run_report run_scenario(const task::scenario_spec& scenario, const run_options& options,
                        const behaviors::registry& registry);

}  // namespace teamtree::sim
