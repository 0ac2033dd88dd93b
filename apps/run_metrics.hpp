#pragma once
// The figures of the run this process holds, for GET /metrics (view::prometheus_text) and the
// progress line: read from the run's env while it exists (its trace log counts as it records,
// so a scrape walks no trace), kept as they were at its end once it is gone. Nothing runs when
// nobody reads; every read is under one lock, from any thread.

#include <cstdint>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include "teamtree/actors/run_env.hpp"
#include "teamtree/task/task_tree.hpp"
#include "teamtree/view/metrics.hpp"

namespace teamtree::cli {

class run_metrics {
 public:
  /// `team`: every robot id by rank (the env's robot indices); `mine`: the ranks this process
  /// holds (one sample each).
  run_metrics(const task::task_tree& tree, std::vector<std::string> team, std::vector<int> mine);

  /// sim::run_options::on_env, net::robot_process_config::on_env.
  void watch(actors::run_env* env);

  /// The Prometheus text now.
  std::string text();
  /// The sample now.
  view::metrics_sample sample();
  /// World time now and conflicts so far (the progress line: cheap, no counts copied).
  std::pair<double, std::uint64_t> time_and_conflicts();

 private:
  void refresh();  // under m_: from the env, if there is one

  const task::task_tree& tree_;
  std::vector<std::string> team_;
  std::vector<int> mine_;
  std::mutex m_;
  actors::run_env* env_ = nullptr;
  view::metrics_sample last_;
  std::size_t latencies_seen_ = 0;
};

}  // namespace teamtree::cli
