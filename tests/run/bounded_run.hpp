#pragma once
// A run in one process under a watchdog: sim::run_scenario on its own thread, waited for with a
// deadline. A run that passes its deadline fails the test at once (the thread is left behind,
// detached, with its own copies of everything it uses) instead of hanging the suite. Also: the
// time a leaf made progress on a robot (its run minus its suspensions), from the trace.

#include <catch2/catch.hpp>
#include <chrono>
#include <future>
#include <memory>
#include <thread>

#include "run_support.hpp"

namespace teamtree::testing::run {

/// Runs `scenario` like run(), failing the test if it has not ended within `deadline_s` wall
/// seconds.
inline run_result run_bounded(tt::scenario_spec scenario, const ts::run_options& opt, double deadline_s,
                              const tb::registry& reg = tb::registry::with_builtins()) {
  auto done = std::make_shared<std::promise<run_result>>();
  auto result = done->get_future();
  std::thread([scenario, opt, reg, done]() mutable {
    try {
      done->set_value(run(std::move(scenario), opt, reg));
    } catch (...) {
      done->set_exception(std::current_exception());
    }
  }).detach();
  if (result.wait_for(std::chrono::duration<double>(deadline_s)) != std::future_status::ready)
    FAIL("the run of '" << scenario.name << "' did not end within " << deadline_s
                        << " wall seconds (a hang: the team neither finished nor reported a stall)");
  return result.get();
}

/// World seconds during which robot `robot` made progress on leaf node `node`: from each
/// start or resume to the next suspend, wait, end, abort, done, fail or released (a joint
/// join counts as a resume).
inline double progress_time(const run_result& r, int robot, tt::node_index node) {
  double total = 0;
  double since = -1;
  for (const auto& e : r.report.trace) {
    if (e.robot != robot || e.node != node) continue;
    const bool opens = e.event == "start" || e.event == "resume" || e.event == "join";
    const bool closes = e.event == "suspend" || e.event == "wait" || e.event == "end" || e.event == "abort" ||
                        e.event == "done" || e.event == "fail" || e.event == "failed" ||
                        e.event == "released";
    if (opens && since < 0)
      since = e.t;
    else if (closes && since >= 0) {
      total += e.t - since;
      since = -1;
    }
  }
  return total;
}

/// Robot indices that have an event `ev` on leaves named `name`.
inline std::set<int> robots_with(const run_result& r, const std::string& name, const std::string& ev) {
  std::set<int> out;
  for (const auto& e : r.events(name, ev)) out.insert(e.robot);
  return out;
}

inline std::string robot_id(const run_result& r, int robot) {
  return robot >= 0 && static_cast<size_t>(robot) < r.report.robots.size()
             ? r.report.robots[static_cast<size_t>(robot)].id
             : "world";
}

}  // namespace teamtree::testing::run
