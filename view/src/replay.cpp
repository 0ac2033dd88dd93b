#include "teamtree/view/replay.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace teamtree::view {

namespace {
std::string speed_error(double x) {
  if (std::isfinite(x) && x >= replay::min_speed && x <= replay::max_speed) return "";
  return "speed must be from " + std::to_string(replay::min_speed).substr(0, 3) + " to 1000 (got " +
         std::to_string(x) + ")";
}
}  // namespace

replay::replay(trace_doc doc, double speed, bool playing)
    : doc_(std::move(doc)), speed_(speed), playing_(playing) {
  if (auto e = speed_error(speed); !e.empty()) throw std::invalid_argument("--speed: " + e);
  for (const auto& e : doc_.events) t_end_ = std::max(t_end_, e.t);
}

team_view replay::make_view() const {
  return team_view(doc_.task, doc_.nodes, doc_.robots, view_mode::replay);
}

void replay::publish(team_view& v) const {
  v.set_replay({{"playing", playing_}, {"speed", speed_}, {"t_end", t_end_}});
}

void replay::advance(team_view& v, double now) {
  if (anchor_wall_ < 0) {
    anchor_wall_ = now;
    anchor_t_ = t_;
    publish(v);
  }
  if (playing_) t_ = std::min(t_end_, anchor_t_ + (now - anchor_wall_) * speed_);
  while (next_ < doc_.events.size() && doc_.events[next_].t <= t_) v.apply(doc_.events[next_++]);
  v.set_time(t_);
  if (next_ == doc_.events.size() && t_ >= t_end_ && !report_.is_null() && !v.ended()) v.set_report(report_);
  if (playing_ && next_ == doc_.events.size() && t_ >= t_end_) {
    playing_ = false;  // the end: it stays there until seek or play
    publish(v);
  }
}

void replay::seek(team_view& v, double t, double now) {
  v.reset();
  next_ = 0;
  t_ = std::clamp(t, 0.0, t_end_);
  anchor_wall_ = now;
  anchor_t_ = t_;
  while (next_ < doc_.events.size() && doc_.events[next_].t <= t_) v.apply(doc_.events[next_++]);
  v.set_time(t_);
}

std::string replay::control(const nlohmann::json& m, team_view& v, double now) {
  advance(v, now);
  if (!m.is_object() || !m.contains("type") || !m["type"].is_string())
    return "expected {\"type\": \"pause\" | \"play\" | \"seek\" | \"speed\"}";
  const std::string type = m["type"].get<std::string>();
  if (type == "pause") {
    playing_ = false;
  } else if (type == "play") {
    if (t_ >= t_end_) seek(v, 0, now);  // play at the end plays it again
    playing_ = true;
    anchor_wall_ = now;
    anchor_t_ = t_;
  } else if (type == "seek") {
    if (!m.contains("t") || !m["t"].is_number() || !std::isfinite(m["t"].get<double>()))
      return "seek needs a number \"t\" (world seconds)";
    seek(v, m["t"].get<double>(), now);
  } else if (type == "speed") {
    if (!m.contains("x") || !m["x"].is_number()) return "speed needs a number \"x\"";
    double x = m["x"].get<double>();
    if (auto e = speed_error(x); !e.empty()) return e;
    speed_ = x;
    anchor_wall_ = now;
    anchor_t_ = t_;
  } else {
    return "unknown message type '" + type.substr(0, 40) + "' (pause, play, seek, speed)";
  }
  publish(v);
  return "";
}

}  // namespace teamtree::view
