// A team in one process splits the work (docs/semantics.md §3, §4, §5): AND children run in parallel
// on different robots, THEN steps never start early on any robot, an OR completes one
// alternative only however many robots race for it, and several roots are all done with the
// robots spread over them.

#include <catch2/catch.hpp>

#include "team_support.hpp"

using namespace teamtree::testing::team;
using teamtree::testing::temp_dir;

namespace {

/// Some instant at which two different robots were both running a leaf.
bool robots_overlap(const run_result& r) {
  auto runs = leaf_runs(r);
  for (size_t i = 0; i < runs.size(); ++i)
    for (size_t j = i + 1; j < runs.size(); ++j)
      if (runs[i].robot != runs[j].robot && runs[i].from < runs[j].to && runs[j].from < runs[i].to)
        return true;
  return false;
}

const char* then_team_yaml = R"Y(scenario: then_team
task:
  task: then_team
  tree: "a THEN (b AND c AND (d OR e)) THEN (f THEN g) THEN (h AND i AND j)"
  behaviors:
    a: {duration: 2}
    b: {duration: 1.5, failure_rate: 0.4, max_retries: 8}
    c: {duration: 1}
    d: {duration: 1, failure_rate: 0.5, max_retries: 1}
    e: {duration: 2}
    f: {duration: 0.5, failure_rate: 0.3, max_retries: 8}
    g: {duration: 1}
    h: {duration: 2, failure_rate: 0.3, max_retries: 8}
    i: {duration: 1}
    j: {duration: 1.5}
robots: [{id: r1}, {id: r2}, {id: r3}]
)Y";

const char* roots_yaml = R"Y(scenario: three_roots
task:
  task: three_roots
  tree:
    - "a THEN b"
    - "c THEN d THEN e"
    - "f"
  behaviors:
    a: {duration: 1}
    b: {duration: 1}
    c: {duration: 2}
    d: {duration: 2}
    e: {duration: 2}
    f: {duration: 1}
robots: [{id: r1}, {id: r2}, {id: r3}]
)Y";

}  // namespace

SCENARIO("two robots do the AND children of tea-and-sandwich in parallel, faster than one robot",
         "[team][split][and]") {
  GIVEN("tea_and_sandwich with one robot and with two robots (virtual clock)") {
    auto one = run_file(config("tea_and_sandwich_1robot.yaml"));
    auto two = run_file(config("tea_and_sandwich_2robots.yaml"));
    INFO("one robot:\n" << dump_brief(one) << "two robots:\n" << dump_brief(two));
    THEN("both are done; the team's makespan is under 15 s and under the single robot's") {
      REQUIRE(one.report.result == ts::outcome::done);
      REQUIRE(two.report.result == ts::outcome::done);
      CHECK(one.report.makespan == Approx(15.0));
      CHECK(two.report.makespan < 15.0);
      CHECK(two.report.makespan < one.report.makespan);
      CHECK(two.report.makespan >= two.report.lower_bound);
      CHECK(two.report.duplicates == 0);
    }
    THEN("both robots ran something, at the same time, and every behavior ran once in the team") {
      REQUIRE(two.report.robots.size() == 2);
      CHECK_FALSE(two.report.robots[0].behaviors.empty());
      CHECK_FALSE(two.report.robots[1].behaviors.empty());
      CHECK(robots_overlap(two));
      for (const char* b : {"cup", "sugar", "tea", "left_bread", "right_bread"}) {
        INFO(b);
        CHECK(two.count(b, "end") == 1);
      }
      CHECK(two.count("meat", "end") + two.count("lettuce", "end") == 1);
      // One robot's busy time cannot exceed the makespan; together they did the work.
      double busy = two.report.robots[0].busy + two.report.robots[1].busy;
      CHECK(busy > two.report.makespan);
    }
  }
  GIVEN("a AND b of 3 s each and two identical robots") {
    auto r = run(tt::load_scenario_file(temp_dir().write("and.yaml", R"Y(scenario: and_two
task:
  task: and_two
  tree: "a AND b"
  behaviors:
    a: {duration: 3}
    b: {duration: 3}
robots: [{id: r1}, {id: r2}]
)Y")));
    INFO(dump_brief(r));
    THEN("each robot runs one child from t=0 and the makespan is 3 s, not 6 s") {
      CHECK(r.report.result == ts::outcome::done);
      CHECK(r.report.makespan == Approx(3.0));
      CHECK(r.report.robots.at(0).behaviors.size() == 1);
      CHECK(r.report.robots.at(1).behaviors.size() == 1);
      CHECK(r.first("a", "start") == Approx(0.0));
      CHECK(r.first("b", "start") == Approx(0.0));
    }
  }
}

SCENARIO("nobody in the team starts a later THEN step before the earlier step is done anywhere",
         "[team][split][then]") {
  temp_dir dir;
  GIVEN("a THEN chain of AND/OR steps with random failures, run by three robots") {
    auto spec = scenario_from(dir, then_team_yaml);
    for (std::uint64_t seed : {1, 2, 3, 4, 5}) {
      WHEN("it runs with the virtual clock and seed " << seed) {
        auto r = run(spec, options(virtual_clock, 0, 2, seed));
        THEN("it is done and every start on every robot follows the earlier steps' completion") {
          INFO(dump_brief(r));
          CHECK(r.report.result == ts::outcome::done);
          CHECK(r.report.duplicates == 0);
          CHECK(check_then_order_team(r) > 0);
        }
      }
    }
    WHEN("it runs with the real clock") {
      auto r = run(spec, options(real_clock, 0, 2, 1, 50));
      THEN("it is done and the THEN order holds across the team") {
        INFO(dump_brief(r));
        CHECK(r.report.result == ts::outcome::done);
        CHECK(check_then_order_team(r) > 0);
      }
    }
  }
  GIVEN("the tea-and-sandwich team and the warehouse team") {
    for (const char* file :
         {"tea_and_sandwich_2robots.yaml", "warehouse_mixed_team.yaml", "carry_and_pour_4robots.yaml"}) {
      WHEN(file << " runs") {
        auto r = run_file(config(file));
        THEN("no robot starts a THEN step early") {
          INFO(dump_brief(r));
          CHECK(r.report.result == ts::outcome::done);
          CHECK(check_then_order_team(r) > 0);
        }
      }
    }
  }
}

/// Exactly one of a and b has an `end`, the other none.
static bool one_alternative(const run_result& r) {
  auto ea = r.count("a", "end"), eb = r.count("b", "end");
  return (ea == 1 && eb == 0) || (ea == 0 && eb == 1);
}

SCENARIO("an OR raced by ten robots completes one alternative only", "[team][split][or]") {
  temp_dir dir;
  GIVEN("race_ten_robots: a OR b, ten idle robots able to run either") {
    auto spec = load_file(config("race_ten_robots.yaml"));
    for (int threads : {1, 2}) {
      WHEN("it runs with the virtual clock and " << threads << " thread(s)") {
        auto r = run(spec, options(virtual_clock, 0, threads, 7));
        THEN("exactly one of a and b has an end, the other none; one robot ran it, the others adopted it") {
          INFO(dump_brief(r));
          CHECK(r.report.result == ts::outcome::done);
          CHECK(one_alternative(r));
          CHECK(r.report.duplicates == 0);
          CHECK(r.count("a", "start") + r.count("b", "start") == 1);
          CHECK(r.count("a", "done") + r.count("b", "done") == 9);
          CHECK(r.report.conflicts == 0);
          CHECK(r.report.makespan == Approx(3.0));
        }
      }
    }
  }
  GIVEN("the same race, a and b made possible for all ten robots at t=1 by a world event") {
    auto spec = scenario_from(dir, R"Y(scenario: ten_robots_race_mid_run
task:
  task: race
  tree: "a OR b"
  behaviors:
    a: {duration: 3, preconditions: [go]}
    b: {duration: 3, preconditions: [go]}
robots: [{id: r1}, {id: r2}, {id: r3}, {id: r4}, {id: r5}, {id: r6}, {id: r7}, {id: r8}, {id: r9}, {id: r10}]
world: {predicates: {go: false}}
events: [{at: 1, set: {go: true}}]
)Y");
    for (int threads : {1, 2}) {
      WHEN("it runs with the real clock and " << threads << " thread(s)") {
        auto r = run(spec, options(real_clock, 0, threads, 7, 100));
        THEN("exactly one of a and b has an end, the other none") {
          INFO(dump_brief(r));
          CHECK(r.report.result == ts::outcome::done);
          CHECK(one_alternative(r));
          CHECK(r.report.duplicates == 0);
        }
      }
    }
  }
}

SCENARIO("race_ten_robots with the real clock completes one alternative, once",
         "[team][split][or][real][bug]") {
  // configs/race_ten_robots.yaml says "exactly one alternative runs to completion, once (no
  // duplicates), whatever the clock". Observed with the real clock (speed 100), 16 runs: with
  // 1 thread 7 of 8 runs complete the chosen alternative on 3–9 robots (duplicates 2–8,
  // conflicts 0: nobody hears the others' claims); with 2 threads 1 of 8 has a duplicate and
  // another completes both a (r7) and b (r9): r9 started b after r7 had claimed a and never
  // aborted, and ended b after its own OR copy was already done. With the race moved to t=1
  // (the scenario above) the same team resolves it; the claims of the first instant are lost.
  GIVEN("configs/race_ten_robots.yaml") {
    auto spec = load_file(config("race_ten_robots.yaml"));
    WHEN("it runs four times with the real clock (1, 1, 1 and 2 threads)") {
      int wrong = 0;
      std::string last_wrong;
      for (int threads : {1, 1, 1, 2}) {
        auto r = run(spec, options(real_clock, 0, threads, 7, 100));
        if (r.report.result != ts::outcome::done || !one_alternative(r) || r.report.duplicates != 0) {
          ++wrong;
          last_wrong = "threads " + std::to_string(threads) + ":\n" + dump_brief(r);
        }
      }
      THEN("every run has exactly one of a and b with one end, the other none, and no duplicate") {
        INFO(wrong << " of 4 runs wrong; the last one:\n" << last_wrong);
        CHECK(wrong == 0);
      }
    }
  }
}

SCENARIO("several roots (the tree a YAML list) are all done and the robots spread over them",
         "[team][split][roots]") {
  temp_dir dir;
  GIVEN("three roots: a THEN b, c THEN d THEN e, f; three robots") {
    auto spec = scenario_from(dir, roots_yaml);
    auto tree = tt::task_tree::build(spec.task);
    REQUIRE(tree.roots().size() == 3);
    WHEN("it runs with the virtual clock") {
      auto r = run(spec);
      THEN(
          "every root is done, every behavior ended once, all three robots start at t=0 on different roots") {
        INFO(dump_brief(r));
        CHECK(r.report.result == ts::outcome::done);
        for (auto root : tree.roots()) {
          INFO("root " << tree.at(root).id);
          CHECK(team_completion(r, root) >= 0);
        }
        for (const char* b : {"a", "b", "c", "d", "e", "f"}) {
          INFO(b);
          CHECK(r.count(b, "end") == 1);
        }
        std::set<int> robots_at_0;
        std::set<tt::node_index> roots_at_0;
        for (const auto& lr : leaf_runs(r))
          if (lr.from == 0.0) {
            robots_at_0.insert(lr.robot);
            tt::node_index top = lr.node;
            while (tree.at(top).parent >= 0) top = tree.at(top).parent;
            roots_at_0.insert(top);
          }
        CHECK(robots_at_0.size() == 3);
        CHECK(roots_at_0.size() == 3);
        for (const auto& rb : r.report.robots) {
          INFO(rb.id);
          CHECK_FALSE(rb.behaviors.empty());
        }
        CHECK(r.report.duplicates == 0);
        CHECK(check_then_order_team(r) > 0);
      }
    }
  }
}

SCENARIO("the makespan of a task with several roots is when the last root is done",
         "[team][split][roots][bug]") {
  // §8: makespan is the run's length. With several roots, the report took the first root
  // event "done" in the trace — here the adoption of the one-leaf root f at t=1 — so the
  // makespan said 1 s for a run that ended at 6 s, and the efficiency (lower bound 6 s /
  // makespan) came out as 6, outside 0..1.
  temp_dir dir;
  GIVEN("three roots whose last one (c THEN d THEN e) is done at t=6") {
    auto spec = scenario_from(dir, roots_yaml);
    auto r = run(spec);
    INFO(dump_brief(r));
    REQUIRE(r.report.result == ts::outcome::done);
    double last_done = 0;
    for (auto root : r.tree.roots()) {
      long k = team_completion(r, root);
      REQUIRE(k >= 0);
      last_done = std::max(last_done, r.report.trace[static_cast<size_t>(k)].t);
    }
    THEN("makespan is 6 s (the last root's completion) and efficiency is at most 1") {
      CHECK(last_done == Approx(6.0));
      CHECK(r.report.makespan == Approx(last_done));
      CHECK(r.report.efficiency <= 1.0);
    }
  }
  GIVEN("two goal roots: a THEN b (done at 2) and c THEN d THEN e (done at 6)") {
    auto spec = scenario_from(dir, R"Y(scenario: two_roots
task:
  task: two_roots
  tree: ["a THEN b", "c THEN d THEN e"]
  behaviors:
    a: {duration: 1}
    b: {duration: 1}
    c: {duration: 2}
    d: {duration: 2}
    e: {duration: 2}
robots: [{id: r1}, {id: r2}]
)Y");
    auto r = run(spec);
    INFO(dump_brief(r));
    THEN("makespan is 6 s, not the 2 s at which the first root was done") {
      REQUIRE(r.report.result == ts::outcome::done);
      CHECK(r.report.makespan == Approx(6.0));
      CHECK(r.report.efficiency <= 1.0);
    }
  }
}
