// Heterogeneous teams (docs/semantics.md §1, §5): a robot never runs a behavior whose capabilities it
// lacks, suitability by distance sends each behavior to the nearer robot, and the human/robot
// tea table is done with the human pouring (only the human can).

#include <catch2/catch.hpp>

#include "team_support.hpp"

using namespace teamtree::testing::team;
using teamtree::testing::temp_dir;

namespace {

// x's object is next to the robot at [10, 0], y's next to the robot at [0, 0]. In the tree x
// comes first, so robot-id or node-id order alone would give x to the first robot. `gated`:
// both become possible at t=1 (a world event), after the team has started up (with the real
// clock, decisions of the very first instant hit the startup bug of exclusive.test.cpp).
std::string nearer_yaml(bool swap_ids, bool gated = false) {
  std::string near_left = swap_ids ? "r2" : "r1", near_right = swap_ids ? "r1" : "r2";
  std::string pre = gated ? ", preconditions: [open]" : "";
  return "scenario: nearer\n"
         "task:\n"
         "  task: nearer\n"
         "  tree: \"x AND y\"\n"
         "  behaviors:\n"
         "    x: {duration: 2, object: right_shelf" +
         pre +
         "}\n"
         "    y: {duration: 2, object: left_shelf" +
         pre +
         "}\n"
         "robots:\n"
         "  - {id: " +
         near_left +
         ", position: [0, 0]}\n"
         "  - {id: " +
         near_right +
         ", position: [10, 0]}\n"
         "world:\n"
         "  objects: {left_shelf: [1, 0], right_shelf: [9, 0]}\n" +
         (gated ? "  predicates: {open: false}\nevents: [{at: 1, set: {open: true}}]\n" : "");
}

// Two arms, each next to one aisle; both picks become possible together when the survey
// (which waits for the lights, switched on at t=1) is done.
const char* two_arms_yaml = R"Y(scenario: two_arms
task:
  task: two_arms
  tree: "survey THEN (pick_a AND pick_b)"
  behaviors:
    survey: {duration: 1, capabilities: [camera], preconditions: [lights_on]}
    pick_a: {duration: 4, capabilities: [arm], object: aisle_a}
    pick_b: {duration: 4, capabilities: [arm], object: aisle_b}
robots:
  - {id: drone, capabilities: [camera], position: [0, 0]}
  - {id: arm1, capabilities: [arm], position: [1, 5]}
  - {id: arm2, capabilities: [arm], position: [9, 5]}
world:
  predicates: {lights_on: false}
  objects: {aisle_a: [0, 5], aisle_b: [10, 5]}
events: [{at: 1, set: {lights_on: true}}]
)Y";

}  // namespace

SCENARIO("peers that lack a capability never run the behavior (warehouse_mixed_team)",
         "[team][hetero][capabilities]") {
  GIVEN("the warehouse: a drone with a camera, two arms, a forklift") {
    auto spec = load_file(config("warehouse_mixed_team.yaml"));
    for (auto clock : {virtual_clock, real_clock}) {
      WHEN("it runs with the " << clock_name(clock) << " clock") {
        auto r = run(spec, options(clock, 0, 2, 1, 50));
        THEN("it is done and every behavior ran only on robots with its capabilities") {
          INFO(dump_brief(r));
          CHECK(r.report.result == ts::outcome::done);
          CHECK(capability_violations(r).empty());
          CHECK(starters(r, "scan_a") == std::set<std::string>{"drone"});
          CHECK(starters(r, "scan_b") == std::set<std::string>{"drone"});
          CHECK(starters(r, "lift_pallet") == std::set<std::string>{"forklift"});
          for (const char* pick : {"pick_a", "pick_b"}) {
            INFO(pick);
            CHECK(r.count(pick, "end") == 1);
            for (const auto& who : starters(r, pick)) CHECK((who == "arm1" || who == "arm2"));
          }
          CHECK(r.report.duplicates == 0);
          // The robots that cannot run a behavior still learn that it is done.
          CHECK(r.count("lift_pallet", "done") == 3);
        }
      }
    }
  }
  GIVEN("the tea table: only the human can pour and arrange flowers") {
    auto r = run_file(config("tea_table.yaml"));
    THEN("no robot started a behavior it lacks a capability for") {
      INFO(dump_brief(r));
      CHECK(capability_violations(r).empty());
    }
  }
}

SCENARIO("suitability sends each behavior to the nearer robot", "[team][hetero][suitability]") {
  temp_dir dir;
  for (bool swap : {false, true}) {
    GIVEN(std::string("x AND y, x's object near the robot at [10,0], y's near the robot at [0,0]") +
          (swap ? " (r2 is at [0,0])" : " (r1 is at [0,0])")) {
      auto spec = scenario_from(dir, nearer_yaml(swap));
      const std::string left = swap ? "r2" : "r1", right = swap ? "r1" : "r2";
      WHEN("it runs with the virtual clock") {
        auto r = run(spec);
        THEN("x runs on the robot at [10,0] and y on the robot at [0,0], in parallel, each once") {
          INFO(dump_brief(r));
          CHECK(r.report.result == ts::outcome::done);
          CHECK(starters(r, "x") == std::set<std::string>{right});
          CHECK(starters(r, "y") == std::set<std::string>{left});
          CHECK(r.report.makespan == Approx(2.0));
        }
      }
      WHEN("both become possible at t=1 and it runs with the real clock") {
        auto r = run(scenario_from(dir, nearer_yaml(swap, true)), options(real_clock, 0, 2, 1, 50));
        THEN("x is completed by the robot at [10,0] and y by the robot at [0,0]") {
          INFO(dump_brief(r));
          CHECK(r.report.result == ts::outcome::done);
          CHECK(finishers(r, "x") == std::set<std::string>{right});
          CHECK(finishers(r, "y") == std::set<std::string>{left});
          CHECK(r.report.duplicates == 0);
        }
      }
    }
  }
  GIVEN("the warehouse: arm1 stands by aisle a, arm2 by aisle b") {
    auto r = run_file(config("warehouse_mixed_team.yaml"));
    THEN("pick_a goes to arm1 and pick_b to arm2 (virtual clock)") {
      INFO(dump_brief(r));
      CHECK(starters(r, "pick_a") == std::set<std::string>{"arm1"});
      CHECK(starters(r, "pick_b") == std::set<std::string>{"arm2"});
    }
  }
}

SCENARIO("with the real clock each pick goes to the nearer arm", "[team][hetero][suitability][real][bug]") {
  // pick_a and pick_b become enabled together when the survey is done (the AND under the
  // THEN is activated as a whole). arm1 is 1 m from aisle a and 9 m from aisle b, arm2 the
  // other way round, so each arm's best leaf is its own pick (score 1/2 against 1/10), as the
  // virtual clock shows (warehouse_mixed_team above). Observed with the real clock (speed 50):
  // in about 40% of the runs arm1 runs pick_b and arm2 pick_a (the same happens in
  // configs/warehouse_mixed_team.yaml). A robot decides on the first leaf report of the burst,
  // before the activation of the better sibling has reached it, and never reconsiders: the
  // two arms run different leaves, so no conflict rule applies.
  temp_dir dir;
  GIVEN("survey THEN (pick_a AND pick_b), arm1 by aisle a, arm2 by aisle b") {
    auto spec = scenario_from(dir, two_arms_yaml);
    WHEN("it runs with the virtual clock") {
      auto r = run(spec);
      THEN("pick_a goes to arm1 and pick_b to arm2") {
        INFO(dump_brief(r));
        CHECK(starters(r, "pick_a") == std::set<std::string>{"arm1"});
        CHECK(starters(r, "pick_b") == std::set<std::string>{"arm2"});
      }
    }
    WHEN("it runs 10 times with the real clock") {
      int wrong = 0;
      std::string last_wrong;
      for (int i = 0; i < 10; ++i) {
        auto r = run(spec, options(real_clock, 0, 1 + i % 2, 1, 50));
        REQUIRE(r.report.result == ts::outcome::done);
        if (starters(r, "pick_a") != std::set<std::string>{"arm1"} ||
            starters(r, "pick_b") != std::set<std::string>{"arm2"}) {
          ++wrong;
          last_wrong = dump_brief(r);
        }
      }
      THEN("every run has pick_a run by arm1 and pick_b by arm2") {
        INFO(wrong << " of 10 runs misrouted; the last one:\n" << last_wrong);
        CHECK(wrong == 0);
      }
    }
  }
}

SCENARIO("the human and the robot set the tea table and the human pours", "[team][hetero][tea_table]") {
  GIVEN("configs/tea_table.yaml: the human (carry, arrange, pour; speed 0.8) and the robot (carry)") {
    for (auto clock : {virtual_clock, real_clock}) {
      WHEN("it runs with the " << clock_name(clock) << " clock") {
        auto r = run(load_file(config("tea_table.yaml")), options(clock, 0, 2, 1, 50));
        THEN("it is done, the human pours, the robot never starts pour or flowers, both worked") {
          INFO(dump_brief(r));
          REQUIRE(r.report.result == ts::outcome::done);
          CHECK(finishers(r, "pour") == std::set<std::string>{"human"});
          CHECK(starters(r, "pour") == std::set<std::string>{"human"});
          CHECK(starters(r, "flowers").count("robot") == 0);
          CHECK(r.count("flowers", "end") + r.count("napkins", "end") == 1);
          CHECK(r.count("lay_cloth", "end") == 1);
          CHECK(r.count("fetch_cups", "end") == 1);
          CHECK(r.count("fetch_teapot", "end") == 1);
          for (const auto& rb : r.report.robots) {
            INFO(rb.id);
            CHECK_FALSE(rb.behaviors.empty());
          }
          // pour is the last step: it starts after everything it follows is done.
          CHECK(check_then_order_team(r) > 0);
          CHECK(r.report.duplicates == 0);
          if (clock == virtual_clock) {
            // The human works at 0.8: pour (2 s) takes 2.5 s.
            REQUIRE(r.first("pour", "start").has_value());
            CHECK(*r.first("pour", "end") - *r.first("pour", "start") == Approx(2.5));
          }
        }
      }
    }
  }
}
