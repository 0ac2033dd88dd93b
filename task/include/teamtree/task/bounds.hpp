#pragma once
// Work measures of a task tree, known from the task alone.
//
//   critical path: THEN sums its children, AND and WHILE take the longest, OR the cheapest;
//   total work:    the durations along the cheapest choices (a joint behavior counts once per
//                  agent it needs), also kept per resource.
// A robot runs behaviors at once only when their resources differ, so the makespan of N
// identical robots is at least max(critical path, work on resource r / N for every r); with the
// default single resource `body` that is max(critical path, total work / N).

#include <limits>
#include <map>
#include <string>
#include <vector>

#include "teamtree/task/task_tree.hpp"

namespace teamtree::task {

struct work_measure {
  double critical_path = 0;
  double total_work = 0;
  std::map<std::string, double> work_by_resource;
  /// Critical paths of the later THEN steps of every ancestor: the work that must follow
  /// this node (measure_all() only; what urgency() adds to a leaf's duration).
  double work_after = 0;
};

work_measure measure(const task_tree& tree, node_index node);

/// measure() of every node, by index: one pass up (children before parents) and one down.
std::vector<work_measure> measure_all(const task_tree& tree);

/// Over all roots (roots run in parallel). Infinity when a joint behavior needs more robots.
/// Only the work a behavior surely takes counts (a condition behavior waits for the world, a
/// maintenance behavior may find its condition holding: both 0), at the fastest robot's speed.
double lower_bound(const task_tree& tree, int robots, double max_speed = 1);

/// A leaf's urgency: its duration plus the work that must follow it (later THEN steps of every
/// ancestor): the longest chain of work that starts with it. Ties between leaves go to the higher.
double urgency(const task_tree& tree, node_index leaf);
/// The same, with measure_all() computed once: constant time a leaf.
double urgency(const task_tree& tree, node_index leaf, const std::vector<work_measure>& measures);

constexpr double infeasible = std::numeric_limits<double>::infinity();

}  // namespace teamtree::task
