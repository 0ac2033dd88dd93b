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
#include <stdexcept>
#include <string>
#include <type_traits>

#include "teamtree/task/behavior_spec.hpp"

namespace teamtree::behaviors {

/// Read access to the world's predicates, as this robot knows them.
class world_view {
 public:
  virtual ~world_view() = default;
  virtual bool holds(const std::string& predicate) const = 0;
};

using timer_id = std::uint64_t;

/// A param missing or of the wrong type: the run fails with this message.
class param_error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Where a run is, for messages to the outside.
struct run_place {
  std::string robot;       // the robot's id
  std::string node;        // the node's id in the tree ("0.1.2")
  std::string goal;        // the nearest named goal above it, else the task's name
  bool maintains = false;  // it is a WHILE's condition (achieved / lost until released)
  int attempt = 1;         // of this leaf on this robot (1-based, aborted ones counted)
};

/// Runs a closure inside the behavior's node, from any thread (behavior_context::inbox).
using inbox_fn = std::function<void(std::function<void()>)>;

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

  /// A world value (docs/semantics.md §6) as this robot knows it; nothing when the world has none of that
  /// name.
  virtual std::optional<task::value> world_value(const std::string& name) const = 0;
  /// Writes a world value.
  virtual void set_value(const std::string& name, const task::value& v) = 0;
  /// How far the run is (0 to 1) and what it is doing: traced, and shown to people.
  virtual void progress(double fraction, const std::string& note) = 0;
  /// A function that any thread may call to run a closure here, inside the node, as long as
  /// this run lasts (afterwards, and after the node is gone, it does nothing). Completions
  /// that come through it are held back like a timer's while the robot is in quarantine.
  virtual inbox_fn inbox() = 0;
  /// Where the run is: robot, node, the goal it serves.
  virtual run_place place() const = 0;
  /// Work done outside the process (a controller's): pending like a blocking job until
  /// end_outside, which calls `then` — at once with the real clock; with the virtual clock
  /// once the world time it really took has passed (world time stands still meanwhile).
  virtual timer_id begin_outside() = 0;
  virtual void end_outside(timer_id id, std::function<void()> then) = 0;

  virtual const task::behavior_spec& spec() const = 0;

  /// The param `key` of the spec as a T (double, int, bool, std::string, std::vector<…>,
  /// task::value for any); throws param_error naming the behavior, the param and the type.
  template <class T>
  T param(const std::string& key) const;
  /// The same, or `fallback` when the spec has no such param.
  template <class T>
  T param_or(const std::string& key, T fallback) const {
    return spec().params.contains(key) && !spec().params[key].is_null() ? param<T>(key) : fallback;
  }
  /// World seconds within which this robot's claim may still be contested (the real clock's
  /// claim window; 0 with the virtual clock): work with side effects waits it out first.
  virtual double claim_window() const = 0;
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
  /// A world value changed while the behavior ran (also while it is paused).
  virtual void value_changed(behavior_context& ctx, const std::string& name, const task::value& v) {
    (void)ctx, (void)name, (void)v;
  }
  /// Maintenance behaviors: the WHILE no longer needs the condition. By default: done.
  virtual void release(behavior_context& ctx) { ctx.succeed(); }
};

template <class T>
T behavior_context::param(const std::string& key) const {
  const auto& b = spec();
  auto it = b.params.find(key);
  if (it == b.params.end() || it->is_null()) {
    std::string msg = "behavior '" + b.name + "': param '" + key + "' is missing";
    if (!b.param_order.empty()) {
      msg += " (its params:";
      for (const auto& k : b.param_order) msg += " " + k;
      msg += ")";
    }
    throw param_error(msg);
  }
  auto mistyped = [&](const char* wanted) {
    return param_error("behavior '" + b.name + "': param '" + key + "' is " +
                       std::string(task::value_type_name(*it)) + " (" + task::value_text(*it) +
                       "), expected " + wanted);
  };
  if constexpr (std::is_same_v<T, task::value>) {
    return *it;
  } else {
    if constexpr (std::is_same_v<T, bool>) {
      if (!it->is_boolean()) throw mistyped("a boolean");
    } else if constexpr (std::is_integral_v<T>) {
      if (!it->is_number_integer()) throw mistyped("an integer");
    } else if constexpr (std::is_floating_point_v<T>) {
      if (!it->is_number()) throw mistyped("a number");
    } else if constexpr (std::is_same_v<T, std::string>) {
      if (!it->is_string()) throw mistyped("a string");
    }
    try {
      return it->template get<T>();
    } catch (const nlohmann::json::exception&) {
      throw mistyped("another type");
    }
  }
}

/// True when every literal ("p" or "!p") of `literals` holds in `w`.
bool all_hold(const std::vector<std::string>& literals, const world_view& w);

/// Applies a spec's effects ("p" sets p, "!p" clears it).
void apply_effects(const task::behavior_spec& spec, behavior_context& ctx);

}  // namespace teamtree::behaviors
