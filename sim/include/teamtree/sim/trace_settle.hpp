#pragma once
// A virtual-clock run traces each goal's status where it settled in each step of the clock (one
// instant and round), not the statuses it passed through on the way: within one wave of
// messages a goal whose children report at once may go INACTIVE and then DONE, or straight to
// DONE, depending on which report came first, which depends on the threads (docs/semantics.md
// §7). Where the wave settles does not.

#include <vector>

#include "teamtree/actors/trace_log.hpp"
#include "teamtree/task/task_tree.hpp"

namespace teamtree::sim {

/// In `trace`, sorted (world time, round, robot, node), keeps of each goal's status events
/// (active, inactive, done, failed) within one instant and round only the last, and drops that
/// one too when it repeats the status the goal had before (INACTIVE before its first event).
void settle_goal_statuses(std::vector<actors::trace_event>& trace, const task::task_tree& tree);

}  // namespace teamtree::sim
