// WHILE across robots in one process (docs/semantics.md §3, §4, issue 8): "c is achieved" is team
// knowledge, so one robot maintains c while another runs x; losing c (a world event, or another
// behavior's `!c` effect) suspends x on whichever robot runs it, keeping its progress, until c
// holds again; x DONE anywhere releases c on its holder. Both clocks; teams of 1, 2, 3 and 6;
// joint x, joint c; a WHILE inside a THEN inside a WHILE. Every run has a deadline.

#include <catch2/catch.hpp>

#include "../run/bounded_run.hpp"
#include "team_support.hpp"

using namespace teamtree::testing::team;
using teamtree::testing::temp_dir;

namespace {

// Real-clock runs here: speed 10 (a world second is 100 ms of wall time), and speed 5 where
// instants matter (loss and resume). A loaded 2-core machine fires timers late, sometimes by a
// few hundred milliseconds, never early: real-clock makespans are checked to be no less than
// the work on their critical path (and not absurdly more); instants are checked relative to
// what caused them (a suspension to the loss, a resumption to c achieved again), within
// `tolerance(clock)` world seconds, where the wrong behavior would be off by 3 s or more.
constexpr double real_speed = 10;
constexpr double timing_speed = 5;
double tolerance(tt::clock_kind c) {
  return c == virtual_clock ? 1e-9 : 1.5;
}
constexpr double deadline_s = 30;

ts::run_options opts(tt::clock_kind clock, int robots = 0, double speed = real_speed) {
  auto o = options(clock, robots, 2, 1, speed);
  if (clock == real_clock) o.stall_timeout_s = 1.0;
  return o;
}

// Virtual clock: exactly `expected`. Real clock: at least `expected` (the critical path), and
// within 5 world seconds of it.
void check_makespan(const run_result& r, tt::clock_kind clock, double expected) {
  if (clock == virtual_clock) {
    CHECK(r.report.makespan == Approx(expected));
  } else {
    CHECK(r.report.makespan >= expected - 1e-3);
    CHECK(r.report.makespan <= expected + 5.0);
  }
}

// The issue's pour: one behavior resource (body) for all; fetch 2 s, hold 1 s to achieve, pour 3 s.
const char* pour_yaml = R"Y(scenario: pour_across
task:
  task: pour_across
  tree: "fetch THEN (pour WHILE hold)"
  behaviors:
    fetch: {duration: 2}
    pour: {duration: 3}
    hold: {kind: maintain, condition: cup_held, duration: 1}
robots: [{id: r1}, {id: r2}]
world: {predicates: {cup_held: false}}
)Y";

// One robot that can hold with its hand while its body pours.
const char* pour_one_robot_yaml = R"Y(scenario: pour_one_robot
task:
  task: pour_one_robot
  tree: "fetch THEN (pour WHILE hold)"
  behaviors:
    fetch: {duration: 2}
    pour: {duration: 3}
    hold: {kind: maintain, condition: cup_held, duration: 1, resources: [hand]}
robots: [{id: r1}]
world: {predicates: {cup_held: false}}
)Y";

// The kitchen: only r2 (the higher index) can hold the bowl, only r1 and r3 can stir.
const char* kitchen_yaml = R"Y(scenario: kitchen
task:
  task: kitchen
  tree: "stir WHILE hold_bowl"
  behaviors:
    stir: {duration: 4, capabilities: [whisk]}
    hold_bowl: {kind: maintain, condition: bowl_held, duration: 1, capabilities: [grip]}
robots:
  - {id: r1, capabilities: [whisk]}
  - {id: r2, capabilities: [grip]}
  - {id: r3, capabilities: [whisk]}
world: {predicates: {bowl_held: false}}
)Y";

// Loss by a world event: r2 alone can hold, r1 alone can pour. fetch 0–2, hold 2–4, pour from 4
// (6 s); at t=7 (3 s into pour) the world drops the cup: hold restores it in 2 s (7–9), pour
// resumes at 9 with 3 s left and ends at 12. Progress lost would end it at 15.
const char* loss_event_yaml = R"Y(scenario: loss_by_event
task:
  task: loss_by_event
  tree: "fetch THEN (pour WHILE hold)"
  behaviors:
    fetch: {duration: 2}
    pour: {duration: 6, capabilities: [spout]}
    hold: {kind: maintain, condition: cup_held, duration: 2, capabilities: [grip]}
robots:
  - {id: r1, capabilities: [spout]}
  - {id: r2, capabilities: [grip]}
world: {predicates: {cup_held: false}}
events: [{at: 7, set: {cup_held: false}}]
)Y";

// Loss by an effect: r3 naps 0–5 then bumps the cup 5–7 (effect !cup_held). Same instants as
// loss_by_event: pour 4–7, suspended 7–9, ends at 12.
const char* loss_effect_yaml = R"Y(scenario: loss_by_effect
task:
  task: loss_by_effect
  tree: "(fetch THEN (pour WHILE hold)) AND (nap THEN bump)"
  behaviors:
    fetch: {duration: 2, capabilities: [spout]}
    pour: {duration: 6, capabilities: [spout]}
    hold: {kind: maintain, condition: cup_held, duration: 2, capabilities: [grip]}
    nap: {duration: 5, capabilities: [knock]}
    bump: {duration: 2, capabilities: [knock], effects: ["!cup_held"]}
robots:
  - {id: r1, capabilities: [spout]}
  - {id: r2, capabilities: [grip]}
  - {id: r3, capabilities: [knock]}
world: {predicates: {cup_held: false}}
)Y";

// Joint x: two robots carry while a third holds. fetch 0–2, hold 2–3, carry 3–7.
const char* joint_x_yaml = R"Y(scenario: joint_x
task:
  task: joint_x
  tree: "fetch THEN (carry WHILE hold)"
  behaviors:
    fetch: {duration: 2}
    carry: {duration: 4, collaboration: joint, min_agents: 2, max_agents: 2}
    hold: {kind: maintain, condition: door_held, duration: 1}
robots: [{id: r1}, {id: r2}, {id: r3}]
world: {predicates: {door_held: false}}
)Y";

// Joint c: two robots steady the cup together while a third pours. fetch 0–2, steady 2–3
// (joint: it makes progress only with both engaged), pour 3–6.
const char* joint_c_yaml = R"Y(scenario: joint_c
task:
  task: joint_c
  tree: "fetch THEN (pour WHILE steady)"
  behaviors:
    fetch: {duration: 2}
    pour: {duration: 3}
    steady: {kind: maintain, condition: cup_steady, duration: 1, collaboration: joint, min_agents: 2, max_agents: 2}
robots: [{id: r1}, {id: r2}, {id: r3}]
world: {predicates: {cup_steady: false}}
)Y";

// Nested: (prep THEN (pour WHILE hold_cup)) WHILE hold_tray. hold_tray 0–1, prep 1–3,
// hold_cup 3–4, pour 4–7: three robots at once (tray, cup, pour).
const char* nested_yaml = R"Y(scenario: nested
task:
  task: nested
  tree: "(prep THEN (pour WHILE hold_cup)) WHILE hold_tray"
  behaviors:
    prep: {duration: 2}
    pour: {duration: 3}
    hold_cup: {kind: maintain, condition: cup_held, duration: 1}
    hold_tray: {kind: maintain, condition: tray_held, duration: 1}
robots: [{id: r1}, {id: r2}, {id: r3}]
world: {predicates: {cup_held: false, tray_held: false}}
)Y";

// Nested, and the OUTER condition is lost while pour runs: hold_tray 0–3, prep 3–5, hold_cup
// 5–6, pour from 6 (6 s); the tray drops at t=9 (3 s into pour) and hold_tray restores it
// 9–12; pour (under the THEN under the outer WHILE) is suspended 9–12 and ends at 15, not 12
// (never suspended) nor 18 (restarted).
const char* nested_loss_yaml = R"Y(scenario: nested_loss
task:
  task: nested_loss
  tree: "(prep THEN (pour WHILE hold_cup)) WHILE hold_tray"
  behaviors:
    prep: {duration: 2}
    pour: {duration: 6}
    hold_cup: {kind: maintain, condition: cup_held, duration: 1}
    hold_tray: {kind: maintain, condition: tray_held, duration: 3}
robots: [{id: r1}, {id: r2}, {id: r3}]
world: {predicates: {cup_held: false, tray_held: false}}
events: [{at: 9, set: {tray_held: false}}]
)Y";

// The robot(s) that achieved maintenance leaf `name` (its "achieved" events).
std::set<int> holders(const run_result& r, const std::string& name) {
  return robots_with(r, name, "achieved");
}

// The robot that completed leaf `name` (exactly one `end`), or -1.
int finisher(const run_result& r, const std::string& name) {
  auto ends = r.events(name, "end");
  return ends.size() == 1 ? ends.front().robot : -1;
}

tt::node_index leaf_index(const run_result& r, const std::string& name) {
  for (tt::node_index i = 0; i < static_cast<tt::node_index>(r.tree.size()); ++i)
    if (r.tree.at(i).is_leaf() && r.tree.at(i).label() == name) return i;
  return -1;
}

// Every pair of runs on one robot that overlap in time and share a resource (§5: a robot runs
// several behaviors at once only when their resources do not overlap).
std::vector<std::string> resource_overlaps(const run_result& r) {
  std::vector<std::string> out;
  auto runs = leaf_runs(r);
  for (size_t i = 0; i < runs.size(); ++i)
    for (size_t j = i + 1; j < runs.size(); ++j) {
      const auto &a = runs[i], &b = runs[j];
      if (a.robot != b.robot || a.node == b.node) continue;
      const double a_to = a.closed_by.empty() ? 1e18 : a.to, b_to = b.closed_by.empty() ? 1e18 : b.to;
      if (!(a.from < b_to && b.from < a_to)) continue;
      const auto& ra = r.tree.at(a.node).behavior.resources;
      const auto& rb = r.tree.at(b.node).behavior.resources;
      for (const auto& x : ra)
        if (std::find(rb.begin(), rb.end(), x) != rb.end()) {
          std::ostringstream m;
          m << robot_id(r, a.robot) << " ran " << r.tree.at(b.node).label() << " from " << b.from << " while "
            << r.tree.at(a.node).label() << " (" << a.from << "–" << a_to << ") held '" << x << "'";
          out.push_back(m.str());
        }
    }
  return out;
}

// Common to every completed WHILE: no robot ran two behaviors on one resource at once; x (`x`)
// started only after c (`c`) was achieved somewhere and
// was completed once (a joint x: by each robot engaged, all at one instant); c was released
// when x was done: on a holder ("released"), the other holders of a joint c stopping then too
// (released, or the holder's DONE adopted), never aborted; every holder is credited with c.
void check_while_done(const run_result& r, const std::string& x, const std::string& c, bool joint_x = false) {
  REQUIRE(r.report.result == ts::outcome::done);
  CHECK(r.report.duplicates == 0);
  CHECK(resource_overlaps(r).empty());
  auto x_ends = r.times(x, "end");
  REQUIRE_FALSE(x_ends.empty());
  if (!joint_x) CHECK(x_ends.size() == 1);
  const double x_end = x_ends.front();
  auto achieved = r.index_of(c, "achieved");
  auto x_start = r.index_of(x, "start");
  REQUIRE(achieved >= 0);
  REQUIRE(x_start >= 0);
  CHECK(achieved < x_start);
  CHECK(*r.first(c, "achieved") <= *r.first(x, "start"));
  auto released = robots_with(r, c, "released");
  CHECK_FALSE(released.empty());
  for (int h : released) CHECK(holders(r, c).count(h) == 1);
  for (double t : r.times(c, "released")) CHECK(t >= x_end - 1e-9);
  // The only abort allowed: a joint c's trim (docs/semantics.md §5), when a robot engaged before
  // it heard that max_agents teammates already were (real clock, many robots, busy machine).
  for (const auto& e : r.events(c, "abort")) {
    INFO("abort of " << c << " on " << robot_id(r, e.robot) << ": " << e.detail);
    CHECK(e.detail.find("withdraws") != std::string::npos);
  }
  for (int h : holders(r, c)) {
    INFO("holder " << robot_id(r, h) << " of " << c);
    bool stopped = false;
    for (const auto& e : r.events(c))
      if (e.robot == h && (e.event == "released" || e.event == "done") && e.t >= x_end - 1e-9) stopped = true;
    CHECK(stopped);
    const auto& done = r.report.robots.at(static_cast<size_t>(h)).behaviors;
    CHECK(std::find(done.begin(), done.end(), c) != done.end());
  }
}

// Loss and resume of c (`c`, held by robot `holder`) while x (`x`, run by robot `runner`, of
// duration `x_s` at speed 1) runs, as the trace shows it whatever the clock: c lost once, on its
// holder; x suspended once, on its runner, at once (within tolerance); resumed once when c is
// achieved again, no sooner than restoring c takes after its loss (`restore_s`); x started once (suspended,
// not aborted and restarted) and made `x_s` of progress in all — not more (restarted: 3 s more
// here), and never while c was lost.
void check_loss_and_resume(const run_result& r, tt::clock_kind clock, const std::string& x, int runner,
                           const std::string& c, int holder, double x_s, double restore_s) {
  const double tol = tolerance(clock);
  check_while_done(r, x, c);
  CHECK(holders(r, c) == std::set<int>{holder});
  CHECK(finisher(r, x) == runner);
  CHECK(r.count(x, "start") == 1);
  CHECK(r.count(x, "abort") == 0);
  auto lost = r.events(c, "lost");
  REQUIRE(lost.size() == 1);
  CHECK(lost[0].robot == holder);
  auto achieved = r.times(c, "achieved");
  REQUIRE(achieved.size() == 2);
  auto susp = r.events(x, "suspend");
  REQUIRE(susp.size() == 1);
  CHECK(susp[0].robot == runner);
  CHECK(susp[0].t >= lost[0].t - 1e-9);
  CHECK(susp[0].t <= lost[0].t + tol);
  auto res = r.events(x, "resume");
  REQUIRE(res.size() == 1);
  CHECK(res[0].robot == runner);
  CHECK(res[0].t >= achieved[1] - 1e-9);
  CHECK(res[0].t <= achieved[1] + tol);
  CHECK(res[0].t - lost[0].t >= restore_s - 1e-3);  // c restored from its loss
  const double progress = progress_time(r, runner, leaf_index(r, x));
  CHECK(progress >= x_s - 1e-3);
  CHECK(progress <= x_s + tol);
}

}  // namespace

SCENARIO("a WHILE whose arms are on different robots: one holds, the other pours", "[team][while][across]") {
  temp_dir dir;
  GIVEN("fetch THEN (pour WHILE hold) on the default resource, two robots") {
    auto spec = scenario_from(dir, pour_yaml);
    for (auto clock : {virtual_clock, real_clock}) {
      WHEN("it runs with the " << clock_name(clock) << " clock") {
        auto r = run_bounded(spec, opts(clock), deadline_s);
        INFO(dump_brief(r));
        THEN("r1 fetches, one robot holds, the OTHER pours, hold is released; done at 6") {
          check_while_done(r, "pour", "hold");
          CHECK(finishers(r, "fetch") == std::set<std::string>{"r1"});
          auto h = holders(r, "hold");
          REQUIRE(h.size() == 1);
          int pourer = finisher(r, "pour");
          REQUIRE(pourer >= 0);
          CHECK(h.count(pourer) == 0);
          CHECK(r.count("pour", "start") == 1);
          CHECK(r.count("pour", "suspend") == 0);
          check_makespan(r, clock, 6.0);
          CHECK_THAT(r.report.reason, !Catch::Contains("resources busy"));
          if (clock == virtual_clock) {
            CHECK(r.times("hold", "achieved") == std::vector<double>{3.0});
            CHECK(r.times("pour", "start") == std::vector<double>{3.0});
            CHECK(r.report.conflicts == 0);
          }
        }
      }
    }
  }
  GIVEN("the same task run by 6 identical robots") {
    auto spec = scenario_from(dir, pour_yaml);
    for (auto clock : {virtual_clock, real_clock}) {
      WHEN("it runs with the " << clock_name(clock) << " clock") {
        auto r = run_bounded(spec, opts(clock, 6), deadline_s);
        INFO(dump_brief(r));
        THEN("one robot holds, another pours, nobody else holds; done at 6") {
          check_while_done(r, "pour", "hold");
          auto h = holders(r, "hold");
          REQUIRE(h.size() == 1);
          int pourer = finisher(r, "pour");
          REQUIRE(pourer >= 0);
          CHECK(h.count(pourer) == 0);
          CHECK(r.count("fetch", "end") == 1);
          check_makespan(r, clock, 6.0);
          if (clock == virtual_clock) {
            CHECK(r.count("hold", "start") == 1);
            CHECK(r.count("pour", "start") == 1);
            CHECK(r.report.conflicts == 0);
          }
        }
      }
    }
  }
  GIVEN("one robot that holds with its hand and pours with its body") {
    auto spec = scenario_from(dir, pour_one_robot_yaml);
    for (auto clock : {virtual_clock, real_clock}) {
      WHEN("it runs with the " << clock_name(clock) << " clock") {
        auto r = run_bounded(spec, opts(clock), deadline_s);
        INFO(dump_brief(r));
        THEN("it holds and pours at once; done at 6") {
          check_while_done(r, "pour", "hold");
          check_makespan(r, clock, 6.0);
        }
      }
    }
  }
}

SCENARIO("the kitchen: the robot able to hold holds, a robot able to stir stirs",
         "[team][while][across][capability]") {
  temp_dir dir;
  GIVEN("stir WHILE hold_bowl; only r2 has grip, r1 and r3 have whisk") {
    auto spec = scenario_from(dir, kitchen_yaml);
    for (auto clock : {virtual_clock, real_clock}) {
      WHEN("it runs with the " << clock_name(clock) << " clock") {
        auto r = run_bounded(spec, opts(clock), deadline_s);
        INFO(dump_brief(r));
        THEN("r2 holds the bowl, r1 or r3 stirs (once), the bowl is released; done at 5") {
          check_while_done(r, "stir", "hold_bowl");
          CHECK(holders(r, "hold_bowl") == std::set<int>{1});
          int stirrer = finisher(r, "stir");
          CHECK((stirrer == 0 || stirrer == 2));
          CHECK(capability_violations(r).empty());
          check_makespan(r, clock, 5.0);
        }
      }
    }
  }
}

SCENARIO("losing c suspends x on the robot that runs it, which resumes with its progress when c holds again",
         "[team][while][across][loss]") {
  temp_dir dir;
  struct variant {
    const char* what;
    const char* yaml;
  };
  for (const auto& v : {variant{"a world event clears cup_held at t=7", loss_event_yaml},
                        variant{"r3's bump (effect !cup_held) ends at t=7", loss_effect_yaml}}) {
    GIVEN("r2 holds the cup, r1 pours (6 s from t=4), and " << v.what) {
      auto spec = scenario_from(dir, v.yaml);
      for (auto clock : {virtual_clock, real_clock}) {
        WHEN("it runs with the " << clock_name(clock) << " clock") {
          auto r = run_bounded(spec, opts(clock, 0, timing_speed), deadline_s);
          INFO(dump_brief(r));
          THEN(
              "hold reports lost, pour is suspended on r1 at once, resumed when hold is achieved again, "
              "and ends with 6 s of progress in all") {
            check_loss_and_resume(r, clock, "pour", 0, "hold", 1, 6.0, 2.0);
            if (clock == virtual_clock) {  // the instants, exactly
              CHECK(r.times("hold", "lost") == std::vector<double>{7.0});
              CHECK(r.times("pour", "suspend") == std::vector<double>{7.0});
              CHECK(r.times("pour", "resume") == std::vector<double>{9.0});
              CHECK(r.times("pour", "end") == std::vector<double>{12.0});
              check_makespan(r, clock, 12.0);
            }
          }
        }
      }
    }
  }
}

SCENARIO("a joint x runs while a third robot holds c", "[team][while][across][joint]") {
  temp_dir dir;
  auto spec = scenario_from(dir, joint_x_yaml);
  for (int robots : {0, 6}) {
    GIVEN("fetch THEN (carry WHILE hold), carry joint for exactly 2, " << (robots ? "6" : "3") << " robots") {
      for (auto clock : {virtual_clock, real_clock}) {
        WHEN("it runs with the " << clock_name(clock) << " clock") {
          auto r = run_bounded(spec, opts(clock, robots), deadline_s);
          INFO(dump_brief(r));
          THEN("two robots other than the holder carry, the holder releases; done at 7") {
            check_while_done(r, "carry", "hold", true);
            auto h = holders(r, "hold");
            REQUIRE(h.size() == 1);
            auto carriers = engaged_at_completion(r, "carry");
            CHECK(carriers.size() == 2);
            for (int c : carriers) CHECK(h.count(c) == 0);
            CHECK(peak_engaged(r, "carry") <= 2);
            check_makespan(r, clock, 7.0);
          }
        }
      }
    }
  }
}

SCENARIO("a joint c held by two robots while a third runs x", "[team][while][across][joint]") {
  temp_dir dir;
  auto spec = scenario_from(dir, joint_c_yaml);
  // 6 robots with the real clock: see the [bug] scenario at the end of this file.
  for (int robots : {0, 6}) {
    GIVEN("fetch THEN (pour WHILE steady), steady a joint maintain for exactly 2, " << (robots ? "6" : "3")
                                                                                    << " robots") {
      for (auto clock : {virtual_clock, real_clock}) {
        if (robots == 6 && clock == real_clock) continue;
        WHEN("it runs with the " << clock_name(clock) << " clock") {
          auto r = run_bounded(spec, opts(clock, robots), deadline_s);
          INFO(dump_brief(r));
          THEN("two robots steady the cup, a third pours, both holders stop when pour is done; done at 6") {
            check_while_done(r, "pour", "steady");
            auto engaged = starters(r, "steady");
            CHECK(peak_engaged(r, "steady") == 2);
            int pourer = finisher(r, "pour");
            REQUIRE(pourer >= 0);
            CHECK(engaged.count(robot_id(r, pourer)) == 0);
            // every robot that steadied until pour was done released it
            CHECK(holders(r, "steady").size() == 2);
            // steady needs both: achieved no earlier than the second robot's start + 1 s
            std::map<int, double> first_start;
            for (const auto& lr : runs_of(r, "steady"))
              if (!first_start.count(lr.robot)) first_start[lr.robot] = lr.from;
            std::vector<double> starts;
            for (const auto& [rb, t] : first_start) starts.push_back(t);
            std::sort(starts.begin(), starts.end());
            REQUIRE(starts.size() >= 2);
            CHECK(*r.first("steady", "achieved") >= starts[1] + 1.0 - tolerance(clock));
            check_makespan(r, clock, 6.0);
          }
        }
      }
    }
  }
}

SCENARIO("a WHILE inside a THEN inside a WHILE: three robots hold the tray, hold the cup and pour",
         "[team][while][across][nested]") {
  temp_dir dir;
  auto spec = scenario_from(dir, nested_yaml);
  for (int robots : {0, 6}) {
    GIVEN("(prep THEN (pour WHILE hold_cup)) WHILE hold_tray, " << (robots ? "6" : "3") << " robots") {
      for (auto clock : {virtual_clock, real_clock}) {
        WHEN("it runs with the " << clock_name(clock) << " clock") {
          auto r = run_bounded(spec, opts(clock, robots), deadline_s);
          INFO(dump_brief(r));
          THEN("tray, cup and pour on three different robots; both holds released; done at 7") {
            check_while_done(r, "pour", "hold_cup");
            check_while_done(r, "pour", "hold_tray");
            CHECK(r.index_of("hold_tray", "achieved") < r.index_of("prep", "start"));
            auto tray = holders(r, "hold_tray");
            auto cup = holders(r, "hold_cup");
            REQUIRE(tray.size() == 1);
            REQUIRE(cup.size() == 1);
            int pourer = finisher(r, "pour");
            REQUIRE(pourer >= 0);
            CHECK(*tray.begin() != *cup.begin());
            CHECK(*tray.begin() != pourer);
            CHECK(*cup.begin() != pourer);
            check_makespan(r, clock, 7.0);
          }
        }
      }
    }
  }
  GIVEN("the same with longer holds and pour, the tray dropped at t=9 while pour runs (3 robots)") {
    auto lossy = scenario_from(dir, nested_loss_yaml, "nested_loss.yaml");
    for (auto clock : {virtual_clock, real_clock}) {
      WHEN("it runs with the " << clock_name(clock) << " clock") {
        auto r = run_bounded(lossy, opts(clock, 0, timing_speed), deadline_s);
        INFO(dump_brief(r));
        THEN(
            "pour, two levels below the outer WHILE, is suspended while the tray is down; one start, 6 s of "
            "progress") {
          check_while_done(r, "pour", "hold_tray");
          REQUIRE(holders(r, "hold_tray").size() == 1);
          check_loss_and_resume(r, clock, "pour", finisher(r, "pour"), "hold_tray",
                                *holders(r, "hold_tray").begin(), 6.0, 3.0);
          if (clock == virtual_clock) {
            CHECK(r.times("pour", "suspend") == std::vector<double>{9.0});
            CHECK(r.times("pour", "resume") == std::vector<double>{12.0});
            CHECK(r.times("pour", "end") == std::vector<double>{15.0});
          }
        }
      }
    }
  }
}

SCENARIO("a robot holding a joint c never also runs x on the same resource",
         "[team][while][across][joint][bug]") {
  // §5: a robot runs several behaviors at once only when their resources do not overlap. Seen
  // with the real clock, 6 robots, now and then (more often on a loaded machine): r2, engaged
  // in the joint maintain steady (body), is the first to achieve it and starts pour (body) at
  // once, holding and pouring with one body ("r2 achieved steady (0.1.1)" at 3.04, "r2 start pour
  // (0.1.0)" at 3.04, "r2 released steady" at 6.04; robot r2: busy 4.01 s).
  temp_dir dir;
  auto spec = scenario_from(dir, joint_c_yaml);
  GIVEN("fetch THEN (pour WHILE steady), steady a joint maintain for exactly 2, 6 robots") {
    WHEN("it runs 30 times with the real clock") {
      THEN("every time, pour runs on a robot that does not hold steady") {
        for (int rep = 0; rep < 30; ++rep) {
          auto r = run_bounded(spec, opts(real_clock, 6), deadline_s);
          INFO("repetition " << rep << "\n" << dump_brief(r));
          std::string overlaps;
          for (const auto& o : resource_overlaps(r)) overlaps += o + "\n";
          INFO("overlaps:\n" << overlaps);
          CHECK(overlaps.empty());
          check_while_done(r, "pour", "steady");
          CHECK(holders(r, "steady").size() == 2);
          CHECK(holders(r, "steady").count(finisher(r, "pour")) == 0);
          if (!overlaps.empty()) break;
        }
      }
    }
  }
}
