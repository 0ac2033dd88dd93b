#include "task_input.hpp"

#include <iostream>

#include "teamtree/task/loader.hpp"
#include "teamtree/task/validate.hpp"

namespace teamtree::cli {

task_input load_task_input(const std::string& file, const std::string& expr, bool use_expr) {
  task_input in;
  if (use_expr) {
    in.task = task::task_from_expression(expr);
    auto diags = task::validate(in.task, nullptr);
    std::vector<task::diagnostic> errors;
    for (auto& d : diags) {
      d.file = "<expr>";
      (d.level == task::severity::error ? errors : in.task.warnings).push_back(d);
    }
    if (!errors.empty()) throw task::task_error(errors);
    return in;
  }
  if (task::is_scenario_file(file)) {
    in.scenario = task::load_scenario_file(file);
    in.task = in.scenario->task;
  } else {
    in.task = task::load_task_file(file);
  }
  return in;
}

void print_errors(const std::exception& e) {
  if (auto te = dynamic_cast<const task::task_error*>(&e)) {
    for (const auto& d : te->diagnostics()) std::cerr << task::format(d) << "\n";
  } else {
    std::cerr << "error: " << e.what() << "\n";
  }
}

void print_warnings(const task::task_spec& t) {
  for (const auto& w : t.warnings) std::cerr << task::format(w) << "\n";
}

}  // namespace teamtree::cli
