// Execution semantics of one robot (docs/semantics.md §2, §3, §8), read from traces and reports of
// virtual-clock runs: THEN order, OR picks one feasible child, AND completes all, WHILE
// suspends and resumes x around its maintained condition, retries and failures, stalls,
// the paper's Figure 1 and makespans.

#include <catch2/catch.hpp>

#include "run_support.hpp"

using namespace teamtree::testing::run;
using teamtree::testing::temp_dir;

namespace {

/// The trace index of the event that completed node `i` on robot 0 ("end" for a leaf, "done"
/// for a goal); -1 when it never completed.
long completed_at(const run_result& r, tt::node_index i) {
  const std::string want = r.tree.at(i).is_leaf() ? "end" : "done";
  for (size_t k = 0; k < r.report.trace.size(); ++k) {
    const auto& e = r.report.trace[k];
    if (e.node == i && e.event == want) return static_cast<long>(k);
  }
  return -1;
}

/// THEN order (§3): no leaf under step j of any THEN starts before every earlier step is
/// done — earlier in the canonical trace and not later in world time.
void check_then_order(const run_result& r) {
  INFO(r.dump());
  size_t checked = 0;
  for (size_t k = 0; k < r.report.trace.size(); ++k) {
    const auto& e = r.report.trace[k];
    if (e.node < 0 || e.event != "start") continue;
    for (tt::node_index a = r.tree.at(e.node).parent, child = e.node; a >= 0;
         child = a, a = r.tree.at(a).parent) {
      if (r.tree.at(a).kind != tt::node_kind::then_node) continue;
      for (auto prev : r.tree.at(a).children) {
        if (prev == child) break;
        long done = completed_at(r, prev);
        INFO("start of " << r.tree.at(e.node).id << " at t=" << e.t << " (trace line " << k << ") under THEN "
                         << r.tree.at(a).id << ", earlier step " << r.tree.at(prev).id);
        REQUIRE(done >= 0);
        CHECK(done < static_cast<long>(k));
        CHECK(r.report.trace[static_cast<size_t>(done)].t <= e.t);
        ++checked;
      }
    }
  }
  CHECK(checked > 0);
}

const char* then_task = R"Y(scenario: then_order
task:
  task: then_order
  tree: "a THEN (b AND (c OR d)) THEN (e THEN f) THEN (g AND (h OR i))"
  defaults: {duration: 1}
  behaviors:
    a: {duration: 2}
    b: {duration: 1.5, failure_rate: 0.5, max_retries: 6}
    c: {duration: 1, failure_rate: 0.5, max_retries: 1}
    d: {duration: 2}
    e: {duration: 0.5, failure_rate: 0.4, max_retries: 6}
    f: {duration: 3}
    g: {duration: 1, failure_rate: 0.3, max_retries: 6}
    h: {duration: 2, failure_rate: 0.6, max_retries: 1}
    i: {duration: 2.5}
robots: [{id: r1}]
)Y";

}  // namespace

SCENARIO("THEN never starts a later step before every earlier step is done, whatever the seed",
         "[run][semantics][then]") {
  temp_dir dir;
  GIVEN("a THEN chain of AND/OR steps whose behaviors fail at random") {
    auto spec = scenario_from(dir, then_task);
    for (std::uint64_t seed : {1, 2, 3, 4, 5, 6, 7, 8}) {
      WHEN("it runs with seed " << seed) {
        ts::run_options o;
        o.seed = seed;
        auto r = run(spec, o);
        THEN("it is done and the THEN order holds on the trace") {
          INFO(r.dump());
          CHECK(r.report.result == ts::outcome::done);
          CHECK(r.report.duplicates == 0);
          check_then_order(r);
        }
      }
    }
  }
  GIVEN("the paper's Figure 1 and tea-and-sandwich tasks") {
    for (const char* file : {"paper_figure1.yaml", "tea_and_sandwich_1robot.yaml"})
      for (std::uint64_t seed : {1, 2, 3}) {
        WHEN(file << " runs with seed " << seed) {
          ts::run_options o;
          o.seed = seed;
          auto r = run_file(config(file), o);
          THEN("it is done and keeps the THEN order") {
            CHECK(r.report.result == ts::outcome::done);
            check_then_order(r);
          }
        }
      }
  }
}

TEST_CASE(
    "the random failures of the THEN-order task depend on the seed (the seeds above cover different runs)",
    "[run][semantics][then]") {
  temp_dir dir;
  auto spec = scenario_from(dir, then_task);
  std::set<std::string> traces;
  for (std::uint64_t seed : {1, 2, 3, 4, 5, 6, 7, 8}) {
    ts::run_options o;
    o.seed = seed;
    traces.insert(run(spec, o).jsonl());
  }
  CHECK(traces.size() >= 3);
}

SCENARIO("OR runs exactly one child: the one whose preconditions hold", "[run][semantics][or]") {
  temp_dir dir;
  GIVEN("a OR b, where a world event at t=3 makes a's precondition true and b's never holds") {
    // b is cheaper, so it draws more activation; it still must not run.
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
)Y"));
    INFO(r.dump());
    THEN("a starts when p becomes true, b never starts, and the task is done when a ends") {
      CHECK(r.report.result == ts::outcome::done);
      REQUIRE(r.times("a", "start") == std::vector<double>{3.0});
      CHECK(r.times("a", "end") == std::vector<double>{5.0});
      CHECK(r.count("b", "start") == 0);
      CHECK(r.report.makespan == Approx(5.0));
      REQUIRE(r.report.robots.size() == 1);
      CHECK(r.report.robots[0].behaviors == std::vector<std::string>{"a"});
    }
  }
  GIVEN("x OR y where both can run") {
    auto r = run(scenario_from(dir, R"Y(scenario: or_both
task:
  task: or_both
  tree: "x OR y"
  behaviors:
    x: {duration: 3}
    y: {duration: 1}
robots: [{id: r1}]
)Y"));
    INFO(r.dump());
    THEN("exactly one alternative runs (the cheaper y) and the OR is done") {
      CHECK(r.report.result == ts::outcome::done);
      CHECK(r.count("x", "start") + r.count("y", "start") == 1);
      CHECK(r.count("y", "end") == 1);
      CHECK(r.count("x", "start") == 0);
      CHECK(r.report.makespan == Approx(1.0));
    }
  }
}

SCENARIO("AND completes every child", "[run][semantics][and]") {
  temp_dir dir;
  GIVEN("an AND of three behaviors and a nested THEN on one robot") {
    auto r = run(scenario_from(dir, R"Y(scenario: and_all
task:
  task: and_all
  tree: "a AND b AND (c THEN d)"
  behaviors:
    a: {duration: 1}
    b: {duration: 2}
    c: {duration: 1.5}
    d: {duration: 0.5}
robots: [{id: r1}]
)Y"));
    INFO(r.dump());
    THEN("each child ends exactly once, one at a time on the body, and the root is done after the last") {
      CHECK(r.report.result == ts::outcome::done);
      for (const char* b : {"a", "b", "c", "d"}) {
        CHECK(r.count(b, "start") == 1);
        CHECK(r.count(b, "end") == 1);
      }
      auto names = r.report.robots.at(0).behaviors;
      std::sort(names.begin(), names.end());
      CHECK(names == std::vector<std::string>{"a", "b", "c", "d"});
      CHECK(r.report.makespan == Approx(5.0));
      CHECK(r.report.robots.at(0).busy == Approx(5.0));
      CHECK(r.first("AND@0", "done") == Approx(5.0));
    }
  }
}

SCENARIO("WHILE runs x only while c holds, suspends it when c is lost and releases c when x is done",
         "[run][semantics][while]") {
  temp_dir dir;
  GIVEN(
      "x WHILE c, c a maintain behavior of duration 1 on another resource, and a world event at t=3 "
      "that makes c's condition false while x runs") {
    auto r = run(scenario_from(dir, R"Y(scenario: while_suspend
task:
  task: while_suspend
  tree: "x WHILE c"
  behaviors:
    x: {duration: 5, resources: [hand]}
    c: {kind: maintain, condition: held, duration: 1, resources: [base]}
robots: [{id: r1}]
world: {predicates: {held: false}}
events: [{at: 3, set: {held: false}}]
)Y"));
    INFO(r.dump());
    THEN("c is achieved after its duration and only then x starts") {
      CHECK(r.report.result == ts::outcome::done);
      CHECK(r.times("c", "start") == std::vector<double>{0.0});
      REQUIRE(r.times("c", "achieved").size() >= 1);
      CHECK(r.times("c", "achieved")[0] == Approx(1.0));
      CHECK(r.times("x", "start") == std::vector<double>{1.0});
      CHECK(r.index_of("c", "achieved") < r.index_of("x", "start"));
    }
    THEN("losing c suspends x; the maintain restores c in its duration and x resumes, keeping its progress") {
      CHECK(r.times("c", "lost") == std::vector<double>{3.0});
      CHECK(r.times("x", "suspend") == std::vector<double>{3.0});
      CHECK(r.times("c", "achieved") == std::vector<double>{1.0, 4.0});
      CHECK(r.times("x", "resume") == std::vector<double>{4.0});
      // 2 s of work before the suspension, 3 s after it.
      CHECK(r.times("x", "end") == std::vector<double>{7.0});
      CHECK(r.report.makespan == Approx(7.0));
      CHECK(r.count("x", "start") == 1);
    }
    THEN("x runs only while the world says held=true") {
      bool held = false;
      auto world = r.world();
      size_t w = 0;
      auto held_at = [&](double t) {  // world state after every change at or before t
        for (; w < world.size() && world[w].first <= t; ++w) held = world[w].second == "held=true";
        return held;
      };
      double running_since = -1;
      for (const auto& e : r.events("x")) {
        if (e.event == "start" || e.event == "resume") {
          CHECK(held_at(e.t));
          running_since = e.t;
        } else if (e.event == "suspend" || e.event == "end") {
          REQUIRE(running_since >= 0);
          for (const auto& [t, d] : world)
            if (t > running_since && t < e.t) CHECK(d != "held=false");
          running_since = -1;
        }
      }
      CHECK(running_since < 0);
    }
    THEN("c is released when x is done, then ends, and never starts again") {
      CHECK(r.times("c", "released") == std::vector<double>{7.0});
      CHECK(r.index_of("x", "end") < r.index_of("c", "released"));
      CHECK(r.index_of("c", "released") < r.index_of("c", "end"));
      CHECK(r.count("c", "start") == 1);
      CHECK(r.count("c", "end") == 1);
      CHECK(r.first("WHILE@0", "done") == Approx(7.0));
    }
  }
}

SCENARIO("a behavior that keeps failing is retried, then its OR sibling runs and the task completes",
         "[run][semantics][faults]") {
  temp_dir dir;
  GIVEN("s THEN (f OR g), f failing every time (failure_rate 1.0, max_retries 1) and cheaper than g") {
    auto r = run(scenario_from(dir, R"Y(scenario: retry_then_sibling
task:
  task: retry
  tree: "s THEN (f OR g)"
  behaviors:
    s: {duration: 1}
    f: {duration: 1, failure_rate: 1.0, max_retries: 1}
    g: {duration: 2}
robots: [{id: r1}]
)Y"));
    INFO(r.dump());
    THEN("f runs twice (one retry), fails for good, and g runs and ends: the task is done") {
      CHECK(r.report.result == ts::outcome::done);
      CHECK(r.times("f", "start") == std::vector<double>{1.0, 2.0});
      CHECK(r.times("f", "fail") == std::vector<double>{2.0, 3.0});
      CHECK(r.times("f", "failed") == std::vector<double>{3.0});
      CHECK(r.count("f", "end") == 0);
      CHECK(r.times("g", "start") == std::vector<double>{3.0});
      CHECK(r.index_of("f", "failed") < r.index_of("g", "start"));
      CHECK(r.times("g", "end") == std::vector<double>{5.0});
      CHECK(r.report.robots.at(0).behaviors == std::vector<std::string>{"s", "g"});
      CHECK(r.report.makespan == Approx(5.0));
    }
  }
}

SCENARIO("a failed THEN child fails the task, and the reason names the path of failed nodes",
         "[run][semantics][faults]") {
  temp_dir dir;
  GIVEN("a THEN (f THEN b), goals named top and inner, f always failing with max_retries 1") {
    auto r = run(scenario_from(dir, R"Y(scenario: then_fails
task:
  task: then_fails
  tree: "a THEN (f THEN b)"
  goals: {"0": top, "0.1": inner}
  behaviors:
    f: {duration: 1, failure_rate: 1.0, max_retries: 1}
robots: [{id: r1}]
)Y"));
    INFO(r.dump());
    THEN("the outcome is failed, b never starts, and the reason names top > inner > f by name and id") {
      CHECK(r.report.result == ts::outcome::failed);
      CHECK(r.count("f", "failed") == 1);
      CHECK(r.count("b", "start") == 0);
      CHECK(r.count("inner", "failed") == 1);
      CHECK(r.count("top", "failed") == 1);
      CHECK_THAT(r.report.reason, Catch::Contains("top") && Catch::Contains("inner") &&
                                      Catch::Contains("f") && Catch::Contains("0.1.0") &&
                                      Catch::Contains("0.1"));
      CHECK(r.report.reason.find("top") < r.report.reason.find("inner"));
      CHECK(r.report.reason.find("inner") < r.report.reason.find("0.1.0"));
      CHECK(r.report.makespan == Approx(3.0));
    }
  }
}

SCENARIO("a precondition that never holds ends the run as stalled, naming the behavior and the predicate",
         "[run][semantics][stall]") {
  temp_dir dir;
  GIVEN("a THEN b where b waits for a predicate nothing ever sets") {
    auto r = run(scenario_from(dir, R"Y(scenario: stalls
task:
  task: stalls
  tree: "a THEN b"
  behaviors:
    b: {duration: 1, preconditions: [door_open]}
robots: [{id: r1}]
world: {predicates: {door_open: false}}
)Y"));
    INFO(r.dump());
    THEN("a runs, b never starts, the outcome is stalled and the reason says b waits for door_open") {
      CHECK(r.report.result == ts::outcome::stalled);
      CHECK(r.count("a", "end") == 1);
      CHECK(r.count("b", "start") == 0);
      CHECK_THAT(r.report.reason, Catch::Contains("b (0.1)") && Catch::Contains("door_open") &&
                                      Catch::Contains("precondition"));
      CHECK(r.report.makespan == Approx(1.0));
    }
  }
}

SCENARIO("the paper's Figure 1 task completes on one robot", "[run][semantics][paper]") {
  auto r = run_file(config("paper_figure1.yaml"));
  INFO(r.dump());
  THEN("it is done: a, d, e, f and g run once, one of b or c, and f runs while g is maintained") {
    CHECK(r.report.result == ts::outcome::done);
    CHECK(r.report.duplicates == 0);
    for (const char* b : {"a", "d", "e", "f", "g"}) CHECK(r.count(b, "start") == 1);
    for (const char* b : {"a", "d", "e", "f"}) CHECK(r.count(b, "end") == 1);
    CHECK(r.count("b", "end") + r.count("c", "end") == 1);
    CHECK(r.count("b", "start") + r.count("c", "start") == 1);
    CHECK(r.index_of("g", "achieved") < r.index_of("f", "start"));
    CHECK(r.index_of("f", "end") < r.index_of("g", "released"));
    CHECK(r.first("figure1", "done").has_value());
    check_then_order(r);
  }
}

SCENARIO("makespan: a simple THEN chain takes the sum of its durations; tea-and-sandwich on one robot 15",
         "[run][semantics][makespan]") {
  temp_dir dir;
  GIVEN("a THEN b THEN c with durations 2, 3.5 and 4") {
    auto r = run(scenario_from(dir, R"Y(scenario: chain
task:
  task: chain
  tree: "a THEN b THEN c"
  behaviors:
    a: {duration: 2}
    b: {duration: 3.5}
    c: {duration: 4}
robots: [{id: r1}]
)Y"));
    INFO(r.dump());
    THEN("the makespan is 9.5 and the steps follow back to back") {
      CHECK(r.report.result == ts::outcome::done);
      CHECK(r.report.makespan == Approx(9.5));
      CHECK(r.times("b", "start") == std::vector<double>{2.0});
      CHECK(r.times("c", "start") == std::vector<double>{5.5});
      CHECK(r.report.lower_bound == Approx(9.5));
      CHECK(r.report.efficiency == Approx(1.0));
    }
  }
  GIVEN("configs/tea_and_sandwich_1robot.yaml") {
    auto r = run_file(config("tea_and_sandwich_1robot.yaml"));
    INFO(r.dump());
    THEN("the makespan is 15 (lettuce, the cheaper filling), busy 15 s, efficiency 1") {
      CHECK(r.report.result == ts::outcome::done);
      CHECK(r.report.makespan == Approx(15.0));
      CHECK(r.report.robots.at(0).busy == Approx(15.0));
      CHECK(r.report.efficiency == Approx(1.0));
      CHECK(r.count("lettuce", "end") == 1);
      CHECK(r.count("meat", "start") == 0);
    }
  }
}

// §2 "Between steps": a shared goal stays ACTIVE here from its first start to its end while its
// robot goes on inside it; the AND's boost therefore keeps a robot on the child it works on.
namespace {
const char* between_task = R"Y(scenario: between_steps
task:
  task: between_steps
  tree: "((a THEN b) THEN (c THEN d)) AND ((e THEN f) THEN g)"
  defaults: {duration: 1}
  behaviors: {a: {}, b: {}, c: {}, d: {}, e: {}, f: {}, g: {}}
robots: [{id: r1}]
)Y";

/// A run of `s` at speed 200 on `clock`, which must end done (its trace in the message).
run_result run_done_at(const tt::scenario_spec& s, tt::clock_kind clock) {
  ts::run_options o;
  o.clock = clock;
  o.speed = 200;
  auto r = run(s, o);
  INFO((clock == tt::clock_kind::real_clock ? "real clock\n" : "virtual clock\n") << r.dump());
  REQUIRE(r.report.result == ts::outcome::done);
  return r;
}

/// Goal events ("active", "inactive", "done") of robot `robot` for node `i`, in trace order.
std::vector<std::string> goal_events(const run_result& r, tt::node_index i, int robot = 0) {
  std::vector<std::string> out;
  for (const auto& e : r.report.trace)
    if (e.node == i && e.robot == robot &&
        (e.event == "active" || e.event == "inactive" || e.event == "done"))
      out.push_back(e.event);
  return out;
}
}  // namespace

SCENARIO("between its steps a shared goal stays active here, and its robot keeps to it",
         "[run][semantics][between]") {
  temp_dir dir;
  auto s = scenario_from(dir, between_task);
  for (auto clock : {tt::clock_kind::virtual_clock, tt::clock_kind::real_clock}) {
    auto r = run_done_at(s, clock);
    INFO((clock == tt::clock_kind::real_clock ? "real clock\n" : "virtual clock\n") << r.dump());
    THEN("every goal goes active once and then done, with no inactive between its steps") {
      for (size_t i = 0; i < r.tree.size(); ++i) {
        if (r.tree.at(static_cast<tt::node_index>(i)).is_leaf()) continue;
        INFO("goal " << r.tree.at(static_cast<tt::node_index>(i)).id);
        CHECK(goal_events(r, static_cast<tt::node_index>(i)) == std::vector<std::string>{"active", "done"});
      }
    }
    THEN("the robot finishes the AND's child it began before it turns to the other") {
      auto a = r.index_of("a", "start"), e = r.index_of("e", "start");
      REQUIRE(a >= 0);
      REQUIRE(e >= 0);
      const char* first = a < e ? "d" : "g";   // the last step of the child begun first
      const char* second = a < e ? "e" : "a";  // the first step of the other
      CHECK(r.index_of(first, "end") < r.index_of(second, "start"));
    }
  }
}

SCENARIO("a robot that leaves a goal unfinished for its sibling keeps their parent active (both clocks)",
         "[run][semantics][between]") {
  // tea_and_sandwich_1robot: after the cup the robot turns to the sandwich, leaving make_tea
  // unfinished; serve (their AND) is shared by both steps and stays ACTIVE (§2 "Between
  // steps"). The let-go of make_tea and the start under make_sandwich reach serve by two paths;
  // with the real clock the order varies from run to run, so it runs several times.
  auto s = load_file(config("tea_and_sandwich_1robot.yaml"));
  for (auto clock : {tt::clock_kind::virtual_clock, tt::clock_kind::real_clock})
    for (int rep = 0; rep < (clock == tt::clock_kind::real_clock ? 5 : 1); ++rep) {
      auto r = run_done_at(s, clock);
      INFO((clock == tt::clock_kind::real_clock ? "real clock\n" : "virtual clock\n") << r.dump());
      CHECK(goal_events(r, r.tree.find("0")) == std::vector<std::string>{"active", "done"});
      // make_tea is left and taken up again: it does go inactive in between.
      CHECK(goal_events(r, r.tree.find("0.0")) ==
            std::vector<std::string>{"active", "inactive", "active", "done"});
    }
}
