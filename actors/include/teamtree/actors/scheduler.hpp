#pragma once
// CAF's scheduler for the actors of a run.
//
// stealing: each worker runs its own queue of ready actors, and one that runs dry takes the
//   oldest job of another: the next actor of a chain of hops runs on the worker that sent to it,
//   with its data still in cache, and no thread is woken for it. CAF 0.17's own work stealing
//   does this, but its queue is a singly linked list, so a theft walks the victim's whole queue
//   under the owner's lock; a claim that wakes the 10,000 copies of a node queues 10,000 jobs
//   on one worker, and the team ran 4–6× slower than with one shared queue. Ours is the same
//   policy on a queue that both ends reach in constant time, run by our own workers, which skip
//   the logger bookkeeping CAF's do around every job (a fifth of a chain of hops' instructions,
//   though CAF's log level is quiet; actors/src/scheduler.cpp).
// sharing: one queue for all workers, behind a mutex; every message may wake a sleeping
//   worker (a system call), so a chain of hops costs two to three times as much.

#include <caf/actor_system_config.hpp>
#include <cstddef>

namespace teamtree::actors {

enum class scheduler_policy { stealing, sharing };

/// Sets `cfg` up for `threads` workers (at least 1) scheduled by `policy`.
void configure_scheduler(caf::actor_system_config& cfg, scheduler_policy policy, std::size_t threads);

}  // namespace teamtree::actors
