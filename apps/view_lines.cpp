#include "view_lines.hpp"

#include <chrono>
#include <iostream>
#include <nlohmann/json.hpp>

namespace teamtree::cli {

namespace {
void apply_view_json(const nlohmann::json& j, bool levels, view::team_view& v, bool world_events);
}

std::string view_line(const actors::trace_event& e, const std::vector<std::string>& team,
                      const task::task_tree& tree) {
  nlohmann::json j{{"t", e.t},
                   {"robot", e.robot >= 0 && static_cast<size_t>(e.robot) < team.size()
                                 ? team[static_cast<size_t>(e.robot)]
                                 : std::string("world")},
                   {"event", e.event}};
  if (e.node >= 0 && static_cast<size_t>(e.node) < tree.size()) j["node"] = tree.at(e.node).id;
  if (!e.detail.empty()) j["detail"] = e.detail;
  return "@view " + j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

level_lines::level_lines(std::shared_ptr<view::view_feed> feed, int me, std::mutex& out)
    : feed_(std::move(feed)), me_(me), out_(out) {
  thread_ = std::thread([this] {
    std::vector<double> last;
    while (!stop_.load()) {
      std::vector<double> now;
      feed_->read([&](const view::team_view& v) {
        for (size_t n = 0; n < v.nodes().size(); ++n) now.push_back(v.at(me_, static_cast<int>(n)).level);
      });
      if (now != last) {
        nlohmann::json l = nlohmann::json::array();
        for (double x : now) l.push_back(x < 0 ? nlohmann::json(nullptr) : nlohmann::json(x));
        std::string line = "@levels " + nlohmann::json{{"robot", me_}, {"l", std::move(l)}}.dump();
        std::lock_guard<std::mutex> lock(out_);
        std::cout << line << std::endl;
        last = std::move(now);
      }
      std::this_thread::sleep_for(
          std::chrono::milliseconds(100));  // a sampling period, not a wait for anything
    }
  });
}

void level_lines::stop() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
}

bool take_view_line(const std::string& line, view::team_view& v, bool world_events) {
  const bool event = line.rfind("@view ", 0) == 0, levels = line.rfind("@levels ", 0) == 0;
  if (!event && !levels) return false;
  auto j = nlohmann::json::parse(line.substr(event ? 6 : 8), nullptr, false);
  if (!j.is_object()) return true;  // a torn line: nothing to draw, nothing to print
  try {
    apply_view_json(j, levels, v, world_events);
  } catch (const nlohmann::json::exception&) {
    // a field of another type: the line is not ours to draw
  }
  return true;
}

namespace {
void apply_view_json(const nlohmann::json& j, bool levels, view::team_view& v, bool world_events) {
  if (levels) {
    int r = j.value("robot", -1);
    const auto& l = j["l"];
    if (!l.is_array()) return;
    for (size_t n = 0; n < l.size(); ++n)
      v.set_level(r, static_cast<int>(n), l[n].is_number() ? l[n].get<double>() : -1);
    return;
  }
  view::trace_line e;
  e.t = j.value("t", 0.0);
  e.robot = j.value("robot", "world");
  e.node = j.value("node", "");
  e.event = j.value("event", "");
  e.detail = j.value("detail", "");
  if (e.robot == "world" && !world_events) return;
  v.apply(e);
}

}  // namespace

}  // namespace teamtree::cli
