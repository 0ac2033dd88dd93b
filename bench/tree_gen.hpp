#pragma once
// Task trees for benchmarks, made in code: chains, full binary trees, random trees.

#include <cstdint>
#include <string>

#include "teamtree/task/scenario_spec.hpp"

namespace teamtree::bench {

/// b0 THEN b1 THEN … THEN b(n-1).
std::string then_chain(int leaves);
/// A full binary tree of THEN nodes with `depth` levels (2^depth - 1 nodes).
std::string binary_then_tree(int depth);
/// A random tree of about `nodes` nodes (THEN, AND, OR; 2–4 children), seeded.
std::string random_tree(int nodes, std::uint64_t seed);

/// A scenario for `expression` with every behavior of `duration` and `robots` identical robots.
task::scenario_spec scenario_for(const std::string& expression, double duration, int robots,
                                 task::clock_kind clock);

}  // namespace teamtree::bench
