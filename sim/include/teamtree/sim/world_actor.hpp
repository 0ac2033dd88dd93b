#pragma once
// The simulated world: predicates that behaviors read and write, and scheduled world events.
// Every change goes to every subscribed robot (on change only).

#include <caf/all.hpp>
#include <map>
#include <string>
#include <vector>

#include "teamtree/actors/messages.hpp"
#include "teamtree/actors/run_env.hpp"
#include "teamtree/behaviors/reports.hpp"
#include "teamtree/task/scenario_spec.hpp"

namespace teamtree::sim {

/// Asked of the world by robots in other processes: its team's name and world time 0, in ns
/// since the system epoch.
using epoch_atom = caf::atom_constant<caf::atom("tt_epoch")>;

/// The world's interface: the robots' (actors::world_api), its epoch for robots in other
/// processes, and the timers of its scheduled events. Published across processes, the
/// interface is checked by the robot that connects (a process of another kind on the world's
/// port is not the world).
using world_actor_type =
    actors::world_api::extend<caf::replies_to<epoch_atom>::with<std::string, std::int64_t>,
                              caf::reacts_to<actors::timer_msg>>;

/// Spawns the world: `send_state_on_subscribe` across processes (a subscriber gets the whole
/// world, then world_synced_atom, on every subscription), where `team` names whose world it is.
world_actor_type spawn_world(caf::actor_system& sys, actors::run_env* env,
                             std::map<std::string, bool> predicates,
                             std::map<std::string, task::value> values, std::vector<task::world_event> events,
                             bool send_state_on_subscribe = false, std::string team = {});

/// A controller's world write (docs/controller-protocol.md: value, set) to the world.
void write_world(const actors::world_api& world, const behaviors::report& r);

}  // namespace teamtree::sim
