// Decision latency in one process: from a behavior's completion to the next behavior's start,
// for a THEN chain and for a deep tree (depth 10, 1,023 nodes), against raw CAF message hops
// measured in the same run. Prints JSON.
//
//   bench/decision_latency [--threads T]
//
// Measured from the trace (real clock, speed 1: world seconds are wall seconds): from the
// `end` of one behavior to the `start` of the next. Hops on that path: the status climbs to the
// goal where the next step is (up), the activation descends to it (down), the leaf tells the
// robot, the robot decides (a message to itself, after what is queued), the start order goes to
// the leaf: up + down + 3. The raw figure is the same number of hops along a ring of plain
// actors passing a small struct.

#include <algorithm>
#include <caf/all.hpp>
#include <cstring>
#include <iostream>
#include <nlohmann/json.hpp>

#include "raw_caf.hpp"
#include "teamtree/actors/scheduler.hpp"
#include "teamtree/behaviors/registry.hpp"
#include "teamtree/sim/team_run.hpp"
#include "teamtree/task/task_tree.hpp"
#include "trace_gaps.hpp"
#include "tree_gen.hpp"

using namespace teamtree;

namespace {

// Mean hops between consecutive leaves in left-to-right (THEN) order.
double mean_hops(const task::task_tree& tree) {
  std::vector<task::node_index> leaves;
  for (size_t i = 0; i < tree.size(); ++i)
    if (tree.at(static_cast<int>(i)).is_leaf()) leaves.push_back(static_cast<int>(i));
  double sum = 0;
  for (size_t k = 1; k < leaves.size(); ++k) {
    // Lowest common ancestor by climbing the deeper one.
    int a = leaves[k - 1], b = leaves[k], up = 0, down = 0;
    while (tree.at(a).depth > tree.at(b).depth) a = tree.at(a).parent, ++up;
    while (tree.at(b).depth > tree.at(a).depth) b = tree.at(b).parent, ++down;
    while (a != b) a = tree.at(a).parent, b = tree.at(b).parent, ++up, ++down;
    sum += up + down + 3;
  }
  return leaves.size() > 1 ? sum / static_cast<double>(leaves.size() - 1) : 0;
}

nlohmann::json measure(const std::string& name, const std::string& expr, int threads, double raw_hop) {
  auto registry = behaviors::registry::with_builtins();
  auto scenario = bench::scenario_for(expr, 0.0, 1, task::clock_kind::real_clock);
  sim::run_options opt;
  opt.threads = threads;
  auto tree = task::task_tree::build(scenario.task);
  auto report = sim::run_scenario(scenario, opt, registry);
  double hops = mean_hops(tree);
  auto gaps = bench::end_to_start_gaps_us(report, tree);
  std::sort(gaps.begin(), gaps.end());
  double median = gaps.empty() ? 0 : gaps[gaps.size() / 2];
  double max = gaps.empty() ? 0 : gaps.back();
  double raw = raw_hop * hops;
  return {{"case", name},
          {"nodes", tree.size()},
          {"outcome", std::string(sim::to_string(report.result))},
          {"decisions", report.robots.empty() ? 0 : report.robots[0].behaviors.size()},
          {"hops", hops},
          {"latency_median_us", median},
          {"latency_max_us", max},
          {"latency_p25_us", gaps.empty() ? 0 : gaps[gaps.size() / 4]},
          {"latency_p75_us", gaps.empty() ? 0 : gaps[gaps.size() * 3 / 4]},
          {"robot_reaction_median_us", report.latency_median_us},
          {"messages_per_decision", report.robots.empty() || report.robots[0].behaviors.empty()
                                        ? 0.0
                                        : static_cast<double>(report.messages_local) /
                                              static_cast<double>(report.robots[0].behaviors.size())},
          {"raw_caf_same_hops_us", raw},
          {"ratio", raw > 0 ? median / raw : 0}};
}

}  // namespace

int main(int argc, char** argv) {
  int threads = 2;
  for (int i = 1; i + 1 < argc; ++i)
    if (!std::strcmp(argv[i], "--threads")) threads = std::atoi(argv[i + 1]);
  nlohmann::json out;
  {
    caf::actor_system_config cfg;
    bench::register_bench_messages(cfg);
    cfg.set("scheduler.max-threads", static_cast<std::size_t>(threads));
    caf::actor_system sys{cfg};
    out["raw_caf_hop_us"] = bench::raw_hop_us(sys, 16, 2000, 7);
    out["raw_caf_struct_hop_us"] = bench::raw_struct_hop_us(sys, 16, 2000, 7);
  }
  {
    // The same ring on teamtree's scheduler (what a run uses): how much of the gap is CAF's
    // own worker loop rather than teamtree's hops.
    caf::actor_system_config cfg;
    bench::register_bench_messages(cfg);
    actors::configure_scheduler(cfg, actors::scheduler_policy::stealing, static_cast<std::size_t>(threads));
    caf::actor_system sys{cfg};
    out["raw_caf_struct_hop_teamtree_scheduler_us"] = bench::raw_struct_hop_us(sys, 16, 2000, 7);
  }
  // Compare with the struct ring: teamtree's messages are structs too.
  double hop = out["raw_caf_struct_hop_us"];
  out["threads"] = threads;
  // On this VM the first second or so after the machine was idle runs a chain of hops across
  // both workers about twice as slow (run alone after 15 s idle: chain 9.6–10 µs; right after
  // another run: 5–6 µs); the raw ring hardly notices. Each case runs once first: that run's
  // median is kept as the cold figure, the second run's is the case's.
  auto warm = [&](const std::string& name, const std::string& expr) {
    auto cold = measure(name, expr, threads, hop);
    auto j = measure(name, expr, threads, hop);
    j["latency_cold_median_us"] = cold["latency_median_us"];
    return j;
  };
  out["cases"] = {warm("then_chain_200", bench::then_chain(200)),
                  warm("binary_tree_depth_10", bench::binary_then_tree(10))};
  std::cout << out.dump(2) << "\n";
}
