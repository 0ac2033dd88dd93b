#include "teamtree/behaviors/controller_hub.hpp"

#include <algorithm>

namespace teamtree::behaviors {

namespace {
bool serves_kind(const std::vector<std::string>& kinds, const std::string& kind) {
  return std::any_of(kinds.begin(), kinds.end(), [&](const std::string& k) { return k == "*" || k == kind; });
}
}  // namespace

task::value start_message(const outside_run& run) {
  return {{"type", "start"},          {"run", run.id},         {"robot", run.robot}, {"node", run.node},
          {"behavior", run.behavior}, {"kind", run.kind},      {"goal", run.goal},   {"params", run.params},
          {"maintain", run.maintain}, {"attempt", run.attempt}};
}

int controller_hub::attach(const std::string& robot, std::vector<std::string> kinds, std::string name,
                           std::shared_ptr<controller_port> port, bool wants_state) {
  int id;
  {
    std::lock_guard<std::mutex> lock(m_);
    id = ++next_controller_;
    controllers_[id] = controller{robot, std::move(kinds), std::move(name), std::move(port), wants_state};
  }
  attached_.notify_all();
  for (auto& w : watchers_of(robot)) w();
  return id;
}

void controller_hub::detach(int id) {
  std::vector<std::pair<run_listener, std::string>> failed;
  std::string robot;
  {
    std::lock_guard<std::mutex> lock(m_);
    auto it = controllers_.find(id);
    if (it == controllers_.end()) return;
    robot = it->second.robot;
    const std::string who =
        "controller " + (it->second.name.empty() ? "#" + std::to_string(id) : "'" + it->second.name + "'") +
        " of " + robot + " disconnected";
    for (auto r = runs_.begin(); r != runs_.end();) {
      if (r->second.controller != id) {
        ++r;
        continue;
      }
      failed.emplace_back(std::move(r->second.listener), who);
      r = runs_.erase(r);
    }
    controllers_.erase(it);
  }
  // The robot hears first that the kinds are gone, then the runs fail: the retry a failure
  // brings must not be offered to this controller again.
  for (auto& w : watchers_of(robot)) w();
  for (auto& [listener, why] : failed) {
    report r;
    r.kind = report_kind::failed;
    r.text = why;
    listener(r);
  }
}

bool controller_hub::deliver(int id, const report& r, std::string& error) {
  run_listener listener;
  std::function<void(const std::string&)> claim;
  std::function<void(const report&)> write;
  {
    std::lock_guard<std::mutex> lock(m_);
    auto c = controllers_.find(id);
    if (c == controllers_.end()) {
      error = "not attached";
      return false;
    }
    if (r.kind == report_kind::claim) {
      auto it = claims_.find(c->second.robot);
      if (it == claims_.end()) {
        error = "robot " + c->second.robot + " takes no claims";
        return false;
      }
      claim = it->second;
    } else if ((r.kind == report_kind::value || r.kind == report_kind::set) && r.run.empty()) {
      write = world_write_;
      if (!write) {
        error = "this endpoint takes no world writes";
        return false;
      }
    } else {
      auto it = runs_.find(r.run);
      if (it == runs_.end() || it->second.controller != id) {
        error =
            "run '" + r.run.substr(0, 64) + "' is not running on this controller (it may just have ended)";
        return false;
      }
      if (r.kind == report_kind::progress && r.fraction >= 0) it->second.progress = r.fraction;
      listener = it->second.listener;
      if (r.kind == report_kind::succeeded || r.kind == report_kind::failed) runs_.erase(it);
    }
  }
  if (claim) claim(r.text);
  if (write) write(r);
  if (listener) listener(r);
  return true;
}

bool controller_hub::serves(const std::string& robot, const std::string& kind) const {
  std::lock_guard<std::mutex> lock(m_);
  for (const auto& [id, c] : controllers_)
    if (c.robot == robot && serves_kind(c.kinds, kind)) return true;
  return false;
}

bool controller_hub::start(outside_run& run, run_listener listener) {
  std::shared_ptr<controller_port> port;
  {
    std::lock_guard<std::mutex> lock(m_);
    for (const auto& [id, c] : controllers_) {
      if (c.robot != run.robot || !serves_kind(c.kinds, run.kind)) continue;
      run.id = run.robot + "/" + run.node + "/" + std::to_string(++next_run_);
      runs_[run.id] = running{id, run, std::move(listener), -1};
      port = c.port;
      break;
    }
  }
  if (!port) return false;
  port->send(start_message(run));
  return true;
}

void controller_hub::tell(const std::string& run, const std::string& type, const std::string& why) {
  std::shared_ptr<controller_port> port;
  {
    std::lock_guard<std::mutex> lock(m_);
    auto it = runs_.find(run);
    if (it == runs_.end()) return;
    auto c = controllers_.find(it->second.controller);
    if (c != controllers_.end()) port = c->second.port;
    if (type == "cancel" || type == "release") runs_.erase(it);
  }
  if (!port) return;
  task::value m{{"type", type}, {"run", run}};
  if (!why.empty()) m["why"] = why;
  port->send(m);
}

void controller_hub::watch(const std::string& robot, std::function<void()> changed) {
  std::lock_guard<std::mutex> lock(m_);
  watchers_.emplace(robot, std::move(changed));
}

void controller_hub::on_claim(const std::string& robot, std::function<void(const std::string&)> claimed) {
  std::lock_guard<std::mutex> lock(m_);
  claims_[robot] = std::move(claimed);
}

void controller_hub::on_world_write(std::function<void(const report&)> write) {
  std::lock_guard<std::mutex> lock(m_);
  world_write_ = std::move(write);
}

std::vector<std::function<void()>> controller_hub::watchers_of(const std::string& robot) const {
  std::lock_guard<std::mutex> lock(m_);
  std::vector<std::function<void()>> out;
  auto [b, e] = watchers_.equal_range(robot);
  for (auto it = b; it != e; ++it) out.push_back(it->second);
  return out;
}

void controller_hub::publish_state(const std::string& robot, const task::value& state) {
  std::vector<std::shared_ptr<controller_port>> ports;
  {
    std::lock_guard<std::mutex> lock(m_);
    for (const auto& [id, c] : controllers_)
      if (c.robot == robot && c.wants_state) ports.push_back(c.port);
  }
  for (auto& p : ports) p->send(state);
}

task::value controller_hub::runs_of(const std::string& robot) const {
  std::lock_guard<std::mutex> lock(m_);
  task::value out = task::value::array();
  for (const auto& [id, r] : runs_)
    if (r.run.robot == robot)
      out.push_back({{"run", id},
                     {"node", r.run.node},
                     {"behavior", r.run.behavior},
                     {"goal", r.run.goal},
                     {"params", r.run.params},
                     {"progress", r.progress < 0 ? task::value() : task::value(r.progress)}});
  return out;
}

bool controller_hub::wait_for_controllers(std::size_t n,
                                          std::chrono::steady_clock::time_point deadline) const {
  std::unique_lock<std::mutex> lock(m_);
  return attached_.wait_until(lock, deadline, [&] { return controllers_.size() >= n; });
}

void controller_hub::end_run() {
  std::lock_guard<std::mutex> lock(m_);
  watchers_.clear();
  claims_.clear();
  world_write_ = nullptr;
}

std::size_t controller_hub::controllers() const {
  std::lock_guard<std::mutex> lock(m_);
  return controllers_.size();
}

}  // namespace teamtree::behaviors
