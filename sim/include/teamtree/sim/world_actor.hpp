#pragma once
// The simulated world: predicates that behaviors read and write, and scheduled world events.
// Every change goes to every subscribed robot (on change only).

#include <caf/all.hpp>
#include <map>
#include <string>
#include <vector>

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

caf::behavior world_actor(caf::stateful_actor<world_state>* self, actors::run_env* env,
                          std::map<std::string, bool> predicates, std::vector<task::world_event> events,
                          bool send_state_on_subscribe = false, std::string team = {});

}  // namespace teamtree::sim
