#pragma once
// A whole task as a file describes it: the tree(s), goal names, behavior specs.

#include <map>
#include <string>
#include <vector>

#include "teamtree/task/behavior_spec.hpp"
#include "teamtree/task/diagnostic.hpp"
#include "teamtree/task/expr.hpp"
#include "teamtree/task/rule_params.hpp"

namespace teamtree::task {

struct goal_spec {
  std::string name;
  collaboration collab = collaboration::shared;
  source_pos pos;
};

struct task_spec {
  std::string name;
  std::string file;                                // where it was read from; empty for --expr
  std::vector<expr> roots;                         // a team task may have several roots
  std::map<std::string, goal_spec> goals;          // by node id ("0.1")
  std::map<std::string, behavior_spec> behaviors;  // by behavior name
  behavior_spec defaults;
  rule_params rules;  // a scenario's `rules:`; the defaults for a task file alone
  std::vector<diagnostic> warnings;
};

/// A task from an expression alone: every behavior gets the defaults.
task_spec task_from_expression(const std::string& text, const std::string& name = "expr");

/// Gives every behavior of the tree that has no spec the defaults (described = false), and
/// every leaf written as a call (`goto(table)`) a spec of its own: its base behavior's with
/// the arguments bound. The errors of the calls (an unknown param, a required one missing).
std::vector<diagnostic> add_default_behaviors(task_spec& spec);

}  // namespace teamtree::task
