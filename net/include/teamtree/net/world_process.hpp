#pragma once
// The world of a team across processes as a process of its own: it publishes the world actor
// (sim::world_actor, which sends its whole state on every subscription) on the team's world
// port, fires the scenario's events on the real clock from its epoch, and runs until it is told
// to stop. `teamtree world` parses options into this and prints what it says.

#include <caf/all.hpp>
#include <functional>
#include <string>
#include <vector>

#include "teamtree/actors/trace_log.hpp"
#include "teamtree/task/scenario_spec.hpp"

namespace teamtree::net {

struct world_process_config {
  task::scenario_spec team;  // the team file, loaded (the real clock)
  /// Lines for the user, one call each; unset: silent. `info`: where it listens; `warning`:
  /// plain TCP; `error`: why it cannot run, at once.
  std::function<void(const std::string&)> info, warning, error;
  /// Every world change as it happens.
  std::function<void(const actors::trace_event&)> on_event;
  /// Blocks until the world is to stop (a signal); called once it listens.
  std::function<void()> wait_for_stop;
  /// Called once the stop is asked, before the world winds down.
  std::function<void()> on_stop;
};

struct world_process_result {
  bool ran = false;                        // it listened until told to stop
  std::string error;                       // else why not
  std::vector<actors::trace_event> trace;  // its world changes, in order
};

/// Runs the world of `c.team` with the actor system configured by `cfg` (the middleman, the
/// team's message types, TLS or not).
world_process_result run_world_process(caf::actor_system_config& cfg, const world_process_config& c);

}  // namespace teamtree::net
