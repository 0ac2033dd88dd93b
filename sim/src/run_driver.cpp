#include "teamtree/sim/run_driver.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>

namespace teamtree::sim {

actors::robot_config robot_config_for(const task::scenario_spec& scenario,
                                      std::shared_ptr<const task::task_tree> tree,
                                      std::shared_ptr<const std::vector<task::robot_spec>> team, int index,
                                      std::uint64_t seed, const behaviors::registry& registry) {
  actors::robot_config rc;
  rc.tree = std::move(tree);
  rc.index = index;
  rc.spec = (*team)[static_cast<size_t>(index)];
  rc.world = scenario.predicates;
  rc.values = scenario.values;
  rc.objects = scenario.objects;
  rc.seed = seed;
  rc.registry = &registry;
  rc.team = std::move(team);
  return rc;
}

double last_event_at(const task::scenario_spec& scenario) {
  double at = 0;
  for (const auto& ev : scenario.events) at = std::max(at, ev.at);
  return at;
}

bool stall_watchdog::stalled(const actors::run_env& env, std::chrono::steady_clock::time_point now) {
  double p = env.last_progress.load();
  if (p != last_progress_ || env.working_robots.load() > 0 || env.now() < last_event_at_) {
    last_progress_ = p;
    last_progress_wall_ = now;
    return false;
  }
  return std::chrono::duration<double>(now - last_progress_wall_).count() >= timeout_s_;
}

run_driver::run_driver(caf::blocking_actor* self, actors::run_env& env, const task::task_tree& tree,
                       const std::vector<task::robot_spec>& team, std::vector<caf::actor> robot_actors,
                       double stall_timeout_s, double last_event_at, end_wait how)
    : self_(self),
      env_(env),
      tree_(tree),
      team_(team),
      robot_actors_(std::move(robot_actors)),
      watchdog_(stall_timeout_s, last_event_at),
      how_(how) {}

void run_driver::stop(outcome result, std::string reason) {
  end_.result = result;
  end_.reason = std::move(reason);
  running_ = false;
}

void run_driver::on_task_end(const actors::task_end_msg& m) {
  if (end_seen_) return;  // in one process every robot reports it; the first tells
  end_seen_ = true;
  end_.result = m.outcome;
  end_.reason = m.reason;
  switch (how_) {
    case end_wait::quiet:
      return;  // running until the clock's quiet_atom
    case end_wait::settle:
      // Real clock: let the end's consequences (releases, adoptions) be handled too.
      env_.notify_when_settled(caf::actor_cast<caf::actor>(self_), actors::end_settle_deadline);
      self_->receive([](actors::settled_atom) {}, caf::after(actors::end_settle_deadline) >> [] {});
      if (!env_.settled())
        spdlog::warn(
            "the task ended, but {} s later the team was still catching up ({} messages and timers in "
            "flight): "
            "the trace may show runs still open",
            std::chrono::duration_cast<std::chrono::seconds>(actors::end_settle_deadline).count(),
            env_.in_flight());
      break;
    case end_wait::at_once:
      break;
  }
  running_ = false;
}

void run_driver::on_explanation(const actors::explanation_msg& m) {
  blocks_.insert(blocks_.end(), m.blocks.begin(), m.blocks.end());
  if (++explanations_ == robot_actors_.size()) stall(blocks_);
}

void run_driver::on_down(const caf::down_msg& m) {
  stop(outcome::failed, std::string(robot_actors_.size() == 1 ? "the" : "a") +
                            " robot actor ended: " + self_->system().render(m.reason));
}

void run_driver::stall(const std::vector<task::leaf_block>& blocks) {
  end_.blocks = blocks;
  stop(outcome::stalled, stall_reason(blocks, tree_, team_));
}

void run_driver::on_tick() {
  if (tick_) tick_();
  if (!running_ || how_ == end_wait::quiet || explaining_) return;
  if (!watchdog_.stalled(env_, std::chrono::steady_clock::now())) return;
  explaining_ = true;
  for (const auto& r : robot_actors_) env_.send(self_, r, actors::explain_msg{});
}

}  // namespace teamtree::sim
