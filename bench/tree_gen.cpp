#include "tree_gen.hpp"

#include <random>

#include "teamtree/task/task_spec.hpp"

namespace teamtree::bench {

std::string then_chain(int leaves) {
  std::string out;
  for (int i = 0; i < leaves; ++i) out += (i ? " THEN b" : "b") + std::to_string(i);
  return out;
}

namespace {
std::string binary(int depth, int& next) {
  if (depth <= 1) return "b" + std::to_string(next++);
  std::string l = binary(depth - 1, next);
  std::string r = binary(depth - 1, next);
  return "(THEN " + l + " " + r + ")";
}

std::string random_node(int budget, int depth, std::mt19937_64& rng, int& next) {
  if (budget <= 1 || depth > 8) return "b" + std::to_string(next++);
  static const char* ops[] = {"THEN", "AND", "OR"};
  std::string op = ops[std::uniform_int_distribution<int>(0, 2)(rng)];
  int k = std::uniform_int_distribution<int>(2, 4)(rng);
  std::string out = "(" + op;
  for (int i = 0; i < k; ++i) out += " " + random_node((budget - 1) / k, depth + 1, rng, next);
  return out + ")";
}
}  // namespace

std::string binary_then_tree(int depth) {
  int next = 0;
  return binary(depth, next);
}

std::string random_tree(int nodes, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  int next = 0;
  return random_node(nodes, 0, rng, next);
}

task::scenario_spec scenario_for(const std::string& expression, double duration, int robots,
                                 task::clock_kind clock) {
  task::scenario_spec s;
  s.name = "bench";
  s.task = task::task_from_expression(expression, "bench");
  for (auto& [name, b] : s.task.behaviors) b.duration = duration;
  for (int i = 1; i <= robots; ++i) {
    task::robot_spec r;
    r.id = "r" + std::to_string(i);
    s.robots.push_back(r);
  }
  s.clock.kind = clock;
  s.stall_timeout_s = 30;
  return s;
}

}  // namespace teamtree::bench
