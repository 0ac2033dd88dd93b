#pragma once
// Checks of a whole task (and, given a scenario, of the task against the team) before
// anything runs. Structural rules the parser already enforces are checked again here so that
// trees built in code get the same guarantees.

#include <vector>

#include "teamtree/task/diagnostic.hpp"
#include "teamtree/task/scenario_spec.hpp"
#include "teamtree/task/task_spec.hpp"

namespace teamtree::task {

/// Every problem found: errors (the task cannot run) and warnings (it can, but look).
std::vector<diagnostic> validate(const task_spec& task, const scenario_spec* scenario);

}  // namespace teamtree::task
