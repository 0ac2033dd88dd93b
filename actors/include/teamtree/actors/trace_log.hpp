#pragma once
// What happened in a run, as the actors report it: trace events, decision latencies,
// conflicts and duplicate completions. Thread-safe; the report and the trace are made from it.

#include <cstdint>
#include <functional>
#include <map>
#include <mutex>
#include <string>
#include <vector>

namespace teamtree::actors {

struct trace_event {
  double t = 0;             // world seconds
  std::uint64_t round = 0;  // decision round of the virtual clock (0 with the real clock)
  int robot = -1;           // robot index, -1 for the world
  int node = -1;            // node index, -1 for robot- or world-level events
  std::string event;        // start, end, fail, abort, suspend, resume, achieved, lost, done, ...
  std::string detail;
  std::uint64_t seq = 0;  // arrival order, the last tie-breaker
};

/// What the log counts as it records, so that metrics need not walk the trace: events by name,
/// per robot index (robot-level events, node -1, under "robot:" + name; the world's are not
/// counted), and each node's `end` events (a second one of an exclusive leaf is a duplicate).
struct trace_counts {
  std::map<std::string, std::vector<std::uint64_t>> events;
  std::vector<std::uint32_t> ends;
};

class trace_log {
 public:
  /// Called with every event as it is recorded (under the log's lock): live output.
  void observe(std::function<void(const trace_event&)> fn) { observer_ = std::move(fn); }
  void record(trace_event e);
  void latency_us(double us);
  void conflict(double wasted_world_s);
  /// A second completion of an exclusive behavior: a bug, reported loudly.
  void duplicate();

  /// Events in world-time order; events of one instant in canonical order (round, robot, node).
  std::vector<trace_event> sorted() const;
  /// Events in arrival order from index `from`, at most `max`: what the live view has not seen.
  std::vector<trace_event> since(std::size_t from, std::size_t max) const;
  std::vector<double> latencies() const;
  int conflicts() const;
  int duplicates() const;
  double wasted() const;
  trace_counts counts() const;
  /// The latencies recorded after the first `from` (a reader that keeps its own histogram
  /// takes only what is new).
  std::vector<double> latencies_from(std::size_t from) const;

 private:
  mutable std::mutex mutex_;
  std::vector<trace_event> events_;
  std::function<void(const trace_event&)> observer_;
  std::vector<double> latencies_;
  int conflicts_ = 0;
  int duplicates_ = 0;
  double wasted_ = 0;
  trace_counts counts_;
};

}  // namespace teamtree::actors
