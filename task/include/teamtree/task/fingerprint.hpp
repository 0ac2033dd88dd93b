#pragma once
// The canonical form of a task and its fingerprint. Robots whose fingerprints differ refuse
// to team up. The form holds what matters for teaming — tree shape, node kinds, goal
// collaboration, behavior specs — and nothing cosmetic: names of goals and of the task, comments,
// key order, whether the tree was written infix, prefix or nested.

#include <string>

#include "teamtree/task/task_spec.hpp"

namespace teamtree::task {

std::string canonical_form(const task_spec& task);

/// 16 hex digits (64-bit FNV-1a of the canonical form).
std::string fingerprint(const task_spec& task);

}  // namespace teamtree::task
