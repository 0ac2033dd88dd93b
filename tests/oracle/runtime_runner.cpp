#include "runtime_runner.hpp"

#include "teamtree/behaviors/registry.hpp"
#include "teamtree/sim/run_report.hpp"
#include "teamtree/sim/team_run.hpp"
#include "teamtree/task/task_tree.hpp"

namespace teamtree::oracle {

runtime_result run_runtime(const task::scenario_spec& scenario, const runtime_options& opt) {
  static const auto registry = behaviors::registry::with_builtins();
  sim::run_options o;
  o.clock = opt.real_clock ? task::clock_kind::real_clock : task::clock_kind::virtual_clock;
  if (opt.real_clock) {
    o.speed = opt.speed;
    o.stall_timeout_s = opt.stall_timeout_s;
  }
  o.seed = opt.seed;
  o.threads = opt.threads;
  auto report = sim::run_scenario(scenario, o, registry);
  runtime_result r;
  r.outcome = std::string(sim::to_string(report.result));
  r.reason = report.reason;
  r.makespan = report.makespan;
  r.duplicates = report.duplicates;
  r.conflicts = report.conflicts;
  r.wall_s = report.wall_s;
  for (const auto& rb : sim::team_of(scenario)) r.ids.push_back(rb.id);
  r.behaviors.resize(r.ids.size());
  for (const auto& rr : report.robots) {
    for (size_t i = 0; i < r.ids.size(); ++i)
      if (r.ids[i] == rr.id) r.behaviors[i] = rr.behaviors;
  }
  r.trace = sim::trace_jsonl(report, task::task_tree::build(scenario.task));
  return r;
}

}  // namespace teamtree::oracle
