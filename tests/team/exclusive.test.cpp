// Exclusive behaviors are completed once, however many robots become eligible for them at the
// same instant (docs/semantics.md §4, §5, §7): 2, 10 and 100 identical robots on an AND of ten
// exclusive behaviors and on `a OR b`, with the virtual clock (rounds: race-free starts) and
// the real clock (simultaneous starts resolved: the lower-ranked robot aborts, a conflict is
// counted, never a duplicate completion).

#include <catch2/catch.hpp>
#include <cstdio>

#include "relay_checks.hpp"
#include "team_support.hpp"

using namespace teamtree::testing::team;
using teamtree::testing::temp_dir;

namespace {

// Ten exclusive behaviors of 1 s; every other one fails at random (retried), so the seed matters.
std::string and10_yaml(bool late) {
  std::ostringstream y;
  y << "scenario: and10\ntask:\n  task: and10\n  tree: \"";
  for (int i = 0; i < 10; ++i) y << (i ? " AND " : "") << "b" << i;
  y << "\"\n  behaviors:\n";
  for (int i = 0; i < 10; ++i) {
    y << "    b" << i << ": {duration: 1";
    if (i % 2) y << ", failure_rate: 0.3, max_retries: 10";
    if (late) y << ", preconditions: [go]";
    y << "}\n";
  }
  y << "robots: [{id: r1}]\n";
  if (late) y << "world: {predicates: {go: false}}\nevents: [{at: 2, set: {go: true}}]\n";
  return y.str();
}

std::string or2_yaml(bool late) {
  std::ostringstream y;
  y << "scenario: or2\ntask:\n  task: or2\n  tree: \"a OR b\"\n  behaviors:\n";
  for (const char* b : {"a", "b"})
    y << "    " << b << ": {duration: 1" << (late ? ", preconditions: [go]" : "") << "}\n";
  y << "robots: [{id: r1}]\n";
  if (late) y << "world: {predicates: {go: false}}\nevents: [{at: 2, set: {go: true}}]\n";
  return y.str();
}

const std::vector<std::string> and_leaves{"b0", "b1", "b2", "b3", "b4", "b5", "b6", "b7", "b8", "b9"};

/// Done, no duplicate, one `end` per AND child.
void check_and_once(const run_result& r) {
  INFO(dump_brief(r));
  CHECK(r.report.result == ts::outcome::done);
  CHECK(r.report.duplicates == 0);
  for (const auto& b : and_leaves) {
    INFO("behavior " << b << " ends on " << finishers(r, b).size() << " robot(s)");
    CHECK(r.count(b, "end") == 1);
  }
}

/// Done, no duplicate, exactly one of a and b has one `end`, the other none.
void check_or_once(const run_result& r) {
  INFO(dump_brief(r));
  CHECK(r.report.result == ts::outcome::done);
  CHECK(r.report.duplicates == 0);
  auto ea = r.count("a", "end"), eb = r.count("b", "end");
  CHECK(((ea == 1 && eb == 0) || (ea == 0 && eb == 1)));
}

/// Real clock: simultaneous starts are resolved, not completed twice. Every conflict counted
/// is an abort in the trace; every conflict abort names a higher-ranked robot (a higher score,
/// or the same score and a lower index) that had started the same leaf before it; every run that
/// did not end was aborted, failed or ended by the teammate's completion.
void check_conflicts_resolved(const run_result& r) {
  INFO(dump_brief(r));
  CHECK(static_cast<size_t>(r.report.conflicts) == aborts_with(r, "conflict"));
  auto runs = leaf_runs(r);
  for (const auto& lr : runs) {
    INFO("robot #" << lr.robot << " " << r.tree.at(lr.node).label() << " from " << lr.from << " closed by "
                   << lr.closed_by << " (" << lr.detail << ")");
    CHECK(!lr.closed_by.empty());
    if (lr.closed_by != "abort" || lr.detail.rfind("conflict", 0) != 0) continue;
    // "conflict: r2 is better placed ...": the winner is named by its robot id.
    const std::string lead = "conflict: ";
    auto is = lr.detail.find(" is ");
    REQUIRE(is != std::string::npos);
    std::string winner_id = lr.detail.substr(lead.size(), is - lead.size());
    int winner = -1;
    for (size_t i = 0; i < r.report.robots.size(); ++i)
      if (r.report.robots[i].id == winner_id) winner = static_cast<int>(i);
    REQUIRE(winner >= 0);
    // Identical robots may still see a leaf at different levels for a moment (what each knows
    // of its siblings differs): the better placed wins (§5), and only a tie goes by robot order.
    auto placed = lr.detail.find(" is better placed (score ");
    if (placed != std::string::npos) {
      double w = 0, l = 0;
      REQUIRE(std::sscanf(lr.detail.c_str() + placed, " is better placed (score %lf against %lf", &w, &l) ==
              2);
      CHECK(w >= l);  // printed to 3 digits
    } else {
      CHECK(lr.detail.find("comes first in robot order") != std::string::npos);
      CHECK(winner < lr.robot);
    }
    // The winner claimed that leaf before the abort. Its run may have stopped a moment before
    // the loser's abort in trace time: a third robot outranked it too, and its withdrawal was
    // still on its way behind the claim the loser acted on (seen on a loaded machine: r011
    // aborted at 0.1468 for r008, r012 at 0.1537 for r011).
    bool winner_claimed = false;
    for (const auto& w : runs)
      winner_claimed = winner_claimed || (w.robot == winner && w.node == lr.node && w.from <= lr.to);
    CHECK(winner_claimed);
  }
}

}  // namespace

SCENARIO("with the virtual clock an exclusive behavior is started and completed once, whatever the team size",
         "[team][exclusive][virtual]") {
  temp_dir dir;
  for (bool late : {false, true}) {
    GIVEN(std::string("an AND of ten exclusive behaviors, all eligible ") +
          (late ? "at t=2 (a world event)" : "at t=0")) {
      auto spec = scenario_from(dir, and10_yaml(late));
      for (int robots : {2, 10, 100})
        for (std::uint64_t seed : {1, 2, 3})
          for (int threads : {1, 2}) {
            WHEN(robots << " robots, seed " << seed << ", " << threads << " thread(s)") {
              auto r = run(spec, options(virtual_clock, robots, threads, seed));
              THEN("each behavior ends exactly once, with no conflict and no abort") {
                check_and_once(r);
                CHECK(r.report.conflicts == 0);
                CHECK(aborts_with(r, "") == 0);
                relay::check_heard_once(r, true);
                // Starts are race-free: nobody starts what a teammate runs.
                for (const auto& lr : leaf_runs(r)) {
                  INFO(r.tree.at(lr.node).label()
                       << " on robot #" << lr.robot << " closed by " << lr.closed_by);
                  CHECK((lr.closed_by == "end" || lr.closed_by == "fail"));
                }
                if (robots >= 10) CHECK(r.report.robots.size() == static_cast<size_t>(robots));
              }
            }
          }
    }
    GIVEN(std::string("a OR b, both eligible ") + (late ? "at t=2 (a world event)" : "at t=0")) {
      auto spec = scenario_from(dir, or2_yaml(late));
      for (int robots : {2, 10, 100})
        for (std::uint64_t seed : {1, 2})
          for (int threads : {1, 2}) {
            WHEN(robots << " robots, seed " << seed << ", " << threads << " thread(s)") {
              auto r = run(spec, options(virtual_clock, robots, threads, seed));
              THEN("one alternative is started once and ends once") {
                check_or_once(r);
                CHECK(r.count("a", "start") + r.count("b", "start") == 1);
                CHECK(r.report.conflicts == 0);
                relay::check_heard_once(r, true);
              }
            }
          }
    }
  }
}

SCENARIO(
    "with the real clock robots that become eligible together mid-run resolve their conflicts: one "
    "completion each",
    "[team][exclusive][real]") {
  temp_dir dir;
  GIVEN("an AND of ten exclusive behaviors that a world event makes eligible at t=2 for every robot") {
    auto spec = scenario_from(dir, and10_yaml(true));
    for (int robots : {2, 10, 100})
      for (int threads : {1, 2}) {
        WHEN(robots << " robots, " << threads << " thread(s), real clock at speed 20") {
          auto r = run(spec, options(real_clock, robots, threads, static_cast<std::uint64_t>(threads), 20));
          THEN("each behavior ends exactly once; losers of a simultaneous start abort with a conflict") {
            check_and_once(r);
            check_conflicts_resolved(r);
            relay::check_heard_once(r, false);
          }
        }
      }
  }
  GIVEN("a OR b that a world event makes eligible at t=2 for every robot") {
    auto spec = scenario_from(dir, or2_yaml(true));
    for (int robots : {2, 10, 100})
      for (int threads : {1, 2}) {
        WHEN(robots << " robots, " << threads << " thread(s), real clock at speed 20") {
          auto r = run(spec, options(real_clock, robots, threads, static_cast<std::uint64_t>(threads), 20));
          THEN("one alternative ends once; every other start was aborted") {
            check_or_once(r);
            check_conflicts_resolved(r);
            relay::check_heard_once(r, false);
          }
        }
      }
  }
}

SCENARIO(
    "with the real clock robots that are eligible from the first instant complete an exclusive behavior once",
    "[team][exclusive][real][bug]") {
  // The same check at t=0, when every robot decides in the first instant of the run. Observed:
  // all robots start the same leaf (b9), none learns of the others' claims (conflicts 0, no
  // abort), and the leaf is completed by 2–4 robots (duplicates 1–3, "BUG: duplicate
  // completion(s)" on stderr) — most often with 10 robots and 1 thread. The same robots
  // resolve everything when the leaves become eligible at t=2 (the scenario above), so the
  // claims sent in the first instant are lost (peer copies not yet listening). Each such run
  // also waits the 2 s end-of-run settle deadline: its in-flight count never drains.
  temp_dir dir;
  // Each of these runs also costs the 2 s settle deadline: keep the matrix small.
  const std::vector<std::pair<int, int>> teams{{2, 1}, {10, 1}, {10, 2}, {100, 1}, {100, 2}};
  GIVEN("an AND of ten exclusive behaviors, eligible at t=0") {
    auto spec = scenario_from(dir, and10_yaml(false));
    for (auto [robots, threads] : teams) {
      WHEN(robots << " robots, " << threads << " thread(s), real clock at speed 20") {
        auto r = run(spec, options(real_clock, robots, threads, 1, 20));
        THEN("each behavior ends exactly once and the conflicts are resolved") {
          check_and_once(r);
          check_conflicts_resolved(r);
        }
      }
    }
  }
  GIVEN("a OR b, eligible at t=0") {
    auto spec = scenario_from(dir, or2_yaml(false));
    for (int threads : {1, 2}) {
      WHEN("100 robots, " << threads << " thread(s), real clock at speed 20") {
        auto r = run(spec, options(real_clock, 100, threads, 1, 20));
        THEN("one alternative ends once") {
          check_or_once(r);
          check_conflicts_resolved(r);
        }
      }
    }
  }
}
