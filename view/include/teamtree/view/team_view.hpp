#pragma once
// What the live view shows (docs/live-view.md): every robot's copy of every node — status,
// activation level, whether that robot runs the behavior, a maintenance condition held — the
// robots present and busy, and the trace so far. Made from trace events (live, merged from a
// team of processes, or replayed) and level samples; a snapshot and frames of what changed since
// a browser's last frame. Not thread-safe: one thread owns it (the endpoint's I/O thread).

#include <cstdint>
#include <deque>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "teamtree/view/trace_file.hpp"

namespace teamtree::view {

enum class cell_status : std::uint8_t { inactive, active, done, failed };
std::string_view to_string(cell_status s);

/// One robot's copy of one node, as the view knows it.
struct cell {
  cell_status status = cell_status::inactive;
  double level = -1;  // < 0: not known (a replay, a robot in another process)
  bool holds = false;
  bool achieved = false;
  std::uint64_t stamp = 0;  // the view's version when it last changed
};

struct robot_presence {
  bool present = true;
  int holding = 0;  // behaviors it runs now
  std::uint64_t stamp = 0;
};

enum class view_mode : std::uint8_t { live, replay };

class team_view {
 public:
  /// Events kept for browsers that connect later (the oldest are dropped beyond this).
  static constexpr std::size_t max_events_kept = 100'000;
  /// Events in a snapshot, and in one frame.
  static constexpr std::size_t max_snapshot_events = 2'000;
  static constexpr std::size_t max_frame_events = 500;

  team_view(std::string task, std::vector<trace_node> nodes, std::vector<std::string> robots,
            view_mode mode = view_mode::live);

  /// A trace event by indices (robot -1: the world; node -1: robot- or world-level).
  void apply(double t, int robot, int node, const std::string& event, const std::string& detail);
  /// A trace event by ids, as a trace file or a robot process's line gives it; unknown ids are
  /// ignored (false).
  bool apply(const trace_line& e);
  void set_level(int robot, int node, double level);
  void set_time(double t);
  void set_report(nlohmann::json report);
  void set_replay(nlohmann::json replay);  // {"playing", "speed", "t_end"} in replay mode
  /// Back to the start (a replay's seek): every cell inactive, no event, no report.
  void reset();

  /// Where a browser is: the version and the event it has seen up to.
  struct cursor {
    std::uint64_t epoch = 0;
    std::uint64_t stamp = 0;
    std::size_t events = 0;  // index of the next event it has not got
  };
  /// Everything, and the cursor that goes with it.
  nlohmann::json snapshot(cursor& c) const;
  /// What changed since c (and c moved on), or nothing when nothing did.
  std::optional<nlohmann::json> frame(cursor& c) const;

  /// Counts resets: a browser whose snapshot is of an older epoch needs a new one.
  std::uint64_t epoch() const { return epoch_; }
  double time() const { return t_; }
  bool ended() const { return !report_.is_null(); }
  const std::vector<trace_node>& nodes() const { return nodes_; }
  const std::vector<std::string>& robots() const { return robots_; }
  const cell& at(int robot, int node) const;
  const robot_presence& robot(int r) const { return presence_.at(static_cast<size_t>(r)); }
  std::size_t events_recorded() const { return first_event_ + events_.size(); }

 private:
  cell& mut(int robot, int node) {
    return cells_[static_cast<size_t>(robot) * nodes_.size() + static_cast<size_t>(node)];
  }
  void set_holds(int robot, cell& c, bool holds);
  void set_present(int robot, bool present);
  nlohmann::json cell_json(const cell& c) const;
  nlohmann::json events_json(std::size_t from, std::size_t max) const;

  std::string task_;
  std::vector<trace_node> nodes_;
  std::vector<std::vector<int>> children_;
  std::vector<std::string> robots_;
  std::map<std::string, int> node_index_, robot_index_;
  view_mode mode_;
  std::vector<cell> cells_;  // robot-major
  std::vector<robot_presence> presence_;
  std::deque<trace_line> events_;
  std::size_t first_event_ = 0;  // index of events_.front() among all recorded
  double t_ = 0;
  nlohmann::json report_;  // null while the run goes
  nlohmann::json replay_;
  std::uint64_t version_ = 0;
  std::uint64_t epoch_ = 0;
  std::uint64_t meta_stamp_ = 0;  // time, report, replay
};

}  // namespace teamtree::view
