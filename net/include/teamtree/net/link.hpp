#pragma once
// The link of one robot process to its teammates: published on the robot's port, it connects
// to every other robot (retrying with backoff, in any start order), runs the handshake, hands
// the accepted teammates' robot and courier handles to the robot actor, and watches them: a teammate
// whose process dies or hangs past the loss timeout (CAF's down message; heartbeats between
// processes) is reported lost, and is linked again when it comes back.

#include <caf/all.hpp>
#include <string>
#include <vector>

#include "teamtree/net/protocol.hpp"

namespace teamtree::net {

struct link_config {
  std::string team;
  std::string fingerprint;
  std::int32_t me = 0;
  std::vector<task::robot_spec> robots;  // the team file's robots, by rank
  std::vector<int> ports;                // by rank
  caf::actor robot;                      // the local robot actor
  caf::actor courier;                    // where teammates' nodes send to ours
  caf::actor driver;                     // told linked_msg, lost_msg, refused_msg, team_ready_msg
  double join_timeout_s = 3;             // a lower rank silent for half of it is dialed once
};

/// What a link says to a teammate's link (published on the robot's port, with this interface,
/// which a dialing link checks).
using link_api =
    caf::typed_actor<caf::replies_to<hello_msg>::with<hello_reply>, caf::reacts_to<hello_done_msg>,
                     caf::reacts_to<resync_msg>, caf::reacts_to<bye_msg>, caf::reacts_to<team_ready_msg>>;
/// The link as its process sees it: also told to say bye (leave_atom), after a freeze to
/// exchange the whole state with every teammate again (resync_atom), and that the process has
/// linked with every teammate (linked_all_atom).
using link_actor_type = link_api::extend<caf::reacts_to<leave_atom>, caf::reacts_to<resync_atom>,
                                         caf::reacts_to<linked_all_atom>>;

/// Spawns the link of one robot process; publish it on the robot's port.
link_actor_type spawn_link(caf::actor_system& sys, link_config cfg);

}  // namespace teamtree::net
