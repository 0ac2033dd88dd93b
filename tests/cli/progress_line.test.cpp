// The progress line of `teamtree run` (apps/progress_line.hpp): its text as a pure function,
// its figures fed by trace events, and the real binary under a pseudo-terminal (forkpty) —
// drawn in place on the terminal, out of the way of the live lines, erased before the
// summary — and silent without a terminal or with -q.

#include "../../apps/progress_line.hpp"

#include <fcntl.h>
#include <poll.h>
#include <pty.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <mutex>
#include <regex>
#include <string>
#include <vector>

#include "../cli_runner.hpp"
#include "../test_support.hpp"
#include "teamtree/task/loader.hpp"

extern char** environ;

namespace tc = teamtree::cli;
namespace tt = teamtree::task;
using teamtree::testing::run_cli;
using teamtree::testing::source_dir;
using teamtree::testing::temp_dir;

namespace {

struct pty_run {
  int code = -1;
  std::string bytes;  // everything the terminal got
  double wall_s = 0;
};

/// `teamtree ARGS` with stdin, stdout and stderr on a pseudo-terminal of 100 columns (TERM=xterm),
/// read to the end (30 s at most, then killed); `stdout_file`: stdout goes there instead.
pty_run run_in_pty(const std::vector<std::string>& args, const std::string& stdout_file = "",
                   const std::string& term = "xterm") {
  std::vector<std::string> all{TEAMTREE_BINARY};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  std::vector<std::string> env_text{"TERM=" + term};
  for (char** e = environ; *e; ++e)
    if (std::string(*e).rfind("TERM=", 0) != 0) env_text.emplace_back(*e);
  std::vector<char*> envp;
  for (auto& e : env_text) envp.push_back(e.data());
  envp.push_back(nullptr);
  int out_fd = -1;
  if (!stdout_file.empty())
    out_fd = ::open(stdout_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);

  struct winsize ws {};
  ws.ws_col = 100;
  ws.ws_row = 30;
  int master = -1;
  auto start = std::chrono::steady_clock::now();
  pid_t pid = forkpty(&master, nullptr, nullptr, &ws);
  REQUIRE(pid >= 0);
  if (pid == 0) {  // async-signal-safe calls only, up to exec
    if (out_fd >= 0) ::dup2(out_fd, STDOUT_FILENO);
    ::execve(argv[0], argv.data(), envp.data());
    ::_exit(127);
  }
  if (out_fd >= 0) ::close(out_fd);
  pty_run r;
  auto deadline = start + std::chrono::seconds(30);
  for (;;) {
    auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) {
      ::kill(pid, SIGKILL);
      break;
    }
    pollfd p{master, POLLIN, 0};
    int n = ::poll(&p, 1, static_cast<int>(left.count()));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) continue;
    char buf[4096];
    ssize_t got = ::read(master, buf, sizeof buf);
    if (got < 0 && errno == EINTR) continue;
    if (got <= 0) break;  // EIO: every end of the terminal's slave side is closed
    r.bytes.append(buf, static_cast<size_t>(got));
  }
  int st = 0;
  ::waitpid(pid, &st, 0);
  ::close(master);
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  r.code = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
  return r;
}

/// What a terminal shows after `bytes`: carriage return, line feed, ESC [ K (erase to the end
/// of the line) and printable characters; any other escape sequence is an error.
std::vector<std::string> screen(const std::string& bytes, std::string& error) {
  std::vector<std::string> lines{""};
  size_t col = 0;
  for (size_t i = 0; i < bytes.size(); ++i) {
    char c = bytes[i];
    auto& line = lines.back();
    if (c == '\r') {
      col = 0;
    } else if (c == '\n') {
      lines.emplace_back();
      col = 0;
    } else if (c == '\x1b') {
      if (bytes.compare(i, 3, "\x1b[K") != 0) {
        error = "an escape sequence other than ESC [ K at byte " + std::to_string(i);
        return lines;
      }
      line.resize(std::min(line.size(), col));
      i += 2;
    } else {
      if (col < line.size())
        line[col] = c;
      else
        line += c;
      ++col;
    }
  }
  return lines;
}

size_t count_of(const std::string& s, const std::string& what) {
  size_t n = 0;
  for (size_t at = s.find(what); at != std::string::npos; at = s.find(what, at + 1)) ++n;
  return n;
}

const std::regex progress_re(
    R"(world [0-9]+\.[0-9]{2} s \| behaviors [0-9]+/7 done \| robots [0-9]/2 busy \| conflicts [0-9]+)");
const std::regex live_re(
    R"(^\[\s*[0-9]+\.[0-9]{2}\] r[12] (start|end|abort|fail) [a-z_]+ \([0-9.]+\)(: .*)?$)");

std::vector<std::string> real_run_args(std::vector<std::string> extra = {}) {
  // Tea-and-sandwich on two robots, 9 world seconds at 5x: about 1.8 s of wall time.
  std::vector<std::string> a{"run",     (source_dir() / "configs" / "tea_and_sandwich_2robots.yaml").string(),
                             "--clock", "real",
                             "--speed", "5"};
  a.insert(a.end(), extra.begin(), extra.end());
  return a;
}

tt::task_tree small_tree() {
  return tt::task_tree::build(
      tt::load_task_text("task: t\n"
                         "tree: \"a THEN (b AND c)\"\n"
                         "behaviors: {a: {duration: 1}, b: {duration: 1}, c: {duration: 1}}\n",
                         "t.yaml"));
}

}  // namespace

TEST_CASE("progress/render: world time, behaviors done of the leaves, robots busy, conflicts",
          "[cli][progress]") {
  tc::progress_figures f;
  f.t = 12.5;
  f.done = 3;
  f.leaves = 7;
  f.busy = 2;
  f.robots = 3;
  f.conflicts = 1;
  CHECK(tc::render_progress(f, 100) == "world 12.50 s | behaviors 3/7 done | robots 2/3 busy | conflicts 1");
  // Never as wide as the terminal (the last column would wrap some), cut rather than wrapped.
  CHECK(tc::render_progress(f, 20) == "world 12.50 s | beh");
  CHECK(tc::render_progress(f, 1).empty());
  CHECK(tc::render_progress(f, 0).empty());
}

TEST_CASE("progress/figures: leaves done once each, a robot busy while it runs a behavior",
          "[cli][progress]") {
  auto tree = small_tree();  // 0 THEN, 0.0 a, 0.1 AND, 0.1.0 b, 0.1.1 c
  std::mutex out;
  std::uint64_t conflicts = 2;
  tc::progress_line p(
      tree, 2,
      [&] {
        return std::pair<double, std::uint64_t>{4.5, conflicts};
      },
      out, -1);
  auto ev = [&](int robot, const std::string& node, const std::string& event) {
    teamtree::actors::trace_event e;
    e.robot = robot;
    e.node = tree.find(node);
    e.event = event;
    p.on_event(e);
  };
  auto f = p.figures();
  CHECK(f.leaves == 3);
  CHECK(f.robots == 2);
  CHECK(f.done == 0);
  CHECK(f.busy == 0);
  CHECK(f.t == 4.5);
  CHECK(f.conflicts == 2);
  ev(0, "0.0", "start");
  ev(1, "0.0", "start");
  CHECK(p.figures().busy == 2);
  ev(1, "0.0", "abort");  // a conflict lost
  CHECK(p.figures().busy == 1);
  ev(0, "0.0", "end");
  ev(1, "0.0", "done");  // adopted from the teammate: not a second leaf done
  ev(0, "0", "active");  // a goal's status: no behavior
  f = p.figures();
  CHECK(f.done == 1);
  CHECK(f.busy == 0);
  ev(0, "0.1.0", "start");
  ev(0, "0.1.1", "start");  // two at once on one robot: still one robot busy
  CHECK(p.figures().busy == 1);
  ev(0, "0.1.0", "suspend");
  CHECK(p.figures().busy == 1);
  ev(0, "0.1.1", "fail");
  CHECK(p.figures().busy == 0);
  ev(0, "0.1.0", "resume");
  ev(0, "0.1.0", "end");
  ev(1, "0.1.1", "start");
  ev(1, "0.1.1", "end");
  f = p.figures();
  CHECK(f.done == 3);
  CHECK(f.busy == 0);
}

TEST_CASE("progress/terminal: drawn in place under the live lines, erased before the summary",
          "[cli][progress]") {
  auto r = run_in_pty(real_run_args());
  std::string error;
  auto lines = screen(r.bytes, error);
  std::string shown;
  for (const auto& l : lines) shown += l + "\n";
  INFO("terminal bytes: " << r.bytes.size() << "\n--- screen:\n" << shown);
  REQUIRE(r.code == 0);
  CHECK(error.empty());
  // Drawn: a carriage return, the line, erase to its end; and redrawn (every 200 ms, or after
  // a live line) — though not more often than the period and the live lines allow.
  const size_t draws = count_of(r.bytes, "\rworld ");
  CHECK(draws >= 2);
  CHECK(std::regex_search(r.bytes, progress_re));
  const size_t live = static_cast<size_t>(std::count_if(
      lines.begin(), lines.end(), [](const std::string& l) { return std::regex_match(l, live_re); }));
  CHECK(live >= 12);  // 6 behaviors, each a start and an end
  CHECK(draws <= static_cast<size_t>(r.wall_s * 5) + 1 + live);
  // The screen: every live line whole, none with progress text in it or after it; the
  // progress line itself gone at the end; the summary there.
  for (const auto& l : lines) {
    INFO("line: " << l);
    if (!l.empty() && l[0] == '[') CHECK(std::regex_match(l, live_re));
    CHECK(l.find("| robots") == std::string::npos);
  }
  CHECK(shown.find("outcome: done") != std::string::npos);
}

TEST_CASE(
    "progress/terminal: with stdout elsewhere, the terminal gets the progress line and the file clean lines",
    "[cli][progress]") {
  temp_dir dir;
  const std::string out = (dir.path() / "stdout").string();
  auto r = run_in_pty(real_run_args(), out);
  INFO(r.bytes);
  REQUIRE(r.code == 0);
  CHECK(count_of(r.bytes, "\rworld ") >= 2);
  CHECK(r.bytes.find("start") == std::string::npos);  // the live lines went to the file
  const std::string text = teamtree::testing::read_text(out);
  INFO(text);
  CHECK(text.find('\r') == std::string::npos);
  CHECK(text.find('\x1b') == std::string::npos);
  CHECK(text.find("outcome: done") != std::string::npos);
}

TEST_CASE("progress/silent: without a terminal, and with -q on one, nothing of it is written",
          "[cli][progress]") {
  SECTION("stdout and stderr to files") {
    auto r = run_cli(real_run_args());
    INFO(r.out << r.err);
    REQUIRE(r.code == 0);
    CHECK(r.err.find("| robots") == std::string::npos);
    CHECK((r.out + r.err).find('\r') == std::string::npos);
    CHECK((r.out + r.err).find('\x1b') == std::string::npos);
    CHECK(r.out.find("outcome: done") != std::string::npos);
  }
  SECTION("-q on a terminal") {
    auto r = run_in_pty(real_run_args({"-q"}));
    INFO(r.bytes);
    REQUIRE(r.code == 0);
    CHECK(r.bytes.find("world ") == std::string::npos);
    CHECK(r.bytes.find('\x1b') == std::string::npos);
  }
  SECTION("-v on a terminal (its debug logs go to stderr at any time)") {
    auto r = run_in_pty(real_run_args({"-v"}));
    INFO(r.bytes);
    REQUIRE(r.code == 0);
    CHECK(r.bytes.find("| robots") == std::string::npos);
    CHECK(r.bytes.find("outcome: done") != std::string::npos);
  }
  SECTION("a terminal that says TERM=dumb (it may not know ESC [ K)") {
    auto r = run_in_pty(real_run_args(), "", "dumb");
    INFO(r.bytes);
    REQUIRE(r.code == 0);
    CHECK(r.bytes.find("world ") == std::string::npos);
    CHECK(r.bytes.find("outcome: done") != std::string::npos);
  }
}
