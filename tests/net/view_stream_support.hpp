#pragma once
// The processes the live-view tests watch: `teamtree run --serve`, `teamtree replay` and
// `teamtree launch --serve` started from the built binary in a temporary directory, their port
// read from the line each prints first; traces recorded by a run and read back as JSON lines.

#include <catch2/catch.hpp>
#include <memory>
#include <regex>

#include "../test_support.hpp"
#include "process_helper.hpp"
#include "view_stream_client.hpp"

namespace teamtree::testing {

inline std::string config(const std::string& name) {
  return (source_dir() / "configs" / name).string();
}

/// A teamtree process that serves the live view, and its port.
struct served {
  std::unique_ptr<process> proc;
  int port = 0;
  std::string output() const { return proc ? proc->all() : ""; }
};

/// `teamtree ARGS` in `dir` (output to TAG.out/.err); waits for its line with the view's URL,
/// whose port is the regex's first group.
inline served start_served(const temp_dir& dir, const std::string& tag, std::vector<std::string> args,
                           const std::regex& line, seconds_d timeout = seconds_d(20)) {
  args.insert(args.begin(), TEAMTREE_BINARY);
  served s;
  s.proc = std::make_unique<process>(args, dir.path() / (tag + ".out"), dir.path() / (tag + ".err"));
  auto found = s.proc->wait_for_line(line, timeout);
  INFO(s.proc->command_line() << "\n" << s.output());
  REQUIRE(found);
  std::smatch m;
  REQUIRE(std::regex_search(*found, m, line));
  s.port = std::stoi(m[1]);
  return s;
}

inline const std::regex& run_serving_line() {
  static const std::regex re(
      R"(^serving controllers on 127\.0\.0\.1:([0-9]+) .*; live view: http://127\.0\.0\.1:\1/view)");
  return re;
}
inline const std::regex& replay_line() {
  static const std::regex re(R"(^replaying .* on http://127\.0\.0\.1:([0-9]+)/view; Ctrl-C ends it)");
  return re;
}
inline const std::regex& launch_view_line() {
  static const std::regex re(R"(live view of the team: http://127\.0\.0\.1:([0-9]+)/view)");
  return re;
}
inline const std::regex& ended_line() {
  static const std::regex re("^the run has ended; still serving");
  return re;
}

/// `teamtree run SCENARIO --serve 127.0.0.1:0 EXTRA...`.
inline served serve_run(const temp_dir& dir, const std::string& tag, const std::string& scenario,
                        const std::vector<std::string>& extra) {
  std::vector<std::string> a{"run", scenario, "--serve", "127.0.0.1:0"};
  a.insert(a.end(), extra.begin(), extra.end());
  return start_served(dir, tag, a, run_serving_line());
}

/// `teamtree replay TRACE --serve 127.0.0.1:0 EXTRA...`.
inline served serve_replay(const temp_dir& dir, const std::string& tag, const std::string& trace,
                           const std::vector<std::string>& extra) {
  std::vector<std::string> a{"replay", trace, "--serve", "127.0.0.1:0"};
  a.insert(a.end(), extra.begin(), extra.end());
  return start_served(dir, tag, a, replay_line());
}

/// A trace as JSON lines: the header, then the events.
struct trace_lines {
  json header;
  std::vector<json> events;
  double t_end() const {
    double t = 0;
    for (const auto& e : events) t = std::max(t, e.value("t", 0.0));
    return t;
  }
  std::size_t up_to(double t) const {
    std::size_t n = 0;
    for (const auto& e : events) n += e.value("t", 0.0) <= t ? 1 : 0;
    return n;
  }
  int node(const std::string& label) const {
    for (std::size_t i = 0; i < header["nodes"].size(); ++i)
      if (header["nodes"][i].value("label", "") == label) return static_cast<int>(i);
    return -1;
  }
};

inline trace_lines read_trace_lines(const fs::path& p) {
  trace_lines out;
  std::istringstream in(slurp(p));
  for (std::string l; std::getline(in, l);) {
    if (l.empty()) continue;
    json j = json::parse(l, nullptr, false);
    REQUIRE_FALSE(j.is_discarded());
    if (out.header.is_null())
      out.header = j;
    else
      out.events.push_back(j);
  }
  REQUIRE(out.header.value("event", "") == "task");
  return out;
}

/// A run's trace (virtual clock: fast) for replays; its path.
inline std::string record_trace(const temp_dir& dir, const std::string& scenario, const std::string& name,
                                const std::vector<std::string>& extra = {}) {
  const std::string path = (dir.path() / name).string();
  std::vector<std::string> a{TEAMTREE_BINARY, "run", scenario, "-q", "--trace", path};
  a.insert(a.end(), extra.begin(), extra.end());
  process p(a, dir.path() / (name + ".out"), dir.path() / (name + ".err"));
  auto code = p.wait(seconds_d(60));
  INFO(p.all());
  REQUIRE(code == std::optional<int>(0));
  return path;
}

/// An event as a key that ignores how it was spelled (missing "detail" is "").
inline std::string event_key(const json& e) {
  char t[32];
  std::snprintf(t, sizeof t, "%.6f", e.value("t", 0.0));
  return std::string(t) + " " + e.value("robot", "") + " " + e.value("node", "") + " " +
         e.value("event", "") + " " + e.value("detail", "");
}

/// The events of `got` and `want` as multisets: what is in one and not the other ("" if none).
inline std::string event_differences(const std::vector<json>& got, const std::vector<json>& want) {
  std::multiset<std::string> a, b;
  for (const auto& e : got) a.insert(event_key(e));
  for (const auto& e : want) b.insert(event_key(e));
  std::string d;
  std::size_t shown = 0;
  for (const auto& k : a)
    if (a.count(k) > b.count(k) && shown++ < 10) d += "extra: " + k + "\n";
  for (const auto& k : b)
    if (b.count(k) > a.count(k) && shown++ < 20) d += "missing: " + k + "\n";
  if (!d.empty()) d += std::to_string(got.size()) + " events against " + std::to_string(want.size()) + "\n";
  return d;
}

/// GET /state parsed (REQUIREd to be a 200 JSON snapshot).
inline json get_state(int port) {
  auto r = beast_get(port, "/state");
  INFO(r.error << " " << r.status << " " << r.body.substr(0, 500));
  REQUIRE(r.status == 200);
  json s = parsed(r);
  REQUIRE(s.is_object());
  return s;
}

/// At most this many frames within any second ("at most ~30 a second", with room for jitter and
/// for a few browsers joining: each one's snapshot goes out at once).
inline constexpr std::size_t max_frames_a_second = 36;

/// Frames a wall second on average over a live real-clock run at `speed`, by the world time
/// each frame carries (0 for fewer than two).
inline double frames_a_second(const view_model& m, double speed) {
  if (m.frame_t.size() < 2 || m.frame_t.back() <= m.frame_t.front()) return 0;
  return static_cast<double>(m.frame_t.size() - 1) / ((m.frame_t.back() - m.frame_t.front()) / speed);
}

/// A live real-clock run's frames at `speed`: ~30 a second at most, on average and within any
/// second of the server's.
inline void check_frame_rate(const view_model& m, double speed) {
  INFO(m.frame_t.size() << " frames, " << frames_a_second(m, speed) << " a second on average, at most "
                        << most_within_world(m.frame_t, speed) << " within a second");
  CHECK(frames_a_second(m, speed) <= 33);
  CHECK(most_within_world(m.frame_t, speed) <= max_frames_a_second);
}

/// Messages that came over a stretch of `at` (arrivals) at ~30 a second at most: no more than
/// 36 a second of it, with a second's room for the browser's own delays.
inline bool no_faster_than_30(const std::vector<clock_type::time_point>& at) {
  if (at.size() < 2) return true;
  const double span = seconds_d(at.back() - at.front()).count();
  return static_cast<double>(at.size()) <= max_frames_a_second * (span + 1);
}

}  // namespace teamtree::testing
