#pragma once
// A trace written by `--trace` (docs/semantics.md, "The trace"), read back: the task header and
// the events, for the Gantt chart and the replay. Bad input is refused with FILE:LINE and why.

#include <cstddef>
#include <istream>
#include <optional>
#include <string>
#include <vector>

namespace teamtree::view {

struct trace_node {
  std::string id, label, kind, collab;  // kind: then, or, and, while, behavior
  int parent = -1;                      // an index into trace_doc::nodes, -1 for a root
  double duration = 0;                  // leaves
};

struct trace_line {
  double t = 0;
  std::string robot;  // a robot id, or "world"
  std::string node;   // a node id, "" for robot- and world-level events
  std::string name;
  std::string event;
  std::string detail;
  int node_index = -1;  // `node` as an index into trace_doc::nodes, -1 when ""
};

struct trace_doc {
  std::string task;
  std::vector<trace_node> nodes;
  std::vector<std::string> robots;
  std::optional<double> lower_bound;
  std::vector<trace_line> events;              // in file order (world-time order)
  int find(const std::string& node_id) const;  // -1 when absent
};

/// Limits of what is read (README "Limits"): an event's line, the header's (it holds the whole
/// task: up to task::limits::max_nodes nodes and max_robots robots), the events of a file, and
/// JSON nesting within a line. An event line holds at most a world value (64 KiB of JSON),
/// escaped once more in the line's string: 1 MiB leaves room for the worst escaping.
inline constexpr std::size_t max_trace_line_bytes = 1024 * 1024;
inline constexpr std::size_t max_trace_header_bytes = 64 * 1024 * 1024;
inline constexpr std::size_t max_trace_events = 10'000'000;
inline constexpr int max_trace_nesting = 32;
/// Times (an event's, a duration, the lower bound): 31 years of world time, so that a chart's
/// scale and ticks stay finite.
inline constexpr double max_trace_seconds = 1e9;

/// Throws std::runtime_error "ORIGIN:LINE: what is wrong" (no header, not JSON, a field of the
/// wrong type, a node id the header does not know, time going back, too long, too many).
/// Blank lines are skipped. Events may name robots the header does not list (a team of
/// processes' header may come from the world, which knows no robots).
trace_doc read_trace(std::istream& in, const std::string& origin);
/// The same with other limits (tests; a caller that wants less).
struct trace_limits {
  std::size_t line_bytes = max_trace_line_bytes;
  std::size_t header_bytes = max_trace_header_bytes;
  std::size_t events = max_trace_events;
};
trace_doc read_trace(std::istream& in, const std::string& origin, const trace_limits& limits);
/// The file at `path` (regular files only), or standard input for "-".
trace_doc read_trace_file(const std::string& path);

}  // namespace teamtree::view
