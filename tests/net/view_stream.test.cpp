// The live view over the network (docs/live-view.md), from Boost.Beast clients of our own against
// real processes: `teamtree run --serve` on either clock with one, two, three and four robots,
// and a robot process's view. GET /view is the page, GET /state the snapshot; the WebSocket
// gives a snapshot, then frames that, applied to it, make the view /state shows at the end, no
// faster than ~30 a second, paced by the browser's acks; a live view refuses every control.
// `teamtree replay` and `teamtree launch --serve` are in view_stream_replay.test.cpp.

#include <catch2/catch.hpp>

#include "net_support.hpp"
#include "view_stream_support.hpp"

using namespace teamtree::testing;
using namespace std::chrono_literals;

namespace {

struct live_case {
  std::string name;
  std::vector<std::string> args;  // scenario first
  std::size_t robots;
  double speed;
};

/// A browser's whole stream, checked: one snapshot first, then frames, within the protocol; the
/// end seen; the same view as /state; every event of the run's trace; the rate (a real-clock run
/// at `speed`).
void check_whole_stream(const view_browser& b, int port, const trace_lines& trace, std::size_t robots,
                        double speed) {
  const view_model m = b.model();
  const auto msgs = b.messages();
  INFO("breaches:\n"
       << [&] {
            std::string s;
            for (const auto& x : m.breaches) s += "  " + x + "\n";
            return s;
          }());
  REQUIRE_FALSE(msgs.empty());
  CHECK(msgs.front().type == "snapshot");
  CHECK(m.snapshots == 1);
  CHECK(m.breaches.empty());
  CHECK(m.idle_frames == 0);
  CHECK(m.gaps == 0);
  CHECK(m.errors.empty());
  CHECK(m.mode == "live");
  CHECK(m.robots.size() == robots);
  CHECK(m.ended);
  REQUIRE(m.report.is_object());
  CHECK(m.report.value("outcome", "") == "done");
  CHECK(m.root_done());
  const json state = get_state(port);
  CHECK(differences(m, state) == "");
  // Connected as soon as the run served: every event from the first.
  CHECK(m.events_first == 0);
  CHECK(event_differences(m.events, trace.events) == "");
  // Frames: some, and no more than ~30 a second.
  CHECK(m.frames >= 10);
  check_frame_rate(m, speed);
}

}  // namespace

TEST_CASE(
    "view_stream/page: GET /view is one self-contained page; /state the protocol's snapshot; the end "
    "with the report --json writes",
    "[net][view]") {
  temp_dir dir;
  const std::string report_path = (dir.path() / "report.json").string();
  auto run = serve_run(dir, "run", config("tea_and_sandwich_2robots.yaml"),
                       {"--clock", "real", "--speed", "3", "--linger", "30", "--json", report_path});
  INFO(run.output());
  auto page = beast_get(run.port, "/view");
  INFO(page.error);
  REQUIRE(page.status == 200);
  CHECK(page.content_type.rfind("text/html", 0) == 0);
  CHECK(page.body.rfind("<!doctype html>", 0) == 0);
  for (const char* needed : {"/ws/view", "/state", "id=\"root-status\"", "id=\"report\""})
    CHECK_THAT(page.body, Catch::Contains(needed));
  // Nothing fetched from elsewhere: no build step, no CDN.
  for (const auto& re : {std::regex(R"((src|href)\s*=\s*["']?(https?:)?//)"), std::regex(R"(@import)"),
                         std::regex(R"(url\(\s*["']?(https?:)?//)"), std::regex(R"(<script[^>]*\ssrc=)")}) {
    CHECK_FALSE(std::regex_search(page.body, re));
  }
  CHECK(beast_get(run.port, "/view?robot=r1").body == page.body);
  CHECK(beast_get(run.port, "/no/such/page").status == 404);

  json s = get_state(run.port);
  INFO(s.dump().substr(0, 2000));
  auto breaches = snapshot_breaches(s);
  CHECK(breaches == std::vector<std::string>{});
  CHECK(s["mode"] == "live");
  CHECK(s["task"] == "tea_and_sandwich");
  CHECK(s["replay"].is_null());
  REQUIRE(s["robots"].size() == 2);
  CHECK(s["robots"][0]["id"] == "r1");
  CHECK(s["robots"][1]["id"] == "r2");
  REQUIRE(s["nodes"].size() == 12);
  CHECK(s["nodes"][0]["parent"] == -1);
  CHECK(s["nodes"][0]["label"] == "serve");
  for (const auto& [label, id] : tea_nodes()) {
    bool found = false;
    for (const auto& n : s["nodes"])
      if (n["label"] == label) {
        found = true;
        CHECK(n["id"] == id);
        CHECK(n["kind"] == "behavior");
        CHECK(n["duration"].get<double>() > 0);
        CHECK(n["children"] == json::array());
      }
    CHECK(found);
  }

  // The end: the report is the one --json writes, every robot's root is done.
  REQUIRE(run.proc->wait_for_line(ended_line(), 40s));
  json end = get_state(run.port);
  CHECK(end["ended"] == true);
  CHECK(end["report"] == read_json(report_path));
  for (const auto& row : end["cells"]) CHECK(row[0][0] == "done");
  // A live run in one process knows its levels.
  std::size_t known = 0;
  for (const auto& row : end["cells"])
    for (const auto& c : row) known += c[1].is_number() ? 1 : 0;
  CHECK(known > 0);
  CHECK(get_state(run.port) == end);  // nothing moves once it is over
  run.proc->signal(SIGTERM);
  CHECK(run.proc->wait(10s) == std::optional<int>(0));
}

TEST_CASE(
    "view_stream/live: a snapshot, then frames that make /state's view at the end; the root done; "
    "at most ~30 frames a second",
    "[net][view]") {
  auto c = GENERATE(
      live_case{"one robot", {config("tea_and_sandwich_1robot.yaml"), "--speed", "5"}, 1, 5},
      live_case{"two robots", {config("tea_and_sandwich_2robots.yaml"), "--speed", "3"}, 2, 3},
      live_case{"three robots", {config("tea_and_sandwich_2robots.yaml"), "-n", "3", "--speed", "3"}, 3, 3},
      live_case{
          "four robots, joint and WHILE", {config("carry_and_pour_4robots.yaml"), "--speed", "4"}, 4, 4});
  SECTION(c.name) {
    temp_dir dir;
    const auto trace_path = dir.path() / "trace.jsonl";
    std::vector<std::string> extra(c.args.begin() + 1, c.args.end());
    for (const char* a : {"--clock", "real", "--linger", "30", "--trace"}) extra.push_back(a);
    extra.push_back(trace_path.string());
    auto run = serve_run(dir, "run", c.args.front(), extra);
    view_browser b(run.port);
    REQUIRE(b.opened());
    INFO(run.output());
    REQUIRE(b.wait_end(60s));
    REQUIRE(run.proc->wait_for_line(ended_line(), 30s));  // the trace is written
    auto trace = read_trace_lines(trace_path);
    check_whole_stream(b, run.port, trace, c.robots, c.speed);
    if (c.robots == 4) {
      const view_model m = b.model();
      INFO("most holders of a leaf: " << m.max_holders);
      CHECK(m.max_holders >= 2);  // carry_table is joint: two or three robots carried it
      const int hold_cup = trace.node("hold_cup");
      REQUIRE(hold_cup >= 0);
      CHECK(m.achieved.count(static_cast<std::size_t>(hold_cup)) == 1);  // the WHILE's condition held
    }
    run.proc->signal(SIGINT);
    CHECK(run.proc->wait(10s) == std::optional<int>(0));  // the run's own exit code: done
  }
}

TEST_CASE("view_stream/virtual clock with --linger: a browser that comes after the end sees the whole run",
          "[net][view]") {
  temp_dir dir;
  const auto trace_path = dir.path() / "trace.jsonl";
  auto run = serve_run(dir, "run", config("carry_and_pour_4robots.yaml"),
                       {"--linger", "30", "--trace", trace_path.string()});
  INFO(run.output());
  REQUIRE(run.proc->wait_for_line(ended_line(), 30s));
  view_browser b(run.port);
  REQUIRE(b.opened());
  REQUIRE(b.wait([](const view_model& m) { return m.snapshots == 1; }, 10s));
  view_model m = b.model();
  CHECK(m.breaches.empty());
  CHECK(m.ended);
  REQUIRE(m.report.is_object());
  CHECK(m.report.value("outcome", "") == "done");
  CHECK(m.root_done());
  auto trace = read_trace_lines(trace_path);
  CHECK(m.events_first == 0);
  CHECK(event_differences(m.events, trace.events) == "");
  CHECK(m.t == Approx(trace.t_end()).margin(1e-9));
  CHECK(differences(m, get_state(run.port)) == "");
  // Nothing changes any more: no frame comes.
  CHECK_FALSE(b.wait([](const view_model& x) { return x.frames > 0; }, 500ms));
  run.proc->signal(SIGINT);
  CHECK(run.proc->wait(10s) == std::optional<int>(0));  // the run's own exit code: done
}

TEST_CASE(
    "view_stream/the lingering ends on its own with browsers watching: exit 0, their connections closed",
    "[net][view]") {
  temp_dir dir;
  auto run = serve_run(dir, "run", config("tea_and_sandwich_2robots.yaml"), {"--linger", "2"});
  INFO(run.output());
  std::vector<std::unique_ptr<view_browser>> browsers;
  for (int i = 0; i < 6; ++i) {
    browsers.push_back(std::make_unique<view_browser>(run.port));
    REQUIRE(browsers.back()->opened());
  }
  CHECK(run.proc->wait(20s) == std::optional<int>(0));
  for (auto& b : browsers) {
    CHECK(b->wait([](const view_model&) { return false; }, 5s) == false);
    CHECK(b->closed());
    CHECK(b->model().breaches.empty());
  }
}

TEST_CASE("view_stream/five browsers at once all see the whole run, each the view /state has",
          "[net][view]") {
  temp_dir dir;
  const auto trace_path = dir.path() / "trace.jsonl";
  auto run = serve_run(dir, "run", config("tea_and_sandwich_2robots.yaml"),
                       {"--clock", "real", "--speed", "3", "--linger", "30", "--trace", trace_path.string()});
  INFO(run.output());
  std::vector<std::unique_ptr<view_browser>> browsers;
  for (int i = 0; i < 5; ++i) browsers.push_back(std::make_unique<view_browser>(run.port));
  for (auto& b : browsers) REQUIRE(b->opened());
  for (auto& b : browsers) REQUIRE(b->wait_end(60s));
  REQUIRE(run.proc->wait_for_line(ended_line(), 30s));
  auto trace = read_trace_lines(trace_path);
  for (std::size_t i = 0; i < browsers.size(); ++i) {
    INFO("browser " << i);
    check_whole_stream(*browsers[i], run.port, trace, 2, 3);
  }
  run.proc->signal(SIGINT);
  CHECK(run.proc->wait(10s) == std::optional<int>(0));  // the run's own exit code: done
}

TEST_CASE("view_stream/live: every control is refused with an error; the stream and the run go on",
          "[net][view]") {
  temp_dir dir;
  auto run = serve_run(dir, "run", config("tea_and_sandwich_2robots.yaml"),
                       {"--clock", "real", "--speed", "2", "--linger", "30"});
  INFO(run.output());
  view_browser b(run.port);
  REQUIRE(b.opened());
  const std::vector<json> controls{
      {{"type", "pause"}}, {{"type", "play"}}, {{"type", "seek"}, {"t", 0}}, {{"type", "speed"}, {"x", 10}}};
  for (std::size_t i = 0; i < controls.size(); ++i) {
    // Right after a frame came: the server is not writing one when the control arrives.
    const int frames = b.model().frames;
    REQUIRE(b.wait([&](const view_model& m) { return m.frames > frames; }, 5s));
    b.send(controls[i]);
    INFO(controls[i].dump());
    REQUIRE(b.wait([&](const view_model& m) { return m.errors.size() > i; }, 5s));
    CHECK_THAT(b.model().errors[i], Catch::Contains("live"));
  }
  // Not paused: time goes on, frames keep coming, and the run ends done.
  const view_model before = b.model();
  CHECK_FALSE(before.ended);
  REQUIRE(
      b.wait([&](const view_model& m) { return m.t > before.t + 0.5 && m.frames > before.frames + 5; }, 10s));
  REQUIRE(b.wait_end(40s));
  CHECK(b.model().report.value("outcome", "") == "done");
  CHECK(b.model().snapshots == 1);
  CHECK(b.model().breaches.empty());
  // After the end (nothing in flight): still refused, each with an error.
  for (std::size_t i = 0; i < controls.size(); ++i) {
    const std::size_t had = b.model().errors.size();
    b.send(controls[i]);
    REQUIRE(b.wait([&](const view_model& m) { return m.errors.size() > had; }, 5s));
  }
  CHECK(differences(b.model(), get_state(run.port)) == "");
  run.proc->signal(SIGINT);
  CHECK(run.proc->wait(10s) == std::optional<int>(0));  // the run's own exit code: done
}

TEST_CASE(
    "view_stream/a robot process's view: a teammate killed is shown lost, back when it is started again",
    "[net][view][processes][faults]") {
  net_team t(5);  // world, r1, r2, r3, r1's view
  const int serve = t.port(3);
  t.write("long.yaml",
          "task: long_work\n"
          "tree: \"long1 AND long2 AND long3\"\n"
          "behaviors:\n"
          "  long1: {duration: 8}\n"
          "  long2: {duration: 8}\n"
          "  long3: {duration: 8}\n");
  const auto team = t.write_team("team.yaml", "view_lost", "long.yaml", {"r1", "r2", "r3"}, 2);
  t.world(team, {"--insecure"});
  auto& r1 =
      t.robot(team, "r1", {"--insecure", "--serve", "127.0.0.1:" + std::to_string(serve), "--linger", "30"});
  t.robot(team, "r2", {"--insecure"});
  auto* r3 = &t.robot(team, "r3", {"--insecure"});
  REQUIRE(r1.wait_for_line(std::regex("live view: http://127\\.0\\.0\\.1:" + std::to_string(serve) + "/view"),
                           15s));
  view_browser b(serve);
  REQUIRE(b.opened());
  REQUIRE(b.wait([](const view_model& m) { return m.snapshots == 1; }, 10s));
  REQUIRE(b.model().robots.size() == 3);
  // r3 has started work when it is killed.
  REQUIRE(wait_until([&] { return !events_of(t.events({"r3"}), "start").empty(); }, 20s));
  r3->signal(SIGKILL);
  REQUIRE(r3->wait(5s));
  {
    INFO(t.outputs({"r1", "r2"}));
    REQUIRE(b.wait([](const view_model& m) { return m.robots[2].value("present", true) == false; }, 20s));
  }
  CHECK(b.model().robots[0]["present"] == true);
  CHECK(b.model().robots[1]["present"] == true);
  r3 = &t.robot(team, "r3", {"--insecure"}, "r3-again");
  {
    INFO(t.outputs({"r1", "r2", "r3-again"}));
    REQUIRE(b.wait([](const view_model& m) { return m.robots[2].value("present", false) == true; }, 30s));
    REQUIRE(b.wait_end(60s));
  }
  view_model m = b.model();
  CHECK(m.breaches.empty());
  CHECK(m.lost == std::set<std::size_t>{2});
  CHECK(m.report.value("outcome", "") == "done");
  CHECK(m.status(0, 0) == "done");  // r1's own copy of the root
  CHECK(differences(m, get_state(serve)) == "");
  t.finish();
}

TEST_CASE(
    "view_stream/flow control: a browser that acks gets its next message only after its ack: one that "
    "applies slowly gets fewer frames and sees the end soon after the others; one that never acks is paced "
    "by its socket",
    "[net][view]") {
  temp_dir dir;
  auto run = serve_run(dir, "run", config("tea_and_sandwich_2robots.yaml"),
                       {"--clock", "real", "--speed", "2", "--linger", "30"});
  INFO(run.output());
  view_browser::options late;  // acks each message 0.3 s after it came, reading on meanwhile
  late.ack_delay = 300ms;
  view_browser::options slow;  // applies each message in 0.3 s, then acks it: a busy page
  slow.read_pause = 300ms;
  view_browser::options no_acks;  // reads slowly and never acks
  no_acks.ack = false;
  no_acks.read_pause = 150ms;
  no_acks.rcvbuf = 4096;
  view_browser fast(run.port), acking(run.port, late), busy(run.port, slow), paced(run.port, no_acks);
  for (auto* b : {&fast, &acking, &busy, &paced}) REQUIRE(b->opened());
  REQUIRE(fast.wait_end(60s));
  const auto fast_end = clock_type::now();
  REQUIRE(acking.wait_end(10s));
  REQUIRE(busy.wait_end(20s));
  const double busy_lag = seconds_d(clock_type::now() - fast_end).count();
  REQUIRE(paced.wait_end(60s));
  const double paced_lag = seconds_d(clock_type::now() - fast_end).count();
  const view_model f = fast.model(), a = acking.model(), b = busy.model(), p = paced.model();
  INFO("frames: fast " << f.frames << "; acking 0.3 s late " << a.frames << " (at most "
                       << acking.most_unacked() << " between two acks); applying in 0.3 s " << b.frames
                       << " (the end " << busy_lag << " s after the fast one); never acking " << p.frames
                       << " (the end " << paced_lag << " s after)");
  // "gets its next frame only after that ack": a message an ack 0.3 s apart, once the server has
  // seen the first ack (before it, ~10 ticks' frames may go out: it cannot know yet).
  const double run_wall = (f.frame_t.back() - f.frame_t.front()) / 2;
  CHECK(a.frames <= run_wall / 0.3 + 12);
  CHECK(b.frames <= run_wall / 0.3 + 12);
  // Fewer, larger frames, never a backlog: the end comes within about one apply and one tick.
  CHECK(busy_lag < 1.5);
  for (const view_model* m : {&f, &a, &b, &p}) {
    CHECK(m->breaches.empty());
    CHECK(m->gaps == 0);
    CHECK(m->errors.empty());  // an ack is no control: no error for it, live or not
    CHECK(m->root_done());
    CHECK(differences(*m, get_state(run.port)) == "");
  }
  run.proc->signal(SIGINT);
  CHECK(run.proc->wait(10s) == std::optional<int>(0));
}
