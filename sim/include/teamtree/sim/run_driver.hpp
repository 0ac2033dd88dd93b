#pragma once
// What every way of running a team shares once the world is known: a robot's configuration from
// the scenario, and the driver that waits for the end of the run — the task's end, a stall (the
// virtual clock's quiet point, or the real clock's watchdog and the robots' explanations), a
// robot actor that ended — and turns it into an outcome and a reason. sim::run_scenario drives
// a whole team in one process with it, net::robot_process one robot of a team of processes.

#include <caf/all.hpp>
#include <chrono>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "teamtree/actors/deadlines.hpp"
#include "teamtree/actors/messages.hpp"
#include "teamtree/actors/robot.hpp"
#include "teamtree/actors/run_env.hpp"
#include "teamtree/behaviors/registry.hpp"
#include "teamtree/sim/run_report.hpp"
#include "teamtree/task/scenario_spec.hpp"
#include "teamtree/task/task_tree.hpp"

namespace teamtree::sim {

/// Robot `index` of `team` as the scenario describes it (its spec, the initial world, the
/// objects, the seed), for actors::spawn_robot; the caller sets where it runs (env, world,
/// driver, in_process_team).
actors::robot_config robot_config_for(const task::scenario_spec& scenario,
                                      std::shared_ptr<const task::task_tree> tree,
                                      std::shared_ptr<const std::vector<task::robot_spec>> team, int index,
                                      std::uint64_t seed, const behaviors::registry& registry);

/// World time of the scenario's last world event (0 without any): the real clock's watchdog
/// sees no stall before it.
double last_event_at(const task::scenario_spec& scenario);

/// The virtual clock tells the driver about a stall: what blocks each wanted leaf, per robot.
struct stalled_msg {
  std::vector<task::leaf_block> blocks;
};
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, stalled_msg& x) {
  return f(caf::meta::type_name("stalled_msg"), x.blocks);
}

/// The real clock's stall rule (docs/semantics.md §8): stalled when no robot works (a
/// maintenance behavior holding its condition or a joint one short of agents does not count),
/// no world event is still due, and nothing was traced for the stall timeout.
class stall_watchdog {
 public:
  stall_watchdog(double stall_timeout_s, double last_event_at)
      : timeout_s_(stall_timeout_s), last_event_at_(last_event_at) {}
  /// Looked at every actors::watchdog_period.
  bool stalled(const actors::run_env& env, std::chrono::steady_clock::time_point now);

 private:
  double timeout_s_;
  double last_event_at_;
  double last_progress_ = -1;
  std::chrono::steady_clock::time_point last_progress_wall_ = std::chrono::steady_clock::now();
};

/// How a run ended.
struct run_end {
  outcome result = outcome::stalled;
  std::string reason;
  std::vector<task::leaf_block> blocks;  // a stall: what the robots wait for
};

/// The driver of a run, on the blocking actor that spawned its robots (the robot_config's
/// driver). One process: every robot actor of the team; a robot process: its one robot (which
/// merges its teammates' explanations of a stall).
class run_driver {
 public:
  enum class end_wait {
    quiet,   // the virtual clock says when the end has settled
    settle,  // real clock in one process: the end's consequences are let happen (at most end_settle_deadline)
    at_once  // a robot process: it halts its robot at once
  };

  run_driver(caf::blocking_actor* self, actors::run_env& env, const task::task_tree& tree,
             const std::vector<task::robot_spec>& team, std::vector<caf::actor> robot_actors,
             double stall_timeout_s, double last_event_at, end_wait how);

  /// Runs until the end; `extra` handles other messages (a robot process's team news); `tick`,
  /// if set, is called every watchdog period (a stop signal). Every turn is a sign of life
  /// (run_env::alive).
  template <class... Extra>
  run_end run(std::function<void()> tick, Extra... extra) {
    tick_ = std::move(tick);
    while (running_) {
      self_->receive(
          [this](const actors::task_end_msg& m) { on_task_end(m); },
          [this](actors::quiet_atom) { running_ = false; }, [this](const stalled_msg& m) { stall(m.blocks); },
          [this](const actors::explanation_msg& m) { on_explanation(m); },
          [this](const caf::down_msg& m) { on_down(m); }, extra...,
          caf::after(how_ == end_wait::quiet ? actors::virtual_watchdog_period : actors::watchdog_period) >>
              [this] { on_tick(); });
      env_.alive();
    }
    return end_;
  }

  /// From a handler or the tick: the run ends with this outcome.
  void stop(outcome result, std::string reason);
  bool running() const { return running_; }

 private:
  void on_task_end(const actors::task_end_msg& m);
  void on_explanation(const actors::explanation_msg& m);
  void on_down(const caf::down_msg& m);
  void on_tick();
  void stall(const std::vector<task::leaf_block>& blocks);

  caf::blocking_actor* self_;
  actors::run_env& env_;
  const task::task_tree& tree_;
  const std::vector<task::robot_spec>& team_;
  std::vector<caf::actor> robot_actors_;
  stall_watchdog watchdog_;
  end_wait how_;
  std::function<void()> tick_;
  bool running_ = true;
  bool end_seen_ = false;
  bool explaining_ = false;
  size_t explanations_ = 0;
  std::vector<task::leaf_block> blocks_;
  run_end end_;
};

}  // namespace teamtree::sim
