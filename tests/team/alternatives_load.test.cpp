// ORs under load (docs/semantics.md §3 "A start the parent has not seen", §5 "What a success
// waits for": "Every teammate's answer" and "Two alternatives at once"; docs/design-notes.md, "A
// team in one process past what the machine follows" and "Two robots on two alternatives of one
// OR, each unaware"). Written from the docs by someone who did not write the runtime,
// adversarially: OR-heavy trees (ORs nested under THEN, AND, WHILE and ORs, alternatives that
// are goals, of different durations and suitabilities), teams of 1 to 300 robots that prefer
// different alternatives of the same OR and reach for them at the same instant, short jobs at
// high speed (so that claims and choices cross), alternatives that FAIL mid-run, odd inputs
// (one behavior as every alternative, instant jobs), and a loaded machine (two busy loops beside
// the team in this process; the `teamtree` binary pinned to one core beside a busy loop, in one
// process and as a team of processes, is tests/net/alternatives_pinned.test.cpp). What must hold
// every time (alternatives_checks.hpp): an OR completes one alternative and keeps to the one it has begun, no
// exclusive behavior is completed twice, no THEN step starts early, no stall, no duplicate reported; and the
// virtual clock gives the same trace for 1 and 2 threads. Every real-clock run has a deadline.

#include <catch2/catch.hpp>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "../net/process_helper.hpp"
#include "../run/bounded_run.hpp"
#include "alternatives_checks.hpp"
#include "alternatives_tasks.hpp"
#include "relay_checks.hpp"
#include "team_support.hpp"

using namespace teamtree::testing::team;
namespace alt = teamtree::testing::team::alternatives;
using alt::burst_yaml;
using alt::keeps;
using alt::or_heavy_yaml;
using teamtree::testing::temp_dir;

namespace {

constexpr double deadline_s = 60;

// ---------------------------------------------------------------------------------------------
// Scenarios.

/// Each alternative for robots of its own (capabilities C1…C4, `per` robots each), all possible
/// at t = 0.5: every alternative is started at the same moment by someone. Alternatives: a THEN,
/// an AND, a leaf, and a WHILE whose x is an OR.
std::string capability_race_yaml(int per) {
  std::ostringstream y;
  y << "scenario: cap_race\ntask:\n  task: cap_race\n"
       "  tree: \"((x1 THEN y1) OR (x2 AND y2) OR x3 OR ((x4 OR y4) WHILE keep4)) THEN fin\"\n"
       "  behaviors:\n"
       "    x1: {duration: 0.1, capabilities: [C1], preconditions: [go]}\n"
       "    y1: {duration: 0.1, capabilities: [C1]}\n"
       "    x2: {duration: 0.1, capabilities: [C2], preconditions: [go]}\n"
       "    y2: {duration: 0.1, capabilities: [C2], preconditions: [go]}\n"
       "    x3: {duration: 0.05, capabilities: [C3], preconditions: [go]}\n"
       "    x4: {duration: 0.05, capabilities: [C4]}\n"
       "    y4: {duration: 0.05, capabilities: [C4]}\n"
       "    keep4: {kind: maintain, condition: held, duration: 0.05, capabilities: [C4], resources: [hand], "
       "preconditions: [go]}\n"
       "    fin: {duration: 0.1}\n"
       "robots:\n";
  for (int k = 1; k <= 4; ++k)
    for (int i = 0; i < per; ++i) y << "  - {id: r" << k << "_" << i << ", capabilities: [C" << k << "]}\n";
  y << "world: {predicates: {go: false, held: false}}\nevents: [{at: 0.5, set: {go: true}}]\n";
  return y.str();
}

/// i OR (j WHILE keep): i for one robot, j and keep for the other; both possible at t = 0.5. The
/// WHILE is the cheaper alternative, i the first: if keep achieves its condition before its
/// robot hears of i, the OR (which keeps i, the lower id) releases keep — it ends DONE (§6) —
/// and then a DONE part of the second alternative must not make the OR complete it as well.
const char* keep_race_yaml = R"Y(scenario: keep_race
task:
  task: keep_race
  tree: "(i OR (j WHILE keep)) THEN fin"
  behaviors:
    i: {duration: 0.6, capabilities: [I], preconditions: [go]}
    j: {duration: 0.2, capabilities: [J]}
    keep: {kind: maintain, condition: held, duration: 0.01, capabilities: [J], resources: [hand], preconditions: [go]}
    fin: {duration: 0.1}
robots:
  - {id: r1, capabilities: [I]}
  - {id: r2, capabilities: [J]}
world: {predicates: {go: false, held: false}}
events: [{at: 0.5, set: {go: true}}]
)Y";

/// Alternatives that FAIL mid-run: bad always fails (FAILED after its retries), so its
/// alternative fails before x can start; the second alternative completes p, then bad2 FAILS:
/// an alternative with a DONE part that FAILED, after which the OR must turn to another. good
/// and slow are left; the second root's OR has only failing alternatives under an AND.
const char* failing_yaml = R"Y(scenario: or_failing
task:
  task: or_failing
  tree: ["((bad THEN x) OR (p THEN bad2) OR good OR slow) THEN (fin1 OR fin2)", "(q1 OR ((w1 OR w2) AND flaky)) THEN tail"]
  behaviors:
    bad: {duration: 0.1, failure_rate: 1.0, max_retries: 1}
    x: {duration: 0.1}
    p: {duration: 0.05}
    bad2: {duration: 0.1, failure_rate: 1.0, max_retries: 1}
    good: {duration: 0.6}
    slow: {duration: 3}
    fin1: {duration: 0.2}
    fin2: {duration: 0.2}
    q1: {duration: 0.5, failure_rate: 1.0, max_retries: 2}
    w1: {duration: 0.1}
    w2: {duration: 0.1}
    flaky: {duration: 0.1, failure_rate: 0.5, max_retries: 30}
    tail: {duration: 0.1}
robots: [{id: r1}]
seed: 4
)Y";

/// Every alternative FAILS: the task fails (not a stall), and what comes after never starts.
const char* all_fail_yaml = R"Y(scenario: or_all_fail
task:
  task: or_all_fail
  tree: "((bad1 THEN n1) OR bad2 OR (ok THEN bad3)) THEN never"
  behaviors:
    bad1: {duration: 0.1, failure_rate: 1.0, max_retries: 1}
    n1: {duration: 0.1}
    bad2: {duration: 0.2, failure_rate: 1.0, max_retries: 1}
    ok: {duration: 0.05}
    bad3: {duration: 0.1, failure_rate: 1.0, max_retries: 1}
    never: {duration: 0.1}
robots: [{id: r1}]
)Y";

/// Odd inputs: one behavior as every alternative of an OR (each place its own node), a nested
/// OR in parentheses inside an OR, an instant job (duration 0) against an instant condition,
/// condition alternatives that wait for the world.
const char* odd_yaml = R"Y(scenario: or_odd
task:
  task: or_odd
  tree: ["(a OR a OR a) THEN ((z0 OR now) AND (a OR (a OR a)))", "(wait OR (a THEN a)) THEN (now OR z0 OR a)"]
  behaviors:
    a: {duration: 0.1}
    z0: {duration: 0}
    now: {kind: condition, condition: yes}
    wait: {kind: condition, condition: later}
robots: [{id: r1}]
world: {predicates: {yes: true, later: false}}
events: [{at: 0.3, set: {later: true}}]
)Y";

// ---------------------------------------------------------------------------------------------
// Checks.

struct judged {
  alt::ltrace trace;
  size_t ors = 0;
};

/// Everything alternatives_checks.hpp checks, plus the report's own figures: the outcome,
/// duplicates, every change heard once (messages between robots a multiple of R − 1: every
/// claim, choice and answer is one delivery, §4/§5).
judged check_run(const run_result& r, const std::set<std::string>& maintenance, bool virtual_run,
                 ts::outcome expected = ts::outcome::done) {
  judged j;
  j.trace = alt::parse_trace(r.jsonl());
  INFO("outcome " << ts::to_string(r.report.result) << " (" << r.report.reason << "), makespan "
                  << r.report.makespan << ", conflicts " << r.report.conflicts << ", duplicates "
                  << r.report.duplicates << ", " << r.report.robots.size() << " robots");
  CHECK(r.report.result == expected);
  CHECK(r.report.duplicates == 0);
  alt::check_options o;
  o.done = r.report.result == ts::outcome::done;
  o.maintenance = maintenance;
  o.one_start_per_or = virtual_run;
  j.ors = alt::check_alternatives(j.trace, o);
  CHECK(j.ors > 0);
  relay::check_heard_once(r, virtual_run && r.report.result == ts::outcome::done);
  if (virtual_run) CHECK(r.report.conflicts == 0);
  return j;
}

/// §7: the virtual clock gives the same trace and report (wall figures and message counts aside)
/// for 1 and 2 threads.
void check_deterministic(const tt::scenario_spec& spec, const run_result& one, int robots = 0) {
  for (int rep = 0; rep < 2; ++rep) {
    auto two = run_bounded(spec, options(virtual_clock, robots, 2, spec.seed), deadline_s);
    INFO("2 threads, repeat " << rep
                              << "; first difference: " << relay::first_difference(one.jsonl(), two.jsonl()));
    CHECK(one.jsonl() == two.jsonl());
    CHECK(comparable_json(one.report, false).dump() == comparable_json(two.report, false).dump());
  }
}

}  // namespace

// =============================================================================================

SCENARIO("OR-heavy trees on the real clock at high speed: one alternative each, nothing twice, no step early",
         "[team][or][alternatives][real]") {
  temp_dir dir;
  struct variant {
    int copies, robots, threads;
    double speed;
  };
  // Teams of 1, 2, 10, 100, 300; 1 and 2 threads; speed 50 (claim window 0.5 world s) and 200
  // (2 world s: every job here is shorter than it and waits it out).
  for (auto v : {variant{4, 1, 2, 200}, variant{4, 2, 1, 200}, variant{4, 2, 2, 50}, variant{4, 10, 1, 50},
                 variant{4, 10, 2, 200}, variant{8, 100, 1, 200}, variant{8, 100, 2, 50},
                 variant{4, 300, 2, 200}, variant{4, 300, 1, 50}}) {
    WHEN(v.copies << " copies, " << v.robots << " robots, " << v.threads << " thread(s), speed " << v.speed) {
      auto spec = scenario_from(dir, or_heavy_yaml(v.copies, v.robots, 7));
      auto r = run_bounded(spec, options(real_clock, 0, v.threads, 1, v.speed), deadline_s);
      THEN("every OR completes one alternative, keeps to the one begun; nothing twice; THEN order kept") {
        check_run(r, keeps(v.copies), false);
      }
    }
  }
}

SCENARIO("a burst of ORs for everyone at once, teammates preferring different alternatives (real clock)",
         "[team][or][alternatives][real][burst]") {
  temp_dir dir;
  struct variant {
    int robots, threads;
    double speed;
    int repeats;
    bool identical;
  };
  for (auto v : {variant{10, 1, 200, 2, false}, variant{10, 2, 50, 2, false}, variant{100, 2, 200, 2, false},
                 variant{100, 1, 50, 1, false}, variant{300, 2, 200, 2, false},
                 variant{300, 1, 200, 1, false}, variant{300, 2, 50, 1, true}}) {
    WHEN(v.robots << (v.identical ? " identical" : "") << " robots, " << v.threads << " thread(s), speed "
                  << v.speed) {
      auto spec = scenario_from(dir, burst_yaml(v.robots, v.identical));
      THEN("every OR completes one alternative; nothing twice; conflicts are counted aborts") {
        for (int rep = 0; rep < v.repeats; ++rep) {
          INFO("repeat " << rep);
          auto r = run_bounded(spec, options(real_clock, v.identical ? v.robots : 0, v.threads, 1, v.speed),
                               deadline_s);
          check_run(r, {}, false);
          CHECK(static_cast<size_t>(r.report.conflicts) == aborts_with(r, "conflict"));
        }
      }
    }
  }
}

SCENARIO("every alternative started at once by robots able to run only it (real clock, high speed)",
         "[team][or][alternatives][real][race]") {
  temp_dir dir;
  for (int per : {1, 5}) {
    auto spec = scenario_from(dir, capability_race_yaml(per));
    for (int threads : {1, 2}) {
      WHEN(per << " robot(s) per alternative, " << threads << " thread(s), speed 200, 8 runs") {
        THEN("one alternative completes each time, and the other alternatives complete no step") {
          for (int rep = 0; rep < 8; ++rep) {
            INFO("run " << rep);
            auto r = run_bounded(spec, options(real_clock, 0, threads, 1, 200), deadline_s);
            check_run(r, {"keep4"}, false);
            CHECK(r.count("fin", "end") == 1);
          }
        }
      }
    }
  }
  GIVEN("i OR (j WHILE keep) with i and the WHILE on different robots") {
    auto spec = scenario_from(dir, keep_race_yaml);
    for (double speed : {50.0, 200.0})
      for (int threads : {1, 2}) WHEN("speed " << speed << ", " << threads << " thread(s), 6 runs") {
          THEN("i or j completes, never both; keep released at most once") {
            for (int rep = 0; rep < 6; ++rep) {
              INFO("run " << rep);
              auto r = run_bounded(spec, options(real_clock, 0, threads, 1, speed), deadline_s);
              auto j = check_run(r, {"keep"}, false);
              INFO(alt::leaf_log(j.trace));
              CHECK(r.count("i", "end") + r.count("j", "end") == 1);
              CHECK(r.count("keep", "released") <= 1);
            }
          }
        }
  }
}

SCENARIO("virtual clock: the same OR-heavy runs are race-free and give one trace for 1 and 2 threads",
         "[team][or][alternatives][virtual][determinism]") {
  temp_dir dir;
  struct named {
    std::string what;
    std::string yaml;
    std::set<std::string> maintenance;
    int robots = 0;
  };
  std::vector<named> cases{
      {"4 copies, 2 robots", or_heavy_yaml(4, 2, 7), keeps(4)},
      {"4 copies, 10 robots", or_heavy_yaml(4, 10, 7), keeps(4)},
      {"8 copies, 100 robots, a burst at t=0.5", or_heavy_yaml(8, 100, 11, true), keeps(8)},
      {"the OR burst, 100 robots", burst_yaml(100), {}},
      {"the OR burst, 300 identical robots", burst_yaml(300, true), {}, 300},
      {"every alternative at once, 5 robots each", capability_race_yaml(5), {"keep4"}},
      {"i OR (j WHILE keep)", keep_race_yaml, {"keep"}},
  };
  for (const auto& c : cases) {
    GIVEN(c.what) {
      auto spec = scenario_from(dir, c.yaml);
      auto one = run_bounded(spec, options(virtual_clock, c.robots, 1, spec.seed), deadline_s);
      THEN("one alternative of each OR is ever started and completed; 2 threads twice give the same trace") {
        check_run(one, c.maintenance, true);
        check_deterministic(spec, one, c.robots);
      }
    }
  }
}

SCENARIO("alternatives that FAIL mid-run: the OR turns to another, and completes one",
         "[team][or][alternatives][failed]") {
  temp_dir dir;
  auto spec = scenario_from(dir, failing_yaml);
  for (int robots : {1, 10, 100}) {
    GIVEN(robots << " robots, virtual clock") {
      auto one = run_bounded(spec, options(virtual_clock, robots, 1, spec.seed), deadline_s);
      THEN("bad and bad2 FAILED, x never starts, good or slow completes; 2 threads give the same trace") {
        check_run(one, {}, true);
        CHECK(one.count("x", "start") == 0);
        CHECK(one.count("good", "end") + one.count("slow", "end") == 1);
        CHECK(one.count("q1", "end") == 0);
        check_deterministic(spec, one, robots);
      }
    }
    for (int threads : {1, 2})
      GIVEN(robots << " robots, real clock at speed 100, " << threads << " thread(s)") {
        auto r = run_bounded(spec, options(real_clock, robots, threads, spec.seed, 100), deadline_s);
        THEN("the same verdict") {
          check_run(r, {}, false);
          CHECK(r.count("x", "start") == 0);
          CHECK(r.count("good", "end") + r.count("slow", "end") == 1);
          CHECK(r.count("q1", "end") == 0);
        }
      }
  }
  auto none = scenario_from(dir, all_fail_yaml, "all_fail.yaml");
  for (int robots : {1, 10, 100})
    for (auto clock : {virtual_clock, real_clock})
      GIVEN("every alternative fails; " << robots << " robots, " << clock_name(clock) << " clock") {
        auto r = run_bounded(none, options(clock, robots, 2, 1, 100), deadline_s);
        THEN("the task fails (not stalled), and the step after the OR never starts") {
          check_run(r, {}, clock == virtual_clock, ts::outcome::failed);
          CHECK(r.count("never", "start") == 0);
          CHECK(r.count("n1", "start") == 0);
        }
      }
}

SCENARIO("odd inputs: one behavior as every alternative, nested ORs, instant jobs and conditions",
         "[team][or][alternatives][odd]") {
  temp_dir dir;
  auto spec = scenario_from(dir, odd_yaml);
  for (int robots : {1, 2, 10, 100}) {
    GIVEN(robots << " robots, virtual clock") {
      auto one = run_bounded(spec, options(virtual_clock, robots, 1), deadline_s);
      THEN("one alternative each; 2 threads give the same trace") {
        check_run(one, {}, true);
        check_deterministic(spec, one, robots);
      }
    }
    GIVEN(robots << " robots, real clock at speed 200, 2 threads, 3 runs") {
      for (int rep = 0; rep < 3; ++rep) {
        INFO("run " << rep);
        auto r = run_bounded(spec, options(real_clock, robots, 2, 1, 200), deadline_s);
        check_run(r, {}, false);
      }
    }
  }
}

SCENARIO("a loaded machine: OR-heavy trees and the burst in this process beside two busy loops",
         "[team][or][alternatives][real][overload]") {
  // The docs' guards are for a machine that runs the team late (design-notes, "A team in one
  // process past what the machine follows"): here two busy loops, one per core of this 2-core
  // machine, compete with the team's scheduler threads. 12 runs, about 8 s.
  temp_dir dir;
  auto heavy = scenario_from(dir, or_heavy_yaml(4, 300, 7), "heavy.yaml");
  auto burst = scenario_from(dir, burst_yaml(300), "burst.yaml");
  const std::vector<std::string> loop{"/bin/sh", "-c", "while :; do :; done"};
  teamtree::testing::process busy1(loop, dir.path() / "busy1.out", dir.path() / "busy1.err");
  teamtree::testing::process busy2(loop, dir.path() / "busy2.out", dir.path() / "busy2.err");
  struct variant {
    bool heavy;
    int threads;
    double speed;
  };
  int k = 0;
  for (int round = 0; round < 3; ++round)
    for (auto v :
         {variant{true, 1, 50}, variant{true, 2, 200}, variant{true, 2, 50}, variant{false, 2, 200}}) {
      ++k;
      INFO("run " << k << ": " << (v.heavy ? "4 OR-heavy copies" : "the OR burst") << ", 300 robots, "
                  << v.threads << " thread(s), speed " << v.speed << ", beside two busy loops");
      auto r =
          run_bounded(v.heavy ? heavy : burst, options(real_clock, 0, v.threads, 1, v.speed), deadline_s);
      check_run(r, v.heavy ? keeps(4) : std::set<std::string>{}, false);
    }
}
