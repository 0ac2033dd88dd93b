#pragma once
// What every actor of one run shares: the clock, the count of messages in flight (the virtual
// clock advances only when it is zero; the real clock's run waits for it at the end), message
// counters and the trace log.

#include <algorithm>
#include <atomic>
#include <caf/all.hpp>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <mutex>
#include <vector>

#include "teamtree/actors/deadlines.hpp"
#include "teamtree/actors/level_board.hpp"
#include "teamtree/actors/messages.hpp"
#include "teamtree/actors/trace_log.hpp"

namespace teamtree::actors {

using go_atom = caf::atom_constant<caf::atom("tt_go")>;
using quiet_atom = caf::atom_constant<caf::atom("tt_quiet")>;
/// Node → its robot once initialized (joined its peer group); robot → driver when all are.
using ready_atom = caf::atom_constant<caf::atom("tt_ready")>;
/// Env → an actor that asked: nothing but timers and jobs is in flight (the wave settled).
using settled_atom = caf::atom_constant<caf::atom("tt_settle")>;
/// Env → robot: this process was frozen for this many wall seconds (a double follows).
using frozen_atom = caf::atom_constant<caf::atom("tt_frozen")>;

class run_env {
 public:
  /// What the run counts of the messages in flight (the virtual clock advances only when
  /// nothing is; a real-clock robot decides once its wave has settled):
  ///   whole_run     one process holds the whole run: every message between its actors;
  ///   this_process  one robot of a team across processes: the messages among this process's
  ///                 actors; those from other processes are not counted (their handlers use
  ///                 remote_guard), nor are writes to the world, which lives elsewhere;
  ///   off           nothing (the world process).
  enum class counting { whole_run, this_process, off };
  run_env(bool virtual_clock, double speed, counting c = counting::whole_run)
      : virtual_(virtual_clock),
        counting_(c != counting::off || virtual_clock),
        whole_run_(c == counting::whole_run || virtual_clock),
        speed_(speed) {}

  bool virtual_clock() const { return virtual_; }
  /// One robot of a team across processes (this process holds only its own part of the run).
  bool across_processes() const { return !whole_run_; }

  /// World seconds: the virtual clock's instant, or wall time × speed since the run began.
  double now() const {
    if (virtual_) return virtual_now_.load(std::memory_order_acquire);
    if (epoch_ns_ != 0) {
      // A team across processes shares the world's epoch (system clock of one machine or NTP).
      auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(
                    std::chrono::system_clock::now().time_since_epoch())
                    .count() -
                epoch_ns_;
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
  void set_clock(clock_api clock) { clock_ = std::move(clock); }
  const clock_api& clock() const { return clock_; }

  /// `self` sends to `to`. A statically typed actor (the world, the clock) may send only to
  /// typed ones: to a dynamically typed actor (a robot, a node) it sends anonymously.
  template <class Self, class Handle, class... Ts>
  static void tell(Self* self, const Handle& to, Ts&&... xs) {
    if constexpr (caf::statically_typed<Self>() && !caf::statically_typed<Handle>())
      caf::anon_send(to, std::forward<Ts>(xs)...);
    else
      self->send(to, std::forward<Ts>(xs)...);
  }

  /// Sends a message that counts as in flight until its handler ends (see handled()).
  template <class Self, class Handle, class... Ts>
  void send(Self* self, const Handle& to, Ts&&... xs) {
    if (counting_) in_flight_.fetch_add(1, std::memory_order_acq_rel);
    tell(self, to, std::forward<Ts>(xs)...);
  }
  /// A message to an actor in another process: counted between robots, never in flight here.
  /// Anonymous: no handler asks who sent a node message (each names its robot), and a sender
  /// would make the receiving process build a proxy of every node that ever tells it anything
  /// and announce each to its owner — R·N proxies and as many BASP messages per process.
  /// The order of two messages to one actor is kept: one connection, one writer, as before.
  template <class Self, class... Ts>
  void send_remote(Self* self, const caf::actor& to, Ts&&... xs) {
    (void)self;
    messages_remote_.fetch_add(1, std::memory_order_relaxed);
    caf::anon_send(to, std::forward<Ts>(xs)...);
  }
  /// The same, for messages between nodes and robots: counted in the report.
  template <class Self, class... Ts>
  void send_node(Self* self, const caf::actor& to, Ts&&... xs) {
    messages_local_.fetch_add(1, std::memory_order_relaxed);
    send(self, to, std::forward<Ts>(xs)...);
  }
  /// A message to a teammate's actor in this process (a team in one process): between robots,
  /// and in flight like any message of the run.
  template <class Self, class... Ts>
  void send_peer(Self* self, const caf::actor& to, Ts&&... xs) {
    messages_remote_.fetch_add(1, std::memory_order_relaxed);
    send(self, to, std::forward<Ts>(xs)...);
  }
  /// Marks work as begun outside a message (the driver's first kick).
  void begin_work() {
    if (counting_) in_flight_.fetch_add(1, std::memory_order_acq_rel);
  }
  /// Real clock: a timer (delayed message) is pending; its handler ends it with timer_done().
  /// A blocking job likewise, ended by job_done(). Both count as in flight, so the end of a run
  /// can wait for everything else, but neither keeps the run from settling: they are pending
  /// work, not consequences still spreading.
  void begin_timer() {
    if (!counting_) return;
    pending_.fetch_add(1, std::memory_order_acq_rel);
    in_flight_.fetch_add(1, std::memory_order_acq_rel);
  }
  void timer_done() {
    if (!virtual_ && counting_) pending_.fetch_sub(1, std::memory_order_acq_rel);
  }
  void begin_job() {
    jobs_.fetch_add(1, std::memory_order_acq_rel);
    if (!counting_) return;
    pending_.fetch_add(1, std::memory_order_acq_rel);
    in_flight_.fetch_add(1, std::memory_order_acq_rel);
  }
  void job_done() {
    jobs_.fetch_sub(1, std::memory_order_acq_rel);
    if (counting_) pending_.fetch_sub(1, std::memory_order_acq_rel);
  }
  /// Blocking jobs running now (the virtual clock does not move time on while one runs).
  std::int64_t jobs() const { return jobs_.load(std::memory_order_acquire); }
  /// Nothing but pending timers and jobs in flight: every consequence so far has been handled.
  bool settled() const {
    return in_flight_.load(std::memory_order_acquire) <= pending_.load(std::memory_order_acquire);
  }
  /// Called when a counted message has been handled; when the run settles, the virtual clock
  /// hears that it is quiet and the actors waiting for it (notify_when_settled) are told.
  /// `eu`: the worker of the handler that calls, if any: notices are queued there (an
  /// anonymous send goes to a worker chosen round-robin, which may be asleep in its poll).
  void handled(caf::execution_unit* eu = nullptr) {
    if (!counting_) return;
    auto left = in_flight_.fetch_sub(1) - 1;
    if (left > pending_.load(std::memory_order_acquire)) {
      // Not quiet; under steady traffic (a big team) a wait ends at its deadline, seen by the
      // first handler after it: no timer.
      if (waiting_.load() > 0 && now_ns() > next_deadline_ns_.load(std::memory_order_relaxed))
        notify_expired(eu);
      return;
    }
    if (virtual_ && clock_) tell_on(eu, caf::actor_cast<caf::abstract_actor*>(clock_), quiescent_atom::value);
    if (waiting_.load() > 0) notify_settled(eu);
  }
  std::int64_t in_flight() const { return in_flight_.load(std::memory_order_acquire); }
  /// Tells `who` (settled_atom, once) when the run has settled, at once if it has, or when
  /// `deadline` has passed (seen by the first handler after it, or by `who`'s own timeout):
  /// each waiter has its own, so that a robot's short wait never cuts a longer one short.
  void notify_when_settled(const caf::actor& who,
                           std::chrono::steady_clock::duration deadline = settle_deadline) {
    {
      std::lock_guard<std::mutex> lock(waiters_mutex_);
      auto until = now_ns() + std::chrono::duration_cast<std::chrono::nanoseconds>(deadline).count();
      if (waiters_.empty() || until < next_deadline_ns_.load(std::memory_order_relaxed))
        next_deadline_ns_.store(until, std::memory_order_relaxed);
      waiters_.push_back(waiter{who, until});
      waiting_.fetch_add(1);
    }
    if (settled()) notify_settled(nullptr);  // it settled before we were in the list
  }

  /// Whether the message `who` is handling is the last consequence in flight (the run settles
  /// as its handler returns) and `who` alone waits for that: it may act at once, in this
  /// handler, instead of being told by a message after it. True withdraws its wait. With two
  /// waiters the notice goes to both at once, as before, so that robots idle together still
  /// decide from the same view (the better placed gets a contested job, docs/semantics.md §5).
  bool settles_with(const caf::actor& who) {
    if (!counting_ ||
        in_flight_.load(std::memory_order_acquire) - 1 > pending_.load(std::memory_order_acquire))
      return false;
    std::lock_guard<std::mutex> lock(waiters_mutex_);
    if (waiters_.size() != 1 || waiters_.front().who != who) return false;
    waiters_.clear();
    waiting_.store(0);
    return true;
  }

  /// RAII: handled() when a handler of a counted message returns.
  struct handler_guard {
    run_env* env;
    caf::execution_unit* eu;
    ~handler_guard() {
      if (env) env->handled(eu);
    }
  };
  handler_guard guard(caf::local_actor* self) { return handler_guard{this, self->context()}; }
  /// The same for a message that may come from another process (a peer's report, a
  /// teammate's state, the link's news, the world's updates): counted only in a whole run.
  handler_guard remote_guard(caf::local_actor* self) {
    return handler_guard{whole_run_ ? this : nullptr, self->context()};
  }
  /// A write to the world: counted when the world is in this run's count.
  template <class Self, class... Ts>
  void send_world(Self* self, const world_api& world, Ts&&... xs) {
    if (whole_run_)
      send(self, world, std::forward<Ts>(xs)...);
    else
      self->send(world, std::forward<Ts>(xs)...);
  }

  std::uint64_t messages_local() const { return messages_local_.load(); }
  std::uint64_t messages_remote() const { return messages_remote_.load(); }

  trace_log& log() { return log_; }

  /// The live view's board (set before the team is spawned, when a view is served): nodes
  /// show their activation level there; without one, show_level costs a branch.
  void attach_levels(std::shared_ptr<level_board> b) { levels_ = std::move(b); }
  const std::shared_ptr<level_board>& levels() const { return levels_; }
  void show_level(int robot, int node, double level) const {
    if (levels_) levels_->set(robot, node, level);
  }

  /// World seconds within which a claim may still be contested by a better-placed robot
  /// (docs/semantics.md §5); 0 (the virtual clock): claims are firm at once.
  double claim_window() const { return claim_window_; }
  /// How long an exclusive behavior's early success waits before it is DONE: the claim window,
  /// widened across processes to twice the age at which teammates' claims have lately been
  /// arriving (see note_claim_age), so that a rival claim still in flight lands first. (Only
  /// the wait widens: contesting a claim already heard of within a wider window would abort
  /// runs far along for nothing.)
  double confirm_window() const {
    if (claim_window_ <= 0) return 0;
    std::lock_guard<std::mutex> lock(claim_age_mutex_);
    if (claim_age_ <= 0) return claim_window_;
    return std::clamp(2 * faded_claim_age(now()), claim_window_, max_claim_window_s * speed_);
  }
  void set_claim_window(double world_seconds) { claim_window_ = world_seconds; }
  /// A teammate's claim reached us `age` world seconds after it was made (one machine's clock,
  /// or the world's epoch). A saturated team of processes delivers claims late: two robots may
  /// both finish a short job before either hears of the other, and both would count it.
  void note_claim_age(double age) {
    if (!(age > 0) || claim_window_ <= 0) return;
    std::lock_guard<std::mutex> lock(claim_age_mutex_);
    double t = now();
    claim_age_ = std::max(age, faded_claim_age(t));
    claim_age_at_ = t;
  }
  /// The widest the confirm window grows, in wall seconds (past the loss timeout a teammate this
  /// late is lost anyway), and how fast a late age is forgotten (world seconds).
  static constexpr double max_claim_window_s = 2.0;
  static constexpr double claim_age_fade_s = 3.0;

  /// Set by the robot that sees the task end; the virtual clock then stops at the next quiet point.
  std::atomic<bool> ended{false};
  /// A team across processes: a gap of this many wall seconds between two signs of life of
  /// this process (the driver's ticks, timers) means it was frozen (SIGSTOP, a debugger), maybe
  /// long enough for its teammates to count it lost and take its work (0: off). The robot then
  /// quarantines itself until it has its teammates' state again (docs/semantics.md §8).
  double freeze_after_s = 0;
  /// Called on every sign of life; true when the gap since the last one was a freeze (the
  /// listener, the robot, is then told, once per freeze).
  bool alive() {
    if (freeze_after_s <= 0) return false;
    auto now = std::chrono::steady_clock::now().time_since_epoch().count();
    auto last = last_alive_.load(std::memory_order_acquire);
    double gap = static_cast<double>(now - last) * 1e-9;
    if (last == 0 || gap < freeze_after_s) {
      last_alive_.store(now, std::memory_order_release);
      return false;
    }
    // The quarantine first, the fresh stamp after: a thread (a leaf's overdue timer, woken
    // with the driver) that sees the stamp sees the quarantine too. Of the threads that saw
    // the gap, the one that stamps tells the listener.
    quarantined_.store(true, std::memory_order_seq_cst);
    if (last_alive_.compare_exchange_strong(last, now, std::memory_order_acq_rel) && freeze_listener_)
      caf::anon_send(freeze_listener_, frozen_atom::value, gap);
    return true;
  }
  void set_freeze_listener(caf::actor a) { freeze_listener_ = std::move(a); }
  /// Since a freeze, until the robot has its teammates' state: nothing completes or starts.
  bool quarantined() const { return quarantined_.load(std::memory_order_acquire); }
  void end_quarantine() { quarantined_.store(false, std::memory_order_release); }

  /// Robots whose behaviors make progress (robot_activity::working); the real clock's stall
  /// watchdog waits while any does.
  std::atomic<int> working_robots{0};
  /// World time of the last trace event (progress), for the real clock's watchdog.
  std::atomic<double> last_progress{0};

 private:
  struct waiter {
    caf::actor who;
    std::int64_t until_ns;  // its deadline (steady clock)
  };
  void notify_settled(caf::execution_unit* eu) {
    std::vector<waiter> told;
    {
      std::lock_guard<std::mutex> lock(waiters_mutex_);
      told.swap(waiters_);
      waiting_.store(0);
    }
    for (const auto& w : told) tell_on(eu, caf::actor_cast<caf::abstract_actor*>(w.who), settled_atom::value);
  }
  // Tells the waiters whose deadline has passed; the others wait on.
  void notify_expired(caf::execution_unit* eu) {
    std::vector<caf::actor> told;
    {
      std::lock_guard<std::mutex> lock(waiters_mutex_);
      auto now = now_ns();
      auto next = std::numeric_limits<std::int64_t>::max();
      auto kept = std::remove_if(waiters_.begin(), waiters_.end(), [&](const waiter& w) {
        if (w.until_ns < now) {
          told.push_back(w.who);
          return true;
        }
        next = std::min(next, w.until_ns);
        return false;
      });
      waiters_.erase(kept, waiters_.end());
      waiting_.store(static_cast<int>(waiters_.size()));
      next_deadline_ns_.store(next, std::memory_order_relaxed);
    }
    for (const auto& a : told) tell_on(eu, caf::actor_cast<caf::abstract_actor*>(a), settled_atom::value);
  }
  /// An anonymous message queued on worker `eu` (null: wherever the scheduler puts it).
  template <class Atom>
  static void tell_on(caf::execution_unit* eu, caf::abstract_actor* to, Atom x) {
    to->enqueue(caf::make_mailbox_element(nullptr, caf::make_message_id(), {}, x), eu);
  }
  static std::int64_t now_ns() {
    return std::chrono::duration_cast<std::chrono::nanoseconds>(
               std::chrono::steady_clock::now().time_since_epoch())
        .count();
  }

  bool virtual_;
  bool counting_;
  bool whole_run_;
  double speed_;
  std::int64_t epoch_ns_ = 0;
  std::chrono::steady_clock::time_point wall_start_ = std::chrono::steady_clock::now();
  std::atomic<double> virtual_now_{0};
  std::atomic<std::uint64_t> round_{0};
  std::atomic<std::int64_t> in_flight_{0};
  std::atomic<std::int64_t> pending_{0};  // timers and jobs counted in in_flight_
  std::atomic<std::int64_t> jobs_{0};
  std::mutex waiters_mutex_;
  std::vector<waiter> waiters_;
  std::atomic<int> waiting_{0};
  std::atomic<std::int64_t> next_deadline_ns_{0};  // the earliest of the waiters' deadlines
  double claim_window_ = 0;
  // The largest recent claim age as it stands at world time t (claim_age_mutex_ held).
  double faded_claim_age(double t) const {
    return claim_age_ * std::exp(-(t - claim_age_at_) / claim_age_fade_s);
  }
  mutable std::mutex claim_age_mutex_;
  double claim_age_ = 0;     // the largest recent age of a teammate's claim (note_claim_age)
  double claim_age_at_ = 0;  // when it was noted
  std::atomic<std::int64_t> last_alive_{0};
  std::atomic<bool> quarantined_{false};
  caf::actor freeze_listener_;
  std::atomic<std::uint64_t> messages_local_{0};
  std::atomic<std::uint64_t> messages_remote_{0};
  clock_api clock_;
  std::shared_ptr<level_board> levels_;
  trace_log log_;
};

}  // namespace teamtree::actors
