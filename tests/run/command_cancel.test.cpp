// `kind: command` behaviors (docs/controller-protocol.md, "Commands") and how their programs end:
// timeout:; cancel, abort, suspension and release take the program's whole process group
// (SIGTERM, SIGKILL 2 s later); a long command beside others, a program that does not exist;
// x WHILE keep with a command for x or keep (achieved, suspended, run again); the supervisor
// dies with the robot process, even under SIGKILL and across processes: no orphan, no zombie.
// What a program is given and says (exit codes, params, stdout) is in command.test.cpp.
//
// Written from the docs alone. Every program's processes are recognised by the test's own
// temporary directory in their command line: the scripts live there, and long sleeps run as
// DIR/mark-sleep (a symlink to /bin/sleep), so a child a script spawned is found too. Waits
// poll with deadlines; no sleep stands in for synchronization.

#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <map>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "../net/net_support.hpp"
#include "../net/process_helper.hpp"
#include "bounded_run.hpp"
#include "command_support.hpp"
#include "teamtree/task/diagnostic.hpp"

// command_support.hpp's namespace brings the run helpers, the process helpers, fs and steady.
using namespace teamtree::testing::command;

// =============================================================================================
// Timeout, cancel, abort, release

TEST_CASE("command/timeout: a sleep 30 with timeout 0.5 fails quickly with 'timed out'",
          "[run][command][timeout]") {
  auto clock = GENERATE(as<std::string>{}, "virtual", "real");
  auto robots = GENERATE(1, 2);
  CAPTURE(clock, robots);
  cmd_env env;
  auto s = env.scenario(
      scenario_text("timeout", "slow",
                    "    slow: {kind: command, max_retries: 0, timeout: 0.5, command: ['@SLEEP@', '30']}\n",
                    robots, clock));
  auto t0 = steady::now();
  auto r = run_bounded(s, {}, run_deadline);
  double wall = since(t0);
  INFO(r.dump());
  CHECK(r.report.result == ts::outcome::failed);
  CHECK_THAT(r.report.reason, Catch::Contains("timed out"));
  CHECK(wall >= 0.4);
  CHECK(wall < 6.0);
  env.check_clean();
}

TEST_CASE("command/cancel: an OR whose other branch wins aborts the command and its whole process group",
          "[run][command][cancel]") {
  // Real clock, two robots, each able to do one alternative only, both waiting for `go` (an
  // event at t = 1): when they start at once, before hearing of each other, the OR keeps the
  // first in child order (quick) and long's holder aborts it (docs/semantics.md §3, OR). That is
  // a race (with the virtual clock robots act one at a time, so it never happens there): when
  // one robot hears of the other's claim first, there is nothing to cancel — then long ends by
  // itself after 3 s and the run is tried again, up to 10 times.
  bool raced = false;
  for (int attempt = 0; attempt < 10 && !raced; ++attempt) {
    cmd_env env;
    env.script("long.sh",
               "@SLEEP@ 300 &\nchild=$!\n: > @DIR@/spawned\n"
               "@SLEEP@ 3\nkill $child\nexit 0\n");
    auto s = env.scenario(env.subst(R"Y(scenario: or_cancel
task:
  task: or_cancel
  tree: "quick OR long"
  behaviors:
    quick: {duration: 1, capabilities: [q], preconditions: [go]}
    long: {kind: command, duration: 1, capabilities: [l], preconditions: [go], command: [/bin/sh, '@DIR@/long.sh']}
robots: [{id: r1, capabilities: [q]}, {id: r2, capabilities: [l]}]
world: {predicates: {go: false}}
events: [{at: 1, set: {go: true}}]
clock: {kind: real, speed: 10}
stall_timeout: 5
)Y"));
    auto t0 = steady::now();
    auto r = run_bounded(s, {}, 15);
    double wall = since(t0);
    if (r.count("long", "start") == 0 || r.count("quick", "start") == 0) {
      env.check_clean(10);
      continue;  // no race this time
    }
    raced = true;
    INFO("attempt " << attempt << "\n" << r.dump());
    CHECK(r.report.result == ts::outcome::done);
    CHECK(r.count("quick", "end") == 1);
    CHECK(r.count("long", "end") == 0);
    CHECK(r.count("long", "abort") >= 1);
    CHECK(wall < 2.5);  // long did not run its 3 s
    env.check_clean(10);
  }
  if (!raced) WARN("the two alternatives never started at once in 10 runs: nothing was cancelled");
}

TEST_CASE(
    "command/abort: x WHILE keep with d = 0, keep lost: x's program and its child are killed, x runs again",
    "[run][command][cancel][while]") {
  cmd_env env;
  REQUIRE(::symlink("/bin/sleep", env.path("mark-x").c_str()) == 0);
  // x: the first run spawns a marked sleep and sleeps; the second (after keep saw the first's
  // processes gone) ends at once.
  env.script("x.sh",
             "echo run >> @DIR@/xruns\n"
             "if [ -e @DIR@/x-gone ]; then exit 0; fi\n"
             "@DIR@/mark-x 300 &\n"
             ": > @DIR@/spawned\n"
             "@DIR@/mark-x 300\n");
  env.script("keep.sh",
             "echo '{\"type\":\"achieved\"}'\n"
             "i=0\n"
             "while [ ! -e @DIR@/spawned ]; do\n"
             "  i=$((i+1)); if [ $i -gt 200 ]; then echo 'x never spawned' >&2; exit 4; fi\n"
             "  @SLEEP@ 0.05\n"
             "done\n"
             "echo '{\"type\":\"lost\"}'\n"
             "i=0\n"
             "while pgrep -f @DIR@/mark-x > /dev/null; do\n"
             "  i=$((i+1)); if [ $i -gt 200 ]; then echo 'x was not killed' >&2; exit 5; fi\n"
             "  @SLEEP@ 0.05\n"
             "done\n"
             ": > @DIR@/x-gone\n"
             "echo '{\"type\":\"achieved\"}'\n"
             "exec @SLEEP@ 300\n");
  auto s =
      env.scenario(scenario_text("while_abort", "\"x WHILE keep\"",
                                 "    x: {kind: command, max_retries: 0, command: [/bin/sh, @DIR@/x.sh]}\n"
                                 "    keep: {kind: command, resources: [mind], max_retries: 0,"
                                 " command: [/bin/sh, @DIR@/keep.sh]}\n",
                                 1, "real", "{}", "rules: {d: 0}\n"));
  auto r = run_bounded(s, {}, 20);
  INFO(r.dump());
  CHECK(env.exists("x-gone"));
  CHECK(r.count("x", "abort") >= 1);
  CHECK(r.report.result == ts::outcome::done);
  CHECK(env.read("xruns") == "run\nrun\n");
  env.check_clean(10);
}

TEST_CASE("command/cancel when the task ends: the running command and the child it spawned are gone",
          "[run][command][cancel]") {
  // Real clock only: with the virtual clock time stands still while long (a job) runs, so the
  // failer's result, due at its start + its wall time, waits for long to end (docs/semantics.md,
  // Virtual clock, 3): by design nothing is cancelled there.
  auto clock = std::string("real");
  auto robots = GENERATE(1, 2);
  auto ignores_term = GENERATE(false, true);
  CAPTURE(clock, robots, ignores_term);
  cmd_env env;
  // long spawns two marked sleeps and says so; failer waits for that, then fails for good, which
  // fails its root and ends the run: long is cancelled. With trap '' TERM (inherited by the
  // sleeps), only the SIGKILL after the grace period ends them.
  env.script("long.sh", std::string(ignores_term ? "trap '' TERM\n" : "") +
                            "@SLEEP@ 300 &\n@SLEEP@ 300 &\n: > @DIR@/spawned\nwait\nwait\n");
  env.script("failer.sh",
             "i=0\n"
             "while [ ! -e @DIR@/spawned ]; do\n"
             "  i=$((i+1)); if [ $i -gt 200 ]; then echo 'long never spawned' >&2; exit 4; fi\n"
             "  @SLEEP@ 0.05\n"
             "done\n"
             "echo 'giving up on purpose' >&2\n"
             "exit 3\n");
  auto s = env.scenario(scenario_text(
      "end_cancel", "[long, failer]",
      "    long: {kind: command, resources: [arm], command: [/bin/sh, @DIR@/long.sh]}\n"
      "    failer: {kind: command, resources: [legs], max_retries: 0, command: [/bin/sh, @DIR@/failer.sh]}\n",
      robots, clock));
  auto r = run_bounded(s, {}, run_deadline);
  INFO(r.dump());
  CHECK(r.report.result == ts::outcome::failed);
  CHECK_THAT(r.report.reason, Catch::Contains("giving up on purpose"));
  CHECK(env.exists("spawned"));
  env.check_clean(ignores_term ? 12 : 8);
}

TEST_CASE("command/a program that ignores SIGTERM is killed after the grace period when its timeout passes",
          "[run][command][cancel][timeout]") {
  cmd_env env;
  env.script("stubborn.sh", "trap '' TERM\n@SLEEP@ 300 &\n: > @DIR@/spawned\nwhile :; do @SLEEP@ 1; done\n");
  auto s = env.scenario(scenario_text(
      "stubborn", "stubborn",
      "    stubborn: {kind: command, max_retries: 0, timeout: 0.5, command: [/bin/sh, @DIR@/stubborn.sh]}\n",
      1, "real"));
  auto t0 = steady::now();
  auto r = run_bounded(s, {}, run_deadline);
  INFO(r.dump());
  CHECK(r.report.result == ts::outcome::failed);
  CHECK_THAT(r.report.reason, Catch::Contains("timed out"));
  CHECK(env.exists("spawned"));
  env.check_clean(12);
  CHECK(since(t0) < 15);
}

TEST_CASE("command/a long command survives other commands starting and ending beside it", "[run][command]") {
  auto clock = GENERATE(as<std::string>{}, "virtual", "real");
  CAPTURE(clock);
  cmd_env env;
  env.script("long.sh", "@SLEEP@ 1.5\n: > @DIR@/long-done\nexit 0\n");
  env.script("short.sh", "exit 0\n");
  auto s = env.scenario(scenario_text(
      "beside", "\"long AND (s1 THEN s2 THEN s3 THEN s4 THEN s5)\"",
      "    long: {kind: command, max_retries: 0, resources: [arm], command: [/bin/sh, @DIR@/long.sh]}\n"
      "    s1: {kind: command, resources: [legs], command: [/bin/sh, @DIR@/short.sh]}\n"
      "    s2: {kind: command, resources: [legs], command: [/bin/sh, @DIR@/short.sh]}\n"
      "    s3: {kind: command, resources: [legs], command: [/bin/sh, @DIR@/short.sh]}\n"
      "    s4: {kind: command, resources: [legs], command: [/bin/sh, @DIR@/short.sh]}\n"
      "    s5: {kind: command, resources: [legs], command: [/bin/sh, @DIR@/short.sh]}\n",
      1, clock));
  auto r = run_bounded(s, {}, run_deadline);
  INFO(r.dump());
  CHECK(r.report.result == ts::outcome::done);
  CHECK(env.exists("long-done"));
  env.check_clean();
}

TEST_CASE("command/a program that does not exist fails with a reason naming it", "[run][command]") {
  auto clock = GENERATE(as<std::string>{}, "virtual", "real");
  CAPTURE(clock);
  cmd_env env;
  SECTION("an absolute path") {
    auto s = env.scenario(scenario_text(
        "noprog", "ghost",
        "    ghost: {kind: command, max_retries: 0, command: [/nonexistent-dir/teamtree-ghost-prog, x]}\n", 1,
        clock));
    auto r = run_bounded(s, {}, run_deadline);
    INFO(r.dump());
    CHECK(r.report.result == ts::outcome::failed);
    CHECK_THAT(r.report.reason, Catch::Contains("teamtree-ghost-prog"));
  }
  SECTION("a bare name on no PATH") {
    auto s = env.scenario(scenario_text(
        "noprog", "ghost", "    ghost: {kind: command, max_retries: 0, command: [teamtree-ghost-prog-zz]}\n",
        1, clock));
    auto r = run_bounded(s, {}, run_deadline);
    INFO(r.dump());
    CHECK(r.report.result == ts::outcome::failed);
    CHECK_THAT(r.report.reason, Catch::Contains("teamtree-ghost-prog-zz"));
  }
  SECTION("a file that is not executable") {
    env.write("plain.txt", "not a program\n");
    auto s = env.scenario(scenario_text(
        "noexec", "ghost", "    ghost: {kind: command, max_retries: 0, command: ['@DIR@/plain.txt']}\n", 1,
        clock));
    auto r = run_bounded(s, {}, run_deadline);
    INFO(r.dump());
    CHECK(r.report.result == ts::outcome::failed);
    CHECK_THAT(r.report.reason, Catch::Contains("plain.txt"));
  }
  env.check_clean();
}

// =============================================================================================
// Maintenance: WHILE

TEST_CASE("command/x WHILE keep, keep a command that says achieved and then sleeps: completes, keep released",
          "[run][command][while]") {
  auto clock = GENERATE(as<std::string>{}, "virtual", "real");
  auto robots = GENERATE(1, 2);
  CAPTURE(clock, robots);
  cmd_env env;
  // Virtual clock too: "a maintenance one that has achieved its condition do[es] not hold [world
  // time]" (docs/semantics.md §6, docs/design-notes.md "Outside work holds virtual time").
  // The virtual variant sleeps 40 s, not 300: if the clock waited for it, the run would hang
  // until then (caught by the deadline) and the sleep still end on its own.
  env.script("keep.sh", "echo '{\"type\":\"achieved\"}'\nexec @SLEEP@ " +
                            std::string(clock == "real" ? "300" : "40") + "\n");
  auto s = env.scenario(
      scenario_text("while_keep", "\"x WHILE keep\"",
                    "    x: {duration: 2}\n"
                    "    keep: {kind: command, resources: [mind], command: [/bin/sh, @DIR@/keep.sh]}\n",
                    robots, clock));
  auto r = run_bounded(s, {}, 20);
  INFO(r.dump());
  CHECK(r.report.result == ts::outcome::done);
  CHECK(r.count("x", "end") == 1);
  CHECK(r.count("keep", "fail") == 0);
  env.check_clean(10);
}

TEST_CASE(
    "command/keep says lost: x (a command) is suspended — its program stopped, not failed — and run again",
    "[run][command][while]") {
  cmd_env env;
  env.script("keep.sh",
             "echo '{\"type\":\"achieved\"}'\n"
             "i=0\n"
             "while [ ! -e @DIR@/xruns ]; do\n"
             "  i=$((i+1)); if [ $i -gt 200 ]; then echo 'x never ran' >&2; exit 4; fi\n"
             "  @SLEEP@ 0.05\n"
             "done\n"
             "@SLEEP@ 0.3\n"
             "echo '{\"type\":\"lost\"}'\n"
             "@SLEEP@ 0.5\n"
             "echo '{\"type\":\"achieved\"}'\n"
             "exec @SLEEP@ 300\n");
  env.script("x.sh", "echo run >> @DIR@/xruns\n@SLEEP@ 1.5\nexit 0\n");
  auto s = env.scenario(
      scenario_text("while_lost", "\"x WHILE keep\"",
                    "    x: {kind: command, max_retries: 0, command: [/bin/sh, @DIR@/x.sh]}\n"
                    "    keep: {kind: command, resources: [mind], command: [/bin/sh, @DIR@/keep.sh]}\n",
                    1, "real"));
  auto r = run_bounded(s, {}, 20);
  INFO(r.dump());
  CHECK(r.report.result == ts::outcome::done);
  CHECK(r.count("x", "suspend") >= 1);
  CHECK(r.count("x", "resume") >= 1);
  CHECK(env.read("xruns") == "run\nrun\n");
  env.check_clean(10);
}

// =============================================================================================
// The robot process dies: no orphan, no zombie

TEST_CASE("command/SIGKILL of a teamtree run leaves no process of its commands behind",
          "[run][command][processes]") {
  auto robots = GENERATE(1, 2);
  CAPTURE(robots);
  cmd_env env;
  env.script("spawn.sh", "cat > /dev/null\n@SLEEP@ 300 &\n@SLEEP@ 300 &\nwait\n");
  auto path =
      env.write("kill.yaml", scenario_text("sigkill", "\"spawn(one) AND spawn(two)\"",
                                           "    spawn: {kind: command, params: {tag: null}, resources: [],"
                                           " command: [/bin/sh, @DIR@/spawn.sh, '{tag}']}\n",
                                           robots, "real", "{}", "", 120));
  process p({TEAMTREE_BINARY, "run", path}, env.path("run.out"), env.path("run.err"));
  std::vector<pid_t> marked;
  bool up =
      wait_until([&] { return (marked = processes_mentioning(env.sleeper())).size() >= 4 || !p.running(); },
                 seconds_d(15));
  INFO("teamtree run output:\n" << p.all());
  REQUIRE(up);
  REQUIRE(p.running());
  REQUIRE(marked.size() == 4);
  p.signal(SIGKILL);
  CHECK(p.wait(seconds_d(5)).value_or(-1) == 128 + SIGKILL);
  env.check_clean(10);
}

TEST_CASE("command/SIGINT to a teamtree run stops its commands' processes", "[run][command][processes]") {
  cmd_env env;
  env.script("spawn.sh", "@SLEEP@ 300 &\n@SLEEP@ 300 &\nwait\n");
  auto path =
      env.write("int.yaml", scenario_text("sigint", "spawn",
                                          "    spawn: {kind: command, command: [/bin/sh, @DIR@/spawn.sh]}\n",
                                          1, "real", "{}", "", 120));
  process p({TEAMTREE_BINARY, "run", path}, env.path("run.out"), env.path("run.err"));
  bool up = wait_until([&] { return processes_mentioning(env.sleeper()).size() >= 2 || !p.running(); },
                       seconds_d(15));
  INFO("teamtree run output:\n" << p.all());
  REQUIRE(up);
  REQUIRE(p.running());
  p.signal(SIGINT);
  CHECK(p.wait(seconds_d(10)).has_value());
  env.check_clean(10);
}

// =============================================================================================
// Across processes

TEST_CASE(
    "command/across processes: a set from r1's command lets r2's command start; SIGKILL of a robot "
    "process takes its command with it",
    "[run][command][net]") {
  teamtree::testing::net_team t;
  const std::string d = t.dir().string();
  auto sub = [&](const std::string& s) { return replace_all(s, "@DIR@", d); };
  auto script = [&](const std::string& name, const std::string& body) {
    auto p = t.write(name, "#!/bin/sh\n" + sub(body));
    ::chmod(p.c_str(), 0755);
    return p;
  };
  script("setter.sh",
         "echo '{\"type\":\"set\",\"predicate\":\"p\",\"value\":true}'\n"
         "i=0\n"
         "while [ ! -e @DIR@/waiter-ran ]; do\n"
         "  i=$((i+1)); if [ $i -gt 300 ]; then echo 'waiter never ran' >&2; exit 4; fi\n"
         "  sleep 0.05\n"
         "done\n");
  script("waiter.sh", ": > @DIR@/waiter-ran\n");
  script("touch.sh", "printf '%s\\n' \"$1\" >> @DIR@/log\n");
  SECTION("launch: the team completes") {
    auto task = t.write("task.yaml", sub("task: cmd_team\n"
                                         "tree: \"(setter AND waiter) THEN touch_file(done)\"\n"
                                         "behaviors:\n"
                                         "  setter: {kind: command, capabilities: [a], max_retries: 0,"
                                         " command: [/bin/sh, @DIR@/setter.sh]}\n"
                                         "  waiter: {kind: command, capabilities: [b], preconditions: [p],"
                                         " command: [/bin/sh, @DIR@/waiter.sh]}\n"
                                         "  touch_file: {kind: command, params: {name: null},"
                                         " command: [/bin/sh, @DIR@/touch.sh, '{name}']}\n"));
    auto team =
        t.write_team("team.yaml", "cmd_team", task,
                     {"{id: r1, capabilities: [a]}", "{id: r2, capabilities: [b]}"}, 10, "{p: false}");
    auto json = (t.dir() / "merged.json").string();
    auto& l = t.start("launch", {"launch", team, "--json", json});
    auto code = l.wait(seconds_d(60));
    INFO(t.output("launch"));
    CHECK(code.value_or(-1) == 0);
    CHECK(fs::exists(t.dir() / "waiter-ran"));
    CHECK(teamtree::testing::slurp(t.dir() / "log") == "done\n");
    t.finish();
  }
  SECTION("a robot process SIGKILLed while its command runs") {
    auto sleeper = d + "/mark-sleep";
    REQUIRE(::symlink("/bin/sleep", sleeper.c_str()) == 0);
    script("spawn.sh", "@DIR@/mark-sleep 300 &\n@DIR@/mark-sleep 300 &\nwait\n");
    auto task = t.write("task.yaml", sub("task: kill_team\n"
                                         "tree: spawn\n"
                                         "behaviors:\n"
                                         "  spawn: {kind: command, command: [/bin/sh, @DIR@/spawn.sh]}\n"));
    auto team = t.write_team("team.yaml", "kill_team", task, {"r1"}, 1);
    t.world(team);
    auto& r1 = t.robot(team, "r1", {"--stall-timeout", "120"});
    bool up =
        wait_until([&] { return processes_mentioning(sleeper).size() >= 2 || !r1.running(); }, seconds_d(20));
    INFO(t.outputs({"world", "r1"}));
    REQUIRE(up);
    REQUIRE(r1.running());
    r1.signal(SIGKILL);
    CHECK(r1.wait(seconds_d(5)).value_or(-1) == 128 + SIGKILL);
    std::vector<pid_t> left;
    bool gone = wait_until([&] { return (left = processes_mentioning(sleeper)).empty(); }, seconds_d(10));
    INFO("left: " << describe_pids(left));
    CHECK(gone);
    t.finish();
  }
}
