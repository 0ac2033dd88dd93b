#pragma once
// Helpers for the multi-robot team tests (tests/team): on top of tests/run/run_support.hpp,
// per-robot views of the sorted trace — who ran which leaf when, how many robots were engaged
// in one leaf at once, completions by anyone in the team — and small scenario generators.

#include <algorithm>
#include <map>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "../run/run_support.hpp"

namespace teamtree::testing::team {

using namespace teamtree::testing::run;

/// One robot's run of one leaf: from `start` to the event that closed it.
struct leaf_run {
  int robot = -1;
  tt::node_index node = -1;
  double from = 0;
  double to = 0;
  std::string closed_by;  // end, abort, done (adopted while running), fail, failed; "" = still open
  std::string detail;
  size_t start_index = 0;  // position of the start event in the trace
};

inline bool closes_run(const std::string& ev) {
  return ev == "end" || ev == "abort" || ev == "done" || ev == "fail" || ev == "failed";
}

/// Every run of every leaf on every robot, in the order the runs started.
inline std::vector<leaf_run> leaf_runs(const run_result& r) {
  std::vector<leaf_run> out;
  std::map<std::pair<int, int>, size_t> open;  // (robot, node) → index in out
  for (size_t k = 0; k < r.report.trace.size(); ++k) {
    const auto& e = r.report.trace[k];
    if (e.node < 0 || e.robot < 0 || !r.tree.at(e.node).is_leaf()) continue;
    auto key = std::make_pair(e.robot, e.node);
    if (e.event == "start") {
      open[key] = out.size();
      out.push_back(leaf_run{e.robot, e.node, e.t, e.t, "", "", k});
    } else if (closes_run(e.event)) {
      auto it = open.find(key);
      if (it == open.end()) continue;
      out[it->second].to = e.t;
      out[it->second].closed_by = e.event;
      out[it->second].detail = e.detail;
      open.erase(it);
    }
  }
  return out;
}

inline std::vector<leaf_run> runs_of(const run_result& r, const std::string& name) {
  std::vector<leaf_run> out;
  for (const auto& lr : leaf_runs(r))
    if (r.tree.at(lr.node).label() == name) out.push_back(lr);
  return out;
}

/// The most robots running leaf `name` at once, walking its start and close events in trace order.
inline int peak_engaged(const run_result& r, const std::string& name) {
  std::set<int> running;
  int peak = 0;
  for (const auto& e : r.report.trace) {
    if (e.node < 0 || e.robot < 0 || r.tree.at(e.node).label() != name) continue;
    if (e.event == "start")
      running.insert(e.robot);
    else if (closes_run(e.event))
      running.erase(e.robot);
    peak = std::max(peak, static_cast<int>(running.size()));
  }
  return peak;
}

/// Robots still engaged in leaf `name` when it was completed: their run was closed by its
/// completion (their own `end`, or `done` adopted while running), not by an abort.
inline std::set<int> engaged_at_completion(const run_result& r, const std::string& name) {
  std::set<int> out;
  for (const auto& lr : runs_of(r, name))
    if (lr.closed_by == "end" || lr.closed_by == "done") out.insert(lr.robot);
  return out;
}

/// Robot ids that ran (started) leaf `name`.
inline std::set<std::string> starters(const run_result& r, const std::string& name) {
  std::set<std::string> out;
  for (const auto& e : r.events(name, "start"))
    out.insert(r.report.robots.at(static_cast<size_t>(e.robot)).id);
  return out;
}
/// Robot ids that completed leaf `name` (an `end` event).
inline std::set<std::string> finishers(const run_result& r, const std::string& name) {
  std::set<std::string> out;
  for (const auto& e : r.events(name, "end")) out.insert(r.report.robots.at(static_cast<size_t>(e.robot)).id);
  return out;
}

/// Trace position of the first completion of node `i` anywhere in the team (a leaf's `end` or
/// adopted `done`, a goal's `done`); -1 when it never completed.
inline long team_completion(const run_result& r, tt::node_index i) {
  const bool leaf = r.tree.at(i).is_leaf();
  for (size_t k = 0; k < r.report.trace.size(); ++k) {
    const auto& e = r.report.trace[k];
    if (e.node != i) continue;
    if (e.event == "done" || (leaf && e.event == "end")) return static_cast<long>(k);
  }
  return -1;
}

/// §3 across the team: no robot starts a leaf under step j of a THEN before every earlier step
/// of that THEN is complete somewhere in the team (earlier in the trace and not later in time).
/// Returns the number of (start, earlier step) pairs checked.
inline size_t check_then_order_team(const run_result& r) {
  size_t checked = 0;
  for (size_t k = 0; k < r.report.trace.size(); ++k) {
    const auto& e = r.report.trace[k];
    if (e.node < 0 || e.event != "start") continue;
    for (tt::node_index child = e.node, a = r.tree.at(e.node).parent; a >= 0;
         child = a, a = r.tree.at(a).parent) {
      if (r.tree.at(a).kind != tt::node_kind::then_node) continue;
      for (auto prev : r.tree.at(a).children) {
        if (prev == child) break;
        long done = team_completion(r, prev);
        INFO("robot " << r.report.robots.at(static_cast<size_t>(e.robot)).id << " starts "
                      << r.tree.at(e.node).label() << " (" << r.tree.at(e.node).id << ") at t=" << e.t
                      << " (trace line " << k << ") under THEN " << r.tree.at(a).id << "; earlier step "
                      << r.tree.at(prev).label() << " (" << r.tree.at(prev).id << ")");
        REQUIRE(done >= 0);
        CHECK(done < static_cast<long>(k));
        CHECK(r.report.trace[static_cast<size_t>(done)].t <= e.t);
        ++checked;
      }
    }
  }
  return checked;
}

/// Every start on a robot whose spec lacks a capability the behavior requires.
inline std::vector<std::string> capability_violations(const run_result& r, int robots_option = 0) {
  auto team = ts::team_of(r.scenario, robots_option);
  std::vector<std::string> out;
  for (const auto& e : r.report.trace) {
    if (e.node < 0 || e.robot < 0 || e.event != "start") continue;
    const auto& spec = team.at(static_cast<size_t>(e.robot));
    for (const auto& cap : r.tree.at(e.node).behavior.capabilities)
      if (std::find(spec.capabilities.begin(), spec.capabilities.end(), cap) == spec.capabilities.end())
        out.push_back(spec.id + " started " + r.tree.at(e.node).label() + " without '" + cap + "'");
  }
  return out;
}

/// Number of `abort` events whose detail starts with `prefix`.
inline size_t aborts_with(const run_result& r, const std::string& prefix) {
  size_t n = 0;
  for (const auto& e : r.report.trace)
    if (e.event == "abort" && e.detail.rfind(prefix, 0) == 0) ++n;
  return n;
}

inline ts::run_options options(task::clock_kind clock, int robots = 0, int threads = 2,
                               std::uint64_t seed = 1, double speed = 20) {
  ts::run_options o;
  o.clock = clock;
  o.robots = robots;
  o.threads = threads;
  o.seed = seed;
  if (clock == task::clock_kind::real_clock) {
    o.speed = speed;
    o.stall_timeout_s = 1.0;
  }
  return o;
}
constexpr auto virtual_clock = task::clock_kind::virtual_clock;
constexpr auto real_clock = task::clock_kind::real_clock;
inline const char* clock_name(task::clock_kind k) {
  return k == virtual_clock ? "virtual" : "real";
}

/// A task for a big team: a THEN of AND/OR groups over `min_behaviors` exclusive behaviors
/// (random durations, some that fail at random and are retried), a joint behavior for three,
/// and a behavior that waits for a world event.
inline std::string generated_team_scenario(std::uint32_t seed, int min_behaviors = 60) {
  std::mt19937 rng(seed);
  auto pick = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  int next = 0;
  std::ostringstream specs;
  auto leaf = [&]() {
    std::string name = "g" + std::to_string(next++);
    specs << "    " << name << ": {duration: " << pick(1, 8) * 0.5;
    if (pick(0, 9) < 3) specs << ", failure_rate: " << pick(1, 3) * 0.1 << ", max_retries: 8";
    specs << "}\n";
    return name;
  };
  std::vector<std::string> parts;
  int group = 0;
  while (next < min_behaviors) {
    const char* op = group++ % 3 == 2 ? " OR " : " AND ";
    std::string g = "(";
    int subs = pick(2, 5);
    for (int s = 0; s < subs; ++s) {
      if (s) g += op;
      int len = pick(1, 3);
      if (len == 1) {
        g += leaf();
      } else {
        g += "(";
        for (int k = 0; k < len; ++k) g += (k ? " THEN " : "") + leaf();
        g += ")";
      }
    }
    parts.push_back(g + ")");
  }
  parts.insert(parts.begin() + 1, "(heave AND door)");
  specs << "    heave: {duration: 2, collaboration: joint, min_agents: 2, max_agents: 3}\n"
        << "    door: {duration: 1, preconditions: [door_open]}\n";
  std::string tree;
  for (size_t i = 0; i < parts.size(); ++i) tree += (i ? " THEN " : "") + parts[i];
  std::ostringstream y;
  y << "scenario: generated_team_" << seed << "\n"
    << "task:\n  task: generated_team\n  tree: \"" << tree << "\"\n  behaviors:\n"
    << specs.str() << "robots: [{id: r1}, {id: r2}]\n"
    << "world: {predicates: {door_open: false}}\n"
    << "events: [{at: 4, set: {door_open: true}}]\n"
    << "seed: 3\n";
  return y.str();
}

inline std::string dump_brief(const run_result& r) {
  std::ostringstream s;
  s << "outcome " << ts::to_string(r.report.result) << " (" << r.report.reason << ") makespan "
    << r.report.makespan << " conflicts " << r.report.conflicts << " duplicates " << r.report.duplicates
    << "\n";
  for (const auto& e : r.report.trace) {
    if (e.node < 0 || !r.tree.at(e.node).is_leaf()) continue;
    if (e.event == "done") continue;  // adoptions: one per robot and leaf, noise here
    s << "t=" << e.t << " " << r.report.robots.at(static_cast<size_t>(e.robot)).id << " "
      << r.tree.at(e.node).label() << " " << e.event << (e.detail.empty() ? "" : " (" + e.detail + ")")
      << "\n";
  }
  return s.str();
}

}  // namespace teamtree::testing::team
