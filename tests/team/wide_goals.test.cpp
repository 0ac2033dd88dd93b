// Wide goals (docs/design-notes.md, session 16: "A wide goal's report costs what it changes" and
// "Two words to the robot fewer a step").
//
// A THEN or an AND of more than four children no longer passes over all its children at each
// child's report: it visits the children touched since its last pass and, for a THEN, the window
// around its first child not DONE (then and now). If that shortcut were wrong a child would miss
// an activation (a step never enabled: a stall) or keep a stale one (a step started early, out of
// THEN order, or twice). And a leaf no longer tells its robot its level while not enabled: the
// robot asks its leaves only when it must explain a stall; if that were wrong a stall reason would
// no longer name the leaves that wait ("… is not enabled anywhere: its WHILE … waits for …"), or
// the explanation would never come.
//
// So this file runs, through sim::run_scenario (and once `teamtree launch`), wide THENs (12 to 100
// steps) and wide ANDs (10 to 60 children), alone and nested (AND of THENs, THEN of ANDs, a THEN
// under a WHILE whose condition the world takes away and the robot restores, a THEN as an OR's
// alternative whose other alternative fails, THENs and ANDs that are exclusive goals), with teams
// of 1, 2, 3, 8 and 9 robots, both clocks, 1 and 2 scheduler threads, several lookaheads and
// failures that are retried; and asserts what docs/semantics.md promises: outcome done, every leaf
// completed exactly once and heard once by every robot, no step of a THEN started before all its
// earlier siblings were DONE (on any robot), virtual-clock runs that repeat exactly, that do not
// depend on the lookahead, and that agree with the oracle (tests/oracle: a second, sequential
// implementation); and wide tasks that cannot go on stall within stall_timeout naming the right
// leaves. Every run has a deadline.
//
// The scenario tagged [bug] shows an open runtime bug found on the way, not of the wide goals: an
// exclusive goal whose claimant is outranked (§5 spreading) by an idle teammate that may not
// enter it stalls (see its comment); it is expected to fail ([!shouldfail]) until that is fixed.

#include <catch2/catch.hpp>

#include "wide_goals_support.hpp"

using namespace teamtree::testing::wide_goals;

// ---------------------------------------------------------------------------------------------
// Wide THENs.

SCENARIO("a wide THEN is done step by step, each step once, by teams of 1, 2 and 8, in both clocks",
         "[team][wide][then]") {
  for (int n : {12, 40, 100}) {
    for (int team : {1, 2, 8}) {
      GIVEN("a THEN of " << n << " steps and " << team << " robot(s)") {
        auto s = load(chain(n, team, false));
        for (int threads : {1, 2}) {
          WHEN("it runs with the virtual clock and " << threads << " thread(s)") {
            auto r = run_it(s, with(virtual_clock, threads));
            THEN("done, in order, each step started and completed once, with no gap between steps") {
              check_done(r, true);
              check_started_once(r);
              CHECK(r.report.makespan == Approx(sum_of_durations(n)));
            }
          }
        }
        WHEN("it runs with the real clock (speed 100) and 2 threads") {
          auto r = run_it(s, with(real_clock, 2));
          THEN("done, in order, each step completed once") {
            check_done(r, false);
            CHECK(r.report.makespan >= sum_of_durations(n) - 1e-6);
          }
        }
      }
    }
  }
}

SCENARIO("a wide THEN handed from robot to robot at every step (each DONE crosses the team first)",
         "[team][wide][then][handoff]") {
  for (auto [n, team] : {std::pair{40, 2}, std::pair{40, 3}, std::pair{60, 9}}) {
    GIVEN("a THEN of " << n << " steps where step i needs capability c(i mod " << team << "), " << team
                       << " robots") {
      auto s = load(chain(n, team, true));
      WHEN("it runs with the virtual clock") {
        auto r = run_it(s, with(virtual_clock, 2));
        THEN("done in order with every step on its robot, and no time lost between steps") {
          check_done(r, true);
          check_started_once(r);
          CHECK(r.report.makespan == Approx(sum_of_durations(n)));
          CHECK(capability_violations(r).empty());
          for (int k = 1; k <= team; ++k) {
            INFO("robot r" << k);
            CHECK(r.report.robots.at(static_cast<size_t>(k - 1)).behaviors.size() ==
                  static_cast<size_t>(n / team + (k - 1 < n % team ? 1 : 0)));
          }
        }
        AND_WHEN("it runs again with one thread") {
          auto again = run_it(s, with(virtual_clock, 1));
          THEN("the trace and the report are the same") {
            relay::check_same_run(r, again);
          }
        }
      }
      for (int threads : {1, 2}) {
        WHEN("it runs with the real clock (speed 100) and " << threads << " thread(s)") {
          auto r = run_it(s, with(real_clock, threads));
          THEN("done, in order, each step completed once") {
            check_done(r, false);
            CHECK(capability_violations(r).empty());
          }
        }
      }
    }
  }
}

SCENARIO("the lookahead changes what later steps see, never what runs", "[team][wide][then][lookahead]") {
  // §3: a THEN's steps k+1…k+lookahead get (a·dʲ, not enabled); only enabled leaves are eligible
  // (§5). So with the virtual clock the trace is the same whatever the lookahead.
  GIVEN("a THEN of 30 steps handed among 3 robots, some failing and retried") {
    auto base = chain(30, 3, true);
    base.behaviors = specs("s", 30, [](int i) {
      return handoff(3)(i) + (i % 7 == 3 ? ", failure_rate: 0.4, max_retries: 20" : "");
    });
    std::string reference;
    for (int lookahead : {1, 0, 2, 5, 29, 30, 1000}) {
      auto w = base;
      w.extra = "rules: {lookahead: " + std::to_string(lookahead) + "}\n";
      auto s = load(w);
      INFO("lookahead " << lookahead);
      auto r = run_it(s, with(virtual_clock, 2));
      check_done(r, true);
      CHECK(r.count("s3", "fail") + r.count("s10", "fail") + r.count("s17", "fail") + r.count("s24", "fail") >
            0);
      if (reference.empty())
        reference = events_only(r);
      else
        CHECK(relay::first_difference(reference, events_only(r)) == "none");
      auto real = run_it(s, with(real_clock, 2));
      check_done(real, false);
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Wide ANDs and nested mixes.

SCENARIO("a wide AND is done with every child once, spread over the team", "[team][wide][and]") {
  for (auto [n, team] : {std::pair{10, 1}, std::pair{10, 8}, std::pair{30, 2}, std::pair{60, 8}}) {
    GIVEN("an AND of " << n << " children and " << team << " robot(s)") {
      wide w;
      w.name = "and_" + std::to_string(n);
      w.tree = join("a", n, " AND ");
      w.behaviors = specs("a", n);
      w.robots = robots(team);
      auto s = load(w);
      WHEN("it runs with the virtual clock") {
        auto r = run_it(s, with(virtual_clock, 2));
        THEN("done, each child started and completed once, every robot busy") {
          check_done(r, true);
          check_started_once(r);
          for (const auto& rb : r.report.robots) CHECK_FALSE(rb.behaviors.empty());
          if (team == 1) CHECK(r.report.makespan == Approx(sum_of_durations(n)));
        }
      }
      WHEN("it runs with the real clock") {
        for (int threads : {1, 2}) {
          auto r = run_it(s, with(real_clock, threads));
          INFO(threads << " thread(s)");
          check_done(r, false);
        }
      }
    }
  }
}

namespace {

/// AND of `ands` THENs of `steps` steps each: t{j}_{i}; every fifth leaf fails at times.
wide and_of_thens(int ands, int steps, int team) {
  wide w;
  w.name = "and_of_thens";
  for (int j = 0; j < ands; ++j) {
    w.tree +=
        std::string(j ? " AND " : "") + "(" + join("t" + std::to_string(j) + "_", steps, " THEN ") + ")";
    w.behaviors += specs("t" + std::to_string(j) + "_", steps, [j](int i) {
      return (i + j) % 5 == 2 ? ", failure_rate: 0.3, max_retries: 20" : "";
    });
  }
  w.robots = robots(team);
  return w;
}

/// THEN of `steps` steps: even steps an AND of `width` leaves g{i}_{k}, odd steps one leaf h{i}.
wide then_of_ands(int steps, int width, int team) {
  wide w;
  w.name = "then_of_ands";
  for (int i = 0; i < steps; ++i) {
    std::string step;
    if (i % 2 == 0) {
      step = "(" + join("g" + std::to_string(i) + "_", width, " AND ") + ")";
      w.behaviors += specs("g" + std::to_string(i) + "_", width, [i](int k) {
        return (i + k) % 4 == 1 ? ", failure_rate: 0.3, max_retries: 20" : "";
      });
    } else {
      step = "h" + std::to_string(i);
      w.behaviors += "    h" + std::to_string(i) + ": {duration: 0.5}\n";
    }
    w.tree += (i ? " THEN " : "") + step;
  }
  w.robots = robots(team);
  return w;
}

}  // namespace

SCENARIO("nested wide goals: an AND of THENs and a THEN of ANDs, with failures retried",
         "[team][wide][nested]") {
  for (int team : {1, 2, 8}) {
    for (bool and_first : {true, false}) {
      GIVEN((and_first ? "an AND of 6 THENs of 8 steps" : "a THEN of 12 steps, every other an AND of 6")
            << ", " << team << " robot(s)") {
        auto s = load(and_first ? and_of_thens(6, 8, team) : then_of_ands(12, 6, team));
        WHEN("it runs with the virtual clock, twice (2 threads, then 1)") {
          auto r = run_it(s, with(virtual_clock, 2));
          auto again = run_it(s, with(virtual_clock, 1));
          THEN("done, each leaf once, THEN order kept, the same run both times") {
            check_done(r, true);
            CHECK(r.report.robots.size() == static_cast<size_t>(team));
            relay::check_same_run(r, again);
          }
        }
        for (int threads : {1, 2}) {
          WHEN("it runs with the real clock and " << threads << " thread(s)") {
            auto r = run_it(s, with(real_clock, threads));
            THEN("done, each leaf once, THEN order kept") {
              check_done(r, false);
            }
          }
        }
      }
    }
  }
}

namespace {

/// w0 AND … AND w4 AND (s0 THEN … s11) AND (e0 AND … e7), the last two exclusive goals.
wide exclusive_wide(int team) {
  wide w;
  w.name = "exclusive_wide";
  w.tree =
      join("w", 5, " AND ") + " AND (" + join("s", 12, " THEN ") + ") AND (" + join("e", 8, " AND ") + ")";
  w.goals =
      R"({"0.5": {name: solo_then, collaboration: exclusive}, "0.6": {name: solo_and, collaboration: exclusive}})";
  for (int i = 0; i < 5; ++i) w.behaviors += "    w" + std::to_string(i) + ": {duration: 0.5}\n";
  for (int i = 0; i < 12; ++i) w.behaviors += "    s" + std::to_string(i) + ": {duration: 1}\n";
  for (int i = 0; i < 8; ++i) w.behaviors += "    e" + std::to_string(i) + ": {duration: 1}\n";
  w.robots = robots(team);
  return w;
}

}  // namespace

SCENARIO("wide goals that are exclusive: one robot does the whole of each", "[team][wide][exclusive]") {
  // §2: an exclusive goal, once ACTIVE on a robot, stays claimed there until DONE; its copies on
  // the teammates give their children nothing. A THEN of 12 and an AND of 8, both exclusive, beside
  // five plain leaves. Durations are chosen so that the claimants are r1 (the THEN: the most
  // urgent) and r2 (the AND: its leaves outlast the plain ones), and that r1 is busy until the
  // AND is done: no idle robot ever outranks a claimant (see the [bug] scenario below for what
  // happens then).
  for (int team : {2, 3, 8}) {
    GIVEN("(w0 AND … AND w4 AND (s0 THEN … s11) AND (e0 AND … e7)), the last two exclusive, " << team
                                                                                              << " robots") {
      auto s = load(exclusive_wide(team));
      WHEN("it runs with the virtual clock") {
        auto r = run_it(s, with(virtual_clock, 2));
        INFO(dump_brief(r));
        THEN("done, each leaf once; all of solo_then by r1, all of solo_and by r2") {
          check_done(r, true);
          check_started_once(r);
          CHECK(finishers_of(r, "s") == std::set<std::string>{"r1"});
          CHECK(finishers_of(r, "e") == std::set<std::string>{"r2"});
        }
      }
    }
  }
}

SCENARIO("wide goals that are exclusive, real clock: one robot does the whole of each",
         "[team][wide][exclusive][real][!mayfail]") {
  // The same task with the real clock. Under load (the full suite beside it) the timing the
  // durations rely on slips, an idle robot outranks the AND's claimant, and the open bug of the
  // [bug] scenario below stalls the team (seen once, 8 robots, 1 thread: "e0 (0.6.0) waits for
  // resources busy on robot r8"). Reported, not counted, until that bug is fixed: then drop
  // [!mayfail].
  for (int team : {2, 3, 8}) {
    GIVEN("(w0 AND … AND w4 AND (s0 THEN … s11) AND (e0 AND … e7)), the last two exclusive, " << team
                                                                                              << " robots") {
      auto s = load(exclusive_wide(team));
      for (int threads : {1, 2}) {
        WHEN("it runs with the real clock and " << threads << " thread(s)") {
          auto r = run_it(s, with(real_clock, threads));
          INFO(dump_brief(r));
          THEN("done, each leaf once; each exclusive goal's leaves completed by one robot") {
            check_done(r, false);
            CHECK(finishers_of(r, "s").size() == 1);
            CHECK(finishers_of(r, "e").size() == 1);
          }
        }
      }
    }
  }
}

SCENARIO("an exclusive AND whose claimant is outranked by an idle teammate that cannot enter it",
         "[team][exclusive][bug][!shouldfail]") {
  // An open runtime bug (docs/design-notes.md, "Open: an exclusive goal's claimant outranked"),
  // not of the wide goals (a goal of four children, passed over in full, shows it). Catch2's
  // [!shouldfail] passes while these checks fail; once the bug is fixed it fails: drop the tag.
  // r2 claims the exclusive AND while r1 runs a; at t=3 both are free at once. §5 spreading: r2's
  // place counts r1 (runs nothing, has the capabilities, lower index), so r2 waits for r1's claim
  // — but r1 may not enter a goal r2 has claimed (§2) and has nothing else to do. Nobody starts
  // e3: "stalled (e3 (0.1.3) waits for resources busy on robot r2)" — r2 runs nothing — though
  // the team can go on (DESIGN §6: a stall is a team that can make no progress; §5: "of several
  // idle robots the best placed gets it"). Both clocks. The oracle (tests/oracle), written from
  // the same §5 text, stalls as well: the text's "place" does not leave out teammates for whom the
  // leaf is inside a goal claimed by another.
  for (auto [tree, what] :
       {std::pair{"a AND (e0 AND e1 AND e2 AND e3)", "four children"},
        std::pair{"a AND (e0 AND e1 AND e2 AND e3 AND e4 AND e5 AND e6 AND e7)", "eight"}}) {
    GIVEN("a (3 s) AND an exclusive AND of " << what << " (1 s each), robots r1 and r2") {
      wide w;
      w.name = "exclusive_outranked";
      w.tree = tree;
      w.goals = R"({"0.1": {name: solo, collaboration: exclusive}})";
      w.behaviors = "    a: {duration: 3}\n";
      w.robots = robots(2);
      auto s = load(w);
      for (auto clock : {virtual_clock, real_clock}) {
        WHEN("it runs with the " << clock_name(clock) << " clock") {
          auto r = run_it(s, with(clock, 2));
          THEN("r2, which holds the claim, does the rest of the AND: done") {
            check_done(r, clock == virtual_clock);
            CHECK(finishers_of(r, "e") == std::set<std::string>{"r2"});
          }
        }
      }
    }
  }
}

SCENARIO("a wide THEN as an OR's alternative: the first fails at its seventh step, the other is done",
         "[team][wide][or]") {
  // §3 OR: the cheaper alternative (12 steps) draws the activation; its step a6 fails twice and is
  // FAILED (§6), so the alternative is FAILED and the OR turns to the other (15 steps). A
  // withdrawn-then-chosen wide THEN must run every step once, in order; the failed one no more.
  for (int team : {1, 2, 8}) {
    GIVEN("(a0 THEN … a11) OR (b0 THEN … b14) with a6 always failing (max_retries 1), " << team
                                                                                        << " robot(s)") {
      wide w;
      w.name = "or_of_thens";
      w.tree = "(" + join("a", 12, " THEN ") + ") OR (" + join("b", 15, " THEN ") + ")";
      w.behaviors = specs("a", 12, [](int i) { return i == 6 ? ", failure_rate: 1, max_retries: 1" : ""; }) +
                    specs("b", 15);
      w.robots = robots(team);
      auto s = load(w);
      auto check = [&](const run_result& r, bool virtual_clock) {
        check_done(r, virtual_clock);
        INFO(dump_brief(r));
        for (int i = 0; i < 6; ++i) CHECK(r.count("a" + std::to_string(i), "end") == 1);
        CHECK(r.count("a6", "fail") >= 2);  // per robot's copy (§6): 2 on one robot, more if others try
        CHECK(r.count("a6", "end") == 0);
        for (int i = 7; i < 12; ++i) CHECK(r.count("a" + std::to_string(i), "start") == 0);
        const long failed_at = r.index_of("a6", "failed");
        REQUIRE(failed_at >= 0);
        for (int i = 0; i < 15; ++i) {
          const std::string b = "b" + std::to_string(i);
          INFO(b);
          CHECK(r.count(b, "end") == 1);
          CHECK(r.index_of(b, "end") > failed_at);
        }
      };
      WHEN("it runs with the virtual clock") {
        auto r = run_it(s, with(virtual_clock, 2));
        THEN("a0…a5 done, a6 FAILED, a7… never started, b0…b14 done once each after that") {
          check(r, true);
          CHECK(r.count("a6", "fail") == 2);  // both attempts on one robot's copy
          check_started_once(r, {"a6"});
        }
      }
      for (int threads : {1, 2}) {
        WHEN("it runs with the real clock and " << threads << " thread(s)") {
          auto r = run_it(s, with(real_clock, threads));
          THEN("the same: no step of b completed before a was FAILED") {
            check(r, false);
          }
        }
      }
    }
  }
}

// ---------------------------------------------------------------------------------------------
// A wide THEN under a WHILE whose condition the world takes away.

namespace {

/// (s0 THEN … s19) WHILE hold; hold restores cup_held in 1 s (with its own gripper, so one robot
/// can hold and step at once); the world clears cup_held three times, each in the middle of a
/// step.
wide flicker(int team, const std::string& rules = "") {
  wide w;
  w.name = "while_flicker";
  w.tree = "(" + join("s", 20, " THEN ") + ") WHILE hold";
  w.behaviors =
      specs("s", 20) + "    hold: {kind: maintain, condition: cup_held, duration: 1, resources: [gripper]}\n";
  w.robots = robots(team);
  w.world = "{cup_held: false}";
  w.events =
      "\n  - {at: 3.1, set: {cup_held: false}}\n  - {at: 7.2, set: {cup_held: false}}\n"
      "  - {at: 12.3, set: {cup_held: false}}";
  w.extra = rules;
  return w;
}

/// Virtual clock: no step under node `x` starts or resumes at an instant after which hold's
/// condition is lost (its last event there `lost`, or its last event before, when it has none
/// there), and every run open when a loss comes is suspended (or, with `aborts`, aborted) at
/// that instant; each of the three losses hits a running step. (Events of one instant are in
/// canonical order, not causal order: the step's `suspend` may come before hold's `lost`.)
void check_held_while_running(const run_result& r, tt::node_index x, bool aborts) {
  REQUIRE(r.tree.at(x).kind == tt::node_kind::then_node);
  const auto& trace = r.report.trace;
  auto is_hold = [&](const trace_event& e) {
    return e.node >= 0 && r.tree.at(e.node).label() == "hold" && (e.event == "achieved" || e.event == "lost");
  };
  auto is_step = [&](const trace_event& e) {
    return e.node >= 0 && r.tree.at(e.node).is_leaf() && is_under(r.tree, e.node, x);
  };
  bool held = false;
  std::set<std::pair<int, tt::node_index>> running;  // (robot, step) running before this instant
  size_t interrupted = 0;
  for (size_t from = 0, to = 0; from < trace.size(); from = to) {
    const double t = trace[from].t;
    bool lost_here = false;
    for (to = from; to < trace.size() && trace[to].t == t; ++to)
      if (is_hold(trace[to])) {
        held = trace[to].event == "achieved";
        lost_here = lost_here || !held;
      }
    if (lost_here) {
      for (const auto& [rb, node] : running) {
        bool stopped = false;
        for (size_t j = from; j < to; ++j)
          stopped = stopped || (trace[j].robot == rb && trace[j].node == node &&
                                trace[j].event == (aborts ? "abort" : "suspend"));
        INFO(r.tree.at(node).label() << " runs on " << robot_id(r, rb) << " when hold is lost at t=" << t);
        CHECK(stopped);
        ++interrupted;
      }
    }
    for (size_t k = from; k < to; ++k) {
      const auto& e = trace[k];
      if (!is_step(e)) continue;
      const auto key = std::make_pair(e.robot, e.node);
      if (e.event == "start" || e.event == "resume") {
        INFO(r.tree.at(e.node).label() << " " << e.event << " on " << robot_id(r, e.robot) << " at t=" << t
                                       << " (trace line " << k << ") while hold is not achieved");
        CHECK(held);
        running.insert(key);
      } else if (closes_run(e.event) || e.event == "suspend") {
        running.erase(key);
      }
    }
  }
  CHECK(interrupted == 3);
}

}  // namespace

SCENARIO("a wide THEN under a WHILE whose condition is lost three times and restored",
         "[team][wide][while]") {
  constexpr tt::node_index x = 1;  // node 0 is the WHILE, 1 its x (node indices are pre-order)
  for (int team : {1, 2, 8}) {
    GIVEN("(s0 THEN … s19) WHILE hold, cup_held cleared at t=3.1, 7.2, 12.3, " << team << " robot(s)") {
      auto s = load(flicker(team));
      WHEN("it runs with the virtual clock") {
        auto r = run_it(s, with(virtual_clock, 2));
        THEN("done; the running step suspended at each loss and resumed, no step started without hold") {
          check_done(r, true);
          check_started_once(r);
          check_held_while_running(r, x, false);
          CHECK(r.count("hold", "lost") == 3);
          CHECK(r.count("hold", "end") == 1);
          // hold's first second, the 20 steps, and 1 s of restoring at each of the three losses.
          CHECK(r.report.makespan == Approx(1 + sum_of_durations(20) + 3));
        }
        AND_WHEN("it runs again with one thread") {
          auto again = run_it(s, with(virtual_clock, 1));
          THEN("the same run") {
            relay::check_same_run(r, again);
          }
        }
      }
      for (int threads : {1, 2}) {
        WHEN("it runs with the real clock and " << threads << " thread(s)") {
          auto r = run_it(s, with(real_clock, threads));
          THEN("done, in order, each step completed once, hold lost three times") {
            check_done(r, false);
            CHECK(r.count("hold", "lost") == 3);
          }
        }
      }
    }
    GIVEN("the same with rules {d: 0, lookahead: 3}: the lost WHILE withdraws its x, " << team
                                                                                       << " robot(s)") {
      // §3: "With d = 0 … a WHILE's x whose c is lost gets level 0: it is aborted instead of
      // suspended." The wide THEN goes from enabled to level 0 and back three times.
      auto s = load(flicker(team, "rules: {d: 0, lookahead: 3}\n"));
      WHEN("it runs with the virtual clock") {
        auto r = run_it(s, with(virtual_clock, 2));
        THEN("done; each loss aborts the running step, which runs again from its start, once") {
          check_done(r, true);
          check_held_while_running(r, x, true);
          CHECK(aborts_with(r, "activation withdrawn") == 3);
          size_t restarts = 0;
          for (int i = 0; i < 20; ++i) {
            const auto n = r.count("s" + std::to_string(i), "start");
            CHECK(n <= 2);
            restarts += n == 2 ? 1 : 0;
          }
          CHECK(restarts == 3);
        }
      }
      WHEN("it runs with the real clock") {
        auto r = run_it(s, with(real_clock, 2));
        THEN("done, in order, each step completed once") {
          check_done(r, false);
        }
      }
    }
  }
}

// ---------------------------------------------------------------------------------------------
// The oracle.

SCENARIO("wide goals against the oracle (virtual clock)", "[team][wide][oracle]") {
  // outcome, makespan, no duplicate, each robot's completed behaviors, decision rounds.
  GIVEN("a THEN of 100 steps, 8 robots") {
    check_oracle(load(chain(100, 8, false)));
  }
  GIVEN("a THEN of 40 steps handed among 3 robots") {
    check_oracle(load(chain(40, 3, true)));
  }
  GIVEN("an AND of 30 children, 8 robots") {
    wide w;
    w.name = "and_30";
    w.tree = join("a", 30, " AND ");
    w.behaviors = specs("a", 30);
    w.robots = robots(8);
    check_oracle(load(w));
  }
  GIVEN("an AND of 6 THENs of 8 steps with failures, 3 robots") {
    check_oracle(load(and_of_thens(6, 8, 3)));
  }
  GIVEN("a THEN of 12 steps, every other an AND of 6, with failures, 8 robots") {
    check_oracle(load(then_of_ands(12, 6, 8)));
  }
  GIVEN("the flickering WHILE over a THEN of 20, 2 robots") {
    check_oracle(load(flicker(2)));
  }
  GIVEN("an AND of 60 children, 8 robots") {
    wide w;
    w.name = "and_60";
    w.tree = join("a", 60, " AND ");
    w.behaviors = specs("a", 60);
    w.robots = robots(8);
    check_oracle(load(w));
  }
  GIVEN("a THEN of 60 steps handed among 9 robots") {
    check_oracle(load(chain(60, 9, true)));
  }
  GIVEN("an AND of 6 THENs of 8 steps with failures, 8 robots") {
    check_oracle(load(and_of_thens(6, 8, 8)));
  }
  GIVEN("a THEN of 12 steps, every other an AND of 6, with failures, 2 robots") {
    check_oracle(load(then_of_ands(12, 6, 2)));
  }
  GIVEN("the flickering WHILE over a THEN of 20, 1 and 8 robots") {
    check_oracle(load(flicker(1)));
    check_oracle(load(flicker(8)));
  }
  GIVEN("the exclusive THEN and AND beside five leaves, 3 robots") {
    check_oracle(load(exclusive_wide(3)));
  }
  GIVEN("the OR of two THENs whose first fails, 2 robots") {
    wide w;
    w.name = "or_of_thens";
    w.tree = "(" + join("a", 12, " THEN ") + ") OR (" + join("b", 15, " THEN ") + ")";
    w.behaviors = specs("a", 12, [](int i) { return i == 6 ? ", failure_rate: 1, max_retries: 1" : ""; }) +
                  specs("b", 15);
    w.robots = robots(2);
    check_oracle(load(w));
  }
}
