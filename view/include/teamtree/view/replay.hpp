#pragma once
// A recorded trace played into a team view (`teamtree replay`): world time runs at `speed`
// world seconds per wall second from where it was; pause, play, seek and speed come from the
// browser. Pure: the wall clock is a parameter, so tests drive it.

#include <nlohmann/json.hpp>
#include <string>

#include "teamtree/view/team_view.hpp"
#include "teamtree/view/trace_file.hpp"

namespace teamtree::view {

class replay {
 public:
  static constexpr double min_speed = 0.1, max_speed = 1000;

  /// Throws std::invalid_argument for a speed out of [min_speed, max_speed].
  replay(trace_doc doc, double speed, bool playing);
  /// The run's report (its --json), shown once the replay reaches the end.
  void set_report(nlohmann::json report) { report_ = std::move(report); }
  /// The empty view this replay plays into.
  team_view make_view() const;
  /// Applies what happened up to the world time of wall instant `now` (seconds). The first
  /// call starts the clock: a replay begins when somebody first looks.
  void advance(team_view& v, double now);
  /// {"type": "pause" | "play" | "seek" (t) | "speed" (x)}: "" when taken, else why not.
  std::string control(const nlohmann::json& message, team_view& v, double now);

  const trace_doc& doc() const { return doc_; }
  double world_time() const { return t_; }
  double end_time() const { return t_end_; }
  bool playing() const { return playing_; }

 private:
  void publish(team_view& v) const;
  void seek(team_view& v, double t, double now);

  trace_doc doc_;
  double speed_;
  bool playing_;
  double t_ = 0, t_end_ = 0;
  double anchor_wall_ = -1, anchor_t_ = 0;  // world time t_ was anchor_t_ at wall anchor_wall_
  std::size_t next_ = 0;                    // the first event not yet applied
  nlohmann::json report_;
};

}  // namespace teamtree::view
