#pragma once
// Running one scenario through both the oracle and the runtime, and saying how they differ.

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>

#include "../test_support.hpp"
#include "oracle.hpp"
#include "runtime_runner.hpp"
#include "teamtree/task/loader.hpp"

namespace teamtree::oracle::testing {

namespace fs = std::filesystem;

inline long env_long(const char* name, long fallback) {
  const char* v = std::getenv(name);
  return v && *v ? std::strtol(v, nullptr, 10) : fallback;
}

/// Where scenarios that disagree are kept (not removed at exit).
inline fs::path failures_dir() {
  auto p = fs::temp_directory_path() / "teamtree-oracle-failures";
  fs::create_directories(p);
  return p;
}

struct comparison {
  bool agree = true;            // outcome, makespan, no duplicates
  bool behaviors_agree = true;  // per robot, the completed behaviors as multisets
  bool rounds_agree = true;     // decision rounds
  std::string what;             // why not
  result o;
  runtime_result rt;
  std::string oracle_trace;
};

inline std::string sorted_names(std::vector<std::string> v) {
  std::sort(v.begin(), v.end());
  std::string s;
  for (auto& x : v) s += x + " ";
  return s;
}

/// Runs both on the scenario (virtual clock unless `rt_opt` says otherwise).
inline comparison compare(const task::scenario_spec& s, const runtime_options& rt_opt = {}) {
  comparison c;
  c.o = run(s);
  c.oracle_trace = format_trace(c.o, s);
  c.rt = run_runtime(s, rt_opt);
  std::ostringstream why;
  if (c.rt.outcome != to_string(c.o.result)) {
    c.agree = false;
    why << "outcome: runtime " << c.rt.outcome << ", oracle " << to_string(c.o.result) << "; ";
  }
  if (std::abs(c.rt.makespan - c.o.makespan) > 1e-6) {
    c.agree = false;
    why << "makespan: runtime " << c.rt.makespan << ", oracle " << c.o.makespan << "; ";
  }
  if (c.rt.duplicates != 0) {
    c.agree = false;
    why << "runtime duplicates " << c.rt.duplicates << "; ";
  }
  if (c.o.gave_up) {
    c.agree = false;
    why << c.o.reason << "; ";
  }
  for (size_t i = 0; i < c.o.robots.size() && i < c.rt.behaviors.size(); ++i) {
    if (c.rt.ids.at(i) != c.o.robots[i].id) {
      c.agree = false;
      why << "robot order: runtime " << c.rt.ids[i] << ", oracle " << c.o.robots[i].id << "; ";
    }
    auto a = sorted_names(c.rt.behaviors[i]), b = sorted_names(c.o.robots[i].behaviors);
    if (a != b) {
      c.behaviors_agree = false;
      why << "behaviors of " << c.o.robots[i].id << ": runtime [" << a << "], oracle [" << b << "]; ";
    }
  }
  if (c.rt.rounds != c.o.rounds) {
    c.rounds_agree = false;
    why << "rounds: runtime " << c.rt.rounds << ", oracle " << c.o.rounds << "; ";
  }
  c.what = why.str();
  return c;
}

inline task::scenario_spec load_yaml(const teamtree::testing::temp_dir& dir, const std::string& yaml,
                                     const std::string& name = "scenario.yaml") {
  return task::load_scenario_file(dir.write(name, yaml));
}

inline std::string report(const std::string& label, const std::string& yaml, const comparison& c) {
  std::ostringstream s;
  s << label << ": " << c.what << "\n--- scenario\n"
    << yaml << "--- runtime: " << c.rt.outcome << " (" << c.rt.reason << ") makespan " << c.rt.makespan
    << " conflicts " << c.rt.conflicts << " rounds " << c.rt.rounds << " (oracle " << c.o.rounds << ")\n"
    << c.rt.trace << "--- " << c.oracle_trace;
  return s.str();
}

}  // namespace teamtree::oracle::testing
