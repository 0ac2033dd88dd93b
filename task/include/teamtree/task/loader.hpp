#pragma once
// Reading task and scenario files (YAML). Every error names file:line:col and what was
// expected; the whole input is validated before it is returned. Input is held to the limits
// of limits.hpp: only regular files are read, and none longer than limits::max_file_bytes.

#include <optional>
#include <string>

#include "teamtree/task/scenario_spec.hpp"
#include "teamtree/task/task_spec.hpp"

namespace teamtree::task {

/// A task file; throws task_error listing every problem.
task_spec load_task_file(const std::string& path);

/// A task from its YAML text; `file` names it in errors.
task_spec load_task_text(const std::string& text, const std::string& file);

/// A scenario file and the task it names (a path relative to it, or inline).
scenario_spec load_scenario_file(const std::string& path);

/// A scenario from its YAML text; `file` names it in errors and is where a task path is
/// taken relative to.
scenario_spec load_scenario_text(const std::string& text, const std::string& file);

/// True when the file is a scenario (has a top-level 'scenario' key) rather than a task.
bool is_scenario_file(const std::string& path);

/// A file that is a task or a scenario, told by its top-level keys as is_scenario_file()
/// does, read and parsed once: `scenario` is set for a scenario, and `task` is its task.
struct task_or_scenario {
  task_spec task;
  std::optional<scenario_spec> scenario;
};
task_or_scenario load_task_or_scenario_file(const std::string& path);

}  // namespace teamtree::task
