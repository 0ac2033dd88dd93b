#pragma once
// What `check` and `dot` read: a task file, a scenario file or an expression.

#include <optional>
#include <string>

#include "teamtree/task/scenario_spec.hpp"

namespace teamtree::cli {

struct task_input {
  task::task_spec task;
  std::optional<task::scenario_spec> scenario;  // when the file was a scenario
};

/// Loads EXPR when use_expr, else FILE (task or scenario, told by its keys); throws task::task_error.
task_input load_task_input(const std::string& file, const std::string& expr, bool use_expr);

/// Prints every diagnostic of the error to stderr, one a line.
void print_errors(const std::exception& e);
/// Prints the task's warnings to stderr.
void print_warnings(const task::task_spec& t);

}  // namespace teamtree::cli
