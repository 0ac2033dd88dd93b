#pragma once
// The world as a robot process sees it: a local actor with the world's interface for robots
// (actors::world_api) that forwards writes and subscriptions to the world process and finds it
// again when the connection is lost (the world restarted, or this robot was stopped past the
// loss timeout): it reconnects, subscribes the robot again (the world answers with its whole
// state) and sends the writes that waited. With TLS, a process on the world's port is the world
// only if it holds the world's certificate.

#include <caf/all.hpp>
#include <cstdint>
#include <string>

#include "teamtree/actors/messages.hpp"
#include "teamtree/sim/world_actor.hpp"

namespace teamtree::net {

/// A proxy for `world` (connected already), of team `team` at host:port.
actors::world_api spawn_world_proxy(caf::actor_system& sys, std::string team, std::string host,
                                    std::uint16_t port, sim::world_actor_type world);

}  // namespace teamtree::net
