#pragma once
// What every actor of one run shares: the clock, the count of messages in flight (the virtual
// clock advances only when it is zero; the real clock's run waits for it at the end), message
// counters and the trace log.

#include <atomic>
#include <caf/all.hpp>
#include <chrono>

#include "teamtree/actors/trace_log.hpp"
#include "teamtree/task/activation.hpp"

namespace teamtree::actors {

using quiescent_atom = caf::atom_constant<caf::atom("quiescent")>;
using go_atom = caf::atom_constant<caf::atom("tt_go")>;
using quiet_atom = caf::atom_constant<caf::atom("tt_quiet")>;
/// Node → its robot once initialized (joined its peer group); robot → driver when all are.
using ready_atom = caf::atom_constant<caf::atom("tt_ready")>;

class run_env {
public:
  /// counting: track messages in flight (one process holds the whole run); off for a robot
  /// whose peers live in other processes.
  run_env(bool virtual_clock, double speed, bool counting = true)
      : virtual_(virtual_clock), counting_(counting || virtual_clock), speed_(speed) {}

  bool virtual_clock() const { return virtual_; }

  /// World seconds: the virtual clock's instant, or wall time × speed since the run began.
  double now() const {
    if (virtual_) return virtual_now_.load(std::memory_order_acquire);
    if (epoch_ns_ != 0) {
      // A team across processes shares the world's epoch (system clock of one machine or NTP).
      auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(
                    std::chrono::system_clock::now().time_since_epoch()).count() - epoch_ns_;
      return static_cast<double>(ns) * 1e-9 * speed_;
    }
    std::chrono::duration<double> d = std::chrono::steady_clock::now() - wall_start_;
    return d.count() * speed_;
  }
  double speed() const { return speed_; }
  void set_virtual_now(double t) { virtual_now_.store(t, std::memory_order_release); }
  void start_wall_clock() { wall_start_ = std::chrono::steady_clock::now(); }
  /// Real clock across processes: world time 0 is this instant (ns since the system epoch).
  void set_epoch_ns(std::int64_t ns) { epoch_ns_ = ns; }
  std::int64_t epoch_ns() const { return epoch_ns_; }
  std::chrono::steady_clock::duration wall_for(double world_seconds) const {
    return std::chrono::duration_cast<std::chrono::steady_clock::duration>(
        std::chrono::duration<double>(world_seconds / speed_));
  }

  std::uint64_t round() const { return round_.load(std::memory_order_relaxed); }
  void set_round(std::uint64_t r) { round_.store(r, std::memory_order_relaxed); }

  /// The virtual clock actor (told when the run falls quiet).
  void set_clock(caf::actor clock) { clock_ = std::move(clock); }
  const caf::actor& clock() const { return clock_; }

  /// Sends a message that counts as in flight until its handler ends (see handled()).
  template <class Self, class... Ts>
  void send(Self* self, const caf::actor& to, Ts&&... xs) {
    if (counting_) in_flight_.fetch_add(1, std::memory_order_acq_rel);
    self->send(to, std::forward<Ts>(xs)...);
  }
  /// A message to an actor in another process: counted between robots, never in flight here.
  template <class Self, class... Ts>
  void send_remote(Self* self, const caf::actor& to, Ts&&... xs) {
    messages_remote_.fetch_add(1, std::memory_order_relaxed);
    self->send(to, std::forward<Ts>(xs)...);
  }
  /// The same, for messages between nodes and robots: counted in the report.
  template <class Self, class... Ts>
  void send_node(Self* self, const caf::actor& to, Ts&&... xs) {
    messages_local_.fetch_add(1, std::memory_order_relaxed);
    send(self, to, std::forward<Ts>(xs)...);
  }
  /// Sends to a group of `members` actors (the copies of one node on every robot, this one
  /// included): each delivery is in flight; all but the sender's own are between robots.
  template <class Self, class... Ts>
  void send_peers(Self* self, const caf::group& to, int members, Ts&&... xs) {
    if (members <= 1) return;
    if (counting_) in_flight_.fetch_add(members, std::memory_order_acq_rel);
    messages_remote_.fetch_add(static_cast<std::uint64_t>(members - 1), std::memory_order_relaxed);
    self->send(to, std::forward<Ts>(xs)...);
  }
  /// Marks work as begun outside a message (the driver's first kick, a blocking job).
  void begin_work() {
    if (counting_) in_flight_.fetch_add(1, std::memory_order_acq_rel);
  }
  /// Real clock: a timer (delayed message) is pending; its handler ends it with timer_done().
  /// Pending timers count as in flight, so the end of a run can wait for everything else.
  void begin_timer() {
    if (!counting_) return;
    timers_.fetch_add(1, std::memory_order_acq_rel);
    in_flight_.fetch_add(1, std::memory_order_acq_rel);
  }
  void timer_done() {
    if (!virtual_ && counting_) timers_.fetch_sub(1, std::memory_order_acq_rel);
  }
  /// Nothing but pending timers in flight: every consequence so far has been handled.
  bool settled() const { return in_flight_.load(std::memory_order_acquire) <= timers_.load(std::memory_order_acquire); }
  /// Called when a counted message has been handled (or counted work ended); the last one
  /// tells the virtual clock that the run is quiet.
  void handled() {
    if (counting_ && in_flight_.fetch_sub(1, std::memory_order_acq_rel) == 1 && virtual_)
      caf::anon_send(clock_, quiescent_atom::value);
  }
  std::int64_t in_flight() const { return in_flight_.load(std::memory_order_acquire); }

  /// RAII: handled() when a handler of a counted message returns.
  struct handler_guard {
    run_env* env;
    ~handler_guard() { env->handled(); }
  };
  handler_guard guard() { return handler_guard{this}; }

  std::uint64_t messages_local() const { return messages_local_.load(); }
  std::uint64_t messages_remote() const { return messages_remote_.load(); }

  trace_log& log() { return log_; }
  const task::rule_params& params() const { return params_; }

  /// Set by the robot that sees the task end; the virtual clock then stops at the next quiet point.
  std::atomic<bool> ended{false};
  /// A team across processes: a timer that fires this much (wall seconds) past its time means
  /// this process was frozen (SIGSTOP, a debugger) long enough for its teammates to count it
  /// lost and take its work; the behavior then gives up instead of completing (0: off).
  double frozen_after_s = 0;
  /// Robots with a running behavior; the real clock's stall watchdog reads it.
  std::atomic<int> busy_robots{0};
  /// World time of the last trace event (progress), for the real clock's watchdog.
  std::atomic<double> last_progress{0};

private:
  bool virtual_;
  bool counting_;
  double speed_;
  std::int64_t epoch_ns_ = 0;
  std::chrono::steady_clock::time_point wall_start_ = std::chrono::steady_clock::now();
  std::atomic<double> virtual_now_{0};
  std::atomic<std::uint64_t> round_{0};
  std::atomic<std::int64_t> in_flight_{0};
  std::atomic<std::int64_t> timers_{0};
  std::atomic<std::uint64_t> messages_local_{0};
  std::atomic<std::uint64_t> messages_remote_{0};
  caf::actor clock_;
  trace_log log_;
  task::rule_params params_;
};

}  // namespace teamtree::actors
