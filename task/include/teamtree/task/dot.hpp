#pragma once
// Graphviz DOT of a task tree, drawn as the paper's Figure 1: goal nodes are boxes labelled
// by kind (and name), behaviors are the leaves; joint behaviors have a double border and
// their agent counts, exclusive goals a bold border, WHILE's maintained child a dashed edge.

#include <string>

#include "teamtree/task/task_tree.hpp"

namespace teamtree::task {

std::string to_dot(const task_tree& tree);

}  // namespace teamtree::task
