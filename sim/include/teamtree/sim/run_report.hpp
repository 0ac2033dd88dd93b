#pragma once
// What a team run reports (docs/semantics.md §9), made from the trace and the run's counters.

#include <map>
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <vector>

#include "teamtree/actors/messages.hpp"
#include "teamtree/actors/run_env.hpp"
#include "teamtree/actors/trace_log.hpp"
#include "teamtree/task/scenario_spec.hpp"
#include "teamtree/task/task_tree.hpp"

namespace teamtree::sim {

using outcome = actors::task_outcome;
using actors::to_string;

struct robot_report {
  std::string id;
  std::vector<std::string> behaviors;  // names of the behaviors it completed, in order
  std::vector<std::string> nodes;      // their node ids
  double busy = 0;                     // world seconds with at least one behavior running (≤ the makespan)
  double work = 0;  // world seconds of behaviors run, summed (parallel behaviors count twice)
};

struct run_report {
  outcome result = outcome::stalled;
  std::string reason;
  double makespan = 0;
  double lower_bound = 0;
  double efficiency = 0;
  std::vector<robot_report> robots;
  int conflicts = 0;
  int duplicates = 0;
  double wasted = 0;
  std::uint64_t messages_local = 0;
  std::uint64_t messages_remote = 0;
  std::uint64_t rounds = 0;  // decision rounds of the virtual clock
  double latency_median_us = 0;
  double latency_max_us = 0;
  double wall_s = 0;
  double run_wall_s = 0;  // from the first activation to the end (no spawning, no teardown)
  long peak_rss_kib = 0;
  double cpu_s = 0;                        // CPU time of this process so far, user + system
  long rss_before_kib = 0;                 // before the team was spawned
  long rss_spawned_kib = 0;                // once every node actor exists, before anything runs
  std::vector<actors::trace_event> trace;  // sorted
  /// A stall: what blocked each wanted leaf, per robot (a team of processes merges them).
  std::vector<task::leaf_block> stall_blocks;
  struct loss {
    std::string robot;  // the robot that was lost
    double t = 0;       // world time it was noticed
  };
  std::vector<loss> lost;
};

/// The report of a run from what its env recorded (everything but the wall-time figures).
/// Peak RSS and CPU time of this process, now (read again after a teardown).
void read_usage(run_report& report);

run_report make_report(actors::run_env& env, const task::task_tree& tree,
                       const std::vector<task::robot_spec>& robots, outcome result, std::string reason);

/// Fills the figures that follow from the trace: behaviors and busy time per robot, duplicates.
void summarize_trace(run_report& r, const task::task_tree& tree);

/// The reason of a stall from every robot's blocks (task::stall_reasons), one line.
std::string stall_reason(const std::vector<task::leaf_block>& blocks, const task::task_tree& tree,
                         const std::vector<task::robot_spec>& robots);

nlohmann::json to_json(const run_report& r);
/// The blocks of a stall as JSON ({node, robot, kind, detail}, node and robot as ids) and back.
nlohmann::json blocks_to_json(const std::vector<task::leaf_block>& blocks, const task::task_tree& tree,
                              const std::vector<task::robot_spec>& robots);
std::vector<task::leaf_block> blocks_from_json(const nlohmann::json& j, const task::task_tree& tree,
                                               const std::vector<task::robot_spec>& robots);
/// The trace's format (docs/semantics.md §9, "The trace"): its first line says which.
inline constexpr int trace_format_version = 1;
/// The trace's first line: {"event":"task", "detail": task name, "trace": version, "nodes":
/// [{id, label, kind, collab, parent, duration (leaves)}] in index order, "robots": [ids],
/// "lower_bound"}, so that a trace alone can be drawn (gantt) and replayed.
nlohmann::json trace_header(const run_report& r, const task::task_tree& tree);
/// The trace as JSON lines: the header, then one event a line, in world-time and canonical order.
std::string trace_jsonl(const run_report& r, const task::task_tree& tree);
/// The human summary printed at the end of `teamtree run`.
void print_summary(std::ostream& out, const run_report& r);

}  // namespace teamtree::sim
