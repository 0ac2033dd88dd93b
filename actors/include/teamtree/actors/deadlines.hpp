#pragma once
// Every time a run waits for something, and how long at most: one place, so that they can be
// read together and tuned together. A wait is always on a message or a condition; these are
// its deadlines, not sleeps.

#include <chrono>

namespace teamtree::actors {

using namespace std::chrono_literals;

/// Real clock in one process: a robot's decision waits for the wave of consequences that
/// triggered it to settle (told by the run), at most this long.
inline constexpr auto settle_deadline = 2ms;
/// Real clock in one process: when the task ends, its consequences (releases, adoptions) are
/// awaited this long at most before the report is made.
inline constexpr auto end_settle_deadline = 2s;
/// How often the real clock's stall watchdog looks at the run.
inline constexpr auto watchdog_period = 50ms;

/// A team across processes: a robot that was frozen waits this many freeze thresholds (at least
/// quarantine_min) for its teammates to send their state again before it goes on without the
/// missing ones (presumed gone).
inline constexpr double quarantine_factor = 4;
inline constexpr auto quarantine_min = 1s;

/// Wall seconds within which a claim may still be contested by a better-placed robot
/// (docs/semantics.md §5): claims cross a process in microseconds, but a robot decides only
/// once the wave has settled, up to settle_deadline later, and scheduling adds jitter.
inline constexpr double default_claim_window_s = 0.01;
/// The same across processes: a claim takes a few hundred microseconds to cross.
inline constexpr double default_remote_claim_window_s = 0.05;

}  // namespace teamtree::actors
