#pragma once
// A second, sequential implementation of the team semantics (docs/semantics.md), written from
// the text alone: no actors, no messages, no threads. The state after every quiescent point is
// computed directly as the fixed point of the rules, and the virtual clock of §7 is a loop over
// instants: events one at a time in (time, robot, node, token) order, then decision rounds.
// It uses the task model (task_tree, specs) as input and none of the runtime's rule functions.

#include <cstdint>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "teamtree/task/scenario_spec.hpp"
#include "teamtree/task/task_tree.hpp"

namespace teamtree::oracle {

enum class outcome { done, failed, stalled };
std::string_view to_string(outcome o);

struct options {
  std::optional<std::uint64_t> seed;  // default: the scenario's
  /// Rounds at one instant before the oracle gives up (a livelock in the model).
  int max_rounds_per_instant = 10000;
  /// Events (timers and world events) before the oracle gives up.
  long max_events = 200000;
};

struct trace_event {
  double t = 0;
  int robot = -1;  // robot index; -1 for the world
  int node = -1;   // node index; -1 for world changes
  std::string
      event;  // start end fail failed abort suspend resume wait join achieved lost released done world
  std::string detail;
};

struct robot_result {
  std::string id;
  std::vector<std::string> behaviors;  // names of the behaviors it completed, in order
  std::vector<std::string> nodes;      // their node ids
};

struct result {
  outcome result = outcome::stalled;
  std::string reason;
  double makespan = 0;               // done/failed: the ending instant; stalled: the instant it stalled
  std::vector<robot_result> robots;  // in robot order
  std::vector<trace_event> trace;
  int duplicates = 0;
  std::uint64_t rounds = 0;  // decision rounds, the last of each instant (choosing nothing) included
  bool gave_up = false;      // hit max_rounds_per_instant or max_events
};

/// The team in robot order: ids sorted with numbers compared as numbers (r2 < r10).
std::vector<task::robot_spec> team_in_order(const task::scenario_spec& scenario);

/// Runs the scenario under the virtual clock of docs/semantics.md §7.
result run(const task::scenario_spec& scenario, const options& opt = {});

/// The trace as text lines "[t] robot event name (id) detail", for failure messages.
std::string format_trace(const result& r, const task::scenario_spec& scenario);

}  // namespace teamtree::oracle
