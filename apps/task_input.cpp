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
  // Read and parsed once, whichever it is (a big file costs yaml-cpp a while).
  task::task_or_scenario loaded = task::load_task_or_scenario_file(file);
  in.task = std::move(loaded.task);
  in.scenario = std::move(loaded.scenario);
  return in;
}

void add_task_source(CLI::App* sub, task_source& src) {
  auto file = sub->add_option("file", src.file, "Task or scenario YAML file");
  auto expr = sub->add_option("--expr,-e", src.expr, "A task expression, e.g. \"a THEN (b OR c)\"");
  file->excludes(expr);
  sub->callback([sub, &src] {
    if (sub->count("file") + sub->count("--expr") == 0) throw CLI::RequiredError("FILE or --expr");
    src.use_expr = sub->count("--expr") > 0;
  });
}

std::optional<task_input> load_or_report(const task_source& src) {
  try {
    task_input in = load_task_input(src.file, src.expr, src.use_expr);
    print_warnings(in.task);
    return in;
  } catch (const std::exception& e) {
    print_errors(e);
    return std::nullopt;
  }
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
