#pragma once
// Internal: a task from a YAML node, for task files and for tasks inline in a scenario.

#include "teamtree/task/scenario_spec.hpp"
#include "teamtree/task/task_spec.hpp"
#include "yaml_fields.hpp"

namespace teamtree::task::detail {

task_spec read_task(const YAML::Node& root, yaml_fields& f);

/// A whole task file, already parsed (`text` is its source, for positions), validated.
task_spec load_task_yaml(const YAML::Node& root, const std::string& text, const std::string& file);

/// A whole scenario file, already parsed, with its task, validated.
scenario_spec load_scenario_yaml(const YAML::Node& root, const std::string& text, const std::string& file);

/// True for the top-level keys of a scenario ('scenario' or 'team').
bool is_scenario(const YAML::Node& root);

}  // namespace teamtree::task::detail
