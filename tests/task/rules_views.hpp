#pragma once
// Hand-made child views and activations for the rule tests (docs/semantics.md §2–§3): stub
// children whose team view a test sets, the way BehaviorTree.CPP's tests set the status of
// their stub action nodes.

#include <catch2/catch.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "teamtree/task/activation.hpp"

namespace teamtree::rules_test {

using task::activation;
using task::child_view;
using task::node_status;

// --- child views -------------------------------------------------------------------------

/// DONE here or at a peer: nothing left to do.
inline child_view done() {
  return child_view{node_status::done, false, false, false, 0};
}

/// FAILED (its behavior failed more than max_retries times, on some robot).
inline child_view failed(double remaining = 1) {
  return child_view{node_status::failed, false, false, false, remaining};
}

/// Not achieved, not pursued here, nobody else holds it.
inline child_view inactive(double remaining = 1) {
  return child_view{node_status::inactive, false, false, false, remaining};
}

/// Being worked on by this robot.
inline child_view active_here(double remaining = 1) {
  return child_view{node_status::active, true, false, false, remaining};
}

/// Not pursued here, but a peer holds (claims) it.
inline child_view active_elsewhere(double remaining = 1) {
  return child_view{node_status::inactive, false, true, false, remaining};
}

/// Some copy reports ACTIVE without this robot running anything under it (status only).
inline child_view active_status_only(double remaining = 1) {
  return child_view{node_status::active, false, false, false, remaining};
}

/// Part of it DONE (a THEN between two steps), nobody working on it now.
inline child_view progressed(double remaining = 1) {
  child_view v = inactive(remaining);
  v.progressed = true;
  return v;
}

/// A maintained condition that holds, maintained by this robot.
inline child_view held_here(double remaining = 1) {
  return child_view{node_status::active, true, false, true, remaining};
}

/// A maintained condition that holds, maintained by a peer (team knowledge).
inline child_view held_elsewhere(double remaining = 1) {
  return child_view{node_status::inactive, false, true, true, remaining};
}

/// A maintenance child being restored here: running, its condition not (or no longer) held.
inline child_view maintaining_not_held(double remaining = 1) {
  return active_here(remaining);
}

// --- activations -------------------------------------------------------------------------

/// (a, enabled): may run now.
inline activation enabled(double level) {
  return activation{level, true};
}
/// (a, not enabled): sees the task coming, may not run yet.
inline activation waiting(double level) {
  return activation{level, false};
}
/// (0, not enabled): nothing.
inline activation nothing() {
  return activation{0, false};
}

/// A goal's input at full level, enabled, as a root receives it.
inline activation full() {
  return enabled(1.0);
}

}  // namespace teamtree::rules_test

namespace Catch {
template <>
struct StringMaker<teamtree::task::activation> {
  static std::string convert(const teamtree::task::activation& a) {
    std::ostringstream s;
    s << "(" << a.level << (a.enabled ? ", enabled)" : ", not enabled)");
    return s.str();
  }
};
template <>
struct StringMaker<teamtree::task::node_status> {
  static std::string convert(teamtree::task::node_status s) { return teamtree::task::to_string(s); }
};
}  // namespace Catch
