#include "teamtree/actors/trace_log.hpp"

#include <algorithm>
#include <tuple>

namespace teamtree::actors {

void trace_log::record(trace_event e) {
  std::lock_guard<std::mutex> lock(mutex_);
  e.seq = events_.size();
  if (e.robot >= 0) {
    // A map lookup under the lock the event is stored under anyway: cheap beside the copy.
    auto& per_robot = e.node < 0 ? counts_.events["robot:" + e.event] : counts_.events[e.event];
    if (per_robot.size() <= static_cast<size_t>(e.robot)) per_robot.resize(static_cast<size_t>(e.robot) + 1);
    ++per_robot[static_cast<size_t>(e.robot)];
    if (e.node >= 0 && e.event == "end") {
      if (counts_.ends.size() <= static_cast<size_t>(e.node))
        counts_.ends.resize(static_cast<size_t>(e.node) + 1);
      ++counts_.ends[static_cast<size_t>(e.node)];
    }
  }
  if (observer_) observer_(e);
  events_.push_back(std::move(e));
}

void trace_log::latency_us(double us) {
  std::lock_guard<std::mutex> lock(mutex_);
  latencies_.push_back(us);
}

void trace_log::conflict(double wasted_world_s) {
  std::lock_guard<std::mutex> lock(mutex_);
  ++conflicts_;
  wasted_ += wasted_world_s;
}

void trace_log::duplicate() {
  std::lock_guard<std::mutex> lock(mutex_);
  ++duplicates_;
}

std::vector<trace_event> trace_log::sorted() const {
  std::vector<trace_event> out;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    out = events_;
  }
  // seq is not part of the canonical order: events of one node at one round keep their order
  // through stable_sort, which is the node's own (deterministic) order.
  std::stable_sort(out.begin(), out.end(), [](const trace_event& a, const trace_event& b) {
    return std::tie(a.t, a.round, a.robot, a.node) < std::tie(b.t, b.round, b.robot, b.node);
  });
  return out;
}

std::vector<trace_event> trace_log::since(std::size_t from, std::size_t max) const {
  std::lock_guard<std::mutex> lock(mutex_);
  if (from >= events_.size()) return {};
  auto end = events_.begin() + static_cast<std::ptrdiff_t>(std::min(events_.size(), from + max));
  return {events_.begin() + static_cast<std::ptrdiff_t>(from), end};
}

std::vector<double> trace_log::latencies() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return latencies_;
}
int trace_log::conflicts() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return conflicts_;
}
int trace_log::duplicates() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return duplicates_;
}
double trace_log::wasted() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return wasted_;
}
trace_counts trace_log::counts() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return counts_;
}
std::vector<double> trace_log::latencies_from(std::size_t from) const {
  std::lock_guard<std::mutex> lock(mutex_);
  if (from >= latencies_.size()) return {};
  return {latencies_.begin() + static_cast<std::ptrdiff_t>(from), latencies_.end()};
}

}  // namespace teamtree::actors
