// A team in one process passes every change (a claim, its withdrawal, a DONE, a FAILED, a
// condition achieved or lost) and every robot's idle/busy news along a relay tree rooted at the
// robot it comes from (docs/semantics.md §4, "How a change travels"; k = 8): teams of up to 9
// robots hear it straight, bigger ones through 1..5 hops. What must hold whatever the path:
// every teammate hears every change exactly once, a robot's changes reach each teammate in the
// order they were made, and outcomes are those of direct sends — nothing done twice, nothing
// taken from a teammate, virtual-clock runs reproducible across repeats and thread counts.
//
// Written against the docs, adversarially: team sizes at the relay tree's depth boundaries
// (9|10, 73|74, 585|586, 4681|4682), work that only robots far apart in each other's relay
// trees can do, a robot's claim / withdrawal / DONE in quick succession, a WHILE whose
// condition flickers 3 hops away from its x, FAILED, joint work, a burst of short jobs for
// hundreds of robots with the real clock, and — the strongest check — robots that can do
// nothing ("bystanders") added to a team: in the virtual clock they may only relay, so the
// working robots' trace must be the one they produce alone, where every change goes straight.
// Every real-clock run has a deadline (run_bounded).

#include <algorithm>
#include <catch2/catch.hpp>
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "../run/bounded_run.hpp"
#include "relay_checks.hpp"
#include "relay_scenarios.hpp"
#include "team_support.hpp"
#include "teamtree/actors/relay_tree.hpp"

using namespace teamtree::testing::team;
using namespace teamtree::testing::team::relay;
using teamtree::testing::temp_dir;
namespace ta = teamtree::actors;

// =============================================================================================

SCENARIO("teams at the relay tree's depth boundaries hear every change exactly once (virtual clock)",
         "[team][relay][virtual]") {
  auto spec = load_file(config("tea_and_sandwich.yaml"));
  // 9: straight; 10: the first robot 2 hops away; 73 | 74: 2 | 3 hops; 585 | 586: 3 | 4 hops.
  // 4681 | 4682: 4 | 5 hops (the most a team of 10,000 has).
  for (int robots : {1, 2, 9, 10, 11, 73, 74, 100, 300, 585, 586, 4682}) {
    GIVEN(robots << " identical robots on tea-and-sandwich") {
      int far = 0;
      for (int me = 0; me < robots; ++me) far = std::max(far, ta::relay_hops(0, me, robots));
      INFO("the farthest robot is " << far << " hop(s) from robot #0");
      THEN(
          "it is done in 7 s, nothing twice, every DONE reaches every robot once; 2 threads, twice, and 4 "
          "threads give the same trace and report") {
        auto one = run(spec, options(virtual_clock, robots, 1));
        INFO(dump_brief(one));
        REQUIRE(one.report.result == ts::outcome::done);
        CHECK(one.report.makespan == Approx(robots == 1 ? 15.0 : robots == 2 ? 8.0 : 7.0));
        CHECK(one.report.conflicts == 0);
        CHECK(aborts_with(one, "") == 0);
        check_exclusive_once(one);
        CHECK(one.count("meat", "end") + one.count("lettuce", "end") == 1);
        CHECK(check_then_order_team(one) > 0);
        check_heard_once(one, true);
        for (int threads : {2, 2, 4}) {
          if (robots > 1000 && threads == 4) break;
          auto again = run(spec, options(virtual_clock, robots, threads));
          INFO(threads << " threads");
          check_same_run(one, again);
          check_heard_once(again, true);
        }
      }
    }
  }
}

SCENARIO("robots that can do nothing only relay: the working robots' run is the one they make alone",
         "[team][relay][virtual][bystanders]") {
  temp_dir dir;
  struct named {
    std::string what;
    tt::scenario_spec spec;
  };
  std::vector<named> cases;
  for (const char* f : {"tea_and_sandwich_2robots.yaml", "carry_and_pour_4robots.yaml",
                        "warehouse_mixed_team.yaml", "race_ten_robots.yaml"})
    cases.push_back({f, load_file(config(f))});
  for (const char* f : {"exclusive_goal_instant_claim.yaml", "exclusive_goal_joint_inside.yaml",
                        "excl_fail_or.yaml", "joint_fail_or.yaml", "while_fail_or.yaml",
                        "paused_maintain_loss.yaml", "paused_maintain_restarts.yaml"}) {
    std::string path = (teamtree::testing::source_dir() / "tests" / "oracle" / "cases" / f).string();
    cases.push_back({f, load_file(path)});
  }
  {
    // Every 8th of the oracle's random scenarios (tests/oracle/cases/new): trees of every kind,
    // joint and exclusive goals, failures, conditions, 1 to 8 robots.
    std::vector<std::string> files;
    for (const auto& e : std::filesystem::directory_iterator(teamtree::testing::source_dir() / "tests" /
                                                             "oracle" / "cases" / "new"))
      if (e.path().extension() == ".yaml") files.push_back(e.path().string());
    std::sort(files.begin(), files.end());
    for (size_t i = 0; i < files.size(); i += 8)
      cases.push_back({std::filesystem::path(files[i]).filename().string(), load_file(files[i])});
  }
  cases.push_back({"the crew task (bystanders between a1, m1 and z1)", scenario_from(dir, crew_yaml)});
  cases.push_back({"a flaky behavior retried 3 hops away from its OR's other alternative",
                   scenario_from(dir, flaky_yaml)});
  cases.push_back({"behaviors that fail for good, a joint one among them", scenario_from(dir, failing_yaml)});
  for (const auto& c : cases) {
    GIVEN(c.what) {
      if (c.spec.clock.kind != virtual_clock) continue;
      const bool between = c.spec.name == "relay_crew";
      auto alone_spec = with_bystanders(c.spec, 0);
      std::set<std::string> crew;
      for (const auto& rb : alone_spec.robots) crew.insert(rb.id);
      for (const auto& id : crew) REQUIRE(tt::robot_id_less(id, "zz1"));
      auto alone = run(alone_spec, options(virtual_clock, 0, 1, alone_spec.seed));
      auto expected = crew_trace(alone, crew);
      THEN(
          "with bystanders making the team 9, 10, 74, 100 and 586 robots, 1 and 2 threads, the crew's trace "
          "is the "
          "same as alone; bystanders start nothing and hear everything once") {
        for (int total : {9, 10, 74, 100, 586}) {
          if (total <= static_cast<int>(crew.size())) continue;
          for (int threads : {1, 2}) {
            INFO("bystanders make the team " << total << " robots, " << threads << " thread(s)");
            auto r = run(with_bystanders(c.spec, total, between),
                         options(virtual_clock, 0, threads, alone_spec.seed));
            REQUIRE(r.report.robots.size() == static_cast<size_t>(total));
            auto got = crew_trace(r, crew);
            INFO("first difference: " << first_difference(expected, got));
            CHECK(got == expected);
            check_bystanders_idle(r, crew);
            check_heard_once(r, true);
            check_exclusive_once(r);
          }
        }
      }
    }
  }
}

SCENARIO(
    "work that only robots far apart in each other's relay trees can do in a team of 74 with scrambled ids",
    "[team][relay][hetero]") {
  temp_dir dir;
  auto spec = scenario_from(dir, far_yaml());
  // The design's premise: these changes travel the longest paths a team of 74 has.
  REQUIRE(ta::relay_hops(70, 69, 74) == 3);  // far_a's DONE → far_b's robot
  REQUIRE(ta::relay_hops(69, 68, 74) == 3);  // far_b's DONE → finish's robot
  REQUIRE(ta::relay_hops(73, 72, 74) == 3);  // c achieved → x's robot
  REQUIRE(ta::relay_hops(0, 73, 74) == 3);   // prep's DONE → c's robot
  auto check_common = [](const run_result& r, bool virtual_run) {
    INFO(dump_brief(r));
    REQUIRE(r.report.result == ts::outcome::done);
    REQUIRE(r.report.robots.size() == 74u);
    CHECK(r.report.robots.at(9).id == "r10");  // ranked by number, not as text or by the file
    CHECK(capability_violations(r).empty());
    CHECK(starters(r, "prep") == ids({"r1"}));
    CHECK(starters(r, "far_a") == ids({"r71"}));
    CHECK(starters(r, "far_b") == ids({"r70"}));
    CHECK(starters(r, "x") == ids({"r73"}));
    CHECK(starters(r, "c") == ids({"r74"}));
    CHECK(starters(r, "finish") == ids({"r69"}));
    CHECK(subset(starters(r, "lift"), ids({"r2", "r10", "r37", "r72"})));
    CHECK(engaged_at_completion(r, "lift").size() == 3);
    CHECK(peak_engaged(r, "lift") <= 3);
    CHECK(r.count("o1", "end") + r.count("o2", "end") == 1);
    CHECK(r.count("c", "released") == 1);
    check_exclusive_once(r);
    CHECK(check_then_order_team(r) > 0);
    check_heard_once(r, virtual_run);
  };
  GIVEN("the virtual clock") {
    auto one = run(spec, options(virtual_clock, 0, 1));
    THEN("every step is done by its robot as soon as it can be: makespan 5") {
      check_common(one, true);
      CHECK(one.report.makespan == Approx(5.0));
      CHECK(one.report.conflicts == 0);
      CHECK(one.first("far_b", "start") == Approx(2.0));
      CHECK(one.first("x", "start") == Approx(2.0));
      CHECK(one.first("finish", "start") == Approx(4.0));
    }
    THEN("2 threads, twice, give the same trace and report") {
      for (int rep = 0; rep < 2; ++rep) check_same_run(one, run(spec, options(virtual_clock, 0, 2)));
    }
  }
  for (int threads : {1, 2}) GIVEN("the real clock at speed 20, " << threads << " thread(s)") {
      auto r = run_bounded(spec, options(real_clock, 0, threads, 1, 20), deadline_s);
      THEN("it is done by the same robots, nothing twice") {
        check_common(r, false);
        CHECK(r.report.makespan >= 5.0 - 1e-3);
        CHECK(r.report.makespan <= 5.0 + 3.0);
      }
    }
}

SCENARIO("a WHILE whose condition flickers at the far end of the relay tree from its x",
         "[team][relay][while]") {
  temp_dir dir;
  for (int robots : {3, 10, 74, 586}) {
    GIVEN(robots << " robots: c on #" << robots - 1 << ", x on #" << robots - 2 << ", "
                 << ta::relay_hops(robots - 1, robots - 2, robots) << " hop(s) apart") {
      auto spec = scenario_from(dir, flicker_yaml(robots));
      CHECK(ta::relay_hops(robots - 1, robots - 2, robots) == (robots == 3    ? 1
                                                               : robots == 10 ? 2
                                                               : robots == 74 ? 3
                                                                              : 4));
      auto one = run(spec, options(virtual_clock, 0, 1));
      THEN("virtual clock: x is suspended at every loss and resumed at every achievement; it ends at 4.3") {
        INFO(dump_brief(one));
        REQUIRE(one.report.result == ts::outcome::done);
        CHECK(one.report.makespan == Approx(4.3));
        CHECK(one.times("x", "start") == std::vector<double>{1.0});
        auto suspends = one.times("x", "suspend"), resumes = one.times("x", "resume");
        REQUIRE(suspends.size() == 3);
        REQUIRE(resumes.size() == 3);
        CHECK(suspends[0] == Approx(2.0));
        CHECK(suspends[1] == Approx(3.0));
        CHECK(suspends[2] == Approx(3.4));
        CHECK(resumes[0] == Approx(2.5));
        CHECK(resumes[1] == Approx(3.2));
        CHECK(resumes[2] == Approx(4.0));
        CHECK(one.count("c", "achieved") == 4);
        CHECK(one.count("c", "lost") == 3);
        CHECK(one.count("c", "released") == 1);
        check_heard_once(one, true);
        for (int rep = 0; rep < 2; ++rep) check_same_run(one, run(spec, options(virtual_clock, 0, 2)));
      }
      if (robots == 10 || robots == 74)
        for (int threads : {1, 2})
          THEN("real clock at speed 10, " << threads << " thread(s): x follows c the same way") {
            auto r = run_bounded(spec, options(real_clock, 0, threads, 1, 10), deadline_s);
            INFO(dump_brief(r));
            REQUIRE(r.report.result == ts::outcome::done);
            CHECK(r.count("x", "start") == 1);
            CHECK(r.count("x", "suspend") == 3);
            CHECK(r.count("x", "resume") == 3);
            REQUIRE(r.first("x", "end").has_value());
            // 1.7 s of progress by 3.4, 0.3 s from 4: running on while c was lost would end
            // it by 3.6; a "lost" heard last, never.
            CHECK(*r.first("x", "end") >= 3.9);
            CHECK(r.report.makespan <= 4.3 + 3.0);
            CHECK(r.count("c", "released") == 1);
            CHECK(r.report.duplicates == 0);
            check_heard_once(r, false);
          }
    }
  }
}

SCENARIO("idle news relayed: two waves of 40 jobs are each spread over 40 idle robots at once",
         "[team][relay][spreading]") {
  // The real-clock run's makespan: 2 if spread, about 4 if each robot took two jobs of a wave.
  // Release builds take 2.6-3.1 (every claim answered by all 73 teammates since session 14);
  // AddressSanitizer slows every message several times over, and 7-12 were seen with it.
#if defined(__SANITIZE_ADDRESS__)
  constexpr double slack_s = 12.0;
#else
  constexpr double slack_s = 3.0;
#endif
  temp_dir dir;
  auto spec = scenario_from(dir, waves_yaml());
  for (int robots : {40, 74, 100}) {
    GIVEN(robots << " identical robots, virtual clock") {
      auto one = run(spec, options(virtual_clock, robots, 1));
      THEN("every job starts at the start of its wave on a robot of its own: makespan 2, no conflict") {
        INFO(dump_brief(one));
        REQUIRE(one.report.result == ts::outcome::done);
        CHECK(one.report.makespan == Approx(2.0));
        CHECK(one.report.conflicts == 0);
        CHECK(aborts_with(one, "") == 0);
        for (const char* wave : {"w", "v"}) {
          std::set<int> who;
          for (int i = 1; i <= 40; ++i) {
            std::string name = wave + std::to_string(i);
            INFO(name);
            REQUIRE(one.count(name, "start") == 1);
            CHECK(one.first(name, "start") == Approx(std::string(wave) == "w" ? 0.0 : 1.0));
            for (int rb : robots_with(one, name, "start")) who.insert(rb);
          }
          CHECK(who.size() == 40);
        }
        check_exclusive_once(one);
        check_heard_once(one, true);
        check_same_run(one, run(spec, options(virtual_clock, robots, 2)));
      }
    }
  }
  GIVEN("74 robots, real clock at speed 20") {
    for (int threads : {1, 2}) {
      auto r = run_bounded(spec, options(real_clock, 74, threads, 1, 20), deadline_s);
      INFO(threads << " thread(s)\n" << dump_brief(r));
      REQUIRE(r.report.result == ts::outcome::done);
      check_exclusive_once(r);
      CHECK(check_then_order_team(r) > 0);
      CHECK(r.report.makespan <= 2.0 + slack_s);
      check_heard_once(r, false);
    }
  }
}

SCENARIO("real clock: bigger teams resolve their races with every change relayed", "[team][relay][real]") {
  temp_dir dir;
  GIVEN("tea-and-sandwich") {
    auto spec = load_file(config("tea_and_sandwich.yaml"));
    for (int robots : {10, 30, 73})
      for (int threads : {1, 2}) {
        WHEN(robots << " robots, " << threads << " thread(s), speed 30") {
          auto r = run_bounded(spec, options(real_clock, robots, threads, 1, 30), deadline_s);
          THEN("done, every exclusive leaf once, no THEN step early, every change heard once") {
            INFO(dump_brief(r));
            REQUIRE(r.report.result == ts::outcome::done);
            check_exclusive_once(r);
            CHECK(r.count("meat", "end") + r.count("lettuce", "end") == 1);
            CHECK(check_then_order_team(r) > 0);
            CHECK(r.report.makespan <= 7.0 + 3.0);
            check_heard_once(r, false);
          }
        }
      }
  }
  GIVEN("ten_robots_race (a OR b, all idle and able at once)") {
    auto spec = load_file(config("race_ten_robots.yaml"));
    for (int robots : {10, 11, 74})
      for (int threads : {1, 2}) {
        WHEN(robots << " robots, " << threads << " thread(s), speed 30") {
          auto r = run_bounded(spec, options(real_clock, robots, threads, 1, 30), deadline_s);
          THEN("one alternative is completed, once") {
            INFO(dump_brief(r));
            REQUIRE(r.report.result == ts::outcome::done);
            CHECK(r.report.duplicates == 0);
            CHECK(r.count("a", "end") + r.count("b", "end") == 1);
            check_heard_once(r, false);
          }
        }
      }
  }
  for (const char* yaml : {crew_yaml, flaky_yaml}) {
    auto base = scenario_from(dir, yaml);
    GIVEN(base.name << " with bystanders to 74 robots, speed 20") {
      std::set<std::string> crew;
      for (const auto& rb : base.robots) crew.insert(rb.id);
      auto spec = with_bystanders(base, 74, base.name == "relay_crew");
      for (int threads : {1, 2}) {
        auto r = run_bounded(spec, options(real_clock, 0, threads, base.seed, 20), deadline_s);
        INFO(threads << " thread(s)\n" << dump_brief(r));
        REQUIRE(r.report.result == ts::outcome::done);
        check_bystanders_idle(r, crew);
        check_exclusive_once(r);
        CHECK(check_then_order_team(r) > 0);
        check_heard_once(r, false);
        if (base.name == "relay_flaky") {
          // The OR completes one alternative: flaky then tail, or alt.
          CHECK(r.count("tail", "end") + r.count("alt", "end") == 1);
        } else {
          CHECK(r.count("pick_x", "end") + r.count("pick_y", "end") == 1);
          CHECK(peak_engaged(r, "lift") <= 2);
          CHECK(r.count("hold", "released") == 1);
        }
      }
    }
  }
}

SCENARIO("FAILED and the withdrawals it causes reach every robot once", "[team][relay][failed]") {
  temp_dir dir;
  auto spec = scenario_from(dir, failing_yaml);
  for (int robots : {5, 10, 74, 100}) {
    GIVEN(robots << " identical robots, virtual clock") {
      auto one = run(spec, options(virtual_clock, robots, 1));
      THEN("bad and j1 are FAILED on every robot once, the OR turns to good, j2 is done") {
        INFO(dump_brief(one));
        REQUIRE(one.report.result == ts::outcome::done);
        CHECK(one.count("bad", "failed") == static_cast<size_t>(robots));
        CHECK(one.count("j1", "failed") == static_cast<size_t>(robots));
        CHECK(one.count("x", "start") == 0);
        CHECK(one.count("good", "end") == 1);
        CHECK(one.count("j2", "end") == 1);
        CHECK(one.count("bad", "end") == 0);
        CHECK(one.count("j1", "end") == 0);
        check_exclusive_once(one);
        check_heard_once(one, true);
        check_same_run(one, run(spec, options(virtual_clock, robots, 2)));
      }
    }
  }
  GIVEN("74 robots, real clock at speed 20") {
    for (int threads : {1, 2}) {
      auto r = run_bounded(spec, options(real_clock, 74, threads, 1, 20), deadline_s);
      INFO(threads << " thread(s)\n" << dump_brief(r));
      REQUIRE(r.report.result == ts::outcome::done);
      CHECK(r.count("good", "end") == 1);
      CHECK(r.count("j2", "end") == 1);
      CHECK(r.count("x", "end") == 0);
      check_exclusive_once(r);
      check_heard_once(r, false);
    }
  }
}

SCENARIO("real clock: a burst of short jobs for everyone at once with claims crossing the relay trees",
         "[team][relay][real][burst]") {
  // Observed (this machine, 2 cores; `teamtree run` of this scenario with -n): with 586 robots, 1
  // thread, speed 100, jobs completed twice in 10 of 10 runs; 300 robots, 2 threads, speed 50:
  // 14 of 20, speed 10: 3 of 10. The same runs at e59c4ee (direct sends, before the relay
  // tree): none in 10 to 20 each. 586 robots run at speed 50, not 100: at 100, with the
  // suite and a build beside it on two cores, one run in a full suite completed two of the OR's
  // alternatives (a 2.7 ms-wall gap between the starts; not reproduced in 3 + 3 runs of this
  // and the older code alone): past what the machine follows, a claim in one process can
  // arrive after the window (session 13's note). In CI (300 robots, 2 threads, speed 50,
  // beside the fuzz test) one robot completed all three, one after another: its OR copy, run
  // late, had not read the first one's start when its robot started the second. Since then a
  // run counts once its parent has answered its start, and claims are answered in one process
  // too (docs/semantics.md §3, §5; docs/design-notes.md, "A team in one process past what the
  // machine follows", which also names the race still open).
  temp_dir dir;
  auto spec = scenario_from(dir, burst_yaml());
  struct variant {
    int robots, threads;
    double speed;
    int repeats;
  };
  for (auto v :
       {variant{10, 1, 50, 1}, variant{10, 2, 50, 1}, variant{74, 1, 50, 1}, variant{74, 2, 50, 1},
        variant{300, 1, 50, 2}, variant{300, 2, 50, 2}, variant{586, 1, 50, 2}, variant{586, 2, 50, 2}}) {
    WHEN(v.robots << " robots, " << v.threads << " thread(s), speed " << v.speed) {
      THEN("every job is done once, one alternative of the OR, no step early; conflicts were settled") {
        for (int rep = 0; rep < v.repeats; ++rep) {
          auto r = run_bounded(spec, options(real_clock, v.robots, v.threads, 1, v.speed), deadline_s);
          INFO("repeat " << rep << "\n" << duplicated_runs(r) << dump_brief(r));
          REQUIRE(r.report.result == ts::outcome::done);
          check_exclusive_once(r);
          CHECK(r.count("k1", "end") + r.count("k2", "end") + r.count("k3", "end") == 1);
          CHECK(check_then_order_team(r) > 0);
          CHECK(static_cast<size_t>(r.report.conflicts) == aborts_with(r, "conflict"));
          for (const auto& lr : leaf_runs(r)) {
            INFO(r.tree.at(lr.node).label() << " on " << robot_id_of(r, lr.robot) << " from " << lr.from);
            CHECK(!lr.closed_by.empty());  // every run ended: done, or aborted, or adopted
          }
          check_heard_once(r, false);
        }
      }
    }
  }
}

SCENARIO("the best-placed robot is the one farthest away in the relay tree", "[team][relay][suitability]") {
  temp_dir dir;
  auto spec = scenario_from(dir, best_far_yaml());
  REQUIRE(ta::relay_hops(0, 73, 74) == 3);
  GIVEN("the virtual clock") {
    auto r = run(spec, options(virtual_clock, 0, 2));
    THEN("r74 does the job, at once, and nobody else starts it") {
      INFO(dump_brief(r));
      REQUIRE(r.report.result == ts::outcome::done);
      CHECK(starters(r, "job") == ids({"r74"}));
      CHECK(r.first("job", "start") == Approx(1.0));
      CHECK(r.report.makespan == Approx(4.0));
      CHECK(r.report.conflicts == 0);
      check_heard_once(r, true);
    }
  }
  for (int threads : {1, 2}) GIVEN("the real clock at speed 20, " << threads << " thread(s)") {
      auto r = run_bounded(spec, options(real_clock, 0, threads, 1, 20), deadline_s);
      THEN("r74 completes the job; anyone else who started it gave way") {
        INFO(dump_brief(r));
        REQUIRE(r.report.result == ts::outcome::done);
        CHECK(finishers(r, "job") == ids({"r74"}));
        CHECK(r.count("job", "end") == 1);
        check_exclusive_once(r);
        check_heard_once(r, false);
      }
    }
}

SCENARIO("joint work in a big team: carry_and_pour with 10 and 74 robots", "[team][relay][joint]") {
  auto spec = load_file(config("carry_and_pour_4robots.yaml"));
  for (int robots : {10, 74}) {
    GIVEN(robots << " robots, virtual clock") {
      auto one = run(spec, options(virtual_clock, robots, 1));
      THEN("2 to 3 carry the table, never more; pour and hold on different robots or not, once each") {
        INFO(dump_brief(one));
        REQUIRE(one.report.result == ts::outcome::done);
        CHECK(peak_engaged(one, "carry_table") <= 3);
        auto engaged = engaged_at_completion(one, "carry_table");
        CHECK(engaged.size() >= 2);
        CHECK(engaged.size() <= 3);
        check_exclusive_once(one);
        CHECK(check_then_order_team(one) > 0);
        check_heard_once(one, true);
        check_same_run(one, run(spec, options(virtual_clock, robots, 2)));
      }
    }
    GIVEN(robots << " robots, real clock at speed 20") {
      auto r = run_bounded(spec, options(real_clock, robots, 2, 1, 20), deadline_s);
      THEN("done; 2 to 3 engaged when the carry completed") {
        INFO(dump_brief(r));
        REQUIRE(r.report.result == ts::outcome::done);
        auto engaged = engaged_at_completion(r, "carry_table");
        CHECK(engaged.size() >= 2);
        CHECK(engaged.size() <= 3);
        check_exclusive_once(r);
        CHECK(check_then_order_team(r) > 0);
        check_heard_once(r, false);
      }
    }
  }
}

SCENARIO("virtual-clock traces do not depend on the thread count: an oracle scenario with 74 robots",
         "[team][relay][virtual][determinism]") {
  // §7: a virtual-clock run depends on the scenario and the seed alone, not on threads: the
  // same trace and the same report. Found by this test: with 2 threads a goal of one robot
  // traced `inactive` and then `done` at one instant where with 1 thread it went straight to
  // `done` (two children's reports in either order), on the relay tree and before it (e59c4ee,
  // direct sends), from 5 robots up; goals' statuses are now traced where each step settled.
  auto spec = load_file(
      (teamtree::testing::source_dir() / "tests" / "oracle" / "cases" / "new" / "virtual_seed_1015.yaml")
          .string());
  GIVEN("virtual_seed_1015 with 74 identical robots") {
    auto one = run(spec, options(virtual_clock, 74, 1));
    REQUIRE(one.report.result == ts::outcome::done);
    THEN("2 threads, 3 times, give the trace of 1 thread") {
      for (int rep = 0; rep < 3; ++rep) {
        auto two = run(spec, options(virtual_clock, 74, 2));
        INFO("repeat " << rep << "; first difference: " << first_difference(one.jsonl(), two.jsonl()));
        CHECK(comparable_json(one.report, false).dump() == comparable_json(two.report, false).dump());
        CHECK(one.jsonl() == two.jsonl());
      }
    }
  }
}
