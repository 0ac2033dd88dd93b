#pragma once
// The live view of a run in this process (`run --serve`, `robot --serve`): a view feed that,
// when a browser asks, takes the trace events recorded since it last looked and samples the
// nodes' activation levels from the run's level board. With nobody watching it does nothing.

#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "teamtree/actors/run_env.hpp"
#include "teamtree/task/task_tree.hpp"
#include "teamtree/view/view_feed.hpp"

namespace teamtree::net {

/// The view's nodes from a task tree (ids, labels, kinds, parents, durations).
std::vector<view::trace_node> view_nodes(const task::task_tree& tree);

class run_view {
 public:
  run_view(const task::task_tree& tree, std::vector<std::string> team);
  const std::shared_ptr<view::view_feed>& feed() const { return feed_; }
  /// An env watcher (actors/env_watch.hpp): with the run's env, attaches a level board and
  /// pulls from it on demand; with nullptr (every actor has stopped), takes what is left.
  void watch(actors::run_env* env);
  /// The run's report, once it ended.
  void set_report(nlohmann::json report);

 private:
  std::size_t robots_, nodes_;
  std::shared_ptr<view::view_feed> feed_;
  actors::run_env* env_ = nullptr;
  std::size_t next_ = 0;  // the first trace event not yet in the view (under the feed's lock)
  void pull(actors::run_env& env, view::team_view& v);
};

}  // namespace teamtree::net
