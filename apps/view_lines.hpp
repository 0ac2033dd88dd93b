#pragma once
// How `launch --serve` sees a team of processes: each robot, started with --view-lines, prints
// every trace event as "@view {json}" and, ten times a second when they changed, its activation
// levels as "@levels {json}" on the stdout the launcher reads anyway; the launcher applies them
// to one team view instead of printing them.

#include <atomic>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "teamtree/actors/trace_log.hpp"
#include "teamtree/task/task_tree.hpp"
#include "teamtree/view/view_feed.hpp"

namespace teamtree::cli {

/// "@view {"t", "robot", "node", "event", "detail"}" (ids as in a trace file).
std::string view_line(const actors::trace_event& e, const std::vector<std::string>& team,
                      const task::task_tree& tree);

/// Prints robot `me`'s levels from `feed` as "@levels {"robot", "l": [level or null per node]}"
/// every 100 ms when they changed, on a thread of its own, under `out`.
class level_lines {
 public:
  level_lines(std::shared_ptr<view::view_feed> feed, int me, std::mutex& out);
  ~level_lines() { stop(); }
  void stop();

 private:
  std::shared_ptr<view::view_feed> feed_;
  int me_;
  std::mutex& out_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

/// A line of a robot's output: applied to `v` and true when it is a view line (events of the
/// world only when `world_events`: every robot sees the world's changes), else false.
bool take_view_line(const std::string& line, view::team_view& v, bool world_events);

}  // namespace teamtree::cli
