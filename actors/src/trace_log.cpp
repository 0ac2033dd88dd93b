#include "teamtree/actors/trace_log.hpp"

#include <algorithm>
#include <tuple>

namespace teamtree::actors {

void trace_log::record(trace_event e) {
  std::lock_guard<std::mutex> lock(mutex_);
  e.seq = events_.size();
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

}  // namespace teamtree::actors
