// Joint behaviors (docs/semantics.md §4, §5, §8): progress only while at least min_agents robots are
// engaged, never more than max_agents engaged (the lowest-ranked withdraw), a stall that names
// the behavior when the team has too few able robots, and the four-robot carry_and_pour.

#include <catch2/catch.hpp>

#include "team_support.hpp"

using namespace teamtree::testing::team;
using teamtree::testing::temp_dir;

namespace {

// r2 prefers a (suitability 5), so r1 starts the joint carry alone at t=0 and r2 joins at t=3.
const char* late_join_yaml = R"Y(scenario: joint_late_join
task:
  task: joint_late_join
  tree: "a AND carry"
  behaviors:
    a: {duration: 3}
    carry: {duration: 4, collaboration: joint, min_agents: 2, max_agents: 2}
robots:
  - {id: r1}
  - {id: r2, suitability: {a: 5}}
)Y";

// carry (min 2, max 3) becomes possible at t=1 for every robot at once.
const char* joint_late_start_yaml = R"Y(scenario: joint_late_start
task:
  task: joint_late_start
  tree: "carry THEN place"
  behaviors:
    carry: {duration: 3, collaboration: joint, min_agents: 2, max_agents: 3, preconditions: [go]}
    place: {duration: 1}
robots: [{id: r1}, {id: r2}, {id: r3}, {id: r4}]
world: {predicates: {go: false}}
events: [{at: 1, set: {go: true}}]
)Y";

}  // namespace

SCENARIO("a joint behavior with min_agents 2 makes progress only while two robots are engaged",
         "[team][joint]") {
  temp_dir dir;
  GIVEN("a AND carry(joint, 2..2, 4 s), r1 free for carry at t=0, r2 busy with a (3 s) until t=3") {
    auto spec = scenario_from(dir, late_join_yaml);
    for (auto clock : {virtual_clock, real_clock}) {
      WHEN("it runs with the " << clock_name(clock) << " clock") {
        auto r = run(spec, options(clock, 0, 2, 1, 20));
        THEN("carry ends no earlier than the second robot's start + 4 s: no progress while r1 was alone") {
          INFO(dump_brief(r));
          REQUIRE(r.report.result == ts::outcome::done);
          auto runs = runs_of(r, "carry");
          std::set<int> robots;
          for (const auto& lr : runs) robots.insert(lr.robot);
          REQUIRE(robots.size() == 2);
          double second_start = 0;
          for (int rb : robots) {
            double first = 1e9;
            for (const auto& lr : runs)
              if (lr.robot == rb) first = std::min(first, lr.from);
            second_start = std::max(second_start, first);
          }
          auto end = r.first("carry", "end");
          REQUIRE(end.has_value());
          // With the real clock a robot learns of its teammates' engagement a few milliseconds
          // late (claims travel as messages); at speed 20, 0.1 world s is 5 ms of wall time.
          double slack = clock == virtual_clock ? 0.0 : 0.1;
          CHECK(*end >= second_start + 4.0 - slack);
          // r1 waited alone, then went on when r2 joined.
          CHECK(r.count("carry", "wait") >= 1);
          CHECK(r.count("carry", "join") >= 1);
          CHECK(r.report.duplicates == 0);
          if (clock == virtual_clock) {
            CHECK(r.first("carry", "start") == Approx(0.0));
            CHECK(second_start == Approx(3.0));
            CHECK(*end == Approx(7.0));
            CHECK(r.report.makespan == Approx(7.0));
          }
        }
      }
    }
  }
}

SCENARIO("a team with fewer able robots than min_agents stalls and names the joint behavior",
         "[team][joint][stall]") {
  temp_dir dir;
  GIVEN("carry_and_pour_4robots run with one robot (carry_table needs 2)") {
    auto spec = load_file(config("carry_and_pour_4robots.yaml"));
    for (auto clock : {virtual_clock, real_clock}) {
      WHEN("it runs with the " << clock_name(clock) << " clock") {
        auto o = options(clock, 1, 2, 1, 20);
        o.stall_timeout_s = 0.3;
        auto r = run(spec, o);
        THEN("the run is stalled, the reason names carry_table and says it is short of agents, nothing ran") {
          INFO(dump_brief(r));
          CHECK(r.report.result == ts::outcome::stalled);
          CHECK_THAT(r.report.reason, Catch::Contains("carry_table") && Catch::Contains("short of agents"));
          CHECK(r.count("carry_table", "end") == 0);
          CHECK(r.count("place_cups", "start") == 0);
        }
      }
    }
  }
  GIVEN("three robots of which only one has the capability a joint lift (2 agents) needs") {
    auto r = run(scenario_from(dir, R"Y(scenario: joint_cap
task:
  task: joint_cap
  tree: "prep THEN lift"
  behaviors:
    prep: {duration: 1}
    lift: {duration: 3, collaboration: joint, min_agents: 2, max_agents: 2, capabilities: [strong]}
robots:
  - {id: r1, capabilities: [strong]}
  - {id: r2}
  - {id: r3}
)Y"));
    THEN("prep is done, then the run stalls naming lift as short of agents; lift never starts") {
      INFO(dump_brief(r));
      CHECK(r.count("prep", "end") == 1);
      CHECK(r.report.result == ts::outcome::stalled);
      CHECK_THAT(r.report.reason, Catch::Contains("lift") && Catch::Contains("short of agents"));
      CHECK(r.count("lift", "start") == 0);
    }
  }
}

SCENARIO("no more than max_agents robots are ever engaged in a joint behavior (virtual clock)",
         "[team][joint][max]") {
  temp_dir dir;
  GIVEN("carry_and_pour (carry_table joint 2..3)") {
    auto spec = load_file(config("carry_and_pour_4robots.yaml"));
    for (int robots : {4, 10, 30}) {
      WHEN(robots << " robots run it") {
        auto r = run(spec, options(virtual_clock, robots));
        THEN("at most 3 and at least 2 robots run carry_table at once, and it is done once") {
          INFO(dump_brief(r));
          CHECK(r.report.result == ts::outcome::done);
          CHECK(peak_engaged(r, "carry_table") <= 3);
          CHECK(peak_engaged(r, "carry_table") >= 2);
          CHECK(engaged_at_completion(r, "carry_table").size() <= 3);
          CHECK(r.report.duplicates == 0);
        }
      }
    }
  }
  GIVEN("a joint carry (2..3) that becomes possible at t=1 for every robot at once") {
    auto spec = scenario_from(dir, joint_late_start_yaml);
    for (int robots : {4, 10, 30}) {
      WHEN(robots << " robots run it") {
        auto r = run(spec, options(virtual_clock, robots));
        THEN("at most 3 robots run carry at any time, and it ends 3 s after t=1") {
          INFO(dump_brief(r));
          CHECK(r.report.result == ts::outcome::done);
          CHECK(peak_engaged(r, "carry") <= 3);
          CHECK(r.first("carry", "start") == Approx(1.0));
          CHECK(r.first("carry", "end") == Approx(4.0));
          CHECK(r.report.makespan == Approx(5.0));
        }
      }
    }
  }
}

SCENARIO("with the real clock, robots over max_agents withdraw: at most max_agents finish a joint behavior",
         "[team][joint][max][real]") {
  temp_dir dir;
  GIVEN("a joint carry (2..3) that becomes possible at t=1 for every robot at once") {
    auto spec = scenario_from(dir, joint_late_start_yaml);
    for (int robots : {4, 10, 30}) {
      WHEN(robots << " robots run it with the real clock") {
        auto r = run(spec, options(real_clock, robots, 2, 1, 20));
        THEN("at most 3 robots are engaged when it completes; every other start withdrew") {
          INFO(dump_brief(r));
          CHECK(r.report.result == ts::outcome::done);
          auto engaged = engaged_at_completion(r, "carry");
          CHECK(engaged.size() <= 3);
          CHECK(engaged.size() >= 2);
          for (const auto& lr : runs_of(r, "carry")) {
            if (engaged.count(lr.robot)) continue;
            INFO("robot #" << lr.robot << " closed by " << lr.closed_by << " (" << lr.detail << ")");
            CHECK(lr.closed_by == "abort");
            CHECK_THAT(lr.detail, Catch::Contains("withdraws"));
          }
          CHECK(r.report.duplicates == 0);
        }
      }
    }
  }
}

SCENARIO("with the real clock, carry_and_pour_4robots has at most max_agents robots carrying the table",
         "[team][joint][max][real][bug]") {
  // carry_table (max_agents 3) is eligible for all four robots at t=0. Observed: all four start
  // it, none withdraws, all four carry it to the end (no abort, conflicts 0). When the same
  // joint behavior becomes eligible at t=1 (the scenario above) the fourth robot withdraws.
  // The claims of the first instant are lost (see the exclusive [bug] case).
  GIVEN("configs/carry_and_pour_4robots.yaml") {
    auto spec = load_file(config("carry_and_pour_4robots.yaml"));
    WHEN("it runs with the real clock") {
      auto r = run(spec, options(real_clock, 0, 2, 1, 20));
      THEN("it is done and at most 3 robots were engaged in carry_table when it completed") {
        INFO(dump_brief(r));
        CHECK(r.report.result == ts::outcome::done);
        CHECK(engaged_at_completion(r, "carry_table").size() <= 3);
      }
    }
  }
}

SCENARIO("four robots complete carry_and_pour: the joint carry, then the cups, then pouring while holding",
         "[team][joint][carry_and_pour]") {
  GIVEN("configs/carry_and_pour_4robots.yaml (virtual clock)") {
    auto r = run_file(config("carry_and_pour_4robots.yaml"));
    INFO(dump_brief(r));
    THEN(
        "it is done in 12 s; carry_table by 2–3 robots from t=0; place_cups after it; pour while hold_cup "
        "held") {
      REQUIRE(r.report.result == ts::outcome::done);
      CHECK(r.report.makespan == Approx(12.0));
      CHECK(r.report.duplicates == 0);
      auto carriers = runs_of(r, "carry_table");
      CHECK(carriers.size() >= 2);
      CHECK(carriers.size() <= 3);
      for (const auto& lr : carriers) CHECK(lr.from == Approx(0.0));
      CHECK(r.first("carry_table", "end") == Approx(6.0));
      REQUIRE(r.first("place_cups", "start").has_value());
      CHECK(*r.first("place_cups", "start") >= 6.0);
      CHECK(r.count("place_cups", "end") == 1);
      REQUIRE(r.first("pour", "start").has_value());
      REQUIRE(r.first("hold_cup", "achieved").has_value());
      CHECK(*r.first("pour", "start") >= *r.first("hold_cup", "achieved"));
      CHECK(r.count("pour", "end") == 1);
      CHECK(r.count("hold_cup", "released") == 1);
      CHECK(check_then_order_team(r) > 0);
    }
  }
}
