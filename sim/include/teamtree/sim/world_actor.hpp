#pragma once
// The simulated world: predicates that behaviors read and write, and scheduled world events.
// Every change goes to every subscribed robot (on change only).

#include <caf/all.hpp>
#include <map>
#include <string>
#include <vector>

#include "teamtree/actors/messages.hpp"
#include "teamtree/actors/run_env.hpp"
#include "teamtree/task/scenario_spec.hpp"

namespace teamtree::sim {

struct world_state {
  static inline const char* name = "teamtree.world";
  actors::run_env* env = nullptr;
  std::map<std::string, bool> predicates;
  std::vector<task::world_event> events;  // scheduled by index (timer token)
  std::vector<caf::actor> subscribers;
  bool send_state = false;  // tell a new subscriber the whole world (robots that join late)
  std::string team;         // whose world it is (robots in other processes check it)
};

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

world_actor_type::behavior_type world_actor(world_actor_type::stateful_pointer<world_state> self, actors::run_env* env,
                                            std::map<std::string, bool> predicates,
                                            std::vector<task::world_event> events,
                                            bool send_state_on_subscribe = false, std::string team = {});

}  // namespace teamtree::sim
