// Parses a task, runs it on one simulated robot, prints the outcome: proof that an installed
// teamtree is usable with find_package.
#include <iostream>

#include "teamtree/behaviors/registry.hpp"
#include "teamtree/sim/team_run.hpp"
#include "teamtree/task/printer.hpp"
#include "teamtree/task/task_spec.hpp"

int main() {
  teamtree::task::scenario_spec s;
  s.task = teamtree::task::task_from_expression("a THEN (b OR c)");
  std::cout << teamtree::task::to_prefix(s.task.roots[0]) << "\n";
  auto report = teamtree::sim::run_scenario(s, {}, teamtree::behaviors::registry::with_builtins());
  std::cout << teamtree::sim::to_string(report.result) << " " << report.makespan << "\n";
  return report.result == teamtree::sim::outcome::done ? 0 : 1;
}
