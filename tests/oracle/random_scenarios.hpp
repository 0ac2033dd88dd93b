#pragma once
// Random scenarios as YAML text, from a seed: trees mixing THEN/OR/AND/WHILE (WHILE's second
// child a maintain behavior, sometimes lost by a world event or an effect, sometimes nested),
// joint behaviors, capabilities, resources, satisfiable preconditions and effects, objects and
// positions, speeds, occasional failure rates. Every scenario is meant to load; the text can be
// saved and rerun with `teamtree run`.

#include <cstdint>
#include <string>

namespace teamtree::oracle {

struct generator_options {
  int min_nodes = 2;
  int max_nodes = 40;
  int max_robots = 8;
  /// For the real clock: no failure rates, no unsatisfiable preconditions, at most one joint
  /// behavior, so that the outcome does not depend on who was first.
  bool real_clock_safe = false;
  /// More robots, joint behaviors, failures, conditions, ORs, resources and special goals: the
  /// contested situations more often.
  bool dense = false;
};

std::string random_scenario(std::uint64_t seed, const generator_options& opt = {});

}  // namespace teamtree::oracle
