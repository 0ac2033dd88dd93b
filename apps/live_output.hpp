#pragma once
// The lines `run`, `robot` and `world` print as a run goes, and the process's signal flag.

#include <atomic>
#include <csignal>
#include <string>

#include "teamtree/actors/trace_log.hpp"
#include "teamtree/task/task_tree.hpp"

namespace teamtree::cli {

/// "[    4.00] r1 start cup (0.0.0)" for the events people follow (world changes if verbose).
std::string live_line(const actors::trace_event& e, const std::string& robot, const task::task_tree& tree,
                      bool verbose);

/// SIGINT and SIGTERM set this (to the signal) instead of killing the process.
extern std::atomic<int> stop_signal;
void install_stop_handlers();
/// Blocks the calling (main) thread until SIGINT or SIGTERM; returns the signal.
int wait_for_stop_signal();

}  // namespace teamtree::cli
