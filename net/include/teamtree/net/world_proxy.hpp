#pragma once
// The world as a robot process sees it: a local actor that forwards writes and subscriptions
// to the world process and finds it again when the connection is lost (the world restarted,
// or this robot was stopped past the loss timeout): it reconnects, subscribes the robot again
// (the world answers with its whole state) and sends the writes that waited. With TLS, a
// process on the world's port is the world only if it holds the world's certificate.

#include <caf/all.hpp>
#include <deque>
#include <string>

namespace teamtree::net {

struct world_proxy_state {
  static inline const char* name = "teamtree.world_proxy";
  std::string team;
  std::string host;
  std::uint16_t port = 0;
  caf::actor world;       // the remote world, when connected
  caf::actor subscriber;  // the local robot
  std::deque<caf::message> waiting;
  bool connecting = false;
};

caf::behavior world_proxy(caf::stateful_actor<world_proxy_state>* self, std::string team, std::string host,
                          std::uint16_t port, caf::actor world);

}  // namespace teamtree::net
