#include "teamtree/view/team_view.hpp"

#include <cmath>
#include <stdexcept>

namespace teamtree::view {

std::string_view to_string(cell_status s) {
  switch (s) {
    case cell_status::inactive:
      return "inactive";
    case cell_status::active:
      return "active";
    case cell_status::done:
      return "done";
    case cell_status::failed:
      return "failed";
  }
  return "?";
}

team_view::team_view(std::string task, std::vector<trace_node> nodes, std::vector<std::string> robots,
                     view_mode mode)
    : task_(std::move(task)), nodes_(std::move(nodes)), robots_(std::move(robots)), mode_(mode) {
  children_.resize(nodes_.size());
  for (size_t i = 0; i < nodes_.size(); ++i) {
    node_index_[nodes_[i].id] = static_cast<int>(i);
    int p = nodes_[i].parent;
    if (p >= 0 && static_cast<size_t>(p) < nodes_.size())
      children_[static_cast<size_t>(p)].push_back(static_cast<int>(i));
  }
  for (size_t r = 0; r < robots_.size(); ++r) robot_index_[robots_[r]] = static_cast<int>(r);
  reset();
}

void team_view::reset() {
  cells_.assign(robots_.size() * nodes_.size(), cell{});
  presence_.assign(robots_.size(), robot_presence{});
  events_.clear();
  first_event_ = 0;
  t_ = 0;
  report_ = nullptr;
  ++epoch_;
  ++version_;
  meta_stamp_ = version_;
  for (auto& c : cells_) c.stamp = version_;
  for (auto& p : presence_) p.stamp = version_;
}

const cell& team_view::at(int robot, int node) const {
  return cells_.at(static_cast<size_t>(robot) * nodes_.size() + static_cast<size_t>(node));
}

void team_view::set_holds(int robot, cell& c, bool holds) {
  if (c.holds == holds) return;
  c.holds = holds;
  auto& p = presence_[static_cast<size_t>(robot)];
  p.holding += holds ? 1 : -1;
  p.stamp = version_;
}

void team_view::set_present(int robot, bool present) {
  auto& p = presence_[static_cast<size_t>(robot)];
  if (p.present == present) return;
  p.present = present;
  p.stamp = ++version_;
}

void team_view::apply(double t, int robot, int node, const std::string& event, const std::string& detail) {
  trace_line line{
      t,
      robot >= 0 && static_cast<size_t>(robot) < robots_.size() ? robots_[static_cast<size_t>(robot)]
                                                                : "world",
      node >= 0 && static_cast<size_t>(node) < nodes_.size() ? nodes_[static_cast<size_t>(node)].id : "",
      node >= 0 && static_cast<size_t>(node) < nodes_.size() ? nodes_[static_cast<size_t>(node)].label : "",
      event,
      detail};
  events_.push_back(std::move(line));
  if (events_.size() > max_events_kept) {
    events_.pop_front();
    ++first_event_;
  }
  if (t > t_) {
    t_ = t;
    meta_stamp_ = ++version_;
  }
  if (node < 0) {
    // Robot-level: a robot reports a teammate (detail: its id) lost, gone or back.
    auto who = robot_index_.find(detail);
    if (who == robot_index_.end()) return;
    // "left": it finished and went, which is no loss to show.
    if (event == "lost") set_present(who->second, false);
    if (event == "joined") set_present(who->second, true);
    return;
  }
  if (robot < 0 || static_cast<size_t>(robot) >= robots_.size() || static_cast<size_t>(node) >= nodes_.size())
    return;
  cell& c = mut(robot, node);
  const cell before = c;
  ++version_;
  if (nodes_[static_cast<size_t>(node)].kind != "behavior") {
    if (event == "inactive") c.status = cell_status::inactive;
    if (event == "active") c.status = cell_status::active;
    if (event == "done") c.status = cell_status::done;
    if (event == "failed") c.status = cell_status::failed;
  } else if (event == "start" || event == "resume") {
    c.status = cell_status::active;
    set_holds(robot, c, true);
  } else if (event == "suspend") {
    c.status = cell_status::inactive;  // still claimed, paused: shown held, not active
  } else if (event == "end" || event == "done") {
    c.status = cell_status::done;
    set_holds(robot, c, false);
    c.achieved = false;
  } else if (event == "failed") {
    c.status = cell_status::failed;
    set_holds(robot, c, false);
  } else if (event == "fail" || event == "abort" || event == "released") {
    if (c.status == cell_status::active) c.status = cell_status::inactive;
    set_holds(robot, c, false);
    c.achieved = false;
  } else if (event == "achieved") {
    c.achieved = true;
  } else if (event == "lost") {
    c.achieved = false;
  }
  if (c.status != before.status || c.holds != before.holds || c.achieved != before.achieved)
    c.stamp = version_;
}

bool team_view::apply(const trace_line& e) {
  int robot = -1, node = -1;
  if (e.robot != "world") {
    auto r = robot_index_.find(e.robot);
    if (r == robot_index_.end()) return false;
    robot = r->second;
  }
  if (!e.node.empty()) {
    auto n = node_index_.find(e.node);
    if (n == node_index_.end()) return false;
    node = n->second;
  }
  apply(e.t, robot, node, e.event, e.detail);
  return true;
}

void team_view::set_level(int robot, int node, double level) {
  if (robot < 0 || node < 0 || static_cast<size_t>(robot) >= robots_.size() ||
      static_cast<size_t>(node) >= nodes_.size())
    return;
  cell& c = mut(robot, node);
  if (!std::isfinite(level) || level < 0) level = -1;
  // Levels move continuously; the view shows 3 digits, and a change below that is no news.
  if (std::abs(c.level - level) < 1e-3) return;
  c.level = level;
  c.stamp = ++version_;
}

void team_view::set_time(double t) {
  if (t == t_) return;
  t_ = t;
  meta_stamp_ = ++version_;
}

void team_view::set_report(nlohmann::json report) {
  report_ = std::move(report);
  meta_stamp_ = ++version_;
}

void team_view::set_replay(nlohmann::json replay) {
  replay_ = std::move(replay);
  meta_stamp_ = ++version_;
}

nlohmann::json team_view::cell_json(const cell& c) const {
  return nlohmann::json::array(
      {std::string(to_string(c.status)),
       c.level < 0 ? nlohmann::json(nullptr) : nlohmann::json(std::round(c.level * 1000) / 1000),
       c.holds ? 1 : 0, c.achieved ? 1 : 0});
}

nlohmann::json team_view::events_json(std::size_t from, std::size_t max) const {
  nlohmann::json out = nlohmann::json::array();
  for (std::size_t i = from; i < events_recorded() && out.size() < max; ++i) {
    const auto& e = events_[i - first_event_];
    nlohmann::json j{{"t", e.t}, {"robot", e.robot}, {"event", e.event}};
    if (!e.node.empty()) {
      j["node"] = e.node;
      j["name"] = e.name;
    }
    if (!e.detail.empty()) j["detail"] = e.detail;
    out.push_back(std::move(j));
  }
  return out;
}

nlohmann::json team_view::snapshot(cursor& c) const {
  nlohmann::json nodes = nlohmann::json::array();
  for (size_t i = 0; i < nodes_.size(); ++i) {
    const auto& n = nodes_[i];
    nodes.push_back({{"id", n.id},
                     {"label", n.label},
                     {"kind", n.kind},
                     {"collab", n.collab},
                     {"parent", n.parent},
                     {"children", children_[i]},
                     {"duration", n.duration}});
  }
  nlohmann::json robots = nlohmann::json::array(), cells = nlohmann::json::array();
  for (size_t r = 0; r < robots_.size(); ++r) {
    robots.push_back(
        {{"id", robots_[r]}, {"present", presence_[r].present}, {"busy", presence_[r].holding > 0}});
    nlohmann::json row = nlohmann::json::array();
    for (size_t n = 0; n < nodes_.size(); ++n) row.push_back(cell_json(cells_[r * nodes_.size() + n]));
    cells.push_back(std::move(row));
  }
  std::size_t from = events_recorded() > max_snapshot_events ? events_recorded() - max_snapshot_events : 0;
  from = std::max(from, first_event_);
  c.epoch = epoch_;
  c.stamp = version_;
  c.events = events_recorded();
  return {{"type", "snapshot"},
          {"view", 1},
          {"mode", mode_ == view_mode::live ? "live" : "replay"},
          {"task", task_},
          {"t", t_},
          {"ended", ended()},
          {"nodes", std::move(nodes)},
          {"robots", std::move(robots)},
          {"cells", std::move(cells)},
          {"events", events_json(from, max_snapshot_events)},
          {"events_from", from},
          {"report", report_},
          {"replay", replay_}};
}

std::optional<nlohmann::json> team_view::frame(cursor& c) const {
  if (c.stamp >= version_ && c.events >= events_recorded()) return std::nullopt;
  nlohmann::json cells = nlohmann::json::array(), robots = nlohmann::json::array();
  for (size_t r = 0; r < robots_.size(); ++r) {
    for (size_t n = 0; n < nodes_.size(); ++n) {
      const cell& x = cells_[r * nodes_.size() + n];
      if (x.stamp <= c.stamp) continue;
      nlohmann::json j = nlohmann::json::array({r, n});
      for (auto& v : cell_json(x)) j.push_back(v);
      cells.push_back(std::move(j));
    }
    if (presence_[r].stamp > c.stamp)
      robots.push_back(nlohmann::json::array({r, presence_[r].present, presence_[r].holding > 0}));
  }
  std::size_t from = std::max(c.events, first_event_);
  nlohmann::json events = events_json(from, max_frame_events);
  nlohmann::json out{{"type", "frame"},
                     {"t", t_},
                     {"ended", ended()},
                     {"cells", std::move(cells)},
                     {"robots", std::move(robots)},
                     {"events_from", from}};
  c.events = from + events.size();
  out["events"] = std::move(events);
  if (meta_stamp_ > c.stamp) {
    out["report"] = report_;
    out["replay"] = replay_;
  }
  c.stamp = version_;
  return out;
}

}  // namespace teamtree::view
