#pragma once
// What `check` and `dot` read: a task file, a scenario file or an expression.

#include <CLI/CLI.hpp>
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

/// Where check and dot take their task from: FILE or --expr EXPR (one of them).
struct task_source {
  std::string file;
  std::string expr;
  bool use_expr = false;
};

/// Adds FILE and --expr to a subcommand, exactly one required.
void add_task_source(CLI::App* sub, task_source& src);

/// Loads the source; prints its errors (returning nothing) or its warnings, to stderr.
std::optional<task_input> load_or_report(const task_source& src);

/// Prints every diagnostic of the error to stderr, one a line.
void print_errors(const std::exception& e);
/// Prints the task's warnings to stderr.
void print_warnings(const task::task_spec& t);

}  // namespace teamtree::cli
