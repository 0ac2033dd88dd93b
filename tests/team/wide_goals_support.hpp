#pragma once
// What the wide-goal tests (wide_goals.test.cpp, wide_goals_stall.test.cpp) share: wide
// scenarios as YAML, runs with a deadline, and the checks of what docs/semantics.md promises.

#include <catch2/catch.hpp>
#include <functional>
#include <future>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "../net/net_support.hpp"
#include "../oracle/compare.hpp"
#include "../run/bounded_run.hpp"
#include "relay_checks.hpp"
#include "team_support.hpp"

namespace teamtree::testing::wide_goals {

using namespace teamtree::testing::team;
using teamtree::testing::temp_dir;
namespace relay = teamtree::testing::team::relay;
namespace oracle = teamtree::oracle;
namespace oracle_cmp = teamtree::oracle::testing;

constexpr double deadline_s = 30;  // wall seconds for any one run (they take well under one)

// ---------------------------------------------------------------------------------------------
// Scenarios.

/// `p0 OP p1 OP … p{n-1}` (OP " THEN " or " AND ").
inline std::string join(const std::string& prefix, int n, const char* op) {
  std::string s;
  for (int i = 0; i < n; ++i) s += (i ? op : "") + prefix + std::to_string(i);
  return s;
}

/// Step i's duration: 0.5, 0.75, 1, 0.5, … (exact in binary: a chain's makespan is their sum).
inline double duration_of(int i) {
  return 0.5 + 0.25 * (i % 3);
}

/// Behavior specs of p0…p{n-1} (one a line, under `behaviors:`); `more(i)` adds keys to step i's.
inline std::string specs(const std::string& prefix, int n, const std::function<std::string(int)>& more = {}) {
  std::ostringstream s;
  for (int i = 0; i < n; ++i)
    s << "    " << prefix << i << ": {duration: " << duration_of(i) << (more ? more(i) : "") << "}\n";
  return s.str();
}

inline double sum_of_durations(int n) {
  double t = 0;
  for (int i = 0; i < n; ++i) t += duration_of(i);
  return t;
}

/// Robots r1…rN; with `relay_caps`, robot k has capability c{k-1} only (see handoff()).
inline std::string robots(int n, bool relay_caps = false) {
  std::string s = "[";
  for (int k = 1; k <= n; ++k)
    s += std::string(k > 1 ? ", " : "") + "{id: r" + std::to_string(k) +
         (relay_caps ? ", capabilities: [c" + std::to_string(k - 1) + "]" : "") + "}";
  return s + "]";
}

/// Step i needs capability c{i mod team}: each step is done by another robot than the last, so
/// every step's DONE crosses the team before the next may start.
inline std::function<std::string(int)> handoff(int team) {
  return [team](int i) { return ", capabilities: [c" + std::to_string(i % team) + "]"; };
}

inline constexpr const char* scenario_template = R"Y(scenario: NAME
task:
  task: NAME
  tree: "TREE"
  goals: GOALS
  behaviors:
BEHAVIORS
robots: ROBOTS
world: {predicates: WORLD}
events: EVENTS
EXTRA)Y";

struct wide {
  std::string name;
  std::string tree;
  std::string behaviors;  // spec lines
  std::string robots;
  std::string goals = "{}";
  std::string world = "{}";
  std::string events = "[]";
  std::string extra;  // more top-level YAML (rules, clock, stall_timeout), each line ending in \n
};

inline std::string yaml_of(const wide& w) {
  std::string y = scenario_template;
  auto put = [&](const std::string& key, const std::string& value) {
    for (auto at = y.find(key); at != std::string::npos; at = y.find(key, at + value.size()))
      y.replace(at, key.size(), value);
  };
  put("BEHAVIORS", w.behaviors.empty() ? "    {}\n" : w.behaviors);
  put("NAME", w.name);
  put("TREE", w.tree);
  put("GOALS", w.goals);
  put("ROBOTS", w.robots);
  put("WORLD", w.world);
  put("EVENTS", w.events);
  put("EXTRA", w.extra);
  return y;
}

inline tt::scenario_spec load(const wide& w) {
  temp_dir dir;
  try {
    return scenario_from(dir, yaml_of(w), w.name + ".yaml");
  } catch (const std::exception& e) {
    FAIL("the scenario does not load: " << e.what() << "\n" << yaml_of(w));
  }
  return {};
}

/// A chain of n steps s0…s{n-1}, for `team` robots (each step to the next robot with `relay`).
inline wide chain(int n, int team, bool relay_caps) {
  wide w;
  w.name = "chain_" + std::to_string(n) + "_" + std::to_string(team) + (relay_caps ? "_handoff" : "");
  w.tree = join("s", n, " THEN ");
  w.behaviors = specs("s", n, relay_caps ? handoff(team) : std::function<std::string(int)>{});
  w.robots = robots(team, relay_caps);
  return w;
}

inline ts::run_options with(tt::clock_kind clock, int threads, double speed = 100) {
  return options(clock, 0, threads, 1, speed);
}

inline run_result run_it(const tt::scenario_spec& s, const ts::run_options& o) {
  return run_bounded(s, o, deadline_s);
}

// ---------------------------------------------------------------------------------------------
// Checks.

/// Done, with every leaf not under an OR completed exactly once (none twice), every completion
/// heard exactly once on every robot (virtual clock; at most once with the real one), and no
/// THEN step started before its earlier siblings were DONE somewhere in the team.
inline void check_done(const run_result& r, bool virtual_clock) {
  INFO(dump_brief(r));
  REQUIRE(r.report.result == ts::outcome::done);
  CHECK(r.report.duplicates == 0);
  relay::check_exclusive_once(r);
  relay::check_heard_once(r, virtual_clock);
  check_then_order_team(r);
  CHECK(r.report.makespan >= r.report.lower_bound - 1e-9);
}

/// Virtual clock without failures: robots decide in rounds from the same state and refuse stale
/// starts, so every leaf that ran was started once, by one robot, with no conflict.
inline void check_started_once(const run_result& r, const std::set<std::string>& except = {}) {
  INFO(dump_brief(r));
  CHECK(r.report.conflicts == 0);
  std::map<tt::node_index, int> starts;
  for (const auto& lr : leaf_runs(r))
    if (!except.count(r.tree.at(lr.node).label())) ++starts[lr.node];
  for (const auto& [node, n] : starts) {
    INFO(r.tree.at(node).label() << " (" << r.tree.at(node).id << ") started " << n << " times");
    CHECK(n == 1);
  }
}

/// Robot ids that completed (`end`) a leaf whose name starts with `prefix`.
inline std::set<std::string> finishers_of(const run_result& r, const std::string& prefix) {
  std::set<std::string> out;
  for (const auto& e : r.report.trace)
    if (e.node >= 0 && e.event == "end" && r.tree.at(e.node).label().rfind(prefix, 0) == 0)
      out.insert(robot_id(r, e.robot));
  return out;
}

/// The trace as JSON lines without its first (header) line, which names the task's rules.
inline std::string events_only(const run_result& r) {
  auto all = r.jsonl();
  return all.substr(all.find('\n') + 1);
}

/// `f()` on its own thread, failing the test if it has not returned within `deadline` seconds.
template <class F>
inline auto within(double deadline, const std::string& what, F f) -> decltype(f()) {
  auto task = std::make_shared<std::packaged_task<decltype(f())()>>(std::move(f));
  auto result = task->get_future();
  std::thread([task] { (*task)(); }).detach();
  if (result.wait_for(std::chrono::duration<double>(deadline)) != std::future_status::ready)
    FAIL(what << " did not end within " << deadline << " wall seconds");
  return result.get();
}

/// The oracle and the runtime (virtual clock) agree: outcome, makespan, no duplicate, the
/// behaviors each robot completed, the decision rounds.
inline void check_oracle(const tt::scenario_spec& s) {
  auto c =
      within(2 * deadline_s, "the oracle comparison of " + s.name, [s] { return oracle_cmp::compare(s); });
  INFO(oracle_cmp::report(s.name, "(above)", c));
  CHECK(std::string(oracle::to_string(c.o.result)) == "done");
  CHECK(c.agree);
  CHECK(c.behaviors_agree);
  CHECK(c.rounds_agree);
}

}  // namespace teamtree::testing::wide_goals
