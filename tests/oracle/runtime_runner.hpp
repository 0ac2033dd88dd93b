#pragma once
// The runtime under test, behind a CAF-free interface: sim::run_scenario on a scenario, its
// report reduced to what the oracle compares. Only runtime_runner.cpp includes CAF headers.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "teamtree/task/scenario_spec.hpp"

namespace teamtree::oracle {

struct runtime_options {
  bool real_clock = false;
  double speed = 1;  // real clock: world seconds per wall second
  int threads = 2;
  double stall_timeout_s = 5;  // real clock
  std::optional<std::uint64_t> seed;
};

struct runtime_result {
  std::string outcome;  // done, failed, stalled
  std::string reason;
  double makespan = 0;
  int duplicates = 0;
  int conflicts = 0;
  std::uint64_t rounds = 0;                         // decision rounds of the virtual clock
  std::vector<std::string> ids;                     // the team in robot order (sim::team_of)
  std::vector<std::vector<std::string>> behaviors;  // per robot, completed behaviors in order
  std::string trace;  // one line an event, in arrival order within an instant, with its round
  double wall_s = 0;
};

runtime_result run_runtime(const task::scenario_spec& scenario, const runtime_options& opt = {});

}  // namespace teamtree::oracle
