// The live view of a replay over the network (docs/live-view.md), from Boost.Beast clients of
// our own against real processes: `teamtree replay` of a run's trace and of a launched team's
// merged one, and `teamtree launch --serve`. A replay takes pause, seek, speed and play, and
// refuses bad controls; --report and --paused; its seeks show joint engagement and a WHILE's
// condition as the run had them; bad input is an error naming the file (and line), exit 2.

#include <catch2/catch.hpp>

#include "../cli_runner.hpp"
#include "net_support.hpp"
#include "view_stream_support.hpp"

using namespace teamtree::testing;
using namespace std::chrono_literals;

TEST_CASE(
    "view_stream/replay: plays the trace, pauses, seeks to a new snapshot, changes speed, ends, plays "
    "again; bad controls get an error and change nothing",
    "[net][view][replay]") {
  temp_dir dir;
  const std::string trace_path = record_trace(dir, config("tea_and_sandwich_2robots.yaml"), "tea.jsonl");
  const auto trace = read_trace_lines(trace_path);
  const double t_end = trace.t_end();
  REQUIRE(t_end > 5);
  auto rp = serve_replay(dir, "replay", trace_path, {"--speed", "2"});
  INFO(rp.output());
  view_browser b(rp.port);
  REQUIRE(b.opened());
  REQUIRE(b.wait([](const view_model& m) { return m.snapshots == 1; }, 10s));
  {
    view_model m = b.model();
    CHECK(m.mode == "replay");
    CHECK(m.task == "tea_and_sandwich");
    REQUIRE(m.replay.is_object());
    CHECK(m.replay["playing"] == true);
    CHECK(m.replay["speed"] == 2);
    CHECK(m.replay["t_end"].get<double>() == Approx(t_end).margin(1e-9));
    CHECK(m.report.is_null());
  }
  // Playing: time moves.
  REQUIRE(b.wait([](const view_model& m) { return m.t > 1; }, 10s));

  // Pause: time stands.
  b.send(json{{"type", "pause"}});
  REQUIRE(b.wait([](const view_model& m) { return m.replay.value("playing", true) == false; }, 5s));
  const double paused_at = b.model().t;
  CHECK_FALSE(b.wait([&](const view_model& m) { return m.t != paused_at; }, 700ms));

  // Seek: a new snapshot at that world time, with the events up to it.
  b.send(json{{"type", "seek"}, {"t", 3}});
  REQUIRE(b.wait([](const view_model& m) { return m.snapshots == 2; }, 5s));
  {
    view_model m = b.model();
    CHECK(m.snapshot_t.back() == 3);
    CHECK(m.t == 3);
    CHECK(m.events_first == 0);
    CHECK(m.events.size() == trace.up_to(3));
    CHECK(m.replay.value("playing", true) == false);
    CHECK(m.breaches.empty());
    // Levels are not known in a replay.
    for (const auto& row : m.cells)
      for (const auto& cell : row) CHECK(cell[1].is_null());
  }

  // Bad controls: an error each (nothing is in flight while paused), and nothing moves.
  const std::vector<std::pair<std::string, std::string>> bad{
      {R"({"type": "seek"})", "seek"},
      {R"({"type": "seek", "t": "soon"})", "seek"},
      {R"({"type": "speed", "x": 0})", "1000"},
      {R"({"type": "speed", "x": 5000})", "1000"},
      {R"({"type": "speed"})", "speed"},
      {R"({"type": "rewind"})", "rewind"},
      {R"({"type": 5})", "type"},
      {R"({})", "type"},
      {R"([1, 2])", "type"},
      {"not json at all", "JSON"},
      {"", "JSON"},
  };
  for (const auto& [text, says] : bad) {
    INFO("sent: " << text);
    const std::size_t had = b.model().errors.size();
    b.send(text);
    REQUIRE(b.wait([&](const view_model& m) { return m.errors.size() > had; }, 5s));
    CHECK_THAT(b.model().errors.back(), Catch::Contains(says));
  }
  {
    view_model m = b.model();
    CHECK(m.snapshots == 2);
    CHECK(m.t == 3);
    CHECK(m.replay.value("playing", true) == false);
    CHECK(m.replay["speed"] == 2);
    CHECK(m.breaches.empty());
  }

  // Faster, then play to the end: stops there, every robot's root done, /state agrees.
  b.send(json{{"type", "speed"}, {"x", 50}});
  REQUIRE(b.wait([](const view_model& m) { return m.replay.value("speed", 0.0) == 50; }, 5s));
  b.send(json{{"type", "play"}});
  REQUIRE(b.wait(
      [&](const view_model& m) {
        return m.t == Approx(t_end).margin(1e-9) && !m.replay.value("playing", true);
      },
      10s));
  {
    view_model m = b.model();
    CHECK(m.root_done());
    CHECK(m.events.size() == trace.events.size());
    CHECK(event_differences(m.events, trace.events) == "");
    CHECK(differences(m, get_state(rp.port)) == "");
    CHECK(m.breaches.empty());
  }

  // Play at the end plays it again, from the start.
  b.send(json{{"type", "play"}});
  REQUIRE(b.wait([](const view_model& m) { return m.snapshots == 3; }, 5s));
  // From the start: the snapshot goes out at the next tick (≤ 33 ms at 50×: ≤ 1.7 world s).
  CHECK(b.model().snapshot_t.back() < 2.5);
  REQUIRE(b.wait(
      [&](const view_model& m) {
        return m.t == Approx(t_end).margin(1e-9) && !m.replay.value("playing", true);
      },
      10s));
  CHECK(b.model().root_done());
  CHECK(b.model().breaches.empty());

  // Seek clamps: below 0 to 0, beyond the end to the end.
  b.send(json{{"type", "seek"}, {"t", -50}});
  REQUIRE(b.wait([](const view_model& m) { return m.snapshots == 4; }, 5s));
  CHECK(b.model().snapshot_t.back() == 0);
  b.send(json{{"type", "seek"}, {"t", 1e9}});
  REQUIRE(b.wait([](const view_model& m) { return m.snapshots == 5; }, 5s));
  CHECK(b.model().snapshot_t.back() == Approx(t_end).margin(1e-9));

  rp.proc->signal(SIGINT);
  CHECK(rp.proc->wait(10s) == std::optional<int>(0));
}

TEST_CASE("view_stream/replay --report: the run's report at the end, none after a seek back",
          "[net][view][replay]") {
  temp_dir dir;
  const std::string report_path = (dir.path() / "report.json").string();
  const std::string trace_path =
      record_trace(dir, config("tea_and_sandwich_2robots.yaml"), "tea.jsonl", {"--json", report_path});
  const json report = read_json(report_path);
  REQUIRE(report.is_object());
  auto rp = serve_replay(dir, "replay", trace_path, {"--speed", "100", "--report", report_path});
  INFO(rp.output());
  view_browser b(rp.port);
  REQUIRE(b.opened());
  REQUIRE(b.wait_end(20s));
  CHECK(b.model().report == report);
  CHECK(b.model().root_done());
  b.send(json{{"type", "seek"}, {"t", 2}});
  REQUIRE(b.wait([](const view_model& m) { return m.snapshots == 2; }, 5s));
  CHECK_FALSE(b.model().ended);
  CHECK(b.model().report.is_null());
  CHECK(b.model().breaches.empty());
  CHECK(differences(b.model(), get_state(rp.port)) == "");
  rp.proc->signal(SIGINT);
  CHECK(rp.proc->wait(10s) == std::optional<int>(0));
  // Not a report: refused before anything is served.
  const std::string bad = dir.write("bad.json", "[1, 2");
  auto r = run_cli({"replay", trace_path, "--serve", "127.0.0.1:0", "--report", bad});
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Catch::Contains("bad.json"));
}

TEST_CASE("view_stream/replay --paused: at world time 0 until play", "[net][view][replay]") {
  temp_dir dir;
  const std::string trace_path = record_trace(dir, config("tea_and_sandwich_1robot.yaml"), "tea1.jsonl");
  auto rp = serve_replay(dir, "replay", trace_path, {"--paused", "--speed", "20"});
  INFO(rp.output());
  view_browser b(rp.port);
  REQUIRE(b.opened());
  REQUIRE(b.wait([](const view_model& m) { return m.snapshots == 1; }, 10s));
  CHECK(b.model().t == 0);
  CHECK(b.model().replay.value("playing", true) == false);
  CHECK(b.model().replay.value("speed", 0.0) == 20);
  CHECK_FALSE(b.wait([](const view_model& m) { return m.t > 0; }, 700ms));
  b.send(json{{"type", "play"}});
  REQUIRE(b.wait([](const view_model& m) { return m.root_done() && !m.replay.value("playing", true); }, 20s));
  CHECK(b.model().breaches.empty());
  rp.proc->signal(SIGTERM);
  CHECK(rp.proc->wait(10s) == std::optional<int>(0));
}

TEST_CASE("view_stream/replay seeks show joint engagement and a WHILE's condition held as the run had them",
          "[net][view][replay]") {
  temp_dir dir;
  const std::string trace_path = record_trace(dir, config("carry_and_pour_4robots.yaml"), "carry.jsonl");
  const auto trace = read_trace_lines(trace_path);
  const int carry = trace.node("carry_table"), hold = trace.node("hold_cup"), pour = trace.node("pour");
  REQUIRE(carry >= 0);
  REQUIRE(hold >= 0);
  REQUIRE(pour >= 0);
  // From the trace itself: who holds carry_table at t = 3, and when hold_cup was achieved.
  std::set<std::string> carriers;
  double achieved_at = -1, pour_end = -1;
  for (const auto& e : trace.events) {
    const std::string label = e.value("name", ""), ev = e.value("event", "");
    if (label == "carry_table" && ev == "start" && e.value("t", 0.0) <= 3)
      carriers.insert(e.value("robot", ""));
    if (label == "hold_cup" && ev == "achieved" && achieved_at < 0) achieved_at = e.value("t", 0.0);
    if (label == "pour" && ev == "end") pour_end = e.value("t", 0.0);
  }
  REQUIRE(carriers.size() >= 2);
  REQUIRE(achieved_at > 0);
  REQUIRE(pour_end > achieved_at);
  auto rp = serve_replay(dir, "replay", trace_path, {"--paused"});
  INFO(rp.output());
  view_browser b(rp.port);
  REQUIRE(b.opened());
  REQUIRE(b.wait([](const view_model& m) { return m.snapshots == 1; }, 10s));
  REQUIRE(b.model().robots.size() == 4);

  b.send(json{{"type", "seek"}, {"t", 3}});
  REQUIRE(b.wait([](const view_model& m) { return m.snapshots == 2; }, 5s));
  {
    view_model m = b.model();
    CHECK(m.holders(static_cast<std::size_t>(carry)) == carriers.size());
    for (std::size_t r = 0; r < m.robots.size(); ++r) {
      const bool carrying = carriers.count(m.robots[r]["id"].get<std::string>()) == 1;
      INFO("robot " << m.robots[r].dump());
      CHECK((m.cells[r][static_cast<std::size_t>(carry)][2] == 1) == carrying);
      CHECK(m.robots[r]["busy"] == carrying);
    }
  }
  const double mid = (achieved_at + pour_end) / 2;
  b.send(json{{"type", "seek"}, {"t", mid}});
  REQUIRE(b.wait([](const view_model& m) { return m.snapshots == 3; }, 5s));
  {
    view_model m = b.model();
    CHECK(m.achieved.count(static_cast<std::size_t>(hold)) == 1);
    CHECK(m.holders(static_cast<std::size_t>(pour)) == 1);
    CHECK(m.holders(static_cast<std::size_t>(carry)) == 0);
    for (std::size_t r = 0; r < m.robots.size(); ++r)
      CHECK(m.status(r, static_cast<std::size_t>(carry)) == "done");
  }
  b.send(json{{"type", "seek"}, {"t", trace.t_end()}});
  REQUIRE(b.wait([](const view_model& m) { return m.snapshots == 4; }, 5s));
  CHECK(b.model().root_done());
  CHECK(b.model().breaches.empty());
  rp.proc->signal(SIGINT);
  CHECK(rp.proc->wait(10s) == std::optional<int>(0));
}

TEST_CASE(
    "view_stream/a launched team: its merged trace replayed shows every robot; launch --serve shows the "
    "team live",
    "[net][view][replay][processes]") {
  net_team t;
  const auto team = t.write_tea_team("team.yaml", "view_team", 6);
  const auto trace_path = t.dir() / "team-trace.jsonl";
  auto& l = t.start("launch", {"launch", team, "--serve", "127.0.0.1:0", "--linger", "30", "--trace",
                               trace_path.string(), "--json", (t.dir() / "team.json").string()});
  auto line = l.wait_for_line(launch_view_line(), 30s);
  INFO(t.output("launch"));
  REQUIRE(line);
  std::smatch mm;
  REQUIRE(std::regex_search(*line, mm, launch_view_line()));
  const int port = std::stoi(mm[1]);

  SECTION("live") {
    view_browser b(port);
    REQUIRE(b.opened());
    REQUIRE(b.wait_end(60s));
    view_model m = b.model();
    INFO("breaches: " << (m.breaches.empty() ? "" : m.breaches.front()));
    CHECK(m.breaches.empty());
    REQUIRE(m.robots.size() == 3);
    CHECK(m.report.value("outcome", "") == "done");
    CHECK(m.root_done());
    CHECK(differences(m, get_state(port)) == "");
    CHECK(no_faster_than_30(b.arrivals("frame")));
  }
  SECTION("replayed") {
    REQUIRE(l.wait_for_line(std::regex("still serving"), 60s));
    const auto trace = read_trace_lines(trace_path);
    CHECK(trace.header["robots"] == json::array({"r1", "r2", "r3"}));
    temp_dir dir;
    auto rp = serve_replay(dir, "replay", trace_path.string(), {"--speed", "50"});
    INFO(rp.output());
    view_browser b(rp.port);
    REQUIRE(b.opened());
    REQUIRE(b.wait([&](const view_model& m) { return m.snapshots == 1; }, 10s));
    CHECK(b.model().robots.size() == 3);
    REQUIRE(b.wait(
        [&](const view_model& m) {
          return m.t == Approx(trace.t_end()).margin(1e-9) && !m.replay.value("playing", true);
        },
        20s));
    view_model m = b.model();
    CHECK(m.breaches.empty());
    CHECK(m.root_done());
    CHECK(event_differences(m.events, trace.events) == "");
    CHECK(differences(m, get_state(rp.port)) == "");
    rp.proc->signal(SIGINT);
    CHECK(rp.proc->wait(10s) == std::optional<int>(0));
  }
  t.finish();
}

TEST_CASE("view_stream/replay's bad input: an error naming the file (and line), exit 2, nothing served",
          "[net][view][replay]") {
  temp_dir dir;
  const std::string good = record_trace(dir, config("tea_and_sandwich_1robot.yaml"), "good.jsonl");
  const auto header = slurp(good).substr(0, slurp(good).find('\n') + 1);
  const std::string not_trace = dir.write("not_trace.jsonl", "{\"t\": 0}\n");
  const std::string bad_node = dir.write(
      "bad_node.jsonl", header + "{\"t\": 1, \"robot\": \"r1\", \"node\": \"9.9\", \"event\": \"start\"}\n");
  const std::string not_json = dir.write("not_json.jsonl", header + "{\"t\": 1, \"robot\n");
  struct bad {
    std::vector<std::string> args;
    std::string says;
  };
  for (const auto& c : std::vector<bad>{
           {{"replay", (dir.path() / "missing.jsonl").string(), "--serve", "127.0.0.1:0"}, "missing.jsonl"},
           {{"replay", not_trace, "--serve", "127.0.0.1:0"}, "not_trace.jsonl:1:"},
           {{"replay", bad_node, "--serve", "127.0.0.1:0"}, "bad_node.jsonl:2:"},
           {{"replay", not_json, "--serve", "127.0.0.1:0"}, "not_json.jsonl:2:"},
           {{"replay", good, "--serve", "127.0.0.1:0", "--speed", "0"}, "--speed"},
           {{"replay", good, "--serve", "127.0.0.1:0", "--speed", "2000"}, "--speed"},
           {{"replay", good, "--serve", "127.0.0.1:70000"}, "70000"},
           {{"replay", good}, "--serve"},
       }) {
    auto r = run_cli(c.args);
    INFO(c.args[1] << ": " << r.out << r.err);
    CHECK(r.code == 2);
    CHECK_THAT(r.err, Catch::Contains(c.says));
    CHECK(r.out.find("replaying") == std::string::npos);
  }
}
