#pragma once
// Real clock: the messages in flight to one robot's actors (its node actors and itself), so
// that the robot decides once the wave that made it want to decide has reached it — siblings
// activated together are weighed together — without waiting for the rest of the team, and
// without a timer or a poll: the handler that ends the wave wakes the robot.
//
// Counted: what a robot's actors send each other and, in a team in one process, its
// teammates' peer and robot-state messages. Not counted: timers and jobs (pending work, not
// consequences spreading), the world's updates, anything from another process.

#include <atomic>
#include <chrono>
#include <cstdint>

#include "teamtree/actors/deadlines.hpp"

namespace teamtree::actors {

class robot_wave {
 public:
  void sent(std::int64_t n = 1) { in_flight_.fetch_add(n, std::memory_order_relaxed); }

  /// A counted message's handler is done. True: the wave has ended (or the wait has lasted
  /// its deadline) while the robot waits, and this caller must wake it (exactly one does).
  bool handled() {
    // Sequentially consistent, as in wait(): one of the two sees the other's write.
    auto left = in_flight_.fetch_sub(1) - 1;
    if (!waiting_.load()) return false;
    if (left > 0 && now_ns() - wait_since_ns_.load(std::memory_order_relaxed) < deadline_ns) return false;
    return waiting_.exchange(false);
  }

  /// The robot wants to decide. True: nothing is in flight, decide now; false: a handler
  /// will wake it (handled() returns true there).
  bool wait() {
    if (waiting_.load()) return false;
    wait_since_ns_.store(now_ns(), std::memory_order_relaxed);
    waiting_.store(true);
    if (in_flight_.load() > 0) return false;
    return waiting_.exchange(false);
  }

  std::int64_t in_flight() const { return in_flight_.load(std::memory_order_acquire); }

 private:
  static constexpr std::int64_t deadline_ns =
      std::chrono::duration_cast<std::chrono::nanoseconds>(settle_deadline).count();

  static std::int64_t now_ns() {
    return std::chrono::duration_cast<std::chrono::nanoseconds>(
               std::chrono::steady_clock::now().time_since_epoch())
        .count();
  }
  // Apart: a robot's wave is touched by its own actors, its teammates' by theirs.
  alignas(64) std::atomic<std::int64_t> in_flight_{0};
  std::atomic<bool> waiting_{false};
  std::atomic<std::int64_t> wait_since_ns_{0};
};

}  // namespace teamtree::actors
