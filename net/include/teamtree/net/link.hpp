#pragma once
// The link of one robot process to its teammates: published on the robot's port, it connects
// to every other robot (retrying with backoff, in any start order), runs the handshake, hands
// the accepted teammates' node directories to the robot actor, and watches them: a teammate
// whose process dies or hangs past the loss timeout (CAF's down message; heartbeats between
// processes) is reported lost, and is linked again when it comes back.

#include <caf/all.hpp>
#include <deque>
#include <map>
#include <random>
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
    bool confirmed = false;  // it accepted us too: told to the driver as linked
    bool left = false;  // said bye: its task was done; not knocked on again
    bool connecting = false;
    int attempt = 0;     // which connect() the callbacks in flight belong to
    caf::actor dialed;   // its link while our hello is on the way (monitored)
    bool holds_slot = false;  // one of the dials in flight
    int backoff_ms = 50;
  };
  std::map<std::int32_t, peer> peers;
  std::minstd_rand jitter;  // spreads retries, so that two robots dialing each other do not keep crossing
  int dials_in_flight = 0;  // at most max_dials: a TLS handshake costs milliseconds of CPU
  std::deque<std::int32_t> dial_queue;
};

caf::behavior link_actor(caf::stateful_actor<link_state>* self, link_config cfg);

}  // namespace teamtree::net
