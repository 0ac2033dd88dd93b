#include "peer_courier.hpp"

#include <spdlog/spdlog.h>

#include "teamtree/actors/drop_unexpected.hpp"

namespace teamtree::actors {

namespace {

caf::behavior peer_courier(caf::event_based_actor* self, node_context_ptr ctx) {
  drop_unexpected(self, "courier");
  return {
      [self, ctx](const peer_msg& m) {
        // Not counted in flight: it came from another process, as it would have straight to
        // the node (whose handler checks the rest: robot, status, numbers).
        if (m.node < 0 || static_cast<size_t>(m.node) >= ctx->nodes.size()) {
          spdlog::warn("robot {}: dropped a peer message for node #{} from robot #{}: this tree has {} nodes",
                       ctx->robot_id, m.node, m.robot, ctx->nodes.size());
          return;
        }
        self->send(ctx->nodes[static_cast<size_t>(m.node)], m);
      },
      [self, ctx](const peer_ack_msg& m) {
        // Answers go to a leaf (a claim) or an OR (a choice).
        if (m.node < 0 || static_cast<size_t>(m.node) >= ctx->nodes.size() ||
            !(ctx->tree->at(m.node).is_leaf() || ctx->tree->at(m.node).kind == task::node_kind::or_node)) {
          spdlog::warn(
              "robot {}: dropped an answer to a claim on node #{} from robot #{}: no such leaf or OR",
              ctx->robot_id, m.node, m.robot);
          return;
        }
        self->send(ctx->nodes[static_cast<size_t>(m.node)], m);
      },
  };
}

}  // namespace

caf::actor spawn_peer_courier(caf::event_based_actor* robot, node_context_ptr ctx) {
  return robot->spawn<caf::linked>(peer_courier, std::move(ctx));
}

}  // namespace teamtree::actors
