#pragma once
// Every time a run waits for something, and how long at most: one place, so that they can be
// read together and tuned together. A wait is always on a message or a condition; these are
// its deadlines, not sleeps.

#include <chrono>

namespace teamtree::actors {

using namespace std::chrono_literals;

/// Real clock: a robot's decision waits until the run has no consequence in flight, at most
/// this long (under steady traffic, a big team: the first handler after it ends the wait).
inline constexpr auto settle_deadline = 2ms;
/// Real clock in one process: when the task ends, its consequences (releases, adoptions) are
/// awaited this long at most before the report is made. A run ends as soon as they are
/// handled; this bounds a machine that runs the team late (a robot a second behind its team
/// under AddressSanitizer beside busy loops still had a maintenance run to release when 2 s
/// were over, and the trace left it open).
inline constexpr auto end_settle_deadline = 10s;
/// How often the real clock's stall watchdog looks at the run (and a robot process at its
/// stop signal).
inline constexpr auto watchdog_period = 50ms;
/// The virtual clock tells its driver of every end itself: the driver only wakes this often.
inline constexpr auto virtual_watchdog_period = 1s;

/// A team across processes: a robot that was frozen waits this many freeze thresholds (at least
/// quarantine_min) for its teammates to send their state again before it goes on without the
/// missing ones (presumed gone).
inline constexpr double quarantine_factor = 4;
inline constexpr auto quarantine_min = 1s;

// A team across processes.

/// CAF's heartbeats between processes: a teammate silent for the loss timeout (four
/// heartbeats, this at least) is lost.
inline constexpr auto heartbeat_interval = 100ms;

/// One connection attempt to a port (TCP, TLS and CAF's handshake) gets this long.
inline constexpr auto connect_deadline = 2s;
/// A teammate's link answers our hello within this, or the attempt is retried.
inline constexpr auto hello_deadline = 3s;
/// A link retries a teammate it could not link with after this, doubling up to the maximum
/// (±25 % jitter, so that a team's retries spread).
inline constexpr auto link_retry_min = 50ms;
inline constexpr auto link_retry_max = 1000ms;
/// A teammate that had said bye and dials again: retried from this backoff.
inline constexpr auto link_retry_rejoin = 200ms;
/// At the start the lower rank of each pair dials the higher (the only one that dials),
/// this much later for each rank between them.
inline constexpr auto link_rank_stagger = 20ms;
/// A robot process linked with every teammate starts once each has said it is too, or after
/// this (a slow link between two others must not hold it for the whole join timeout).
inline constexpr auto team_ready_grace = 2s;
/// Finding the world at a robot process's start: retries from the minimum, doubling to the
/// maximum; then it must answer (its team and epoch) within world_answer_deadline.
inline constexpr auto world_retry_min = 20ms;
inline constexpr auto world_retry_max = 500ms;
inline constexpr auto world_answer_deadline = 10s;
/// The world proxy finds the world again after a loss: retries after this, or after
/// world_impostor_retry when the process on the world's port is not the world.
inline constexpr auto world_reconnect_retry = 200ms;
inline constexpr auto world_impostor_retry = 1s;
/// A robot process's node actors are all initialized within this, and its robot answers with
/// its courier within courier_deadline.
inline constexpr auto spawn_deadline = 30s;
inline constexpr auto courier_deadline = 5s;
/// At its end a robot process lets its last messages leave: its claims withdrawn
/// (halt_flush), then its bye (leave_flush), looking every flush_period.
inline constexpr auto halt_flush = 100ms;
inline constexpr auto leave_flush = 200ms;
inline constexpr auto flush_period = 20ms;

/// `launch` and `chaos` wake at least this often while they supervise a team's processes
/// (their output wakes them at once): to reap exits, check the deadline, apply a fault.
inline constexpr auto supervise_period = 50ms;

/// Wall seconds within which a claim may still be contested by a better-placed robot
/// (docs/semantics.md §5): claims cross a process in microseconds, but a robot decides only
/// once the wave has settled, up to settle_deadline later, and scheduling adds jitter.
inline constexpr double default_claim_window_s = 0.01;
/// The same across processes: a claim takes a few hundred microseconds to cross.
inline constexpr double default_remote_claim_window_s = 0.05;

}  // namespace teamtree::actors
