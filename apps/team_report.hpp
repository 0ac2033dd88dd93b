#pragma once
// One team report from the reports of a team's robot processes (docs/semantics.md §9), and
// the team's tally of its leaves: completed once, twice, never; DONE lost.
//
// Definitions (README "Faults, measured"):
// - A *completion* is a robot's own "end" of a leaf: in its report's nodes, or — for a process
//   that wrote no report (killed) — in its printed "end" lines, which a robot prints before the
//   DONE leaves the process. A DONE adopted from a teammate is not a completion. A leaf DONE at
//   the end that no process completed is inferred to be a completion of a process without a
//   report (its teammates' view: they adopted it), if there is one.
// - The *final team state* is the union of the DONE that each process that wrote a report holds
//   at its end (its report's "done"; DONE only grows, merging is safe), goals derived from it.
// - *DONE lost*: a node DONE somewhere during the run (completed, or in a report's "done" or
//   "undone") that the final team state does not hold.
// - *Needed* leaves: walking down from the roots, every child of THEN and AND, the x of a WHILE,
//   and of an OR the first child DONE in the final team state (else the first with a completion
//   below it, else its first child). *Never*: a needed leaf with no completion.
// - *Twice*: an exclusive leaf with two or more completions (by two robots or one twice).

#include <filesystem>
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <vector>

#include "teamtree/sim/run_report.hpp"
#include "teamtree/task/scenario_spec.hpp"
#include "teamtree/task/task_tree.hpp"

namespace teamtree::cli {

/// One process of a robot: the report it wrote (null if none) and its printed completions.
struct robot_process {
  std::string robot;
  std::string tag;
  nlohmann::json report;
  std::vector<std::string> ended;
};

/// What a robot knows is DONE at its end, from its trace: {"done": {node id: world time it
/// became DONE here}, "undone": [nodes DONE for a while, not at the end]}, for its JSON report.
nlohmann::json done_state(const sim::run_report& r, const task::task_tree& tree);

/// The team's report (the keys of §8, and "duplicated", "done", "done_lost", "never",
/// "completions", "inferred", "reports").
nlohmann::json merge_reports(const std::vector<robot_process>& ps,
                             const std::vector<task::robot_spec>& robots, const task::task_tree& tree,
                             double wall_s);

/// The tags of the processes, in order.
std::vector<std::string> tags_of(const std::vector<robot_process>& ps);

/// The team's trace from every process's own (dir/world.trace.jsonl, dir/<tag>.trace.jsonl):
/// world-time order, and within an instant the canonical order of an in-process run (round,
/// robot rank with the world first, node index).
bool write_merged_trace(const std::string& path, const std::filesystem::path& dir,
                        const std::vector<std::string>& tags, const std::vector<task::robot_spec>& robots,
                        const task::task_tree& tree);

/// The lines `launch` ends with: outcome, makespan, duplicates (and which), conflicts,
/// messages, each robot's completions, the robots lost.
void print_team_summary(std::ostream& out, const std::string& team, const nlohmann::json& t);

/// Reads a report file (null when missing or unreadable).
nlohmann::json read_report(const std::string& path);

}  // namespace teamtree::cli
