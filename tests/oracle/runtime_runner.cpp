#include "runtime_runner.hpp"

#include <algorithm>
#include <cstdio>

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
  r.rounds = report.rounds;
  r.wall_s = report.wall_s;
  for (const auto& rb : sim::team_of(scenario)) r.ids.push_back(rb.id);
  r.behaviors.resize(r.ids.size());
  for (const auto& rr : report.robots) {
    for (size_t i = 0; i < r.ids.size(); ++i)
      if (r.ids[i] == rr.id) r.behaviors[i] = rr.behaviors;
  }
  // The trace in arrival order (seq) within each instant, with the decision round: what
  // happened first, which the canonical order of trace_jsonl hides.
  auto tree = task::task_tree::build(scenario.task);
  auto events = report.trace;
  std::stable_sort(events.begin(), events.end(),
                   [](const actors::trace_event& a, const actors::trace_event& b) {
                     if (a.t != b.t) return a.t < b.t;
                     return a.seq < b.seq;
                   });
  for (const auto& e : events) {
    char t[32];
    std::snprintf(t, sizeof t, "%8.3f", e.t);
    r.trace +=
        std::string("[") + t + "] #" + std::to_string(e.round) + " " +
        (e.robot >= 0 && static_cast<size_t>(e.robot) < r.ids.size() ? r.ids[static_cast<size_t>(e.robot)]
                                                                     : std::string("world")) +
        " " + e.event;
    if (e.node >= 0) r.trace += " " + tree.at(e.node).label() + " (" + tree.at(e.node).id + ")";
    if (!e.detail.empty()) r.trace += " " + e.detail;
    r.trace += "\n";
  }
  return r;
}

}  // namespace teamtree::oracle
