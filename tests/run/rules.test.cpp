// A scenario's `rules:` (docs/semantics.md §3) take effect in a run in one process: the same
// scenario with other parameters gives another trace, as the rule says it should.

#include <catch2/catch.hpp>

#include "run_support.hpp"

using namespace teamtree::testing::run;
using teamtree::testing::temp_dir;

namespace {

// x WHILE c; the world drops c's condition at t=3, 2 s into x's 5 s.
std::string while_scenario(const std::string& rules) {
  return R"Y(scenario: while_rules
task:
  task: while_rules
  tree: "x WHILE c"
  behaviors:
    x: {duration: 5, resources: [hand]}
    c: {kind: maintain, condition: held, duration: 1, resources: [base]}
robots: [{id: r1}]
world: {predicates: {held: false}}
events: [{at: 3, set: {held: false}}]
)Y" + rules;
}

// A THEN of four steps on one robot.
std::string then_scenario(const std::string& rules) {
  return R"Y(scenario: then_rules
task: {task: then_rules, tree: "a THEN b THEN c THEN d"}
robots: [{id: r1}]
)Y" + rules;
}

}  // namespace

SCENARIO("rules/with d = 0 losing c aborts x instead of suspending it", "[run][rules][while]") {
  temp_dir dir;
  GIVEN("x WHILE c whose condition the world drops 2 s into x") {
    WHEN("the rules are the defaults (d = 0.5)") {
      auto r = run(scenario_from(dir, while_scenario("")));
      INFO(r.dump());
      THEN("x is suspended at 3, resumes at 4 with its progress and ends at 7") {
        CHECK(r.times("x", "suspend") == std::vector<double>{3.0});
        CHECK(r.count("x", "abort") == 0);
        CHECK(r.times("x", "end") == std::vector<double>{7.0});
        CHECK(r.report.makespan == Approx(7.0));
      }
    }
    WHEN("the scenario says rules: {d: 0}") {
      auto r = run(scenario_from(dir, while_scenario("rules: {d: 0}\n")));
      INFO(r.dump());
      THEN("x gets level 0 at 3: it is aborted, losing its progress, starts again at 4 and ends at 9") {
        CHECK(r.report.result == ts::outcome::done);
        CHECK(r.count("x", "suspend") == 0);
        CHECK(r.times("x", "abort") == std::vector<double>{3.0});
        CHECK(r.times("x", "start") == std::vector<double>{1.0, 4.0});
        CHECK(r.times("x", "end") == std::vector<double>{9.0});
        CHECK(r.report.makespan == Approx(9.0));
      }
    }
  }
}

SCENARIO("rules/lookahead 0 sends later THEN steps nothing, and changes no event", "[run][rules][then]") {
  temp_dir dir;
  GIVEN("a THEN of four steps on one robot") {
    auto ahead = run(scenario_from(dir, then_scenario("rules: {lookahead: 2}\n"), "ahead.yaml"));
    auto normal = run(scenario_from(dir, then_scenario(""), "normal.yaml"));
    auto blind = run(scenario_from(dir, then_scenario("rules: {lookahead: 0}\n"), "blind.yaml"));
    THEN("the same trace, with fewer activation messages the shorter the horizon") {
      CHECK(blind.jsonl() == normal.jsonl());
      CHECK(ahead.jsonl() == normal.jsonl());
      CHECK(blind.report.messages_local < normal.report.messages_local);
      CHECK(normal.report.messages_local < ahead.report.messages_local);
    }
  }
}
