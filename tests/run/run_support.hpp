#pragma once
// Helpers for the single-robot runtime tests: load or write a scenario, run it in process
// through sim::run_scenario, and query the sorted trace by behavior/goal name and event.

#include <algorithm>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "../test_support.hpp"
#include "teamtree/behaviors/registry.hpp"
#include "teamtree/sim/run_report.hpp"
#include "teamtree/sim/team_run.hpp"
#include "teamtree/task/loader.hpp"
#include "teamtree/task/task_tree.hpp"

namespace teamtree::testing::run {

namespace tt = teamtree::task;
namespace ts = teamtree::sim;
namespace tb = teamtree::behaviors;
using teamtree::actors::trace_event;

inline std::string config(const std::string& name) {
  return (source_dir() / "configs" / name).string();
}

/// One finished run with the tree its node indices refer to.
struct run_result {
  tt::scenario_spec scenario;
  tt::task_tree tree;
  ts::run_report report;

  const tt::tree_node& node(const trace_event& e) const { return tree.at(e.node); }

  /// Events of nodes whose label (behavior or goal name) is `name`, with event `ev` ("" = any).
  std::vector<trace_event> events(const std::string& name, const std::string& ev = "") const {
    std::vector<trace_event> out;
    for (const auto& e : report.trace)
      if (e.node >= 0 && tree.at(e.node).label() == name && (ev.empty() || e.event == ev)) out.push_back(e);
    return out;
  }
  std::vector<double> times(const std::string& name, const std::string& ev) const {
    std::vector<double> out;
    for (const auto& e : events(name, ev)) out.push_back(e.t);
    return out;
  }
  size_t count(const std::string& name, const std::string& ev) const { return events(name, ev).size(); }
  /// Time of the first such event; nullopt when there is none.
  std::optional<double> first(const std::string& name, const std::string& ev) const {
    auto ts_ = times(name, ev);
    if (ts_.empty()) return std::nullopt;
    return ts_.front();
  }
  /// Position in the trace of the first such event; -1 when there is none.
  long index_of(const std::string& name, const std::string& ev) const {
    for (size_t i = 0; i < report.trace.size(); ++i) {
      const auto& e = report.trace[i];
      if (e.node >= 0 && tree.at(e.node).label() == name && e.event == ev) return static_cast<long>(i);
    }
    return -1;
  }
  /// World changes ("p=true"), in order, with their times.
  std::vector<std::pair<double, std::string>> world() const {
    std::vector<std::pair<double, std::string>> out;
    for (const auto& e : report.trace)
      if (e.node < 0 && e.event == "world") out.emplace_back(e.t, e.detail);
    return out;
  }
  std::string jsonl() const { return ts::trace_jsonl(report, tree); }
  /// The trace, for INFO() on failure.
  std::string dump() const {
    std::ostringstream s;
    s << "outcome " << ts::to_string(report.result) << " (" << report.reason << ") makespan "
      << report.makespan << "\n"
      << jsonl();
    return s.str();
  }
};

inline run_result run(tt::scenario_spec scenario, const ts::run_options& opt = {},
                      const tb::registry& reg = tb::registry::with_builtins()) {
  run_result r;
  r.tree = tt::task_tree::build(scenario.task);
  r.report = ts::run_scenario(scenario, opt, reg);
  r.scenario = std::move(scenario);
  return r;
}

/// A scenario file, or a task file run by one default robot (as `teamtree run` does).
inline tt::scenario_spec load_file(const std::string& path) {
  if (tt::is_scenario_file(path)) return tt::load_scenario_file(path);
  tt::scenario_spec s;
  s.task = tt::load_task_file(path);
  s.name = s.task.name;
  s.file = path;
  return s;
}

inline run_result run_file(const std::string& path, const ts::run_options& opt = {},
                           const tb::registry& reg = tb::registry::with_builtins()) {
  return run(load_file(path), opt, reg);
}

/// Writes a scenario YAML into `dir` and loads it (the loader validates it as a user's file).
inline tt::scenario_spec scenario_from(const temp_dir& dir, const std::string& yaml,
                                       const std::string& name = "scenario.yaml") {
  return tt::load_scenario_file(dir.write(name, yaml));
}

inline ts::run_options with_threads(int threads) {
  ts::run_options o;
  o.threads = threads;
  return o;
}

/// The report as JSON without the wall-clock figures (§5a: those alone may differ).
inline nlohmann::json comparable_json(const ts::run_report& r, bool keep_messages = true) {
  auto j = ts::to_json(r);
  j.erase("wall_s");
  j.erase("peak_rss_kib");
  j.erase("cpu_s");
  j.erase("decision_latency_us");
  if (!keep_messages) j.erase("messages");
  return j;
}

/// Every leaf index under node `i` (itself included if a leaf).
inline void leaves_under(const tt::task_tree& tree, tt::node_index i, std::vector<tt::node_index>& out) {
  const auto& n = tree.at(i);
  if (n.is_leaf()) {
    out.push_back(i);
    return;
  }
  for (auto c : n.children) leaves_under(tree, c, out);
}

inline bool is_under(const tt::task_tree& tree, tt::node_index i, tt::node_index ancestor) {
  for (; i >= 0; i = tree.at(i).parent)
    if (i == ancestor) return true;
  return false;
}

}  // namespace teamtree::testing::run
