#pragma once
// A run's figures as Prometheus text (exposition format 0.0.4), for GET /metrics on the
// endpoint (docs/user-guide.md#metrics lists every series). A pure formatter: the caller
// gathers a sample, this writes it.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace teamtree::view {

/// One robot's counts since its run began (trace events, docs/semantics.md §9).
struct robot_metrics {
  std::string robot;
  std::uint64_t started = 0;    // `start`: attempts begun
  std::uint64_t completed = 0;  // `end`: attempts that succeeded
  std::uint64_t failed = 0;     // `fail`: attempts that failed
  std::uint64_t aborted = 0;    // `abort`: attempts given up (a conflict, a teammate's DONE, ...)
  std::uint64_t peers_linked = 0, peers_lost = 0, peers_left = 0;  // robot-level joined, lost, left
};

/// Buckets by upper bound; `counts` per bucket (not cumulative), one more than `bounds`: the
/// last is above every bound (+Inf).
struct histogram {
  std::vector<double> bounds;  // ascending
  std::vector<std::uint64_t> counts;
  double sum = 0;

  explicit histogram(std::vector<double> upper_bounds = {});
  void observe(double x);
  std::uint64_t count() const;
};

/// Decision latency buckets in seconds: 10 µs to 1 s, 1, 2.5, 5 a decade.
std::vector<double> latency_buckets_s();

struct metrics_sample {
  std::string task;
  std::vector<robot_metrics> robots;  // the robots of this process
  std::uint64_t conflicts = 0;
  std::uint64_t duplicates = 0;  // second completions of an exclusive behavior (a bug)
  std::uint64_t messages_local = 0, messages_remote = 0;
  histogram decision_latency{latency_buckets_s()};  // seconds
  double world_time = 0;
  bool ended = false;
};

/// Every series, HELP and TYPE first, one sample a line, ending with a newline.
std::string prometheus_text(const metrics_sample& s);

/// A label value as the format wants it: backslash, double quote and line feed escaped.
std::string escape_label_value(std::string_view v);
/// A sample value: integers as such, others in the shortest form that reads back the same,
/// +Inf, -Inf, NaN.
std::string format_value(double v);

}  // namespace teamtree::view
