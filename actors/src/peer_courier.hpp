#pragma once
// A robot's courier: in a team across processes the one actor of this robot that teammates'
// nodes send their peer messages to; it hands each to the node it names. A link carries one
// actor handle instead of a whole node directory: CAF makes a proxy for every remote handle a
// process receives (and tells its owner), so a team of R processes with N nodes each used to
// make R²·N proxies while linking, and as many messages.

#include <caf/all.hpp>

#include "node_context.hpp"

namespace teamtree::actors {

/// Spawns the courier of the robot whose nodes `ctx` names, linked to `robot`.
caf::actor spawn_peer_courier(caf::event_based_actor* robot, node_context_ptr ctx);

}  // namespace teamtree::actors
