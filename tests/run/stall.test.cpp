// Real-clock stalls (docs/semantics.md §8, issue 8): a real-clock team that can make no progress
// reports `stalled` within the scenario's stall_timeout, whatever the reason — a maintenance
// behavior holding forever with nobody able to do x, a condition behavior waiting forever, a
// joint behavior short of agents, a precondition never true, a WHILE whose c nobody can achieve —
// in one process and across processes (`teamtree launch`), never hanging (every run has a
// deadline). The reason comes from the team view: never "resources busy on robot r1" when
// another robot is idle and able. Exit codes (§9): 0 done, 1 failed or stalled, 2 bad input.

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "../cli_runner.hpp"
#include "../net/net_support.hpp"
#include "bounded_run.hpp"

using namespace teamtree::testing::run;
using teamtree::testing::temp_dir;
using namespace std::chrono_literals;

namespace {

// stall_timeout 0.5 s and speed 50 are in each scenario (not in the run's options): a run that
// ignored them would take the default 5 s and miss the deadline.
constexpr double deadline_s = 4.0;

std::string with_real_clock(const std::string& body) {
  return body + "clock: {kind: real, speed: 50}\nstall_timeout: 0.5\n";
}

struct stall_case {
  const char* what;
  const char* yaml;                     // without clock and stall_timeout
  std::vector<std::string> must;        // the reason contains each
  std::vector<std::string> must_not;    // and none of these
  std::vector<std::string> done_first;  // behaviors completed before the stall
  std::string strip_capability = "";    // taken from every robot after loading (C++ only)
};

// One robot: it fetches, then holds with its body; nobody is left to pour.
const char* hold_alone_yaml = R"Y(scenario: hold_alone
task:
  task: hold_alone
  tree: "fetch THEN (pour WHILE hold)"
  behaviors:
    fetch: {duration: 1}
    pour: {duration: 2}
    hold: {kind: maintain, condition: cup_held, duration: 1}
robots: [{id: r1}]
world: {predicates: {cup_held: false}}
)Y";

// Two robots: only r1 can hold and only r1 can pour; r2 is idle and unable.
const char* hold_nobody_able_yaml = R"Y(scenario: hold_nobody_able
task:
  task: hold_nobody_able
  tree: "fetch THEN (pour WHILE hold)"
  behaviors:
    fetch: {duration: 1}
    pour: {duration: 2, capabilities: [spout]}
    hold: {kind: maintain, condition: cup_held, duration: 1, capabilities: [grip]}
robots:
  - {id: r1, capabilities: [grip, spout]}
  - {id: r2}
world: {predicates: {cup_held: false}}
)Y";

// Two robots: one holds, the other is idle and able, but pour waits for a predicate nobody sets.
const char* idle_able_precondition_yaml = R"Y(scenario: idle_able_precondition
task:
  task: idle_able_precondition
  tree: "fetch THEN (pour WHILE hold)"
  behaviors:
    fetch: {duration: 1}
    pour: {duration: 2, preconditions: [lid_off]}
    hold: {kind: maintain, condition: cup_held, duration: 1}
robots: [{id: r1}, {id: r2}]
world: {predicates: {cup_held: false, lid_off: false}}
)Y";

// hold can never start (its precondition never holds): pour is never enabled.
const char* c_by_nobody_yaml = R"Y(scenario: c_by_nobody
task:
  task: c_by_nobody
  tree: "fetch THEN (pour WHILE hold)"
  behaviors:
    fetch: {duration: 1}
    pour: {duration: 2}
    hold: {kind: maintain, condition: cup_held, duration: 1, preconditions: [cup_there]}
robots: [{id: r1}, {id: r2}]
world: {predicates: {cup_held: false, cup_there: false}}
)Y";

// A condition behavior that waits forever.
const char* condition_forever_yaml = R"Y(scenario: condition_forever
task:
  task: condition_forever
  tree: "a THEN wait_door"
  behaviors:
    a: {duration: 1}
    wait_door: {kind: condition, condition: door_open}
robots: [{id: r1}, {id: r2}]
world: {predicates: {door_open: false}}
)Y";

// A joint carry for two while the other of two robots holds: short of agents for ever.
const char* joint_short_yaml = R"Y(scenario: joint_short
task:
  task: joint_short
  tree: "fetch THEN (carry WHILE hold)"
  behaviors:
    fetch: {duration: 1}
    carry: {duration: 2, collaboration: joint, min_agents: 2, max_agents: 2}
    hold: {kind: maintain, condition: door_held, duration: 1}
robots: [{id: r1}, {id: r2}]
world: {predicates: {door_held: false}}
)Y";

// The nested WHILE of tests/team/while_across with two robots: tray and cup held, nobody pours.
const char* nested_two_yaml = R"Y(scenario: nested_two
task:
  task: nested_two
  tree: "(prep THEN (pour WHILE hold_cup)) WHILE hold_tray"
  behaviors:
    prep: {duration: 1}
    pour: {duration: 2}
    hold_cup: {kind: maintain, condition: cup_held, duration: 1}
    hold_tray: {kind: maintain, condition: tray_held, duration: 1}
robots: [{id: r1}, {id: r2}]
world: {predicates: {cup_held: false, tray_held: false}}
)Y";

// A capability no robot has: the loader refuses such a scenario (an error naming it), so the
// test takes arm away from r1 in C++ after loading, as a program building its own team might.
const char* no_capability_yaml = R"Y(scenario: no_capability
task:
  task: no_capability
  tree: "prep THEN lift"
  behaviors:
    prep: {duration: 1}
    lift: {duration: 2, capabilities: [arm]}
robots: [{id: r1, capabilities: [arm]}, {id: r2}]
)Y";

const std::vector<stall_case>& cases() {
  static const std::vector<stall_case> all{
      {"one robot that holds with its body and so cannot pour",
       hold_alone_yaml,
       {"pour (0.1.0)", "hold (0.1.1)"},
       {},
       {"fetch"}},
      {"two robots where only r1 can hold and only r1 can pour",
       hold_nobody_able_yaml,
       {"pour (0.1.0)", "'spout'", "r2"},
       {},
       {"fetch"}},
      {"two robots, one holds, the other idle and able but pour waits for lid_off",
       idle_able_precondition_yaml,
       {"pour (0.1.0) waits for precondition 'lid_off'"},
       {"resources busy", "robot #"},
       {"fetch"}},
      {"a WHILE whose c cannot start (its precondition never holds)",
       c_by_nobody_yaml,
       {"pour (0.1.0) is not enabled anywhere: its WHILE (0.1) waits for hold (0.1.1), achieved by nobody",
        "hold (0.1.1) waits for precondition 'cup_there'"},
       {"resources busy"},
       {"fetch"}},
      {"a joint carry for two while the only other robot holds the door",
       joint_short_yaml,
       {"carry (0.1.0)", "short of agents"},
       {},
       {"fetch"}},
      {"a WHILE inside a THEN inside a WHILE with two robots (three needed)",
       nested_two_yaml,
       {"pour (0.0.1.0)", "hold_tray (0.1)", "hold_cup (0.0.1.1)"},
       {},
       {"prep"}},
      {"a behavior needing a capability no robot has",
       no_capability_yaml,
       {"lift (0.1) needs capability 'arm' that no robot has"},
       {"resources busy"},
       {"prep"},
       "arm"},
  };
  return all;
}

// Stalls whose reason does not say what blocks the task (runtime bugs, see the SCENARIO).
const std::vector<stall_case>& bug_cases() {
  static const std::vector<stall_case> all{
      {"a condition behavior waiting for a door nobody opens",
       condition_forever_yaml,
       {"wait_door (0.1)", "door_open"},
       {"nothing runs"},
       {"a"}},
  };
  return all;
}

tt::scenario_spec load_case(const temp_dir& dir, const stall_case& c, bool real) {
  tt::scenario_spec spec;
  try {
    spec = scenario_from(dir, real ? with_real_clock(c.yaml) : std::string(c.yaml));
  } catch (const std::exception& e) {
    FAIL("the scenario does not load: " << e.what());
  }
  if (!c.strip_capability.empty())
    for (auto& rb : spec.robots)
      rb.capabilities.erase(std::remove(rb.capabilities.begin(), rb.capabilities.end(), c.strip_capability),
                            rb.capabilities.end());
  return spec;
}

std::string brief(const run_result& r) {
  std::ostringstream s;
  s << "outcome " << ts::to_string(r.report.result) << "\nreason: " << r.report.reason << "\nwall "
    << r.report.wall_s << " s\n"
    << r.jsonl();
  return s.str();
}

void check_reason(const std::string& reason, const stall_case& c) {
  INFO("reason: " << reason);
  for (const auto& m : c.must) CHECK_THAT(reason, Catch::Contains(m));
  for (const auto& m : c.must_not) CHECK_THAT(reason, !Catch::Contains(m));
}

void check_stall_in_process(const stall_case& c) {
  temp_dir dir;
  for (bool real : {true, false}) {
    WHEN("it runs in one process with the "
         << (real ? "real clock (speed 50, stall_timeout 0.5 in the scenario)" : "virtual clock")) {
      auto r = run_bounded(load_case(dir, c, real), {}, deadline_s);
      INFO(brief(r));
      THEN("the outcome is stalled, what could be done was done, and the reason names the block") {
        CHECK(r.report.result == ts::outcome::stalled);
        for (const auto& b : c.done_first) CHECK(r.count(b, "end") == 1);
        check_reason(r.report.reason, c);
        CHECK(r.report.duplicates == 0);
      }
    }
  }
}

}  // namespace

SCENARIO("a team that can make no progress reports stalled (real clock: within stall_timeout), saying why",
         "[run][stall][real]") {
  for (const auto& c : cases()) {
    GIVEN(c.what) {
      check_stall_in_process(c);
    }
  }
}

SCENARIO("a condition behavior waiting forever: the stall's reason names it and its condition",
         "[run][stall][real][bug]") {
  // §8: "every robot says what blocks each leaf the task wants". Seen: "nothing is eligible and
  // nothing runs", while wait_door runs (started at t=1), waiting for door_open.
  for (const auto& c : bug_cases()) {
    GIVEN(c.what) {
      check_stall_in_process(c);
    }
  }
}

namespace {

// `teamtree ARGS` with its output in `dir`, which must exit within `deadline_s` (else the test
// fails; the process is killed when it goes out of scope).
teamtree::testing::cli_result run_cli_bounded(const temp_dir& dir, const std::vector<std::string>& args,
                                              double deadline_s = 10) {
  std::vector<std::string> argv{TEAMTREE_BINARY};
  argv.insert(argv.end(), args.begin(), args.end());
  teamtree::testing::process p(argv, dir.path() / "cli.out", dir.path() / "cli.err");
  auto code = p.wait(teamtree::testing::seconds_d(deadline_s));
  teamtree::testing::cli_result r;
  r.out = p.out();
  r.err = p.err();
  if (!code) FAIL("teamtree did not exit within " << deadline_s << " s\n" << r.out << r.err);
  r.code = *code;
  return r;
}

struct net_case {
  const char* what;
  const char* task;  // the task part of a stall case, as a task file
  std::vector<std::string> robots;
  std::string predicates;
  std::vector<std::string> must;
  std::vector<std::string> must_not;
};

const std::vector<net_case>& net_cases() {
  static const std::vector<net_case> all{
      {"two robots: one holds, the other idle and able, pour waits for lid_off",
       "task: t\ntree: \"fetch THEN (pour WHILE hold)\"\nbehaviors:\n  fetch: {duration: 1}\n"
       "  pour: {duration: 2, preconditions: [lid_off]}\n  hold: {kind: maintain, condition: cup_held, "
       "duration: 1}\n",
       {"r1", "r2"},
       "{cup_held: false, lid_off: false}",
       {"pour (0.1.0) waits for precondition 'lid_off'"},
       {"resources busy"}},
      {"one robot that holds with its body and so cannot pour",
       "task: t\ntree: \"fetch THEN (pour WHILE hold)\"\nbehaviors:\n  fetch: {duration: 1}\n"
       "  pour: {duration: 2}\n  hold: {kind: maintain, condition: cup_held, duration: 1}\n",
       {"r1"},
       "{cup_held: false}",
       {"pour (0.1.0)", "hold (0.1.1)"},
       {}},
      {"a WHILE whose c cannot start",
       "task: t\ntree: \"fetch THEN (pour WHILE hold)\"\nbehaviors:\n  fetch: {duration: 1}\n"
       "  pour: {duration: 2}\n  hold: {kind: maintain, condition: cup_held, duration: 1, preconditions: "
       "[cup_there]}\n",
       {"r1", "r2"},
       "{cup_held: false, cup_there: false}",
       {"pour (0.1.0) is not enabled anywhere: its WHILE (0.1) waits for hold (0.1.1), achieved by nobody"},
       {}},
  };
  return all;
}

// Stalls across processes whose merged reason does not say what blocks the task (bugs).
const std::vector<net_case>& net_bug_cases() {
  static const std::vector<net_case> all{
      {"a condition behavior waiting for a door nobody opens",
       "task: t\ntree: \"a THEN wait_door\"\nbehaviors:\n  a: {duration: 1}\n"
       "  wait_door: {kind: condition, condition: door_open}\n",
       {"r1", "r2"},
       "{door_open: false}",
       {"wait_door (0.1)", "door_open"},
       {"nothing runs"}},
      {"a joint carry for two while the only other robot holds the door",
       "task: t\ntree: \"fetch THEN (carry WHILE hold)\"\nbehaviors:\n  fetch: {duration: 1}\n"
       "  carry: {duration: 2, collaboration: joint, min_agents: 2, max_agents: 2}\n"
       "  hold: {kind: maintain, condition: door_held, duration: 1}\n",
       {"r1", "r2"},
       "{door_held: false}",
       {"carry (0.1.0)", "short of agents"},
       {}},
  };
  return all;
}

// Launches the case; the launch must end within 20 s. With stall_timeout 0.5 in the team file,
// the robots must stop well before the default 5 s would have them: in the merged trace, from
// the last event of progress (start, end, achieved, lost, resume, world) to the first sign of
// stopping (an abort "robot stopping", a teammate "left") there are less than 2.5 s of wall time.
void check_net_stall(const net_case& c) {
  using namespace teamtree::testing;
  constexpr double speed = 20;
  net_team t(static_cast<int>(c.robots.size()) + 2);
  t.write("task.yaml", c.task);
  auto team = t.write_team("team.yaml", "stall_net", "task.yaml", c.robots, speed, c.predicates,
                           "stall_timeout: 0.5\n");
  auto json = (t.dir() / "team-report.json").string();
  auto trace = (t.dir() / "team-trace.jsonl").string();
  WHEN("it is launched") {
    auto& l = t.start("launch", {"launch", team, "--json", json, "--trace", trace});
    auto code = l.wait(20s);
    INFO(t.output("launch"));
    INFO("merged trace:\n" << slurp(trace));
    REQUIRE(code.has_value());
    THEN("exit 1, the merged report says stalled and why") {
      CHECK(*code == 1);
      auto r = read_json(json);
      REQUIRE(r.is_object());
      CHECK(r.value("outcome", "") == "stalled");
      const std::string reason = r.value("reason", "");
      INFO("merged reason: " << reason);
      for (const auto& m : c.must) CHECK_THAT(reason, Catch::Contains(m));
      for (const auto& m : c.must_not) CHECK_THAT(reason, !Catch::Contains(m));
      AND_THEN("the robots stopped within about stall_timeout of the last progress") {
        double last_progress = -1, stop = -1;
        std::istringstream in(slurp(trace));
        for (std::string line; std::getline(in, line);) {
          auto e = nlohmann::json::parse(line, nullptr, false);
          if (e.is_discarded()) continue;
          const std::string ev = e.value("event", "");
          const double at = e.value("t", 0.0);
          const bool stopping = (ev == "abort" && e.value("detail", "") == "robot stopping") || ev == "left";
          if (stopping && stop < 0) stop = at;
          if (stop < 0 && (ev == "start" || ev == "end" || ev == "achieved" || ev == "lost" ||
                           ev == "resume" || ev == "world"))
            last_progress = std::max(last_progress, at);
        }
        REQUIRE(last_progress >= 0);
        REQUIRE(stop >= 0);
        CHECK((stop - last_progress) / speed < 2.5);
      }
    }
    t.check_clean();
  }
}

}  // namespace

SCENARIO("teamtree run exits 1 when stalled or failed, 0 when done, 2 on bad input",
         "[run][stall][cli][exit]") {
  temp_dir dir;
  GIVEN("the real-clock stall of a joint carry short of agents") {
    auto file = dir.write("joint_short.yaml", with_real_clock(joint_short_yaml));
    auto r = run_cli_bounded(dir, {"run", file, "--json", (dir.path() / "j.json").string()}, deadline_s);
    INFO(r.out << r.err);
    THEN("exit 1, 'outcome: stalled' with the reason on stdout and in the JSON") {
      CHECK(r.code == 1);
      CHECK_THAT(r.out, Catch::Contains("outcome: stalled"));
      CHECK_THAT(r.out, Catch::Contains("short of agents"));
      auto j = nlohmann::json::parse(teamtree::testing::read_text(dir.path() / "j.json"));
      CHECK(j.at("outcome") == "stalled");
      CHECK_THAT(j.at("reason").get<std::string>(), Catch::Contains("carry (0.1.0)"));
    }
  }
  GIVEN("a behavior that always fails (real and virtual clock)") {
    auto file = dir.write("fails.yaml", R"Y(scenario: fails
task:
  task: fails
  tree: "a THEN b"
  behaviors:
    a: {duration: 1, failure_rate: 1, max_retries: 1}
robots: [{id: r1}, {id: r2}]
clock: {kind: real, speed: 50}
stall_timeout: 0.5
)Y");
    for (const char* clock : {"real", "virtual"}) {
      auto r = run_cli_bounded(dir, {"run", file, "--clock", clock});
      INFO(clock << "\n" << r.out << r.err);
      CHECK(r.code == 1);
      CHECK_THAT(r.out, Catch::Contains("outcome: failed"));
    }
  }
  GIVEN("the pour of the issue with two robots (done)") {
    auto file = dir.write("pour.yaml", with_real_clock(R"Y(scenario: pour_done
task:
  task: pour_done
  tree: "fetch THEN (pour WHILE hold)"
  behaviors:
    fetch: {duration: 1}
    pour: {duration: 2}
    hold: {kind: maintain, condition: cup_held, duration: 1}
robots: [{id: r1}, {id: r2}]
world: {predicates: {cup_held: false}}
)Y"));
    auto r = run_cli_bounded(dir, {"run", file});
    INFO(r.out << r.err);
    CHECK(r.code == 0);
    CHECK_THAT(r.out, Catch::Contains("outcome: done"));
  }
  GIVEN("a scenario with an unknown key") {
    auto file = dir.write("bad.yaml",
                          "scenario: bad\ntask:\n  task: bad\n  tree: \"a\"\n  behaviors:\n"
                          "    a: {durration: 1}\nrobots: [{id: r1}]\n");
    auto r = run_cli_bounded(dir, {"run", file});
    INFO(r.out << r.err);
    CHECK(r.code == 2);
    CHECK_THAT(r.err, Catch::Contains("durration"));
  }
}

SCENARIO("across processes a stalled team reports stalled and why", "[run][stall][net][processes]") {
  for (const auto& c : net_cases()) {
    GIVEN(c.what << " as a team of processes (speed 20, stall_timeout 0.5)") {
      check_net_stall(c);
    }
  }
}

SCENARIO(
    "across processes the merged stall reason is the team's: a waiting condition, a joint short of agents",
    "[run][stall][net][processes][bug]") {
  // §8: the reason comes from the team view, one sentence per node merging what every robot
  // says. Seen: a waiting condition behavior gives "nothing is eligible and nothing runs" (also
  // in one process); for the joint carry each robot reports only its own block (r1: "carry
  // (0.1.0) waits for resources busy on robot r1 (hold (0.1.1))", r2: "... short of agents:
  // needs 2 engaged at once (engaged: r2)") and the merged reason is r1's alone — while one
  // process gives both, merged.
  for (const auto& c : net_bug_cases()) {
    GIVEN(c.what << " as a team of processes (speed 20, stall_timeout 0.5)") {
      check_net_stall(c);
    }
  }
}
