#pragma once
// The link of one robot process to its teammates: published on the robot's port, it connects
// to every other robot (retrying with backoff, in any start order), runs the handshake, hands
// the accepted teammates' node directories to the robot actor, and watches them: a teammate
// whose process dies or hangs past the loss timeout (CAF's down message; heartbeats between
// processes) is reported lost, and is linked again when it comes back.

#include <caf/all.hpp>
#include <map>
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
  std::vector<caf::actor> nodes;         // its node directory
  caf::actor driver;                     // told linked_msg, lost_msg, refused_msg
};

struct link_state {
  static inline const char* name = "teamtree.link";
  link_config cfg;
  struct peer {
    caf::actor link;
    caf::actor robot_actor;         // its robot and node directory, from its hello
    std::vector<caf::actor> nodes;
    bool alive = false;
    bool left = false;  // said bye: its task was done; not knocked on again
    bool connecting = false;
    int backoff_ms = 50;
  };
  std::map<std::int32_t, peer> peers;
};

caf::behavior link_actor(caf::stateful_actor<link_state>* self, link_config cfg);

}  // namespace teamtree::net
