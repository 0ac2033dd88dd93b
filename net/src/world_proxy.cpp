#include "teamtree/net/world_proxy.hpp"

#include <caf/io/all.hpp>
#include <spdlog/spdlog.h>

#include "teamtree/actors/messages.hpp"
#include "teamtree/net/transport.hpp"

namespace teamtree::net {

namespace {

using reconnect_atom = caf::atom_constant<caf::atom("tt_recon")>;
using proxy_ptr = caf::stateful_actor<world_proxy_state>*;

void reconnect(proxy_ptr self) {
  auto& st = self->state;
  if (st.connecting) return;
  st.connecting = true;
  self->request(connector(self->system()), std::chrono::seconds(2), caf::connect_atom::value, st.host, st.port)
      .then(
          [=](const caf::node_id&, caf::strong_actor_ptr& ptr, const std::set<std::string>&) {
            auto world = caf::actor_cast<caf::actor>(ptr);
            if (!world) {
              self->state.connecting = false;
              self->delayed_send(self, std::chrono::milliseconds(200), reconnect_atom::value);
              return;
            }
            // The process on the world's port must hold the world's certificate (with TLS).
            check_peer(self, world.node(), cert_identity::world(self->state.team), [=](const std::string& why) {
              auto& s = self->state;
              s.connecting = false;
              if (!why.empty()) {
                spdlog::warn("world proxy: the process at {}:{} is not the world: {}", s.host, s.port, why);
                self->delayed_send(self, std::chrono::milliseconds(1000), reconnect_atom::value);
                return;
              }
              s.world = world;
              self->monitor(s.world);
              if (s.subscriber) self->send(s.world, actors::world_subscribe_msg{s.subscriber});
              while (!s.waiting.empty()) {
                self->send(s.world, std::move(s.waiting.front()));
                s.waiting.pop_front();
              }
            });
          },
          [=](caf::error&) {
            self->state.connecting = false;
            self->delayed_send(self, std::chrono::milliseconds(200), reconnect_atom::value);
          });
}

void forward(proxy_ptr self, caf::message m) {
  auto& st = self->state;
  if (st.world) self->send(st.world, std::move(m));
  else st.waiting.push_back(std::move(m));
}

}  // namespace

caf::behavior world_proxy(caf::stateful_actor<world_proxy_state>* self, std::string team, std::string host,
                          std::uint16_t port, caf::actor world) {
  self->state.team = std::move(team);
  self->state.host = std::move(host);
  self->state.port = port;
  self->state.world = std::move(world);
  if (self->state.world) self->monitor(self->state.world);
  self->set_down_handler([=](caf::down_msg& dm) {
    if (dm.source != self->state.world.address()) return;
    self->state.world = nullptr;
    reconnect(self);
  });
  return {
      [=](const actors::world_set_msg& m) { forward(self, caf::make_message(m)); },
      [=](const actors::world_subscribe_msg& m) {
        self->state.subscriber = m.subscriber;
        forward(self, caf::make_message(m));
      },
      [=](reconnect_atom) { reconnect(self); },
  };
}

}  // namespace teamtree::net
