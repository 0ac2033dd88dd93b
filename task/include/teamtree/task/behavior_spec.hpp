#pragma once
// What a task file says about one behavior (docs/semantics.md §1), defaults filled in.

#include <string>
#include <vector>

#include "teamtree/task/expr.hpp"
#include "teamtree/task/params.hpp"

namespace teamtree::task {

/// exclusive: one robot does it; shared: several work inside it on different children;
/// joint: it needs (min_agents) or permits (max_agents) several robots at once.
enum class collaboration { exclusive, shared, joint };

std::string_view to_string(collaboration c);

struct behavior_spec {
  std::string name;
  std::string kind = "timed";              // timed | condition | maintain | a registered behavior's name
  double duration = 1.0;                   // world seconds at speed 1
  std::vector<std::string> preconditions;  // predicate names; "!p" asks that p be false
  std::vector<std::string> effects;        // "p" sets p, "!p" clears it, when the behavior ends
  std::vector<std::string> capabilities;   // every one is required of the robot
  std::vector<std::string> resources{"body"};
  collaboration collab = collaboration::exclusive;
  int min_agents = 1;
  int max_agents = 1;
  double suitability = 1.0;   // multiplies the activation level when robots choose
  double failure_rate = 0.0;  // probability that one run fails
  int max_retries = 2;
  std::string object;                    // world object whose distance lowers suitability
  std::string condition;                 // predicate of condition and maintain behaviors
  value params = value::object();        // declared params with their defaults; null: required
  std::vector<std::string> param_order;  // as declared: positional arguments bind in this order
  std::string base;                      // a call `goto(table)` instantiates `goto`; else empty
  std::vector<std::string> command;      // kind command: the program and its arguments
  double timeout = 0;                    // seconds an attempt may take (0: no limit)
  bool described = false;                // false when the task file did not describe it (defaults only)
  source_pos pos;                        // where it is described
};

/// Effect or precondition text split into predicate and wanted value ("!p" → p, false).
struct literal {
  std::string predicate;
  bool value = true;
};
literal parse_literal(const std::string& text);

}  // namespace teamtree::task
