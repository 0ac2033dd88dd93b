// Reports that add up (docs/semantics.md §1, §7, §9; issue 8): a robot's busy time (world time
// with at least one behavior running) never exceeds the makespan, its work (run times summed)
// may; the efficiency (lower bound / makespan) never exceeds 1 — over hand-made cases that
// tempt each figure to go wrong (parallel resources, fast robots, maintain and condition
// behaviors that find their condition true, a blocking job shorter than its declared duration)
// and over many random scenarios; a blocking user behavior takes the world time it really took
// with the virtual clock; a conflict is told with robot ids and the reason, not "robot #2".

#include <atomic>
#include <catch2/catch.hpp>
#include <chrono>
#include <random>
#include <thread>

#include "bounded_run.hpp"

using namespace teamtree::testing::run;
using teamtree::testing::temp_dir;

namespace {

constexpr double eps = 1e-9;
constexpr double deadline_s = 30;

ts::run_options clock_opts(tt::clock_kind clock, double speed = 50) {
  ts::run_options o;
  o.clock = clock;
  if (clock == tt::clock_kind::real_clock) {
    o.speed = speed;
    o.stall_timeout_s = 1.0;
  }
  return o;
}
const char* clock_name(tt::clock_kind k) {
  return k == tt::clock_kind::virtual_clock ? "virtual" : "real";
}

std::string brief(const run_result& r) {
  std::ostringstream s;
  s << "outcome " << ts::to_string(r.report.result) << " (" << r.report.reason << ") makespan "
    << r.report.makespan << " lower bound " << r.report.lower_bound << " efficiency " << r.report.efficiency
    << "\n";
  for (const auto& rb : r.report.robots)
    s << "  " << rb.id << ": busy " << rb.busy << " work " << rb.work << "\n";
  s << r.jsonl();
  return s.str();
}

// The invariants of §9 on a finished run.
void check_adds_up(const run_result& r) {
  INFO(brief(r));
  CHECK(r.report.makespan >= 0);
  CHECK(r.report.lower_bound >= 0);
  CHECK(r.report.lower_bound <= r.report.makespan + eps);
  CHECK(r.report.efficiency <= 1.0 + eps);
  CHECK(r.report.efficiency >= 0);
  // a task done at once (conditions that hold) has makespan 0: nothing to divide
  if (r.report.makespan > 0)
    CHECK(r.report.efficiency == Approx(r.report.lower_bound / r.report.makespan).epsilon(1e-6));
  for (const auto& rb : r.report.robots) {
    INFO("robot " << rb.id);
    CHECK(rb.busy >= 0);
    CHECK(rb.busy <= r.report.makespan + eps);
    CHECK(rb.busy <= rb.work + eps);
  }
}

const char* parallel_yaml = R"Y(scenario: parallel_resources
task:
  task: parallel_resources
  tree: "a AND b AND c"
  behaviors:
    a: {duration: 2, resources: [left]}
    b: {duration: 2, resources: [right]}
    c: {duration: 1, resources: [left]}
robots: [{id: r1}]
)Y";

const char* fast_yaml = R"Y(scenario: fast_robot
task:
  task: fast_robot
  tree: "a THEN b"
  behaviors:
    a: {duration: 2}
    b: {duration: 2}
robots: [{id: r1, speed: 2}]
)Y";

const char* fast_team_yaml = R"Y(scenario: fast_team
task:
  task: fast_team
  tree: "a AND b AND c AND d"
  behaviors:
    a: {duration: 3}
    b: {duration: 3}
    c: {duration: 3}
    d: {duration: 3}
robots: [{id: r1, speed: 4}, {id: r2, speed: 0.5}, {id: r3, speed: 1.5}]
)Y";

// hold and ready find their condition true at once: their declared 10 s are never spent.
const char* true_conditions_yaml = R"Y(scenario: true_conditions
task:
  task: true_conditions
  tree: "ready THEN (pour WHILE hold)"
  behaviors:
    ready: {kind: condition, condition: door_open, duration: 10}
    pour: {duration: 1}
    hold: {kind: maintain, condition: cup_held, duration: 10, resources: [hand]}
robots: [{id: r1, speed: 3}]
world: {predicates: {cup_held: true, door_open: true}}
)Y";

// A random scenario that can always finish: every condition is initially true or set by an
// event; maintained conditions are made true by their maintain behavior.
std::string random_scenario(std::uint32_t seed) {
  std::mt19937 rng(seed);
  auto pick = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  std::ostringstream specs, preds, events;
  int leaves = 0, maintained = 0, conds = 0;
  auto timed = [&]() {
    std::string n = "t" + std::to_string(leaves++);
    specs << "    " << n << ": {duration: " << pick(1, 8) * 0.5;
    if (pick(0, 4) == 0) specs << ", resources: [arm]";
    if (pick(0, 5) == 0) specs << ", failure_rate: 0.3, max_retries: 6";
    specs << "}\n";
    return n;
  };
  auto condition = [&]() {
    std::string n = "w" + std::to_string(conds++);
    std::string p = "q_" + n;
    specs << "    " << n << ": {kind: condition, condition: " << p << ", duration: " << pick(1, 10) << "}\n";
    if (pick(0, 1) == 0)
      preds << p << ": true, ";
    else
      events << "  - {at: " << pick(0, 12) * 0.5 << ", set: {" << p << ": true}}\n";
    return n;
  };
  auto maintain = [&]() {
    std::string n = "m" + std::to_string(maintained++);
    std::string p = "held_" + n;
    specs << "    " << n << ": {kind: maintain, condition: " << p << ", duration: " << pick(1, 8) * 0.5;
    if (pick(0, 2) == 0) specs << ", resources: [hand]";
    specs << "}\n";
    preds << p << ": " << (pick(0, 2) == 0 ? "true" : "false") << ", ";
    return n;
  };
  std::function<std::string(int)> tree = [&](int depth) -> std::string {
    int k = depth <= 0 ? 0 : pick(0, 9);
    if (k <= 2) return k == 0 && pick(0, 3) == 0 ? condition() : timed();
    if (k == 9) return "(" + tree(depth - 1) + " WHILE " + maintain() + ")";
    const char* op = k <= 4 ? " THEN " : k <= 6 ? " AND " : " OR ";
    int n = pick(2, 4);
    std::string s = "(";
    for (int i = 0; i < n; ++i) s += (i ? op : "") + tree(depth - 1);
    return s + ")";
  };
  std::string t = tree(3);
  std::ostringstream robots;
  const double speeds[] = {0.5, 1, 1, 1.5, 2, 3};
  int nrobots = pick(1, 4);
  for (int i = 1; i <= nrobots; ++i)
    robots << "  - {id: r" << i << ", speed: " << speeds[pick(0, 5)] << "}\n";
  std::ostringstream y;
  y << "scenario: random_" << seed << "\n"
    << "task:\n  task: random_" << seed << "\n  tree: \"" << t << "\"\n  behaviors:\n"
    << specs.str() << "robots:\n"
    << robots.str() << "world: {predicates: {" << preds.str() << "}}\n";
  if (!events.str().empty()) y << "events:\n" << events.str();
  y << "seed: " << seed << "\n";
  return y.str();
}

}  // namespace

SCENARIO("busy never exceeds the makespan; work sums behaviors run at once on different resources",
         "[run][report][busy]") {
  temp_dir dir;
  GIVEN("one robot, a (2 s, left) AND b (2 s, right) AND c (1 s, left)") {
    auto spec = scenario_from(dir, parallel_yaml);
    for (auto clock : {tt::clock_kind::virtual_clock, tt::clock_kind::real_clock}) {
      WHEN("it runs with the " << clock_name(clock) << " clock") {
        auto r = run_bounded(spec, clock_opts(clock), deadline_s);
        INFO(brief(r));
        THEN("makespan 3, busy 3 (≤ makespan), work 5 (a + b + c)") {
          REQUIRE(r.report.result == ts::outcome::done);
          check_adds_up(r);
          if (clock == tt::clock_kind::virtual_clock) {
            CHECK(r.report.makespan == Approx(3.0));
            CHECK(r.report.robots.at(0).busy == Approx(3.0));
            CHECK(r.report.robots.at(0).work == Approx(5.0));
          } else {  // a loaded machine delays timers: only what no delay can change
            CHECK(r.report.makespan >= 3.0 - 1e-3);
            CHECK(r.report.robots.at(0).work >= 5.0 - 1e-3);
          }
          CHECK(r.report.robots.at(0).work > r.report.makespan);
        }
      }
    }
  }
}

SCENARIO("efficiency never exceeds 1 with fast robots and with condition and maintain behaviors",
         "[run][report][efficiency]") {
  temp_dir dir;
  struct variant {
    const char* what;
    const char* yaml;
    double makespan;  // virtual clock
  };
  for (const auto& v :
       {variant{"one robot of speed 2 doing a THEN b (2 s each)", fast_yaml, 2.0},
        variant{"robots of speed 4, 0.5 and 1.5 sharing four 3 s jobs", fast_team_yaml, -1},
        variant{"a condition and a maintain behavior (10 s declared) whose conditions hold at once",
                true_conditions_yaml, 1.0 / 3}}) {
    GIVEN(v.what) {
      auto spec = scenario_from(dir, v.yaml);
      for (auto clock : {tt::clock_kind::virtual_clock, tt::clock_kind::real_clock}) {
        WHEN("it runs with the " << clock_name(clock) << " clock") {
          auto r = run_bounded(spec, clock_opts(clock), deadline_s);
          THEN("lower bound ≤ makespan, efficiency ≤ 1, busy ≤ makespan") {
            INFO(brief(r));
            REQUIRE(r.report.result == ts::outcome::done);
            check_adds_up(r);
            if (v.makespan > 0 && clock == tt::clock_kind::virtual_clock)
              CHECK(r.report.makespan == Approx(v.makespan));
          }
        }
      }
    }
  }
}

SCENARIO("over many random scenarios every report adds up", "[run][report][random]") {
  temp_dir dir;
  struct tally {
    int done = 0, runs = 0;
  };
  for (auto clock : {tt::clock_kind::virtual_clock, tt::clock_kind::real_clock}) {
    const int count = clock == tt::clock_kind::virtual_clock ? 150 : 12;
    WHEN(count << " random scenarios (1–4 robots of speeds 0.5–3, maintain and condition behaviors, two "
                  "resources, retries) run with the "
               << clock_name(clock) << " clock") {
      tally t;
      for (std::uint32_t seed = 1; seed <= static_cast<std::uint32_t>(count); ++seed) {
        auto yaml = random_scenario(seed);
        INFO("seed " << seed << "\n" << yaml);
        auto spec = scenario_from(dir, yaml, "random.yaml");
        auto o = clock_opts(clock, 100);
        if (clock == tt::clock_kind::real_clock) o.stall_timeout_s = 0.5;
        auto r = run_bounded(spec, o, deadline_s);
        ++t.runs;
        // Seen with the real clock (seed 2, about one run in eight): a condition behavior that
        // holds at once completed by two robots; pinned down by tests/team/contest.test.cpp.
        CHECK(r.report.duplicates == 0);
        if (r.report.result != ts::outcome::done) continue;  // a stall of nested holds: no figures to check
        ++t.done;
        check_adds_up(r);
      }
      THEN("most of them finished (so the checks meant something)") {
        INFO(t.done << " of " << t.runs << " done");
        CHECK(t.done * 2 >= t.runs);
      }
    }
  }
}

namespace {

// A registry with `slow_io`: a blocking job that sleeps 200 ms (the job itself, a slow driver
// call) and records how long it took in `job_us`.
tb::registry slow_io_registry(std::atomic<long>& job_us) {
  auto reg = tb::registry::with_builtins();
  reg.add_blocking("slow_io", [&job_us](const tt::behavior_spec&) -> std::optional<std::string> {
    auto from = std::chrono::steady_clock::now();
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    job_us = std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now() - from)
                 .count();
    return std::nullopt;
  });
  return reg;
}

const char* blocking_pair_yaml = R"Y(scenario: blocking_world_time
task:
  task: blocking_world_time
  tree: "(save AND tick) THEN after"
  behaviors:
    save: {kind: slow_io, duration: 5}
    tick: {duration: 1}
    after: {duration: 2}
robots: [{id: r1}, {id: r2}]
)Y";

const char* blocking_alone_yaml = R"Y(scenario: blocking_alone
task:
  task: blocking_alone
  tree: "save"
  behaviors:
    save: {kind: slow_io, duration: 5}
robots: [{id: r1}]
)Y";

}  // namespace

SCENARIO("a blocking user behavior takes the world time it really took with the virtual clock",
         "[run][report][blocking]") {
  temp_dir dir;
  std::atomic<long> job_us{0};
  auto reg = slow_io_registry(job_us);
  GIVEN("two robots: save (blocking, 200 ms of wall time, 5 s declared) AND tick (1 s), then after (2 s)") {
    auto r = run_bounded(scenario_from(dir, blocking_pair_yaml), clock_opts(tt::clock_kind::virtual_clock),
                         deadline_s, reg);
    INFO(brief(r));
    THEN("save ends at least its wall time after it started, not after its declared 5 s; busy counts it") {
      REQUIRE(r.report.result == ts::outcome::done);
      auto start = r.first("save", "start");
      auto end = r.first("save", "end");
      REQUIRE(start);
      REQUIRE(end);
      const double took = static_cast<double>(job_us.load()) / 1e6;
      CHECK(took >= 0.2);
      CHECK(*end - *start >= took - 1e-6);
      CHECK(*end - *start < 5.0);  // not its declared duration: the time it took
      CHECK(r.times("tick", "end") == std::vector<double>{1.0});
      CHECK(r.report.makespan == Approx(3.0));
      auto saver = r.events("save", "end").front().robot;
      CHECK(r.report.robots.at(static_cast<size_t>(saver)).busy >= *end - *start - 1e-6);
      for (const auto& rb : r.report.robots) CHECK(rb.busy <= r.report.makespan + eps);
    }
  }
  GIVEN("one robot whose only job is the blocking save (5 s declared, 0.2 s of wall time)") {
    auto r = run_bounded(scenario_from(dir, blocking_alone_yaml), clock_opts(tt::clock_kind::virtual_clock),
                         deadline_s, reg);
    INFO(brief(r));
    THEN("the makespan is the job's world time and busy equals it") {
      REQUIRE(r.report.result == ts::outcome::done);
      CHECK(r.report.makespan >= 0.2);
      CHECK(r.report.makespan < 5.0);
      CHECK(r.report.robots.at(0).busy == Approx(r.report.makespan));
    }
  }
}

SCENARIO("efficiency stays ≤ 1 when a blocking job takes less than its declared duration",
         "[run][report][blocking][efficiency][bug]") {
  // §1: the lower bound counts only sure work; §9: efficiency ≤ 1. Seen: a blocking behavior's
  // declared duration is counted as sure work, so a job declared 5 s that takes 0.2 s gives
  // "lower bound 5, makespan 0.2, efficiency 24.98" (two robots: lower bound 7, makespan 3,
  // efficiency 2.33). The world time a blocking job takes is only known when it ends.
  temp_dir dir;
  std::atomic<long> job_us{0};
  auto reg = slow_io_registry(job_us);
  for (const char* yaml : {blocking_alone_yaml, blocking_pair_yaml}) {
    GIVEN("the scenario\n" << yaml) {
      auto r =
          run_bounded(scenario_from(dir, yaml), clock_opts(tt::clock_kind::virtual_clock), deadline_s, reg);
      THEN("lower bound ≤ makespan and efficiency ≤ 1") {
        REQUIRE(r.report.result == ts::outcome::done);
        check_adds_up(r);
      }
    }
  }
}

SCENARIO("a conflict is told with the robots' ids and the reason", "[run][report][conflict][real]") {
  temp_dir dir;
  // r1 (worse placed) claims grab at t=1.0, r2 (better placed) is free at t=1.15 and contests it
  // within the claim window (tests/team/contest.test.cpp): r1 aborts with a conflict.
  auto spec = scenario_from(dir, R"Y(scenario: contest_text
task:
  task: contest_text
  tree: "a AND b AND grab"
  behaviors:
    a: {duration: 1, capabilities: [A]}
    b: {duration: 1.15, capabilities: [B]}
    grab: {duration: 1, object: cup}
robots:
  - {id: r1, position: [0, 0], capabilities: [A]}
  - {id: r2, position: [9, 0], capabilities: [B]}
world: {objects: {cup: [10, 0]}}
)Y");
  GIVEN("a worse-placed r1 that claims a job a moment before the better-placed r2 is free") {
    WHEN("it runs with the real clock until a conflict happens (at most 20 times)") {
      std::vector<std::string> details;
      for (int rep = 0; rep < 20 && details.empty(); ++rep) {
        auto r = run_bounded(spec, clock_opts(tt::clock_kind::real_clock, 50), deadline_s);
        INFO(brief(r));
        REQUIRE(r.report.result == ts::outcome::done);
        for (const auto& e : r.report.trace)
          if (e.event == "abort" && e.detail.find("conflict") != std::string::npos)
            details.push_back(e.detail);
        CHECK(static_cast<size_t>(r.report.conflicts) == details.size());
      }
      THEN("the abort names r2 and says it is better placed, and no robot is named by number") {
        REQUIRE_FALSE(details.empty());
        for (const auto& d : details) {
          INFO("abort detail: " << d);
          CHECK_THAT(d, Catch::Contains("r2 is better placed"));
          CHECK_THAT(d, !Catch::Contains("#"));
          CHECK_THAT(d, !Catch::Contains("robot 1") && !Catch::Contains("robot 0"));
        }
      }
    }
  }
}
