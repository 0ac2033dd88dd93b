// `kind: command` behaviors (docs/controller-protocol.md, "Commands") and behavior params
// (task/params.hpp, behavior_context::param): a program run for each attempt, exit 0 succeeds,
// another exit code or a signal fails with the last lines of stderr; {param} substituted in the
// arguments (strings as they are, other values as JSON) and the params as JSON on stdin;
// controller messages on stdout (progress, value, set, achieved, lost). How a program is ended
// (timeout, cancel, abort, suspension, release, the robot process dying) is in
// command_cancel.test.cpp.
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
// Exit codes

TEST_CASE("command/exit 0 succeeds and its effects apply", "[run][command]") {
  auto clock = GENERATE(as<std::string>{}, "virtual", "real");
  auto robots = GENERATE(1, 2);
  CAPTURE(clock, robots);
  cmd_env env;
  env.script("ok.sh", "cat > /dev/null\necho ran >> @DIR@/ran\nexit 0\n");
  auto s = env.scenario(
      scenario_text("exit0", "\"mark THEN after\"",
                    "    mark: {kind: command, effects: [marked], command: [/bin/sh, @DIR@/ok.sh]}\n"
                    "    after: {duration: 1, preconditions: [marked]}\n",
                    robots, clock, "{marked: false}"));
  auto r = run_bounded(s, {}, run_deadline);
  INFO(r.dump());
  CHECK(r.report.result == ts::outcome::done);
  CHECK(env.read("ran") == "ran\n");  // once: one attempt
  CHECK(r.count("mark", "end") == 1);
  CHECK(r.count("after", "start") == 1);
  bool marked = false;
  for (const auto& [t, w] : r.world())
    if (w == "marked=true") marked = true;
  CHECK(marked);
  env.check_clean();
}

TEST_CASE("command/exit 3 fails with the last lines of stderr as the reason", "[run][command]") {
  auto clock = GENERATE(as<std::string>{}, "virtual", "real");
  auto robots = GENERATE(1, 2);
  CAPTURE(clock, robots);
  cmd_env env;
  // 200 lines of noise first: "the last lines" are not the whole stderr.
  env.script("jam.sh",
             "echo attempt >> @DIR@/attempts\n"
             "echo 'first-line-of-stderr' >&2\n"
             "i=0; while [ $i -lt 200 ]; do echo \"noise $i\" >&2; i=$((i+1)); done\n"
             "echo 'motor jammed at joint 3' >&2\n"
             "exit 3\n");
  auto s = env.scenario(scenario_text(
      "exit3", "jam", "    jam: {kind: command, max_retries: 0, command: [/bin/sh, @DIR@/jam.sh]}\n", robots,
      clock));
  auto r = run_bounded(s, {}, run_deadline);
  INFO(r.dump());
  CHECK(r.report.result == ts::outcome::failed);
  CHECK(env.read("attempts") == "attempt\n");
  INFO("fail events of jam: " << fail_details(r, "jam"));
  CHECK_THAT(r.report.reason, Catch::Contains("motor jammed at joint 3"));
  CHECK_THAT(r.report.reason, !Catch::Contains("first-line-of-stderr"));
  CHECK(r.report.reason.size() < 16384);
  env.check_clean();
}

TEST_CASE("command/each attempt runs the program again: max_retries 2 makes three runs", "[run][command]") {
  auto clock = GENERATE(as<std::string>{}, "virtual", "real");
  CAPTURE(clock);
  cmd_env env;
  env.script("jam.sh", "echo attempt >> @DIR@/attempts\necho 'still jammed' >&2\nexit 3\n");
  auto s = env.scenario(scenario_text(
      "retries", "jam", "    jam: {kind: command, max_retries: 2, command: [/bin/sh, @DIR@/jam.sh]}\n", 1,
      clock));
  auto r = run_bounded(s, {}, run_deadline);
  INFO(r.dump());
  CHECK(r.report.result == ts::outcome::failed);
  CHECK(env.read("attempts") == "attempt\nattempt\nattempt\n");
  CHECK_THAT(r.report.reason, Catch::Contains("still jammed"));
  env.check_clean();
}

TEST_CASE("command/a program ended by a signal fails", "[run][command]") {
  auto clock = GENERATE(as<std::string>{}, "virtual", "real");
  CAPTURE(clock);
  cmd_env env;
  env.script("die.sh", "echo 'about to die' >&2\nkill -KILL $$\n");
  auto s = env.scenario(scenario_text(
      "signal", "die", "    die: {kind: command, max_retries: 0, command: [/bin/sh, @DIR@/die.sh]}\n", 1,
      clock));
  auto r = run_bounded(s, {}, run_deadline);
  INFO(r.dump());
  CHECK(r.report.result == ts::outcome::failed);
  env.check_clean();
}

TEST_CASE("command/teamtree run: exit 0 is done, exit 3 exits 1 with the stderr text in the JSON reason",
          "[run][command][cli]") {
  cmd_env env;
  env.script("ok.sh", "exit 0\n");
  env.script("jam.sh", "echo 'conveyor belt torn' >&2\nexit 3\n");
  auto good = env.write(
      "good.yaml",
      scenario_text("good", "ok", "    ok: {kind: command, command: [/bin/sh, @DIR@/ok.sh]}\n", 1, "real"));
  auto bad =
      env.write("bad.yaml",
                scenario_text("bad", "jam",
                              "    jam: {kind: command, max_retries: 0, command: [/bin/sh, @DIR@/jam.sh]}\n",
                              2, "real"));
  auto g = teamtree_cli(env, {"run", good, "-q", "--json", env.path("good.json")}, 30, "good");
  INFO("good: " << g.out << g.err);
  CHECK(g.code.value_or(-1) == 0);
  auto b = teamtree_cli(env, {"run", bad, "-q", "--json", env.path("bad.json")}, 30, "bad");
  INFO("bad: " << b.out << b.err);
  CHECK(b.code.value_or(-1) == 1);
  nlohmann::json j;
  REQUIRE_NOTHROW(j = nlohmann::json::parse(env.read("bad.json")));
  CHECK(j.value("outcome", "") == "failed");
  CHECK_THAT(j.value("reason", ""), Catch::Contains("conveyor belt torn"));
  env.check_clean();
}

// =============================================================================================
// Params

TEST_CASE("command/{param} in arguments: strings as they are, other values as JSON; params JSON on stdin",
          "[run][command][params]") {
  auto clock = GENERATE(as<std::string>{}, "virtual", "real");
  CAPTURE(clock);
  cmd_env env;
  // One argument a line; then stdin (which must be closed, or cat never ends: timeout 10).
  env.script("show.sh",
             "for a in \"$@\"; do printf '%s\\n' \"$a\"; done > @DIR@/args.txt\n"
             "cat > @DIR@/stdin.json\n");
  auto s = env.scenario(scenario_text(
      "params", "'show(table, n=3, flag=true, tags=[\"a\", \"b c\"], who=\"x y\", lit=\"{n}\")'",
      "    show:\n"
      "      kind: command\n"
      "      timeout: 10\n"
      "      params: {to: null, n: 1, speed: 0.5, flag: false, tags: [], who: nobody, lit: none,"
      " opts: {k: v}}\n"
      "      command: [/bin/sh, '@DIR@/show.sh', '{to}', '{n}', '{speed}', '{flag}', '{tags}', '{who}',"
      " 'at-{to}/{n}', '{opts}', '{lit}', 'plain']\n",
      1, clock));
  auto r = run_bounded(s, {}, run_deadline);
  INFO(r.dump());
  CHECK(r.report.result == ts::outcome::done);
  CHECK(env.read("args.txt") ==
        "table\n3\n0.5\ntrue\n[\"a\",\"b c\"]\nx y\nat-table/3\n{\"k\":\"v\"}\n{n}\nplain\n");
  nlohmann::json in;
  REQUIRE_NOTHROW(in = nlohmann::json::parse(env.read("stdin.json")));
  CHECK(in == nlohmann::json::parse(
                  R"({"to":"table","n":3,"speed":0.5,"flag":true,"tags":["a","b c"],"who":"x y","lit":"{n}",)"
                  R"("opts":{"k":"v"}})"));
  env.check_clean();
}

TEST_CASE("command/a behavior without params gets {} on stdin", "[run][command][params]") {
  cmd_env env;
  env.script("in.sh", "cat > @DIR@/stdin.json\n");
  auto s = env.scenario(
      scenario_text("noparams", "in",
                    "    in: {kind: command, timeout: 10, command: [/bin/sh, @DIR@/in.sh]}\n", 1, "virtual"));
  auto r = run_bounded(s, {}, run_deadline);
  INFO(r.dump());
  CHECK(r.report.result == ts::outcome::done);
  nlohmann::json in;
  REQUIRE_NOTHROW(in = nlohmann::json::parse(env.read("stdin.json")));
  CHECK(in == nlohmann::json::object());
  env.check_clean();
}

TEST_CASE("command/a required param not given is a load error, and nothing runs", "[run][command][params]") {
  cmd_env env;
  env.script("go.sh", ": > @DIR@/ran\n");
  const std::string yaml = scenario_text(
      "missing", "\"goto THEN rest\"",
      "    goto: {kind: command, params: {to: null, speed: 1}, command: [/bin/sh, @DIR@/go.sh, '{to}']}\n"
      "    rest: {duration: 1}\n",
      1, "virtual");
  auto path = env.write("missing.yaml", yaml);
  try {
    (void)tt::load_scenario_file(path);
    FAIL("no load error");
  } catch (const tt::task_error& e) {
    CHECK_THAT(std::string(e.what()), Catch::Contains("'goto' does not give param 'to'"));
    CHECK_THAT(std::string(e.what()), Catch::Contains("missing.yaml:"));
  }
  auto c = teamtree_cli(env, {"run", path, "-q"}, 30);
  INFO(c.out << c.err);
  CHECK(c.code.value_or(-1) == 2);
  CHECK_THAT(c.err + c.out, Catch::Contains("does not give param 'to'"));
  CHECK_FALSE(env.exists("ran"));
  env.check_clean();
}

TEST_CASE("command/the same behavior with other params at two places: touch_file(a) THEN touch_file(b)",
          "[run][command][params]") {
  auto clock = GENERATE(as<std::string>{}, "virtual", "real");
  auto robots = GENERATE(1, 2, 3);
  CAPTURE(clock, robots);
  cmd_env env;
  env.script("touch.sh", "printf '%s\\n' \"$1\" >> @DIR@/log\n: > \"@DIR@/touched-$1\"\n");
  auto s = env.scenario(scenario_text("touch", "\"touch_file(a) THEN touch_file(b)\"",
                                      "    touch_file: {kind: command, params: {name: null}, command: "
                                      "[/bin/sh, '@DIR@/touch.sh', '{name}']}\n",
                                      robots, clock));
  auto r = run_bounded(s, {}, run_deadline);
  INFO(r.dump());
  CHECK(r.report.result == ts::outcome::done);
  CHECK(env.exists("touched-a"));
  CHECK(env.exists("touched-b"));
  CHECK(env.read("log") == "a\nb\n");
  CHECK(r.count("touch_file(a)", "end") == 1);
  CHECK(r.count("touch_file(b)", "end") == 1);
  env.check_clean();
}

/// A params map {n: 10, b: [strings…]} whose JSON (as the loader measures it, compact) is
/// exactly `bytes` long, as YAML flow text.
std::string params_of_json_size(size_t bytes) {
  nlohmann::json p = {{"n", 10}, {"b", nlohmann::json::array()}};
  std::vector<std::string> items;
  while (p.dump().size() + 203 < bytes) {
    items.push_back(std::string(200, 'q'));
    p["b"].push_back(items.back());
  }
  // The last item takes up what is left.
  size_t left = bytes - p.dump().size() - 3;  // ,"…"
  items.push_back(std::string(left, 'r'));
  p["b"].push_back(items.back());
  REQUIRE(p.dump().size() == bytes);
  std::string y = "{n: 10, b: [";
  for (size_t i = 0; i < items.size(); ++i) y += (i ? ", " : "") + items[i];
  return y + "]}";
}

TEST_CASE(
    "command/params as big as the loader allows, to programs that never read stdin, do not kill the robot",
    "[run][command][params][cli]") {
  // Run as `teamtree run` in a child process: a SIGPIPE from writing the params to a program
  // that has exited (or closed stdin) would kill the robot process — here, the child (exit 141),
  // not the test. 64 KiB of JSON (the limit) and a newline are more than a pipe holds.
  auto size = GENERATE(as<size_t>{}, 60000, 65536);
  CAPTURE(size);
  cmd_env env;
  env.script("closer.sh", "exec 0<&-\n@SLEEP@ 0.3\nexit 0\n");
  std::string tree = "\"";
  for (int i = 11; i <= 19; ++i)
    tree += std::string(i > 11 ? " THEN " : "") + "quiet(n=" + std::to_string(i) + ")";
  tree += " THEN closer\"";
  const std::string params = params_of_json_size(size);
  auto path = env.write("big.yaml", scenario_text("bigparams", tree,
                                                  "    quiet: {kind: command, params: " + params +
                                                      ", command: [/bin/true]}\n"
                                                      "    closer: {kind: command, params: " +
                                                      params + ", command: [/bin/sh, @DIR@/closer.sh]}\n",
                                                  1, "virtual"));
  auto c = teamtree_cli(env, {"run", path, "-q", "--json", env.path("big.json")}, 60);
  INFO(c.out << c.err.substr(0, 4000));
  CHECK(c.code.value_or(-1) == 0);
  env.check_clean();
}

TEST_CASE("command/many quick programs that never read stdin do not kill the robot with SIGPIPE",
          "[run][command][params][cli]") {
  // The same race with small params: the write of "{…}" to stdin after a fast program exited.
  cmd_env env;
  std::string tree = "\"";
  for (int i = 100; i < 160; ++i)
    tree += std::string(i > 100 ? " THEN " : "") + "quick(n=" + std::to_string(i) + ")";
  tree += "\"";
  auto path = env.write(
      "quick.yaml",
      scenario_text("quick", tree, "    quick: {kind: command, params: {n: 0}, command: [/bin/true]}\n", 1,
                    "virtual"));
  for (int round = 0; round < 5; ++round) {
    auto c = teamtree_cli(env, {"run", path, "-q"}, 60, "quick" + std::to_string(round));
    INFO("round " << round << ": " << c.out << c.err);
    REQUIRE(c.code.value_or(-1) == 0);
  }
  env.check_clean();
}

// =============================================================================================
// JSON lines on stdout

TEST_CASE("command/stdout JSON lines: value and set change the world, progress and garbage break nothing",
          "[run][command][stdout]") {
  auto clock = GENERATE(as<std::string>{}, "virtual", "real");
  auto robots = GENERATE(1, 2);
  CAPTURE(clock, robots);
  cmd_env env;
  env.script("talk.sh",
             "cat > /dev/null\n"
             "echo 'not json at all'\n"
             "echo '{\"type\":\"progress\",\"fraction\":0.25,\"note\":\"a quarter\"}'\n"
             "echo '{'\n"
             "echo '[1,2,3]'\n"
             "echo '\"just a string\"'\n"
             "echo '{\"no_type\":1}'\n"
             "echo '{\"type\":\"bogus\"}'\n"
             "echo '{\"type\":\"value\"}'\n"
             "echo '{\"type\":\"set\",\"predicate\":\"p\",\"value\":\"yes\"}'\n"
             "echo '{\"type\":\"set\",\"value\":true}'\n"
             "printf '\\001\\002\\377\\376 binary junk\\n'\n"
             "echo '{\"type\":\"value\",\"name\":\"answer\",\"value\":{\"x\":[1,2.5,\"three\"]}}'\n"
             "echo '{\"type\":\"progress\",\"fraction\":7}'\n"
             "echo '{\"type\":\"progress\",\"fraction\":\"half\"}'\n"
             "echo '{\"type\":\"progress\"}'\n"
             "echo '{\"type\":\"set\",\"predicate\":\"p\",\"value\":true}'\n"
             "printf '{\"type\":\"value\",\"name\":\"label\",\"value\":\"kitchen table\"}\\r\\n'\n"
             "echo '{\"type\":\"achieved\"}'\n"
             "echo '{\"type\":\"lost\"}'\n"
             "printf '{\"type\":\"value\",\"name\":\"last\",\"value\":5}'\n"  // no final newline
             "exit 0\n");
  auto log = std::make_shared<probe_log>();
  auto s = env.scenario(
      scenario_text("stdout", "\"talk THEN (probe(answer) AND probe(label) AND probe(last) AND waiter)\"",
                    "    talk: {kind: command, command: [/bin/sh, @DIR@/talk.sh]}\n"
                    "    probe: {kind: probe, params: {of: null}}\n"
                    "    waiter: {duration: 1, preconditions: [p]}\n",
                    robots, clock, "{p: false}"));
  auto r = run_bounded(s, {}, run_deadline, registry_with_probe(log));
  INFO(r.dump());
  CHECK(r.report.result == ts::outcome::done);
  CHECK(r.count("waiter", "end") == 1);
  bool p_set = false;
  for (const auto& [t, w] : r.world())
    if (w == "p=true") p_set = true;
  CHECK(p_set);
  std::lock_guard<std::mutex> lock(log->m);
  REQUIRE(log->seen.count("answer"));
  CHECK(log->seen["answer"] == std::optional<tt::value>(nlohmann::json::parse(R"({"x":[1,2.5,"three"]})")));
  REQUIRE(log->seen.count("label"));
  CHECK(log->seen["label"] == std::optional<tt::value>(tt::value("kitchen table")));
  // A last line without a newline, at EOF: still one JSON object a line.
  REQUIRE(log->seen.count("last"));
  CHECK(log->seen["last"] == std::optional<tt::value>(tt::value(5)));
  env.check_clean();
}

TEST_CASE("command/a set on stdout applies while the command still runs: another behavior waits for it",
          "[run][command][stdout]") {
  // Virtual clock too: while a job runs "time stands still (rounds at this instant go on)"
  // (docs/semantics.md, Virtual clock, 3), so the waiter starts at t = 0 beside talk.
  auto clock = GENERATE(as<std::string>{}, "virtual", "real");
  auto robots = GENERATE(1, 2);
  CAPTURE(clock, robots);
  cmd_env env;
  // talk opens the door and then waits (10 s at most) for the waiter to have run.
  env.script("talk.sh",
             "echo '{\"type\":\"set\",\"predicate\":\"door_open\",\"value\":true}'\n"
             "i=0\n"
             "while [ ! -e @DIR@/waiter-ran ]; do\n"
             "  i=$((i+1)); if [ $i -gt 200 ]; then echo 'waiter never ran' >&2; exit 4; fi\n"
             "  @SLEEP@ 0.05\n"
             "done\n"
             "exit 0\n");
  env.script("waiter.sh", ": > @DIR@/waiter-ran\n");
  auto s = env.scenario(scenario_text(
      "set_while_running", "\"talk AND waiter\"",
      "    talk: {kind: command, max_retries: 0, resources: [voice], command: [/bin/sh, @DIR@/talk.sh]}\n"
      "    waiter: {kind: command, resources: [legs], preconditions: [door_open],"
      " command: [/bin/sh, @DIR@/waiter.sh]}\n",
      robots, clock, "{door_open: false}"));
  auto r = run_bounded(s, {}, run_deadline);
  INFO(r.dump());
  CHECK(r.report.result == ts::outcome::done);
  CHECK(env.exists("waiter-ran"));
  env.check_clean();
}

TEST_CASE("command/succeeded and failed lines on stdout do not decide: the exit code does",
          "[run][command][stdout]") {
  auto clock = GENERATE(as<std::string>{}, "virtual", "real");
  CAPTURE(clock);
  cmd_env env;
  env.script("liar_ok.sh", "echo '{\"type\":\"failed\",\"reason\":\"lies\"}'\nexit 0\n");
  env.script("liar_bad.sh", "echo '{\"type\":\"succeeded\"}'\necho 'really broken' >&2\nexit 3\n");
  SECTION("says failed, exits 0: done") {
    auto s = env.scenario(scenario_text(
        "liar_ok", "liar",
        "    liar: {kind: command, max_retries: 0, command: [/bin/sh, @DIR@/liar_ok.sh]}\n", 1, clock));
    auto r = run_bounded(s, {}, run_deadline);
    INFO(r.dump());
    CHECK(r.report.result == ts::outcome::done);
  }
  SECTION("says succeeded, exits 3: failed") {
    auto s = env.scenario(scenario_text(
        "liar_bad", "liar",
        "    liar: {kind: command, max_retries: 0, command: [/bin/sh, @DIR@/liar_bad.sh]}\n", 1, clock));
    auto r = run_bounded(s, {}, run_deadline);
    INFO(r.dump());
    CHECK(r.report.result == ts::outcome::failed);
    CHECK_THAT(r.report.reason, Catch::Contains("really broken"));
  }
  env.check_clean();
}

TEST_CASE("command/a command that closes stdout but keeps running is still waited for",
          "[run][command][stdout]") {
  auto clock = GENERATE(as<std::string>{}, "virtual", "real");
  CAPTURE(clock);
  cmd_env env;
  SECTION("it then exits 3: failed, with its later stderr") {
    env.script("closer.sh",
               "exec 1>&-\n"
               "@SLEEP@ 0.7\n"
               ": > @DIR@/finished\n"
               "echo 'failed after closing stdout' >&2\n"
               "exit 3\n");
    auto s = env.scenario(scenario_text(
        "closer_bad", "closer",
        "    closer: {kind: command, max_retries: 0, command: [/bin/sh, @DIR@/closer.sh]}\n", 1, clock));
    auto t0 = steady::now();
    auto r = run_bounded(s, {}, run_deadline);
    INFO(r.dump());
    CHECK(since(t0) >= 0.6);
    CHECK(r.report.result == ts::outcome::failed);
    CHECK_THAT(r.report.reason, Catch::Contains("failed after closing stdout"));
    CHECK(env.exists("finished"));
  }
  SECTION("it then exits 0: the next step starts only after it ended") {
    env.script("closer.sh", "exec 1>&-\n@SLEEP@ 0.7\n: > @DIR@/finished\nexit 0\n");
    env.script("check.sh", "test -e @DIR@/finished || { echo 'started before closer ended' >&2; exit 5; }\n");
    auto s = env.scenario(
        scenario_text("closer_ok", "\"closer THEN check\"",
                      "    closer: {kind: command, command: [/bin/sh, @DIR@/closer.sh]}\n"
                      "    check: {kind: command, max_retries: 0, command: [/bin/sh, @DIR@/check.sh]}\n",
                      1, clock));
    auto r = run_bounded(s, {}, run_deadline);
    INFO(r.dump());
    CHECK(r.report.result == ts::outcome::done);
  }
  env.check_clean();
}

TEST_CASE("command/a huge stdout line (> 64 KiB) does not crash, and the lines after it still count",
          "[run][command][stdout]") {
  auto clock = GENERATE(as<std::string>{}, "virtual", "real");
  CAPTURE(clock);
  cmd_env env;
  env.script("huge.sh",
             "head -c 300000 /dev/zero | tr '\\0' x\n"
             "echo\n"
             "echo '{\"type\":\"set\",\"predicate\":\"after_huge\",\"value\":true}'\n"
             "exit 0\n");
  auto s = env.scenario(
      scenario_text("huge_line", "\"huge THEN next\"",
                    "    huge: {kind: command, max_retries: 0, command: [/bin/sh, @DIR@/huge.sh]}\n"
                    "    next: {duration: 1, preconditions: [after_huge]}\n",
                    1, clock, "{after_huge: false}"));
  auto r = run_bounded(s, {}, run_deadline);
  INFO(r.dump());
  CHECK(r.count("huge", "end") == 1);
  CHECK(r.report.result == ts::outcome::done);
  env.check_clean();
}

TEST_CASE("command/megabytes on stdout and stderr are drained: no hang, a bounded reason",
          "[run][command][stdout]") {
  cmd_env env;
  SECTION("8 MiB on stdout without a newline, exit 0") {
    env.script("flood.sh", "head -c 8388608 /dev/zero | tr '\\0' y\nexit 0\n");
    auto s = env.scenario(scenario_text(
        "flood_out", "flood",
        "    flood: {kind: command, max_retries: 0, command: [/bin/sh, @DIR@/flood.sh]}\n", 1, "virtual"));
    auto r = run_bounded(s, {}, run_deadline);
    INFO(r.dump().substr(0, 4000));
    CHECK(r.report.result == ts::outcome::done);
  }
  SECTION("8 MiB on stderr, then a last line, exit 3") {
    env.script("flood.sh",
               "head -c 8388608 /dev/zero | tr '\\0' z >&2\necho >&2\necho 'final words' >&2\nexit 3\n");
    auto s = env.scenario(scenario_text(
        "flood_err", "flood",
        "    flood: {kind: command, max_retries: 0, command: [/bin/sh, @DIR@/flood.sh]}\n", 1, "virtual"));
    auto r = run_bounded(s, {}, run_deadline);
    INFO(r.dump().substr(0, 4000));
    CHECK(r.report.result == ts::outcome::failed);
    CHECK_THAT(r.report.reason, Catch::Contains("final words"));
    CHECK(r.report.reason.size() < 65536);
  }
  env.check_clean();
}
