// The live view against hostile and broken browsers (docs/live-view.md: "the team never waits for
// a browser"): browsers that never read, in a real run and on an endpoint in this process fed
// as fast as a team can; a flood of controls; a 1 MB control; 40 browsers where 32 are taken;
// HTTP garbage on the port. Whatever they do, the run keeps its pace, every other browser keeps
// its frames, at most ~30 a second, and ends with the view /state has.

#include <catch2/catch.hpp>
#include <random>

#include "teamtree/net/endpoint.hpp"
#include "view_stream_support.hpp"

using namespace teamtree::testing;
using namespace std::chrono_literals;

namespace {

constexpr std::size_t max_browsers = 32;  // the endpoint's bound (net/src/view_server.hpp)

double makespan(const fs::path& report) {
  json r = json::parse(slurp(report), nullptr, false);
  REQUIRE(r.is_object());
  REQUIRE(r.value("outcome", "") == "done");
  return r.value("makespan", -1.0);
}

/// A fast browser that watched a whole live run (real clock at `speed`): the end, the view
/// /state has, within the rate.
void check_watched_to_the_end(const view_browser& b, int port, double speed) {
  REQUIRE(b.wait_end(60s));
  const view_model m = b.model();
  INFO("breaches: " << (m.breaches.empty() ? "" : m.breaches.front()));
  CHECK(m.breaches.empty());
  CHECK(m.report.value("outcome", "") == "done");
  CHECK(m.root_done());
  CHECK(m.gaps == 0);
  CHECK(differences(m, get_state(port)) == "");
  CHECK(m.frames >= 10);
  check_frame_rate(m, speed);
}

/// What the server did with raw bytes on a fresh connection: closed it (after answering, maybe)
/// within the time given, or not.
struct raw_result {
  bool closed = false;
  std::string got;
};

raw_result raw_exchange(int port, const std::string& bytes, seconds_d timeout) {
  asio::io_context io;
  tcp::socket s(io);
  raw_result r;
  beast::error_code ec;
  s.connect(tcp::endpoint(asio::ip::make_address("127.0.0.1"), static_cast<unsigned short>(port)), ec);
  if (ec) return r;
  asio::write(s, asio::buffer(bytes), ec);  // the server may close before all is written
  std::array<char, 65536> chunk;
  std::function<void()> read = [&] {
    s.async_read_some(asio::buffer(chunk), [&](beast::error_code e, std::size_t n) {
      r.got.append(chunk.data(), std::min<std::size_t>(n, 4096 - std::min<std::size_t>(4096, r.got.size())));
      if (e) {
        r.closed = true;
        return;
      }
      read();
    });
  };
  read();
  io.run_for(std::chrono::duration_cast<std::chrono::steady_clock::duration>(timeout));
  return r;
}

}  // namespace

TEST_CASE("view_hostile/browsers that never read: the run keeps its pace, the others get every frame",
          "[net][view][hostile]") {
  temp_dir dir;
  auto one_run = [&](const std::string& tag, int stuck) {
    const auto report = dir.path() / (tag + ".json");
    auto run = serve_run(dir, tag, config("tea_and_sandwich_2robots.yaml"),
                         {"--clock", "real", "--speed", "2", "--linger", "30", "--json", report.string()});
    INFO(run.output());
    std::vector<std::unique_ptr<view_browser>> never;
    view_browser::options o;
    o.read = false;
    o.rcvbuf = 2048;
    for (int i = 0; i < stuck; ++i) {
      never.push_back(std::make_unique<view_browser>(run.port, o));
      REQUIRE(never.back()->opened());
    }
    view_browser::options slow_o;  // and one that reads, slowly: fewer, larger frames
    slow_o.rcvbuf = 4096;
    slow_o.read_pause = 150ms;
    view_browser slow(run.port, slow_o);
    REQUIRE(slow.opened());
    view_browser b(run.port);
    REQUIRE(b.opened());
    check_watched_to_the_end(b, run.port, 2);
    const auto fast_end = clock_type::now();
    REQUIRE(slow.wait_end(30s));
    const double lag = seconds_d(clock_type::now() - fast_end).count();
    const view_model s = slow.model();
    INFO("the slow browser got " << s.frames << " frames, the fast one " << b.model().frames
                                 << "; the slow one saw the end " << lag
                                 << " s after the fast one; breaches: "
                                 << (s.breaches.empty() ? "none" : s.breaches.front()));
    CHECK(s.breaches.empty());
    CHECK(s.gaps == 0);
    CHECK(s.root_done());
    CHECK(differences(s, get_state(run.port)) == "");
    CHECK(s.frames < b.model().frames);
    REQUIRE(run.proc->wait_for_line(ended_line(), 30s));
    run.proc->signal(SIGINT);
    CHECK(run.proc->wait(10s) == std::optional<int>(0));  // the run's own exit code: done
    return makespan(report);
  };
  const double alone = one_run("alone", 0);
  const double beside_stuck = one_run("stuck", 8);
  INFO("makespan " << alone << " s alone, " << beside_stuck << " s beside 8 browsers that never read");
  CHECK(beside_stuck <= alone * 1.2 + 0.5);
}

TEST_CASE(
    "view_hostile/in this process: a feed as fast as a team never waits for a browser that never "
    "reads; that browser is dropped; the fast one catches up",
    "[net][view][hostile]") {
  using teamtree::view::team_view;
  std::vector<teamtree::view::trace_node> nodes{{"0", "job", "then", "shared", -1, 0},
                                                {"0.0", "a", "behavior", "exclusive", 0, 1},
                                                {"0.1", "b", "behavior", "exclusive", 0, 1}};
  auto feed = std::make_shared<teamtree::view::view_feed>(team_view("flood", nodes, {"r1", "r2"}));
  teamtree::behaviors::controller_hub hub;
  teamtree::net::endpoint_info info;
  info.task = "flood";
  info.team = {"r1", "r2"};
  info.view = feed;
  teamtree::net::endpoint ep(hub, "127.0.0.1", 0, info);
  const int port = ep.port();

  view_browser::options o;
  o.read = false;
  o.rcvbuf = 2048;
  view_browser stuck(port, o);
  REQUIRE(stuck.opened());
  view_browser fast(port);
  REQUIRE(fast.opened());
  REQUIRE(wait_until([&] { return ep.viewers() == 2; }, 5s));

  // About 6,000 events a second of 2 KB each for 3 s: the stuck browser's socket fills at once.
  const std::string detail(2048, 'x');
  std::size_t applied = 0;
  seconds_d longest{0};
  const auto until = clock_type::now() + 3s;
  while (clock_type::now() < until) {
    for (int i = 0; i < 60; ++i) {
      const auto t0 = clock_type::now();
      feed->update([&](team_view& v) {
        const int r = static_cast<int>(applied % 2), n = 1 + static_cast<int>(applied / 2 % 2);
        v.apply(static_cast<double>(applied) * 1e-3, r, n, applied % 4 < 2 ? "start" : "end", detail);
        v.set_level(r, 0, static_cast<double>(applied % 100));
      });
      longest = std::max(longest, seconds_d(clock_type::now() - t0));
      ++applied;
    }
    std::this_thread::sleep_for(10ms);  // pacing the load, not waiting for anything
  }
  INFO(applied << " events; the longest update took " << longest.count() * 1000 << " ms");
  CHECK(applied > 3000);
  CHECK(longest < 1s);  // waiting for a browser would be 20 s (its write deadline), or for ever
  // The fast browser got frames all along, and catches up with everything.
  const auto frames = fast.arrivals("frame");
  REQUIRE(frames.size() > 20);
  CHECK(seconds_d(clock_type::now() - frames.back()) < 1s);
  CHECK(no_faster_than_30(frames));
  feed->update([](team_view& v) { v.set_report(json{{"outcome", "done"}}); });
  REQUIRE(fast.wait([&](const view_model& m) { return m.events_next == applied && m.ended; }, 20s));
  view_model m = fast.model();
  CHECK(m.breaches.empty());
  CHECK(m.gaps == 0);
  CHECK(differences(m, get_state(port)) == "");
  // The one that never read: dropped once its frame has waited long enough.
  CHECK(wait_until([&] { return ep.viewers() == 1; }, 40s));
  CHECK(fast.model().frames >= m.frames);
  CHECK_FALSE(fast.closed());
}

TEST_CASE(
    "view_hostile/40 browsers: 32 are taken, the others refused; the 32 see the whole replay; a place "
    "freed is taken again",
    "[net][view][hostile]") {
  temp_dir dir;
  const std::string trace_path = record_trace(dir, config("tea_and_sandwich_2robots.yaml"), "tea.jsonl");
  const double t_end = read_trace_lines(trace_path).t_end();
  auto rp = serve_replay(dir, "replay", trace_path, {"--paused", "--speed", "10"});
  INFO(rp.output());
  std::vector<std::unique_ptr<view_browser>> all;
  for (int i = 0; i < 40; ++i) all.push_back(std::make_unique<view_browser>(rp.port));
  std::vector<view_browser*> open;
  for (auto& b : all)
    if (b->opened()) open.push_back(b.get());
  CHECK(open.size() == max_browsers);
  for (auto* b : open) REQUIRE(b->wait([](const view_model& m) { return m.snapshots == 1; }, 10s));
  get_state(rp.port);  // plain HTTP still served

  open.front()->send(json{{"type", "play"}});
  for (auto* b : open) {
    REQUIRE(b->wait(
        [&](const view_model& m) {
          return m.t == Approx(t_end).margin(1e-9) && !m.replay.value("playing", true);
        },
        30s));
    view_model m = b->model();
    CHECK(m.root_done());
    CHECK(m.breaches.empty());
    CHECK_FALSE(b->closed());
  }
  // One leaves: a newcomer gets its place (once the server has seen it go).
  for (auto& b : all)
    if (b.get() == open.back()) b.reset();
  std::unique_ptr<view_browser> newcomer;
  CHECK(wait_until(
      [&] {
        newcomer = std::make_unique<view_browser>(rp.port);
        return newcomer->opened();
      },
      10s));
  rp.proc->signal(SIGINT);
  CHECK(rp.proc->wait(10s) == std::optional<int>(0));
}

TEST_CASE("view_hostile/a 1 MB control: that browser is refused or closed, nothing else changes",
          "[net][view][hostile]") {
  temp_dir dir;
  const std::string trace_path = record_trace(dir, config("tea_and_sandwich_2robots.yaml"), "tea.jsonl");
  auto rp = serve_replay(dir, "replay", trace_path, {"--paused", "--speed", "20"});
  INFO(rp.output());
  view_browser watcher(rp.port), big(rp.port);
  REQUIRE(watcher.opened());
  REQUIRE(big.opened());
  REQUIRE(watcher.wait([](const view_model& m) { return m.snapshots == 1; }, 10s));
  json seek{{"type", "seek"}, {"t", 4}, {"pad", std::string(1 << 20, 'x')}};
  big.send(seek);
  // Within a few seconds it hears of it: an error, or the connection closed.
  const bool heard = big.wait([](const view_model& m) { return !m.errors.empty(); }, 5s) || big.closed();
  CHECK(heard);
  INFO("the big sender: " << big.why() << " (close code " << big.close_code() << ")");
  // The seek was not taken, and the watcher is as it was.
  CHECK_FALSE(watcher.wait([](const view_model& m) { return m.snapshots > 1 || m.t != 0; }, 1s));
  CHECK_FALSE(watcher.closed());
  watcher.send(json{{"type", "play"}});
  REQUIRE(watcher.wait([](const view_model& m) { return m.root_done() && !m.replay.value("playing", true); },
                       20s));
  CHECK(watcher.model().breaches.empty());
  view_browser later(rp.port);
  CHECK(later.opened());
  get_state(rp.port);
  CHECK(rp.proc->running());
  rp.proc->signal(SIGINT);
  CHECK(rp.proc->wait(10s) == std::optional<int>(0));
}

TEST_CASE(
    "view_hostile/a flood of controls on a live run: refused, and nobody's frames come faster than "
    "~30 a second; the run keeps its pace",
    "[net][view][hostile]") {
  temp_dir dir;
  const auto report = dir.path() / "report.json";
  auto run = serve_run(dir, "run", config("tea_and_sandwich_2robots.yaml"),
                       {"--clock", "real", "--speed", "2", "--linger", "30", "--json", report.string()});
  INFO(run.output());
  view_browser flooder(run.port), watcher(run.port);
  REQUIRE(flooder.opened());
  REQUIRE(watcher.opened());
  REQUIRE(watcher.wait([](const view_model& m) { return m.frames >= 5; }, 10s));
  constexpr int sent = 3000;
  for (int i = 0; i < sent; ++i) flooder.send(json{{"type", "pause"}});
  REQUIRE(wait_until([&] { return flooder.unsent() == 0 || flooder.closed(); }, 20s));
  check_watched_to_the_end(watcher, run.port, 2);
  view_model f = flooder.model();
  INFO(f.errors.size() << " errors for " << sent << " controls; the flooder "
                       << (flooder.closed() ? "was closed: " + flooder.why() : "is open"));
  CHECK(f.errors.size() <= static_cast<std::size_t>(sent));
  CHECK_FALSE(f.errors.empty());
  check_frame_rate(f, 2);
  REQUIRE(run.proc->wait_for_line(ended_line(), 30s));
  CHECK(makespan(report) < 12);  // tea for two at 2x ends at about 9 s of world time
  run.proc->signal(SIGINT);
  CHECK(run.proc->wait(10s) == std::optional<int>(0));  // the run's own exit code: done
}

TEST_CASE(
    "view_hostile/a flood of seeks on a replay: the last one wins; the other browser's messages come no "
    "faster than ~30 a second",
    "[net][view][hostile][replay]") {
  temp_dir dir;
  const std::string trace_path = record_trace(dir, config("tea_and_sandwich_2robots.yaml"), "tea.jsonl");
  const auto trace = read_trace_lines(trace_path);
  auto rp = serve_replay(dir, "replay", trace_path, {"--paused"});
  INFO(rp.output());
  view_browser flooder(rp.port), watcher(rp.port);
  REQUIRE(flooder.opened());
  REQUIRE(watcher.opened());
  REQUIRE(watcher.wait([](const view_model& m) { return m.snapshots == 1; }, 10s));
  constexpr int sent = 2000;
  for (int i = 0; i < sent; ++i) flooder.send(json{{"type", "seek"}, {"t", i % 9}});
  flooder.send(json{{"type", "seek"}, {"t", 4.5}});
  REQUIRE(wait_until([&] { return flooder.unsent() == 0; }, 20s));
  REQUIRE(watcher.wait(
      [](const view_model& m) { return !m.snapshot_t.empty() && m.snapshot_t.back() == 4.5; }, 10s));
  // Settled: nothing more comes.
  const int snapshots = watcher.model().snapshots;
  CHECK_FALSE(watcher.wait([&](const view_model& m) { return m.snapshots > snapshots; }, 500ms));
  view_model m = watcher.model();
  CHECK(m.breaches.empty());
  CHECK(m.t == 4.5);
  CHECK(m.events.size() == trace.up_to(4.5));
  CHECK(differences(m, get_state(rp.port)) == "");
  auto to_watcher = watcher.arrivals("");
  INFO(to_watcher.size() << " messages to the watcher, " << m.snapshots << " snapshots");
  CHECK(no_faster_than_30(to_watcher));
  view_browser later(rp.port);
  CHECK(later.opened());
  rp.proc->signal(SIGINT);
  CHECK(rp.proc->wait(10s) == std::optional<int>(0));
}

TEST_CASE(
    "view_hostile/HTTP garbage on the port: each such connection answered or closed, browsers "
    "unaffected, no place of a browser lost",
    "[net][view][hostile]") {
  temp_dir dir;
  auto run = serve_run(dir, "run", config("tea_and_sandwich_2robots.yaml"),
                       {"--clock", "real", "--speed", "2", "--linger", "30"});
  INFO(run.output());
  view_browser b(run.port);
  REQUIRE(b.opened());
  REQUIRE(b.wait([](const view_model& m) { return m.frames >= 3; }, 10s));

  std::mt19937 rng(12);
  std::string noise(70000, '\0');
  for (auto& c : noise) c = static_cast<char>(rng() % 255 + 1);
  for (auto& c : noise)
    if (c == '\n') c = 'n';
  const std::string upgrade =
      "GET /ws/view HTTP/1.1\r\nHost: x\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n";
  std::vector<std::string> garbage{
      noise,
      "GARBAGE\r\n\r\n",
      std::string("\x16\x03\x01\x02\x00\x01\x00\x01\xfc\x03\x03", 11) + "\n",
      "GET /state HTTP/1.1\r\nHost: x\r\nContent-Length: 99999999999\r\n\r\n",
      upgrade + "\r\n",  // no key
      upgrade + "Sec-WebSocket-Key: !!\r\nSec-WebSocket-Version: 99\r\n\r\n",
      "GET /view HTTP/1.1\r\nX: " + std::string(100000, 'h') + "\r\n\r\n",
      "GET /view HTTP/1.1\r\nHost: x\r\n",  // half a request
      "POST /state HTTP/1.1\r\nHost: x\r\nContent-Length: 5\r\n\r\nhello",
      "GET /../../../etc/passwd HTTP/1.1\r\nHost: x\r\n\r\n",
      "GET /ws/view HTTP/0.9\r\n\r\n",
      "\r\n\r\n\r\n",
  };
  for (int i = 0; i < 40; ++i) garbage.push_back(upgrade + "\r\n");  // would leak places, if any leaked
  std::vector<raw_result> results(garbage.size());
  std::vector<std::thread> threads;
  for (std::size_t i = 0; i < garbage.size(); ++i)
    threads.emplace_back([&, i] { results[i] = raw_exchange(run.port, garbage[i], 20s); });
  for (auto& t : threads) t.join();
  for (std::size_t i = 0; i < garbage.size(); ++i) {
    INFO("garbage " << i << ": " << garbage[i].substr(0, 60)
                    << "\nanswer: " << results[i].got.substr(0, 200));
    CHECK(results[i].closed);
  }
  CHECK(results[9].got.find("root:") == std::string::npos);

  // The browser went on, the page and the state are served, the run ends done.
  const int frames = b.model().frames;
  REQUIRE(b.wait([&](const view_model& m) { return m.frames > frames + 3 || m.ended; }, 10s));
  CHECK(beast_get(run.port, "/view").status == 200);
  check_watched_to_the_end(b, run.port, 2);
  // Every place but b's is free: 31 more browsers are taken.
  std::vector<std::unique_ptr<view_browser>> more;
  for (std::size_t i = 0; i + 1 < max_browsers; ++i) more.push_back(std::make_unique<view_browser>(run.port));
  std::size_t taken = 0;
  for (auto& x : more) taken += x->opened() ? 1 : 0;
  CHECK(taken == max_browsers - 1);
  CHECK_FALSE(b.closed());
  run.proc->signal(SIGINT);
  CHECK(run.proc->wait(10s) == std::optional<int>(0));  // the run's own exit code: done
}
