// Behaviors plugged in by users (registry::add, add_blocking), behaviors that misbehave,
// unknown kinds, and the real clock: runs to completion and stall detection.

#include <algorithm>
#include <atomic>
#include <catch2/catch.hpp>
#include <chrono>
#include <iterator>
#include <mutex>
#include <thread>

#include "run_support.hpp"

using namespace teamtree::testing::run;
using teamtree::testing::temp_dir;

namespace {

/// A user behavior: takes its duration on the run's clock, then rings (sets `chimed`).
class chime : public tb::behavior {
 public:
  explicit chime(std::atomic<int>* starts) : starts_(starts) {}
  void start(tb::behavior_context& ctx) override {
    ++*starts_;
    timer_ = ctx.after(ctx.spec().duration / ctx.speed(), [&ctx] {
      ctx.set("chimed", true);
      ctx.succeed();
    });
  }
  void cancel(tb::behavior_context& ctx) override { ctx.cancel_timer(timer_); }

 private:
  std::atomic<int>* starts_;
  tb::timer_id timer_ = 0;
};

/// A user behavior with its own precondition, beyond the spec's: the world must say "go".
class gated : public tb::behavior {
 public:
  bool preconditions_hold(const tt::behavior_spec& spec, const tb::world_view& w) const override {
    return w.holds("go") && tb::behavior::preconditions_hold(spec, w);
  }
  void start(tb::behavior_context& ctx) override { ctx.succeed(); }
};

class bomb : public tb::behavior {
 public:
  void start(tb::behavior_context&) override { throw std::runtime_error("bomb went off in start()"); }
};

const char* stall_yaml = R"Y(scenario: stalls
task:
  task: stalls
  tree: "a THEN b"
  behaviors:
    b: {duration: 1, preconditions: [door_open]}
robots: [{id: r1}]
world: {predicates: {door_open: false}}
)Y";

}  // namespace

SCENARIO("a user behavior registered by name runs where a task's kind names it", "[run][behaviors]") {
  temp_dir dir;
  std::atomic<int> starts{0};
  auto reg = tb::registry::with_builtins();
  reg.add("chime", [&starts](const tt::behavior_spec&) { return std::make_unique<chime>(&starts); });
  GIVEN("ring THEN listen, ring of kind chime (duration 2), listen needing what ring sets") {
    auto s = scenario_from(dir, R"Y(scenario: user_behavior
task:
  task: user_behavior
  tree: "ring THEN listen"
  behaviors:
    ring: {kind: chime, duration: 2}
    listen: {duration: 1, preconditions: [chimed]}
robots: [{id: r1}]
world: {predicates: {chimed: false}}
)Y");
    auto r = run(s, {}, reg);
    INFO(r.dump());
    THEN("the user's class runs once, takes its duration, its world write enables the next step") {
      CHECK(r.report.result == ts::outcome::done);
      CHECK(starts == 1);
      CHECK(r.times("ring", "start") == std::vector<double>{0.0});
      CHECK(r.times("ring", "end") == std::vector<double>{2.0});
      CHECK(r.times("listen", "start") == std::vector<double>{2.0});
      CHECK(r.report.makespan == Approx(3.0));
      auto w = r.world();
      REQUIRE(w.size() == 1);
      CHECK(w[0] == std::make_pair(2.0, std::string("chimed=true")));
    }
  }
}

SCENARIO("a user behavior's own preconditions_hold decides when the robot may start it", "[run][behaviors]") {
  temp_dir dir;
  auto reg = tb::registry::with_builtins();
  reg.add("gated", [](const tt::behavior_spec&) { return std::make_unique<gated>(); });
  auto r = run(scenario_from(dir, R"Y(scenario: gated
task: {task: gated, tree: "a AND g", behaviors: {a: {duration: 1}, g: {kind: gated}}}
robots: [{id: r1}]
world: {predicates: {go: false}}
events: [{at: 4, set: {go: true}}]
)Y"),
               {}, reg);
  INFO(r.dump());
  CHECK(r.report.result == ts::outcome::done);
  CHECK(r.times("g", "start") == std::vector<double>{4.0});
  CHECK(r.report.makespan == Approx(4.0));
}

SCENARIO(
    "a blocking job registered with add_blocking runs off the scheduler and the virtual clock waits for it",
    "[run][behaviors][blocking]") {
  temp_dir dir;
  std::atomic<int> calls{0};
  std::mutex m;
  std::vector<std::string> names;
  auto reg = tb::registry::with_builtins();
  reg.add_blocking("slow_io", [&](const tt::behavior_spec& spec) -> std::optional<std::string> {
    ++calls;
    {
      std::lock_guard<std::mutex> lock(m);
      names.push_back(spec.name);
    }
    // The job's work: a real blocking call.
    std::this_thread::sleep_for(std::chrono::milliseconds(150));
    return std::nullopt;
  });
  GIVEN("(fetch THEN after) AND tick: fetch a 150 ms blocking job, tick a timed behavior of 1 s beside it") {
    auto r = run(scenario_from(dir, R"Y(scenario: blocking
task:
  task: blocking
  tree: "(fetch THEN after) AND tick"
  behaviors:
    fetch: {kind: slow_io, resources: [io]}
    after: {duration: 2, resources: [io]}
    tick: {duration: 1}
robots: [{id: r1}]
)Y"),
                 {}, reg);
    INFO(r.dump());
    THEN("the job runs once with its spec and takes the world time it really took; the task is done") {
      CHECK(r.report.result == ts::outcome::done);
      CHECK(calls == 1);
      CHECK(names == std::vector<std::string>{"fetch"});
      CHECK(r.times("fetch", "start") == std::vector<double>{0.0});
      // World time stands still while the job runs, then its end comes at start + its wall
      // time (150 ms at speed 1): before tick's end at 1 s.
      auto fetch_end = r.times("fetch", "end");
      REQUIRE(fetch_end.size() == 1);
      CHECK(fetch_end[0] >= 0.15);
      CHECK(fetch_end[0] < 1.0);
      CHECK(r.times("tick", "end") == std::vector<double>{1.0});
      CHECK(r.times("after", "start") == fetch_end);
      CHECK(r.report.makespan == Approx(fetch_end[0] + 2.0));
    }
  }
}

SCENARIO("a blocking job that reports a failure fails its behavior with that reason",
         "[run][behaviors][blocking]") {
  temp_dir dir;
  std::atomic<int> calls{0};
  auto reg = tb::registry::with_builtins();
  reg.add_blocking("flaky_io", [&](const tt::behavior_spec&) -> std::optional<std::string> {
    ++calls;
    return std::string("disk full");
  });
  auto r = run(scenario_from(dir, R"Y(scenario: blocking_fails
task:
  task: blocking_fails
  tree: "save OR print"
  behaviors:
    save: {kind: flaky_io, duration: 1, max_retries: 1}
    print: {duration: 5}
robots: [{id: r1}]
)Y"),
               {}, reg);
  INFO(r.dump());
  CHECK(r.report.result == ts::outcome::done);
  CHECK(calls == 2);
  auto fails = r.events("save", "fail");
  REQUIRE(fails.size() == 2);
  CHECK_THAT(fails[0].detail, Catch::Contains("disk full"));
  CHECK(r.count("save", "failed") == 1);
  CHECK(r.count("print", "end") == 1);
}

SCENARIO("a behavior whose start() throws ends the run as failed with a clear reason, not a hang",
         "[run][behaviors][faults][bug]") {
  // §6: a failure is reported with the path of nodes that failed. The reason must say which
  // behavior failed (boom, 0.1) or what it threw, not only that an actor ended.
  temp_dir dir;
  auto reg = tb::registry::with_builtins();
  reg.add("bomb", [](const tt::behavior_spec&) { return std::make_unique<bomb>(); });
  for (int threads : {1, 2}) {
    WHEN("a THEN boom THEN c runs, boom of kind bomb, with " << threads << " thread(s)") {
      auto r = run(scenario_from(dir, R"Y(scenario: throws
task:
  task: throws
  tree: "a THEN boom THEN c"
  behaviors:
    boom: {kind: bomb}
robots: [{id: r1}]
)Y"),
                   with_threads(threads), reg);
      INFO(r.dump());
      THEN("the outcome is failed, c never starts, and the reason names the behavior or the exception") {
        CHECK(r.report.result == ts::outcome::failed);
        CHECK(r.count("c", "start") == 0);
        CHECK(r.count("a", "end") == 1);
        bool names_it = r.report.reason.find("boom") != std::string::npos ||
                        r.report.reason.find("bomb went off") != std::string::npos;
        CHECK(names_it);
      }
    }
  }
}

SCENARIO("run_options.on_event sees every event of the trace as it happens, with the robot's id",
         "[run][behaviors][events]") {
  // The report's trace keeps a goal's statuses as each step of the virtual clock settled
  // (sim/trace_settle.hpp); the live stream has every change, so it may have more of those.
  std::mutex m;
  std::vector<std::pair<std::string, std::string>> live;  // (robot id, event)
  ts::run_options o;
  o.on_event = [&](const teamtree::actors::trace_event& e, const std::string& robot,
                   const tt::task_tree& tree) {
    std::lock_guard<std::mutex> lock(m);
    live.emplace_back(robot,
                      e.node >= 0 ? e.event + " " + tree.at(e.node).label() : e.event + " " + e.detail);
  };
  auto r = run_file(config("tea_and_sandwich_1robot.yaml"), o);
  REQUIRE(r.report.result == ts::outcome::done);
  std::multiset<std::pair<std::string, std::string>> seen(live.begin(), live.end()), traced;
  for (const auto& e : r.report.trace)
    traced.emplace(e.robot >= 0 ? "r1" : "world",
                   e.node >= 0 ? e.event + " " + r.tree.at(e.node).label() : e.event + " " + e.detail);
  std::multiset<std::pair<std::string, std::string>> missing, extra;
  std::set_difference(traced.begin(), traced.end(), seen.begin(), seen.end(),
                      std::inserter(missing, missing.end()));
  std::set_difference(seen.begin(), seen.end(), traced.begin(), traced.end(),
                      std::inserter(extra, extra.end()));
  for (const auto& [robot, what] : missing) INFO("traced, not seen live: " << robot << " " << what);
  CHECK(missing.empty());
  for (const auto& [robot, what] : extra) {
    INFO("seen live, not traced: " << robot << " " << what);
    bool goal_status = what.rfind("active ", 0) == 0 || what.rfind("inactive ", 0) == 0;
    CHECK(goal_status);
  }
  CHECK(seen.count({"r1", "start cup"}) == 1);
  CHECK(seen.count({"world", "world cup_on_table=true"}) == 1);
}

SCENARIO("an unknown behavior kind is a bad-input error naming behavior and kind, before anything runs",
         "[run][behaviors][input]") {
  temp_dir dir;
  auto s = scenario_from(dir, R"Y(scenario: unknown_kind
task:
  task: unknown_kind
  tree: "a THEN dance"
  behaviors:
    dance: {kind: tango_step}
robots: [{id: r1}]
)Y");
  int events = 0;
  ts::run_options o;
  o.on_event = [&](const teamtree::actors::trace_event&, const std::string&, const tt::task_tree&) {
    ++events;
  };
  try {
    ts::run_scenario(s, o, tb::registry::with_builtins());
    FAIL("run_scenario accepted an unknown kind");
  } catch (const tt::task_error& e) {
    REQUIRE_FALSE(e.diagnostics().empty());
    const auto& d = e.diagnostics().front();
    CHECK_THAT(d.message, Catch::Contains("dance") && Catch::Contains("tango_step"));
    CHECK(d.line > 0);
    CHECK_THAT(std::string(e.what()), Catch::Contains("tango_step"));
  }
  CHECK(events == 0);
}

SCENARIO("the real clock completes tea-and-sandwich with the same behaviors as the virtual one",
         "[run][real]") {
  auto s = load_file(config("tea_and_sandwich_1robot.yaml"));
  auto virt = run(s);
  ts::run_options o;
  o.clock = tt::clock_kind::real_clock;
  o.speed = 100;  // 15 world seconds in ~0.15 s
  auto real = run(s, o);
  INFO("virtual:\n" << virt.dump() << "\nreal:\n" << real.dump());
  REQUIRE(virt.report.result == ts::outcome::done);
  REQUIRE(real.report.result == ts::outcome::done);
  auto a = virt.report.robots.at(0).behaviors, b = real.report.robots.at(0).behaviors;
  std::sort(a.begin(), a.end());
  std::sort(b.begin(), b.end());
  CHECK(a == b);
  CHECK(real.report.makespan >= 15.0);
  CHECK(real.report.duplicates == 0);
  CHECK(real.report.conflicts == 0);
}

SCENARIO("the real clock runs world events at their time", "[run][real]") {
  temp_dir dir;
  ts::run_options o;
  o.clock = tt::clock_kind::real_clock;
  o.speed = 20;
  auto r = run(scenario_from(dir, R"Y(scenario: or_precondition
task:
  task: or_pre
  tree: "a OR b"
  behaviors:
    a: {duration: 2, preconditions: [p]}
    b: {duration: 1, preconditions: [q]}
robots: [{id: r1}]
world: {predicates: {p: false, q: false}}
events: [{at: 3, set: {p: true}}]
)Y"),
               o);
  INFO(r.dump());
  CHECK(r.report.result == ts::outcome::done);
  CHECK(r.count("a", "end") == 1);
  CHECK(r.count("b", "start") == 0);
  REQUIRE(r.first("a", "start"));
  CHECK(*r.first("a", "start") >= 3.0);
}

SCENARIO("the real clock reports a stall within the configured stall timeout", "[run][real][stall]") {
  temp_dir dir;
  auto s = scenario_from(dir, stall_yaml);
  GIVEN("a THEN b, b waiting for a predicate nothing sets, stall_timeout 0.3 s") {
    ts::run_options o;
    o.clock = tt::clock_kind::real_clock;
    o.speed = 10;
    o.stall_timeout_s = 0.3;
    auto r = run(s, o);
    INFO(r.dump());
    THEN("the outcome is stalled and the reason names b and its predicate") {
      CHECK(r.report.result == ts::outcome::stalled);
      CHECK(r.count("a", "end") == 1);
      CHECK(r.count("b", "start") == 0);
      CHECK_THAT(r.report.reason, Catch::Contains("b (0.1)") && Catch::Contains("door_open"));
    }
  }
}
