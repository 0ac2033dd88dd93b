// Two alternatives of an OR started at once on different robots (docs/semantics.md §3, OR, "A
// withdrawal crossing a start"): the OR keeps the first in child order, whatever order the
// copies hear of the two starts in; and once a step of one is DONE, nobody starts another
// between its steps. Each robot is able to run one alternative only, and all may start at the
// same moment; the virtual clock, where robots act one at a time, is the reference. Run many
// times, every run must hold.

#include <algorithm>
#include <catch2/catch.hpp>

#include "../run/bounded_run.hpp"
#include "team_support.hpp"

using namespace teamtree::testing::team;
using teamtree::testing::temp_dir;

namespace {

constexpr int repetitions = 25;
constexpr double deadline_s = 30;

// n alternatives, alternative k a THEN of two steps xk THEN yk that only robots with
// capability Ck can run; `per` robots for each. Every x waits for `go`, set at t = 0.5: the
// robots hear it at the same moment and start their alternatives together.
std::string race_yaml(int alternatives, int per) {
  std::ostringstream tree, behaviors, robots;
  for (int k = 1; k <= alternatives; ++k) {
    tree << (k > 1 ? " OR " : "") << "(x" << k << " THEN y" << k << ")";
    behaviors << "    x" << k << ": {duration: 1, capabilities: [C" << k << "], preconditions: [go]}\n"
              << "    y" << k << ": {duration: 1, capabilities: [C" << k << "]}\n";
    for (int i = 0; i < per; ++i)
      robots << "  - {id: r" << k << "_" << i << ", capabilities: [C" << k << "]}\n";
  }
  std::ostringstream y;
  y << "scenario: or_race\ntask:\n  task: or_race\n  tree: \"" << tree.str() << "\"\n  behaviors:\n"
    << behaviors.str() << "robots:\n"
    << robots.str() << "world: {predicates: {go: false}}\nevents: [{at: 0.5, set: {go: true}}]\n";
  return y.str();
}

// The whole verdict. One alternative k is completed, and it is the first in child order of those
// started before any step was done (§3 OR: of alternatives started at once the first keeps it,
// whichever start its copies heard of first). No other alternative completes a step: once part of
// one is DONE the OR keeps to it, so no work is thrown away. Nothing is done twice.
void check_verdict(const run_result& r, int alternatives) {
  REQUIRE(r.report.result == ts::outcome::done);
  CHECK(r.report.duplicates == 0);
  double first_end = 1e300;
  for (const auto& e : r.report.trace)
    if (e.node >= 0 && e.event == "end") first_end = std::min(first_end, e.t);
  int first = 0;  // the first alternative started before any step ended
  for (int k = alternatives; k >= 1; --k)
    for (double t : r.times("x" + std::to_string(k), "start"))
      if (t < first_end) first = k;
  REQUIRE(first > 0);
  for (int k = 1; k <= alternatives; ++k) {
    INFO("alternative " << k << "; the first started before any step ended: " << first);
    CHECK(r.count("x" + std::to_string(k), "end") == (k == first ? 1u : 0u));
    CHECK(r.count("y" + std::to_string(k), "end") == (k == first ? 1u : 0u));
  }
}

}  // namespace

SCENARIO("an OR whose alternatives start at once on different robots keeps the first, on every run",
         "[team][or][race]") {
  temp_dir dir;
  struct variant {
    int alternatives, per;
  };
  for (auto v : {variant{2, 1}, variant{3, 1}, variant{2, 3}, variant{4, 2}}) {
    GIVEN(v.alternatives << " alternatives, each for " << v.per << " robot(s) of its own") {
      auto spec = scenario_from(dir, race_yaml(v.alternatives, v.per));
      WHEN("it runs with the virtual clock") {
        auto r = run_bounded(spec, options(virtual_clock), deadline_s);
        INFO(dump_brief(r));
        THEN("the first alternative is done, the others never start") {
          check_verdict(r, v.alternatives);
          CHECK(r.count("x2", "start") == 0);
        }
      }
      for (int threads : {1, 2})
        WHEN("it runs " << repetitions << " times with the real clock, on " << threads << " thread(s)") {
          THEN("every time the first alternative started is done, and no other completes a step") {
            int raced = 0;
            for (int rep = 0; rep < repetitions; ++rep) {
              auto r = run_bounded(spec, options(real_clock, 0, threads, 1, 20), deadline_s);
              INFO("repetition " << rep << "\n" << dump_brief(r));
              check_verdict(r, v.alternatives);
              if (r.count("x1", "start") > 0 && r.count("x2", "start") > 0) ++raced;
            }
            // In one process the alternatives started at the same moment in about 1 run in 10 (the
            // first claim is usually heard before the second robot decides), and rarely since OR
            // copies tell each other their choice (one hop, docs/semantics.md §5, "Two
            // alternatives at once"; tests/actors/goal_node.test.cpp has it); those runs, and the
            // gaps between steps in all of them, are what this checks. With the stamps of
            // stale_withdrawal.hpp turned off, one run of this file failed 8 verdict checks; the crossing
            // itself is made deterministic in tests/actors (goal_node, behavior_node) and frequent across
            // processes (tests/net/or_race.test.cpp).
            if (raced == 0) WARN("x1 and x2 never started at once in " << repetitions << " runs");
          }
        }
    }
  }
}
