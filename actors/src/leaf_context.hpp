#pragma once
// The behavior_context of one run of a leaf's behavior: its timers (on the virtual clock or
// as delayed messages), its blocking jobs, its world writes. A run ends with close(): timers
// and jobs of an older run are ignored (each token carries the run's generation).

#include <caf/all.hpp>
#include <chrono>
#include <functional>
#include <map>
#include <optional>
#include <random>
#include <string>

#include "leaf_state.hpp"
#include "teamtree/behaviors/behavior.hpp"

namespace teamtree::actors {

class leaf_context : public behaviors::behavior_context {
 public:
  using self_ptr = caf::stateful_actor<leaf_state>*;
  leaf_context(self_ptr self, std::uint64_t generation);

  double now() const override;
  bool holds(const std::string& p) const override;
  behaviors::timer_id after(double world_seconds, std::function<void()> fn) override;
  void cancel_timer(behaviors::timer_id id) override;
  void set(const std::string& p, bool v) override;
  void run_blocking(std::function<std::optional<std::string>()> job,
                    std::function<void(std::optional<std::string>)> done) override;
  void succeed() override;
  void fail(std::string reason) override;
  void achieved(bool h) override;
  std::optional<task::value> world_value(const std::string& name) const override;
  void set_value(const std::string& name, const task::value& v) override;
  void progress(double fraction, const std::string& note) override;
  behaviors::inbox_fn inbox() override;
  behaviors::run_place place() const override;
  behaviors::timer_id begin_outside() override;
  void end_outside(behaviors::timer_id id, std::function<void()> then) override;
  const task::behavior_spec& spec() const override;
  double speed() const override;
  double claim_window() const override;
  std::mt19937_64& rng() override;

  /// A timer of this run came due (one of an older run or a cancelled one is ignored).
  void fire(std::uint64_t token);
  /// A blocking job ended. With the virtual clock its result is delivered at the world time it
  /// really took (start + wall time × speed), through the clock; with the real clock at once.
  void job_ended(const job_done_msg& m);
  /// Work done outside the process (a controller's): pending like a job until end_outside,
  /// which calls `then` — at once with the real clock, with the virtual clock once the world
  /// time it really took has passed (world time stands still meanwhile).
  /// Ends the run: its timers and jobs are void from now on.
  void close();
  std::uint64_t generation() const { return generation_; }
  bool closed() const { return closed_; }
  /// Something of this run is pending (a timer or a job): the behavior is making progress.
  bool pending() const { return !timers_.empty() || !jobs_.empty() || !outside_.empty(); }

 private:
  run_env& env() const;
  std::uint64_t token(behaviors::timer_id id) const { return (generation_ << 32) | id; }
  void finish_job(behaviors::timer_id id, bool failed, std::string reason);

  self_ptr self_;
  std::uint64_t generation_;
  int attempt_;  // the leaf's attempt this run is (the seed's)
  behaviors::timer_id next_timer_ = 0;
  std::map<behaviors::timer_id, std::function<void()>> timers_;
  std::map<behaviors::timer_id, std::function<void(std::optional<std::string>)>> jobs_;
  std::map<behaviors::timer_id, std::chrono::steady_clock::time_point> outside_;
  // Seeded when first asked for (a seeding costs thousands of instructions; most behaviors
  // never draw).
  std::optional<std::mt19937_64> rng_;
  bool closed_ = false;
};

}  // namespace teamtree::actors
