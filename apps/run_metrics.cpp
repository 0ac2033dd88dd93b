#include "run_metrics.hpp"

namespace teamtree::cli {

run_metrics::run_metrics(const task::task_tree& tree, std::vector<std::string> team, std::vector<int> mine)
    : tree_(tree), team_(std::move(team)), mine_(std::move(mine)) {
  last_.task = tree.name();
  for (int r : mine_) last_.robots.push_back({team_.at(static_cast<size_t>(r))});
}

void run_metrics::watch(actors::run_env* env) {
  std::lock_guard<std::mutex> lock(m_);
  refresh();  // the last figures of a run that ends
  env_ = env;
  if (!env) last_.ended = true;
  refresh();
}

view::metrics_sample run_metrics::sample() {
  std::lock_guard<std::mutex> lock(m_);
  refresh();
  return last_;
}

std::pair<double, std::uint64_t> run_metrics::time_and_conflicts() {
  std::lock_guard<std::mutex> lock(m_);
  if (!env_) return {last_.world_time, last_.conflicts};
  return {env_->now(), static_cast<std::uint64_t>(env_->log().conflicts())};
}

std::string run_metrics::text() {
  return view::prometheus_text(sample());
}

void run_metrics::refresh() {
  if (!env_) return;
  auto& log = env_->log();
  const actors::trace_counts c = log.counts();
  auto count = [&](const char* event, int robot) -> std::uint64_t {
    auto it = c.events.find(event);
    if (it == c.events.end() || static_cast<size_t>(robot) >= it->second.size()) return 0;
    return it->second[static_cast<size_t>(robot)];
  };
  for (size_t i = 0; i < mine_.size(); ++i) {
    auto& r = last_.robots[i];
    const int rank = mine_[i];
    r.started = count("start", rank);
    r.completed = count("end", rank);
    r.failed = count("fail", rank);
    r.aborted = count("abort", rank);
    r.peers_linked = count("robot:joined", rank);
    r.peers_lost = count("robot:lost", rank);
    r.peers_left = count("robot:left", rank);
  }
  // As the report counts them: every end of an exclusive leaf after its first.
  last_.duplicates = 0;
  for (size_t n = 0; n < c.ends.size() && n < tree_.size(); ++n)
    if (c.ends[n] > 1 && tree_.at(static_cast<task::node_index>(n)).collab == task::collaboration::exclusive)
      last_.duplicates += c.ends[n] - 1;
  last_.conflicts = static_cast<std::uint64_t>(log.conflicts());
  last_.messages_local = env_->messages_local();
  last_.messages_remote = env_->messages_remote();
  // Latencies only grow: the histogram takes what is new since the last read.
  for (double us : log.latencies_from(latencies_seen_)) {
    last_.decision_latency.observe(us * 1e-6);
    ++latencies_seen_;
  }
  last_.world_time = env_->now();
  last_.ended = last_.ended || env_->ended.load();
}

}  // namespace teamtree::cli
