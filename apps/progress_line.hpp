#pragma once
// The one-line progress display of `teamtree run` on a terminal: world time, behaviors done of
// the task's leaves, robots busy of the team, conflicts, rewritten in place on stderr (carriage
// return, erase to end of line) at most 5 times a second. Fed by the trace (on_event, under the
// trace log's lock: it only counts) and drawn by a timer thread of its own; the run never waits
// for it. When stdout is the same terminal, it steps aside for each live line (print_above):
// the live lines scroll, the progress line stays at the bottom.

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <ostream>
#include <set>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "teamtree/actors/trace_log.hpp"
#include "teamtree/task/task_tree.hpp"

namespace teamtree::cli {

struct progress_figures {
  double t = 0;  // world seconds
  int done = 0, leaves = 0;
  int busy = 0, robots = 0;
  std::uint64_t conflicts = 0;
};

/// "world 12.50 s | behaviors 3/7 done | robots 2/3 busy | conflicts 1", cut to `width`
/// columns (the last column stays free: writing it would wrap on some terminals).
std::string render_progress(const progress_figures& f, std::size_t width);

/// Whether `run` shows a progress line: not quiet (nor verbose: spdlog's lines share stderr
/// and would land inside it), stderr a terminal, TERM not "dumb".
bool progress_wanted(bool quiet);

class progress_line {
 public:
  /// What the trace does not say (world time now, conflicts so far): asked at each draw.
  using live_figures = std::function<std::pair<double, std::uint64_t>()>;
  static constexpr auto period = std::chrono::milliseconds(200);

  /// Draws on `fd`; `out` serializes it with whoever prints the live lines on stdout.
  progress_line(const task::task_tree& tree, int robots, live_figures live, std::mutex& out, int fd = 2);
  ~progress_line();  // stop()
  progress_line(const progress_line&) = delete;
  progress_line& operator=(const progress_line&) = delete;

  /// A trace event (any thread, under the trace log's lock).
  void on_event(const actors::trace_event& e);
  /// What would be drawn now.
  progress_figures figures() const;

  void start();
  /// Ends the timer and erases the line (idempotent).
  void stop();
  /// Prints a live line on `os` (stdout) with the progress line out of its way; the caller
  /// holds `out`.
  void print_above(std::ostream& os, const std::string& line);

 private:
  void loop();
  void draw();  // takes out_
  void write_all(const std::string& bytes) const;

  const task::task_tree& tree_;
  live_figures live_;
  std::mutex& out_;
  int fd_;
  bool shares_terminal_;  // stdout is the same terminal: step aside for the live lines

  mutable std::mutex m_;  // what follows, short holds only
  std::vector<bool> done_;
  int done_count_ = 0;
  int leaves_ = 0;
  std::set<std::pair<int, int>> running_;  // (robot, node)
  std::vector<int> holding_;               // per robot: behaviors running
  int busy_ = 0;

  std::string drawn_;  // on screen now (under out_)
  std::mutex stop_m_;
  std::condition_variable stop_cv_;
  bool stopping_ = false;
  std::thread thread_;
};

}  // namespace teamtree::cli
