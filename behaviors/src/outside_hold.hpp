#pragma once
// Work outside the process (a program, a controller) holds virtual world time while it lasts
// (behavior_context::begin_outside); commands and external behaviors share the hold.

#include <functional>

#include "teamtree/behaviors/behavior.hpp"

namespace teamtree::behaviors::detail {

class outside_hold {
 public:
  void hold(behavior_context& ctx) {
    if (!held_) id_ = ctx.begin_outside();
    held_ = true;
  }
  /// Ends the hold; `then` runs once the world time the work took has passed (at once when
  /// nothing was held or with the real clock).
  void release(behavior_context& ctx, std::function<void()> then) {
    if (!held_) {
      if (then) then();
      return;
    }
    held_ = false;
    ctx.end_outside(
        id_, then ? std::move(then) : [] {});
  }

 private:
  bool held_ = false;
  timer_id id_ = 0;
};

}  // namespace teamtree::behaviors::detail
