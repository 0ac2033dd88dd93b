#pragma once
// What the `world` and `robot` processes of a team share: the team file, the CAF
// configuration for crossing processes, and finding the world.

#include <caf/all.hpp>
#include <caf/io/all.hpp>
#include <optional>
#include <string>

#include "teamtree/task/scenario_spec.hpp"

namespace teamtree::cli {

struct team_options {
  std::string team_file;
  int robots = 0;             // > 0: that many identical robots (r01…) instead of the file's
  double speed = 0;           // > 0: overrides the file's clock speed
  double loss_timeout = 1.0;  // seconds without heartbeats before a robot counts as lost
  int threads = 2;
  std::string scheduler = "sharing";  // CAF scheduler policy for team processes (see README)
};

/// The team file, loaded and validated; throws task::task_error.
task::scenario_spec load_team(const team_options& o);

/// CAF for a team across processes: the middleman, every message type, heartbeats on both
/// sides (a hung peer with its connection open is dropped after loss_timeout).
void configure_for_team(caf::actor_system_config& cfg, const team_options& o);

/// Connects to the world actor, retrying until `deadline_s`; nothing if it cannot be reached.
std::optional<caf::actor> connect_world(caf::scoped_actor& self, const task::scenario_spec& team, double deadline_s);

}  // namespace teamtree::cli
