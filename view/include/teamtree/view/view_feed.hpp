#pragma once
// A team view shared between whoever feeds it (a run, a team's processes, a replay) and the
// endpoint that serves it to browsers: every access is under one lock. A puller, when set,
// brings the view up to date just before it is read, so a run pays for its view only when a
// browser asks; a controller takes a browser's messages (a replay's pause, play, seek).

#include <cstdint>
#include <functional>
#include <mutex>
#include <string>

#include "teamtree/view/team_view.hpp"

namespace teamtree::view {

class view_feed {
 public:
  using puller = std::function<void(team_view&)>;
  /// Returns "" when the message was taken, else why not; may reset the view (then epoch()).
  using controller = std::function<std::string(const nlohmann::json&, team_view&)>;

  explicit view_feed(team_view v) : view_(std::move(v)) {}

  template <class F>
  void update(F&& f) {
    std::lock_guard<std::mutex> lock(mutex_);
    f(view_);
  }
  void set_puller(puller p) {
    std::lock_guard<std::mutex> lock(mutex_);
    pull_ = std::move(p);
  }
  void set_controller(controller c) {
    std::lock_guard<std::mutex> lock(mutex_);
    control_ = std::move(c);
  }
  /// Pulls, then hands the view to f.
  template <class F>
  void read(F&& f) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (pull_) pull_(view_);
    f(static_cast<const team_view&>(view_));
  }
  std::string control(const nlohmann::json& message) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!control_) return "this view is live: it takes no controls";
    return control_(message, view_);
  }

 private:
  std::mutex mutex_;
  team_view view_;
  puller pull_;
  controller control_;
};

}  // namespace teamtree::view
