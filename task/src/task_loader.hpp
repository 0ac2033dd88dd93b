#pragma once
// Internal: a task from a YAML node, for task files and for tasks inline in a scenario.

#include "teamtree/task/task_spec.hpp"
#include "yaml_fields.hpp"

namespace teamtree::task::detail {

task_spec read_task(const YAML::Node& root, yaml_fields& f);

}  // namespace teamtree::task::detail
