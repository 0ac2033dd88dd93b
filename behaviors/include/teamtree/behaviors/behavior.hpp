#pragma once
// The behavior interface: what a leaf of the task tree does when a robot runs it.
//
// A behavior never blocks: start() arranges work (timers, world writes, a blocking job run
// off the scheduler threads) and returns; completion is reported later through the context.
// Every call happens inside the behavior node's actor, one at a time.

#include <functional>
#include <memory>
#include <optional>
#include <random>
#include <string>

#include "teamtree/task/behavior_spec.hpp"

namespace teamtree::behaviors {

/// Read access to the world's predicates, as this robot knows them.
class world_view {
 public:
  virtual ~world_view() = default;
  virtual bool holds(const std::string& predicate) const = 0;
};

using timer_id = std::uint64_t;

/// What a running behavior may do. Implemented by the behavior node actor.
class behavior_context : public world_view {
 public:
  /// World seconds since the run began.
  virtual double now() const = 0;
  /// Calls fn after `world_seconds` of world time (on the run's clock, virtual or real).
  virtual timer_id after(double world_seconds, std::function<void()> fn) = 0;
  virtual void cancel_timer(timer_id id) = 0;
  /// Writes a predicate of the world.
  virtual void set(const std::string& predicate, bool value) = 0;
  /// Runs `job` off the scheduler threads (it may block); `done` gets its result back here:
  /// nothing for success, a reason for failure.
  virtual void run_blocking(std::function<std::optional<std::string>()> job,
                            std::function<void(std::optional<std::string>)> done) = 0;

  virtual void succeed() = 0;
  virtual void fail(std::string reason) = 0;
  /// Maintenance behaviors: the condition holds (true) or was lost (false).
  virtual void achieved(bool holds) = 0;

  virtual const task::behavior_spec& spec() const = 0;
  /// The robot's work rate: a behavior of duration d takes d / speed.
  virtual double speed() const = 0;
  /// Seeded per robot, node and attempt: runs are reproducible.
  virtual std::mt19937_64& rng() = 0;
};

class behavior {
 public:
  virtual ~behavior() = default;
  /// May it start now? By default: every precondition of the spec holds.
  virtual bool preconditions_hold(const task::behavior_spec& spec, const world_view& w) const;
  virtual void start(behavior_context& ctx) = 0;
  /// Aborted (a teammate took it, its OR alternative lost, the task ended): stop at once.
  virtual void cancel(behavior_context& ctx) { (void)ctx; }
  /// WHILE suspension: its condition was lost. By default the behavior keeps no progress.
  virtual void pause(behavior_context& ctx) { cancel(ctx); }
  virtual void resume(behavior_context& ctx) { start(ctx); }
  /// A predicate of the world changed while the behavior ran (also while it is paused).
  virtual void world_changed(behavior_context& ctx, const std::string& predicate, bool value) {
    (void)ctx, (void)predicate, (void)value;
  }
  /// Maintenance behaviors: the WHILE no longer needs the condition. By default: done.
  virtual void release(behavior_context& ctx) { ctx.succeed(); }
};

/// True when every literal ("p" or "!p") of `literals` holds in `w`.
bool all_hold(const std::vector<std::string>& literals, const world_view& w);

/// Applies a spec's effects ("p" sets p, "!p" clears it).
void apply_effects(const task::behavior_spec& spec, behavior_context& ctx);

}  // namespace teamtree::behaviors
