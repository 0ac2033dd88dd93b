#pragma once
// The built-in behaviors.
//   timed     takes its duration of world time (paused by WHILE suspension, keeping progress),
//             then fails with probability failure_rate or applies its effects and succeeds.
//   condition done as soon as its condition (a world predicate) holds.
//   maintain  for WHILE's second slot: takes its duration to make its condition true, reports
//             "achieved", restores the condition (taking its duration again) whenever the world
//             loses it; released, it ends and is done.
//   command   runs a program for each attempt (docs/controller-protocol.md "Commands"): exit 0
//             succeeds, anything else fails; cancel, abort and suspension stop it.

#include <chrono>
#include <memory>

#include "teamtree/behaviors/behavior.hpp"

namespace teamtree::behaviors {

std::unique_ptr<behavior> make_timed(const task::behavior_spec& spec);
std::unique_ptr<behavior> make_condition(const task::behavior_spec& spec);
std::unique_ptr<behavior> make_maintain(const task::behavior_spec& spec);
std::unique_ptr<behavior> make_command(const task::behavior_spec& spec);

class controller_hub;
/// kind: external, and a person's behaviors: carried out by a controller through `hub`
/// (null: the run has no endpoint, and every attempt fails saying so).
std::unique_ptr<behavior> make_external(controller_hub* hub);

/// A command asked to stop gets SIGTERM, and SIGKILL this long after.
inline constexpr std::chrono::milliseconds command_grace{2000};

}  // namespace teamtree::behaviors
