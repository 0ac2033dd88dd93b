// The controllers' endpoint (docs/controller-protocol.md), tested from the outside: `teamtree run
// --serve` and `teamtree robot --serve` as real processes, and the test's own controllers (JSON
// lines over TCP, controller_client.hpp) carrying out `kind: external` behaviors. What is checked
// is what the document promises: which robot gets which behavior and with which params, what is
// credited, stalls and their reasons, hello, disconnects and retries. Hostile input and the
// bounds are in controllers_hostile.test.cpp, WebSocket /ws and HTTP in controllers_ws.test.cpp.
// Every wait has a deadline; no sleep stands in for synchronization.

#include <catch2/catch.hpp>

#include "controller_client.hpp"
#include "net_support.hpp"
#include "served_run.hpp"

using namespace teamtree::testing;
using namespace std::chrono_literals;
using json = nlohmann::json;

// ---------------------------------------------------------------------------------------------
// teamtree run --serve: the basic flow

TEST_CASE(
    "controllers/one robot: goto(table) THEN goto(sink) come to its controller in order, with their params",
    "[net][controllers]") {
  served_run run;
  run.start(scenario_yaml("fetch", "goto(table) THEN goto(sink)", goto_behavior, {"r1"},
                          "{kind: real, speed: 1}", "  goals: {\"0\": fetch_it}\n"),
            {"--wait-controllers", "1"});
  bot b(run.port(), {"r1", {"goto"}, false, "the-bot", false, 50ms, {}});
  REQUIRE(b.connected());
  json welcome = b.wait_welcome(5s);
  {
    INFO(b.transcript() << run.output());
    REQUIRE(welcome.is_object());
  }
  int code = exit_of(run, 30s, b.transcript());

  INFO(b.transcript() << run.output());
  CHECK(code == 0);
  // The welcome names the protocol, the robot, its kinds, the task and the team.
  CHECK(welcome.value("protocol", 0) == 1);
  CHECK(welcome.value("robot", "") == "r1");
  CHECK(welcome.value("kinds", json()) == json({"goto"}));
  CHECK(welcome.value("task", "") == "fetch_task");
  CHECK(welcome.value("team", json()) == json({"r1"}));

  auto starts = b.starts();
  REQUIRE(starts.size() == 2);
  const json& s0 = starts[0].msg;
  const json& s1 = starts[1].msg;
  // Every field of the table, the right params for each instance of the same behavior.
  for (const char* f : {"run", "robot", "node", "behavior", "kind", "params", "goal", "attempt"}) {
    INFO("field " << f);
    CHECK(s0.contains(f));
    CHECK(s1.contains(f));
  }
  CHECK(s0["run"].is_string());
  CHECK(s0.value("robot", "") == "r1");
  CHECK(s0.value("behavior", "") == "goto(table)");
  CHECK(s0.value("kind", "") == "goto");
  CHECK(s0.value("node", "") == "0.0");
  CHECK(s0.value("params", json()) == json({{"to", "table"}}));
  CHECK(s0.value("attempt", 0) == 1);
  CHECK(s0.value("goal", json()) == "fetch_it");
  CHECK(s1.value("behavior", "") == "goto(sink)");
  CHECK(s1.value("kind", "") == "goto");
  CHECK(s1.value("node", "") == "0.1");
  CHECK(s1.value("params", json()) == json({{"to", "sink"}}));
  CHECK(s1.value("attempt", 0) == 1);
  CHECK(s1.value("goal", json()) == "fetch_it");
  CHECK(s0.value("run", "") != s1.value("run", ""));
  // THEN: the second start only after the first was answered.
  auto answered = b.answered();
  REQUIRE(answered.count(s0.value("run", "")));
  CHECK(starts[1].at >= answered.at(s0.value("run", "")));
  // Nothing was refused.
  CHECK(b.of_type("error").empty());

  auto report = run.report();
  check_done(report);
  CHECK(report.value("reason", "?") == "");
  auto nodes = node_credits(report);
  CHECK(nodes["0.0"] == std::vector<std::string>{"r1"});
  CHECK(nodes["0.1"] == std::vector<std::string>{"r1"});
  CHECK(nodes.size() == 2);
  // The controller's progress is in the trace.
  CHECK_FALSE(trace_events(run.trace(), "progress").empty());
}

TEST_CASE(
    "controllers/three robots: each behavior goes to the robot whose controller serves it, and it is "
    "credited",
    "[net][controllers]") {
  served_run run;
  const std::string behaviors = goto_behavior +
                                "    wash: {kind: external}\n"
                                "    dry: {kind: external}\n"
                                "    stack: {kind: external}\n";
  run.start(scenario_yaml("kitchen", "wash AND dry AND stack AND goto(a) AND goto(b) AND goto(c)", behaviors,
                          {"r1", "r2", "r3"}),
            {"--wait-controllers", "3"});
  bot b1(run.port(), {"r1", {"wash", "goto"}, false, "b1", false, 150ms, {}});
  bot b2(run.port(), {"r2", {"dry", "goto"}, false, "b2", false, 150ms, {}});
  bot b3(run.port(), {"r3", {"stack", "goto"}, false, "b3", false, 150ms, {}});
  std::vector<bot*> bots{&b1, &b2, &b3};
  for (auto* b : bots) {
    INFO(b->transcript() << run.output());
    REQUIRE(b->wait_welcome(5s).is_object());
    CHECK(b->wait_welcome(0s).value("team", json()) == json({"r1", "r2", "r3"}));
  }
  int code = exit_of(run, 30s, transcripts(bots));
  INFO(transcripts(bots) << run.output());
  CHECK(code == 0);
  auto report = run.report();
  check_done(report);
  auto c = credits(report);
  CHECK(c["wash"] == std::vector<std::string>{"r1"});
  CHECK(c["dry"] == std::vector<std::string>{"r2"});
  CHECK(c["stack"] == std::vector<std::string>{"r3"});
  for (const char* g : {"goto(a)", "goto(b)", "goto(c)"}) {
    INFO(g);
    CHECK(c[g].size() == 1);
  }
  // Each start came to a controller of its own robot, of a kind it serves; the robot credited
  // with a behavior is the one whose controller said succeeded for it.
  for (auto* b : bots) {
    for (const auto& s : b->starts()) {
      INFO(b->opts().name << " got " << s.msg.dump());
      CHECK(s.msg.value("robot", "") == b->opts().robot);
      const std::string kind = s.msg.value("kind", "");
      CHECK(std::find(b->opts().kinds.begin(), b->opts().kinds.end(), kind) != b->opts().kinds.end());
    }
  }
  for (const auto& [behavior, who] : c) {
    if (who.size() != 1) continue;
    bot* b = who[0] == "r1" ? &b1 : who[0] == "r2" ? &b2 : &b3;
    bool answered = false;
    auto ans = b->answers();
    for (const auto& s : b->starts())
      if (s.msg.value("behavior", "") == behavior && ans[s.msg.value("run", "")] == "succeeded")
        answered = true;
    INFO(behavior << " credited to " << who[0]);
    CHECK(answered);
  }
}

TEST_CASE(
    "controllers/three robots: goto(table) THEN goto(sink) THEN goto(door) carry their own params wherever "
    "they go",
    "[net][controllers]") {
  served_run run;
  run.start(
      scenario_yaml("tour", "goto(table) THEN goto(sink) THEN goto(door)", goto_behavior, {"r1", "r2", "r3"}),
      {"--wait-controllers", "3"});
  bot b1(run.port(), {"r1", {"goto"}, false, "b1", false, 100ms, {}});
  bot b2(run.port(), {"r2", {"goto"}, false, "b2", false, 100ms, {}});
  bot b3(run.port(), {"r3", {"*"}, false, "b3", false, 100ms, {}});
  std::vector<bot*> bots{&b1, &b2, &b3};
  for (auto* b : bots) REQUIRE(b->wait_welcome(5s).is_object());
  int code = exit_of(run, 30s, transcripts(bots));
  INFO(transcripts(bots) << run.output());
  CHECK(code == 0);
  check_done(run.report());
  const std::map<std::string, std::string> to{{"0.0", "table"}, {"0.1", "sink"}, {"0.2", "door"}};
  int seen = 0;
  for (auto* b : bots)
    for (const auto& s : b->starts()) {
      ++seen;
      INFO(s.msg.dump());
      const std::string node = s.msg.value("node", "");
      REQUIRE(to.count(node));
      CHECK(s.msg.value("params", json()) == json({{"to", to.at(node)}}));
      CHECK(s.msg.value("behavior", "") == "goto(" + to.at(node) + ")");
      CHECK(s.msg.value("kind", "") == "goto");
    }
  CHECK(seen >= 3);
  auto c = credits(run.report());
  for (const char* g : {"goto(table)", "goto(sink)", "goto(door)"}) {
    INFO(g);
    CHECK(c[g].size() == 1);
  }
}

TEST_CASE("controllers/the virtual clock with --wait-controllers still completes", "[net][controllers]") {
  served_run run;
  const std::string behaviors = goto_behavior + "    wash: {kind: external}\n    dry: {kind: external}\n";
  run.start(scenario_yaml("virt", "goto(a) THEN (wash AND dry)", behaviors, {"r1", "r2"}, "{kind: virtual}"),
            {"--clock", "virtual", "--wait-controllers", "2"});
  bot b1(run.port(), {"r1", {"goto", "wash"}, false, "b1", false, 100ms, {}});
  bot b2(run.port(), {"r2", {"goto", "dry"}, false, "b2", false, 100ms, {}});
  REQUIRE(b1.wait_welcome(5s).is_object());
  REQUIRE(b2.wait_welcome(5s).is_object());
  int code = exit_of(run, 30s, transcripts({&b1, &b2}));
  INFO(transcripts({&b1, &b2}) << run.output());
  CHECK(code == 0);
  auto report = run.report();
  check_done(report);
  auto c = credits(report);
  CHECK(c["wash"] == std::vector<std::string>{"r1"});
  CHECK(c["dry"] == std::vector<std::string>{"r2"});
  CHECK(c["goto(a)"].size() == 1);
}

// ---------------------------------------------------------------------------------------------
// Which behaviors go where: unserved kinds

TEST_CASE("controllers/a behavior only r2's controller serves is never started on r1", "[net][controllers]") {
  served_run run;
  const std::string behaviors = goto_behavior + "    lift: {kind: external}\n";
  run.start(scenario_yaml("lift", "goto(a) THEN lift THEN goto(b)", behaviors, {"r1", "r2"}),
            {"--wait-controllers", "2"});
  bot b1(run.port(), {"r1", {"goto"}, false, "b1", false, 50ms, {}});
  bot b2(run.port(), {"r2", {"lift"}, false, "b2", false, 50ms, {}});
  REQUIRE(b1.wait_welcome(5s).is_object());
  REQUIRE(b2.wait_welcome(5s).is_object());
  int code = exit_of(run, 30s, transcripts({&b1, &b2}));
  INFO(transcripts({&b1, &b2}) << run.output());
  CHECK(code == 0);
  auto report = run.report();
  check_done(report);
  auto c = credits(report);
  CHECK(c["lift"] == std::vector<std::string>{"r2"});
  CHECK(c["goto(a)"] == std::vector<std::string>{"r1"});
  CHECK(c["goto(b)"] == std::vector<std::string>{"r1"});
  for (const auto& s : b1.starts()) CHECK(s.msg.value("kind", "") != "lift");
  for (const auto& s : b2.starts()) CHECK(s.msg.value("kind", "") == "lift");
  // Nor did r1 start it in the trace (not even for a moment).
  for (const auto& e : trace_events(run.trace(), "start")) {
    INFO(e.dump());
    if (e.value("name", "") == "lift") CHECK(e.value("robot", "") == "r2");
  }
}

TEST_CASE("controllers/with no controller for a kind the run stalls, exit 1, and the reason names it",
          "[net][controllers]") {
  served_run run;
  const std::string behaviors = goto_behavior + "    lift: {kind: external}\n";
  run.start(scenario_yaml("stall", "goto(a) THEN lift", behaviors, {"r1"}),
            {"--wait-controllers", "1", "--stall-timeout", "1.5"});
  bot b1(run.port(), {"r1", {"goto"}, false, "b1", false, 0ms, {}});
  REQUIRE(b1.wait_welcome(5s).is_object());
  int code = exit_of(run, 30s, b1.transcript());
  INFO(b1.transcript() << run.output());
  // README / user guide: exit 1 failed or stalled.
  CHECK(code == 1);
  auto report = run.report();
  REQUIRE(report.is_object());
  CHECK(report.value("outcome", "") == "stalled");
  const std::string reason = report.value("reason", "");
  CHECK_THAT(reason, Catch::Contains("lift"));
  CHECK_THAT(reason, Catch::Contains("r1"));
  CHECK_THAT(reason, Catch::Contains("controller"));
  CHECK(credits(report)["goto(a)"] == std::vector<std::string>{"r1"});
  CHECK(credits(report).count("lift") == 0);
  for (const auto& s : b1.starts()) CHECK(s.msg.value("kind", "") == "goto");
  // Said on stdout too.
  CHECK(process::find_line(run.proc().out(), std::regex("^outcome: stalled.*lift.*r1")));
}

TEST_CASE("controllers/doc: the stall reason reads \"no controller serves 'KIND' on ROBOT\"",
          "[net][controllers][doc]") {
  // docs/controller-protocol.md: "stalls with the reason "no controller serves 'goto' on r1"".
  served_run run;
  run.start(scenario_yaml("stall_doc", "goto(a)", goto_behavior, {"r1"}), {"--stall-timeout", "1"});
  int code = exit_of(run, 30s);
  INFO(run.output());
  CHECK(code == 1);
  auto report = run.report();
  REQUIRE(report.is_object());
  CHECK(report.value("outcome", "") == "stalled");
  CHECK_THAT(report.value("reason", ""), Catch::Contains("waits for a controller that serves 'goto' on r1"));
}

TEST_CASE("controllers/doc: goal is the nearest named goal, or the task's name", "[net][controllers][doc]") {
  // docs/controller-protocol.md: "`goal` is the name of the nearest named goal above the leaf
  // (what the job serves), or the task's name".
  served_run run;
  run.start(scenario_yaml("goal_doc", "goto(a) THEN goto(b)", goto_behavior, {"r1"}),
            {"--wait-controllers", "1"});
  bot b(run.port(), {"r1", {"goto"}, false, "b", false, 0ms, {}});
  REQUIRE(b.wait_welcome(5s).is_object());
  int code = exit_of(run, 30s, b.transcript());
  INFO(b.transcript() << run.output());
  CHECK(code == 0);
  auto starts = b.starts();
  REQUIRE(!starts.empty());
  const json goal = starts[0].msg.value("goal", json());
  INFO("goal: " << goal.dump());
  // No goal is named: the task's name (scenario_yaml names the task after the scenario).
  CHECK(goal == "goal_doc_task");
}

TEST_CASE("controllers/doc: before hello nothing but hello is answered, and a refused hello closes",
          "[net][controllers][doc]") {
  // docs/controller-protocol.md: hello "must come first; answered by `welcome`, or by `error`
  // and the connection closes"; "only a refused hello, a line or frame over the limit, a full
  // queue or a missing hello" close a connection.
  served_run run;
  run.start(scenario_yaml("hello_doc", "goto(a)", goto_behavior, {"r1"}),
            {"--wait-controllers", "1", "--stall-timeout", "30"});
  bot good(run.port(),
           {"r1", {"goto"}, false, "good", false, 0ms, [](const json&) { return std::string("hold"); }});
  REQUIRE(good.wait_welcome(5s).is_object());
  auto s0 = good.wait_start(0, 10s);
  REQUIRE(s0);
  {
    line_conn a(run.port());
    a.write_raw("{\"type\":\"ping\"}\n");
    json m = first_reply(a);
    INFO("ping before hello got: " << m.dump());
    CHECK(m.value("type", "") == "pong");  // the protocol: ping is answered also before hello
  }
  const std::vector<std::pair<std::string, json>> bad_hellos{
      {"kinds a string", {{"type", "hello"}, {"protocol", 1}, {"robot", "r1"}, {"kinds", "goto"}}},
      {"protocol a string", {{"type", "hello"}, {"protocol", "1"}, {"robot", "r1"}, {"kinds", {"goto"}}}},
      {"no robot", {{"type", "hello"}, {"protocol", 1}, {"kinds", {"goto"}}}},
      {"no protocol", {{"type", "hello"}, {"robot", "r1"}, {"kinds", {"goto"}}}},
  };
  for (const auto& [what, h] : bad_hellos) {
    line_conn c(run.port());
    c.send(h);
    json m = first_reply(c);
    INFO("hello with " << what << " got: " << m.dump());
    CHECK(m.value("type", "") == "error");
    // A malformed hello is an error, and the connection may try again: it is still open.
    c.send({{"type", "ping"}});
    CHECK(first_reply(c).value("type", "") == "pong");
  }
  good.succeed(s0->value("run", ""));
  CHECK(exit_of(run, 30s, good.transcript()) == 0);
}

// ---------------------------------------------------------------------------------------------
// Disconnects

TEST_CASE("controllers/a controller that disconnects mid-run fails its run; the other robot takes the work",
          "[net][controllers]") {
  served_run run;
  run.start(scenario_yaml("drop2", "goto(a) THEN goto(b)", goto_behavior, {"r1", "r2"}),
            {"--wait-controllers", "2"});
  std::atomic<bool> first{true};
  auto drop_first = [&](const json&) {
    return first.exchange(false) ? std::string("drop") : std::string("succeed");
  };
  bot b1(run.port(), {"r1", {"goto"}, false, "ctl-one", false, 50ms, drop_first});
  bot b2(run.port(), {"r2", {"goto"}, false, "ctl-two", false, 50ms, drop_first});
  REQUIRE(b1.wait_welcome(5s).is_object());
  REQUIRE(b2.wait_welcome(5s).is_object());
  int code = exit_of(run, 30s, transcripts({&b1, &b2}));
  INFO(transcripts({&b1, &b2}) << run.output());
  CHECK(code == 0);
  REQUIRE(b1.dropped() != b2.dropped());
  bot& gone = b1.dropped() ? b1 : b2;
  bot& stays = b1.dropped() ? b2 : b1;
  const std::string lost_robot = gone.opts().robot, other = stays.opts().robot;
  auto report = run.report();
  check_done(report);
  auto c = credits(report);
  CHECK(c["goto(a)"] == std::vector<std::string>{other});
  CHECK(c["goto(b)"] == std::vector<std::string>{other});
  // The failed attempt, with the reason the doc gives: "controller … of r1 disconnected".
  auto fails = trace_events(run.trace(), "fail");
  INFO("fail events:\n" << dump_all(fails));
  REQUIRE(fails.size() == 1);
  CHECK(fails[0].value("robot", "") == lost_robot);
  CHECK(fails[0].value("name", "") == "goto(a)");
  CHECK(std::regex_search(fails[0].value("detail", ""),
                          std::regex("controller .* of " + lost_robot + " disconnected")));
  // The name of the hello is what the logs go by.
  CHECK_THAT(fails[0].value("detail", ""), Catch::Contains(gone.opts().name));
}

TEST_CASE(
    "controllers/a controller that disconnects mid-run: a new controller of the same robot gets attempt 2",
    "[net][controllers]") {
  served_run run;
  run.start(scenario_yaml("drop1", "goto(table) THEN goto(sink)", goto_behavior, {"r1"}),
            {"--wait-controllers", "1", "--stall-timeout", "20"});
  bot first(run.port(),
            {"r1", {"goto"}, false, "first", false, 0ms, [](const json&) { return std::string("drop"); }});
  REQUIRE(first.wait_welcome(5s).is_object());
  REQUIRE(wait_until([&] { return first.gone(); }, 10s));
  // The failed attempt is said (a live line) before the next controller comes.
  bool failed =
      run.proc()
          .wait_for_line(std::regex("r1 fail goto\\(table\\) \\(0\\.0\\): controller .* of r1 disconnected"),
                         10s)
          .has_value();
  bot second(run.port(), {"r1", {"goto"}, false, "second", false, 0ms, {}});
  REQUIRE(second.wait_welcome(5s).is_object());
  int code = exit_of(run, 30s, transcripts({&first, &second}));
  INFO(transcripts({&first, &second}) << run.output() << "trace:\n" << dump_all(run.trace()));
  CHECK(failed);
  CHECK(code == 0);
  check_done(run.report());
  auto s = second.starts();
  REQUIRE(s.size() == 2);
  CHECK(s[0].msg.value("node", "") == "0.0");
  CHECK(s[0].msg.value("params", json()) == json({{"to", "table"}}));
  CHECK(s[0].msg.value("attempt", 0) == 2);
  CHECK(s[0].msg.value("run", "") != first.starts().at(0).msg.value("run", ""));
  CHECK(s[1].msg.value("node", "") == "0.1");
  CHECK(s[1].msg.value("attempt", 0) == 1);
  auto fails = trace_events(run.trace(), "fail");
  REQUIRE(fails.size() == 1);
  CHECK_THAT(fails[0].value("detail", ""), Catch::Contains("first"));
}

TEST_CASE("controllers/a failed run is retried: the retry's start says attempt 2; max_retries bounds it",
          "[net][controllers]") {
  SECTION("failed once, then succeeded") {
    served_run run;
    run.start(scenario_yaml("retry", "goto(table) THEN goto(sink)", goto_behavior, {"r1"}),
              {"--wait-controllers", "1"});
    std::atomic<int> n{0};
    bot b(run.port(), {"r1", {"goto"}, false, "b", false, 0ms, [&](const json&) {
                         return n++ == 0 ? std::string("fail:not today") : std::string("succeed");
                       }});
    REQUIRE(b.wait_welcome(5s).is_object());
    int code = exit_of(run, 30s, b.transcript());
    INFO(b.transcript() << run.output());
    CHECK(code == 0);
    check_done(run.report());
    auto s = b.starts();
    REQUIRE(s.size() == 3);
    CHECK(s[0].msg.value("attempt", 0) == 1);
    CHECK(s[1].msg.value("node", "") == "0.0");
    CHECK(s[1].msg.value("params", json()) == json({{"to", "table"}}));
    CHECK(s[1].msg.value("attempt", 0) == 2);
    CHECK(s[2].msg.value("node", "") == "0.1");
    CHECK(s[2].msg.value("attempt", 0) == 1);
    auto fails = trace_events(run.trace(), "fail");
    REQUIRE(fails.size() == 1);
    CHECK_THAT(fails[0].value("detail", ""), Catch::Contains("not today"));
  }
  SECTION("failed every time: three attempts (max_retries 2), then the task fails, exit 1") {
    served_run run;
    run.start(scenario_yaml("retry_fail", "goto(table)", goto_behavior, {"r1"}), {"--wait-controllers", "1"});
    bot b(run.port(),
          {"r1", {"goto"}, false, "b", false, 0ms, [](const json&) { return std::string("fail:jammed"); }});
    REQUIRE(b.wait_welcome(5s).is_object());
    int code = exit_of(run, 30s, b.transcript());
    INFO(b.transcript() << run.output());
    CHECK(code == 1);
    auto report = run.report();
    REQUIRE(report.is_object());
    CHECK(report.value("outcome", "") == "failed");
    CHECK_THAT(report.value("reason", ""), Catch::Contains("jammed"));
    auto s = b.starts();
    REQUIRE(s.size() == 3);
    for (size_t i = 0; i < s.size(); ++i) {
      INFO("start " << i << ": " << s[i].msg.dump());
      CHECK(s[i].msg.value("attempt", 0) == static_cast<int>(i) + 1);
    }
  }
}

TEST_CASE(
    "controllers/a person whose page is not open does not hold back a robot whose controller serves the job",
    "[net][controllers]") {
  // docs/controller-protocol.md: a behavior that no connected controller serves is not eligible
  // on that robot: "the team gives it to another". alice ranks before r1 (ids in order).
  served_run run;
  run.start(scenario_yaml("nopage", "goto(table) THEN goto(sink)", goto_behavior,
                          {"{id: r1}", "{id: alice, kind: human}"}),
            {"--wait-controllers", "1", "--stall-timeout", "3"});
  bot b(run.port(), {"r1", {"goto"}, false, "b", false, 0ms, {}});
  REQUIRE(b.wait_welcome(5s).is_object());
  int code = exit_of(run, 30s, b.transcript());
  INFO(b.transcript() << run.output());
  CHECK(code == 0);
  auto report = run.report();
  check_done(report);
  auto c = credits(report);
  CHECK(c["goto(table)"] == std::vector<std::string>{"r1"});
  CHECK(c["goto(sink)"] == std::vector<std::string>{"r1"});
}

// ---------------------------------------------------------------------------------------------
// Across processes: teamtree robot --serve

TEST_CASE(
    "controllers/across processes: world and two robot processes, each with its endpoint and controller",
    "[net][controllers][processes]") {
  net_team t(5);  // world, r1, r2, and the two endpoints
  const int serve1 = t.port(2), serve2 = t.port(3);
  const std::string task = t.write("task.yaml",
                                   "task: chores\n"
                                   "tree: \"wash AND dry AND goto(a) AND goto(b)\"\n"
                                   "behaviors:\n"
                                   "  wash: {kind: external}\n"
                                   "  dry: {kind: external}\n"
                                   "  goto: {kind: external, params: {to: null}}\n");
  const std::string team = t.write_team("team.yaml", "chores_team", task, {"r1", "r2"}, 1);
  t.world(team, {"--insecure"});
  auto& p1 =
      t.robot(team, "r1",
              {"--insecure", "--serve", "127.0.0.1:" + std::to_string(serve1), "--wait-controllers", "1"});
  auto& p2 =
      t.robot(team, "r2",
              {"--insecure", "--serve", "127.0.0.1:" + std::to_string(serve2), "--wait-controllers", "1"});
  for (auto [p, port] : {std::pair<process*, int>{&p1, serve1}, {&p2, serve2}}) {
    auto line =
        p->wait_for_line(std::regex("serving controllers on 127\\.0\\.0\\.1:" + std::to_string(port)), 15s);
    INFO(t.outputs({"r1", "r2"}));
    REQUIRE(line);
  }
  // Each endpoint serves its own robot only.
  {
    line_conn wrong(serve1);
    wrong.send(hello("r2", {"dry"}));
    json m = first_reply(wrong);
    INFO(m.dump());
    CHECK(m.value("type", "") == "error");
    CHECK(wrong.wait_closed(5s));
  }
  bot b1(serve1, {"r1", {"wash", "goto"}, false, "b1", false, 100ms, {}});
  bot b2(serve2, {"r2", {"dry", "goto"}, false, "b2", false, 100ms, {}});
  json w1 = b1.wait_welcome(5s), w2 = b2.wait_welcome(5s);
  {
    INFO(transcripts({&b1, &b2}) << t.outputs({"r1", "r2"}));
    REQUIRE(w1.is_object());
    REQUIRE(w2.is_object());
  }
  CHECK(w1.value("team", json()) == json({"r1", "r2"}));
  CHECK(w1.value("task", "") == "chores");
  auto c1 = p1.wait(40s), c2 = p2.wait(40s);
  INFO(transcripts({&b1, &b2}) << t.outputs({"world", "r1", "r2"}));
  REQUIRE(c1.has_value());
  REQUIRE(c2.has_value());
  CHECK(*c1 == 0);
  CHECK(*c2 == 0);
  auto r1 = t.report("r1"), r2 = t.report("r2");
  REQUIRE(r1.is_object());
  REQUIRE(r2.is_object());
  CHECK(r1.value("outcome", "") == "done");
  CHECK(r2.value("outcome", "") == "done");
  CHECK(r1.value("duplicates", -1) == 0);
  CHECK(r2.value("duplicates", -1) == 0);
  auto mine = [](const json& r, const std::string& id) {
    std::vector<std::string> out;
    if (r.contains("robots") && r["robots"].contains(id))
      for (const auto& b : r["robots"][id].value("behaviors", json::array()))
        out.push_back(b.get<std::string>());
    return out;
  };
  auto m1 = mine(r1, "r1"), m2 = mine(r2, "r2");
  INFO("r1 did: " << json(m1).dump() << ", r2 did: " << json(m2).dump());
  CHECK(std::count(m1.begin(), m1.end(), "wash") == 1);
  CHECK(std::count(m2.begin(), m2.end(), "wash") == 0);
  CHECK(std::count(m2.begin(), m2.end(), "dry") == 1);
  CHECK(std::count(m1.begin(), m1.end(), "dry") == 0);
  for (const char* g : {"goto(a)", "goto(b)"}) {
    INFO(g);
    CHECK(std::count(m1.begin(), m1.end(), g) + std::count(m2.begin(), m2.end(), g) == 1);
  }
  for (const auto& s : b1.starts()) CHECK(s.msg.value("robot", "") == "r1");
  for (const auto& s : b2.starts()) CHECK(s.msg.value("robot", "") == "r2");
  t.finish();
}
