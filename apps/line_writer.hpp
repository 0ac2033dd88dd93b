#pragma once
// Lines that actors print as a run goes (the live start/end lines) are handed to a thread of
// their own: the actor appends them to a buffer and goes on. Written in the actor's handler
// they cost a system call before its news reached a teammate (a peer message across processes
// waited for its `end` line), and a reader that falls behind (a launcher, a full pipe) would
// block a scheduler thread. A burst of lines goes out in one write; lines keep their order.

#include <condition_variable>
#include <mutex>
#include <ostream>
#include <string>
#include <thread>

namespace teamtree::cli {

class line_writer {
 public:
  /// `guard`, if given, is held while lines are written (others print to `out` under it too).
  explicit line_writer(std::ostream& out, std::mutex* guard = nullptr);
  ~line_writer();  // writes what is left, then stops
  line_writer(const line_writer&) = delete;
  line_writer& operator=(const line_writer&) = delete;

  /// Queues whole lines, each ending in '\n'. Never waits for the output.
  void write(const std::string& lines);
  /// Waits until every line queued so far has been written (before other output follows).
  void flush();

 private:
  void run();
  std::ostream& out_;
  std::mutex* guard_;
  std::mutex mutex_;
  std::condition_variable wake_, drained_;
  std::string queued_;
  bool idle_ = false;     // the thread waits for lines
  bool writing_ = false;  // the thread writes lines it took
  bool stop_ = false;
  std::thread thread_;
};

}  // namespace teamtree::cli
