#pragma once
// What the latency benchmarks read from a run's trace.

#include <vector>

#include "teamtree/sim/run_report.hpp"
#include "teamtree/task/task_tree.hpp"

namespace teamtree::bench {

/// Microseconds from each behavior's `end` to the next behavior's `start` (real clock, speed
/// 1: world seconds are wall seconds), in trace order.
std::vector<double> end_to_start_gaps_us(const sim::run_report& report, const task::task_tree& tree);

}  // namespace teamtree::bench
