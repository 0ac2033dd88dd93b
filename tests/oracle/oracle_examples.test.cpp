// The oracle on hand-written scenarios whose answers were worked out by hand from
// docs/semantics.md (the reasoning is in the comments), so that a disagreement with the runtime
// can be blamed on the right side. Each case checks the oracle against the hand answer, then the
// runtime against the same answer.

#include <catch2/catch.hpp>

#include "compare.hpp"

namespace to = teamtree::oracle;
using namespace teamtree::oracle::testing;
using teamtree::testing::temp_dir;

namespace {

struct expected {
  std::string outcome;
  double makespan;
  std::vector<std::vector<std::string>> behaviors;  // per robot in robot order, sorted; empty: not checked
};

void check_both(const std::string& yaml, const expected& want) {
  temp_dir dir;
  auto s = load_yaml(dir, yaml);
  auto c = compare(s);
  INFO(report("example", yaml, c));
  CHECK(std::string(to::to_string(c.o.result)) == want.outcome);
  CHECK(c.o.makespan == Approx(want.makespan).margin(1e-9));
  if (!want.behaviors.empty()) {
    REQUIRE(c.o.robots.size() == want.behaviors.size());
    for (size_t i = 0; i < want.behaviors.size(); ++i) {
      auto got = c.o.robots[i].behaviors;
      std::sort(got.begin(), got.end());
      CHECK(got == want.behaviors[i]);
    }
  }
  // The runtime against the same answer.
  CHECK(c.rt.outcome == want.outcome);
  CHECK(c.rt.makespan == Approx(want.makespan).margin(1e-6));
  CHECK(c.rt.duplicates == 0);
  CHECK(c.behaviors_agree);
  CHECK(c.rounds_agree);
}

const char* figure1_task = R"Y(task:
  task: figure1
  tree: "a THEN ((b OR c) AND (d THEN e THEN (f WHILE g)))"
  behaviors:
    a: {duration: 2}
    b: {duration: 3}
    c: {duration: 1}
    d: {duration: 1}
    e: {duration: 2}
    f: {duration: 2, resources: [hand]}
    g: {kind: maintain, condition: g_holds, duration: 1, resources: [base]}
)Y";

}  // namespace

SCENARIO("oracle/paper_figure1_one_robot", "[oracle][examples]") {
  // a 0–2. At 2: c (level 1, urgency 1) and d (level 1, urgency 1+2+2=5): d first, 2–3 (body).
  // At 3: e (urgency 4) before c: 3–5. At 5: c and g tie (score 1, urgency 1), c first in node
  // order; c uses body, g base: both start, 5–6. At 6 g is achieved, f (hand) 6–8; x DONE
  // releases g: done at 8.
  check_both(std::string("scenario: fig1_1\n") + figure1_task + "robots:\n  - {id: r1}\n",
             {"done", 8, {{"a", "c", "d", "e", "f", "g"}}});
}

SCENARIO("oracle/paper_figure1_two_robots", "[oracle][examples]") {
  // a on r1 0–2 (r2's place is past the one tied leaf). At 2 d (urgency 5) goes to r1; r2's place
  // is past it; next round r2 takes c (2–3). At 3 e on r1 (3–5); at 5 g on r1 (5–6, r2's place
  // past it); at 6 f: r1 holds g on base and sees f at level 1.5 (AND boost: it is active in
  // that child), so it acts first and takes f on hand (6–8). Done at 8.
  check_both(std::string("scenario: fig1_2\n") + figure1_task + "robots:\n  - {id: r1}\n  - {id: r2}\n",
             {"done", 8, {{"a", "d", "e", "f", "g"}, {"c"}}});
}

SCENARIO("oracle/fetch_then_pour_while_hold_two_robots", "[oracle][examples]") {
  // fetch 0–2 on r1 (r1 is first placed); hold can only be done by r1 (grip): 2–3 it makes
  // cup_held true and is achieved; pour (only r2 can) 3–6; then hold is released. Done at 6.
  check_both(R"Y(scenario: pour
task:
  task: pour
  tree: "fetch THEN (pour WHILE hold)"
  behaviors:
    fetch: {duration: 2}
    pour: {duration: 3, capabilities: [pourer]}
    hold: {kind: maintain, condition: cup_held, duration: 1, capabilities: [grip]}
robots:
  - {id: r1, capabilities: [grip]}
  - {id: r2, capabilities: [pourer]}
)Y",
             {"done", 6, {{"fetch", "hold"}, {"pour"}}});
}

SCENARIO("oracle/joint_carry_needs_two_of_three", "[oracle][examples]") {
  // carry (joint, 2 agents) then place. r1 takes carry and waits; next round r2 (first placed
  // among the idle) joins at level 2; r3 finds it full. Both progress 0–4; r1's timer fires
  // first (robot order) and completes it for both; place 4–5 on r1. Done at 5.
  check_both(R"Y(scenario: carry
task:
  task: carry
  tree: "carry THEN place"
  behaviors:
    carry: {duration: 4, collaboration: joint, min_agents: 2, max_agents: 2}
    place: {duration: 1}
robots:
  - {id: r1}
  - {id: r2}
  - {id: r3}
)Y",
             {"done", 5, {{"carry", "place"}, {"carry"}, {}}});
}

SCENARIO("oracle/joint_carry_the_faster_robot_finishes_it_for_both", "[oracle][examples]") {
  // As above, but r2 works twice as fast: its own timer fires at 2 and completes carry for
  // both; place then goes to r1 (first placed, equal suitability): 2–3.
  check_both(R"Y(scenario: carry_fast
task:
  task: carry
  tree: "carry THEN place"
  behaviors:
    carry: {duration: 4, collaboration: joint, min_agents: 2, max_agents: 2}
    place: {duration: 1}
robots:
  - {id: r1}
  - {id: r2, speed: 2}
  - {id: r3}
)Y",
             {"done", 3, {{"carry", "place"}, {"carry"}, {}}});
}

SCENARIO("oracle/while_suspends_x_when_the_condition_is_lost", "[oracle][examples]") {
  // hold (left_arm) makes h 0–1; work (body, 4 s) runs 1–…; at 2 the world clears h: work is
  // suspended with 1 s done, hold restores h 2–3, work resumes 3–6. Done at 6.
  check_both(R"Y(scenario: lost
task:
  task: lost
  tree: "work WHILE hold"
  behaviors:
    work: {duration: 4}
    hold: {kind: maintain, condition: h, duration: 1, resources: [left_arm]}
robots:
  - {id: r1}
events:
  - {at: 2, set: {h: false}}
)Y",
             {"done", 6, {{"hold", "work"}}});
}

SCENARIO("oracle/or_takes_the_cheaper_alternative", "[oracle][examples]") {
  // OR weights: long 1/3, short 1: one robot takes short (0–1). Done at 1.
  check_both(R"Y(scenario: or
task:
  task: or
  tree: "long OR short"
  behaviors:
    long: {duration: 3}
    short: {duration: 1}
robots:
  - {id: r1}
)Y",
             {"done", 1, {{"short"}}});
}

SCENARIO("oracle/two_idle_robots_spread_over_tied_leaves", "[oracle][examples]") {
  // x, y tie (score 1, urgency 1): r1 takes x, r2 (place 1) takes y, both 0–1. Done at 1.
  check_both(R"Y(scenario: spread
task:
  task: spread
  tree: "x AND y"
  behaviors:
    x: {duration: 1}
    y: {duration: 1}
robots:
  - {id: r1}
  - {id: r2}
)Y",
             {"done", 1, {{"x"}, {"y"}}});
}

SCENARIO("oracle/a_failing_behavior_is_retried_then_failed", "[oracle][examples]") {
  // failure_rate 1: every run fails; 1 + max_retries(1) attempts of 1 s each: FAILED at 2.
  check_both(R"Y(scenario: fail
task:
  task: fail
  tree: "flaky THEN after"
  behaviors:
    flaky: {duration: 1, failure_rate: 1, max_retries: 1}
    after: {duration: 1}
robots:
  - {id: r1}
)Y",
             {"failed", 2, {{}}});
}

SCENARIO("oracle/a_precondition_nothing_sets_stalls", "[oracle][examples]") {
  // b waits for 'door' that nothing sets: after a (0–1) nothing is scheduled: stalled at 1.
  temp_dir dir;
  auto s = load_yaml(dir, R"Y(scenario: stall
task:
  task: stall
  tree: "a THEN b"
  behaviors:
    a: {duration: 1}
    b: {duration: 1, preconditions: [door]}
robots:
  - {id: r1}
)Y");
  auto o = to::run(s);
  CHECK(o.result == to::outcome::stalled);
  CHECK(o.makespan == Approx(1));
  auto rt = to::run_runtime(s);
  CHECK(rt.outcome == "stalled");
}
