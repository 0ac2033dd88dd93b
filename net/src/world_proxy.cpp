#include "teamtree/net/world_proxy.hpp"

#include <spdlog/spdlog.h>

#include <deque>
#include <variant>

#include "teamtree/actors/deadlines.hpp"
#include "teamtree/net/transport.hpp"

namespace teamtree::net {

namespace {

using reconnect_atom = caf::atom_constant<caf::atom("tt_recon")>;
using proxy_type = actors::world_api::extend<caf::reacts_to<reconnect_atom>>;

struct proxy_state {
  static inline const char* name = "teamtree.world_proxy";
  std::string team;
  std::string host;
  std::uint16_t port = 0;
  sim::world_actor_type world;  // the remote world, when connected
  caf::actor subscriber;        // the local robot
  std::deque<std::variant<actors::world_set_msg, actors::world_value_msg>> waiting;  // writes, in order
  bool connecting = false;
};

using proxy_ptr = proxy_type::stateful_pointer<proxy_state>;

void reconnect(proxy_ptr self) {
  auto& st = self->state;
  if (st.connecting) return;
  st.connecting = true;
  auto retry = [=](auto after) {
    self->state.connecting = false;
    self->delayed_send(self, after, reconnect_atom::value);
  };
  connect_to(self, st.host, st.port, [=](caf::expected<remote_actor> found) {
    if (!found || !found->handle) return retry(actors::world_reconnect_retry);
    auto world = caf::actor_cast<sim::world_actor_type>(found->handle);
    // The process on the world's port must be a world, holding the world's certificate (with TLS).
    check_peer(self, world.node(), cert_identity::world(self->state.team), [=](const std::string& tls_why) {
      auto& s = self->state;
      auto why =
          tls_why.empty() ? interface_mismatch<sim::world_actor_type>(self->system(), *found) : tls_why;
      if (!why.empty()) {
        spdlog::warn("world proxy: the process at {}:{} is not the world: {}", s.host, s.port, why);
        return retry(actors::world_impostor_retry);
      }
      s.connecting = false;
      s.world = world;
      self->monitor(s.world);
      if (s.subscriber) self->send(s.world, actors::world_subscribe_msg{s.subscriber});
      for (auto& m : s.waiting) std::visit([&](auto& w) { self->send(s.world, std::move(w)); }, m);
      s.waiting.clear();
    });
  });
}

proxy_type::behavior_type world_proxy(proxy_ptr self, std::string team, std::string host, std::uint16_t port,
                                      sim::world_actor_type world) {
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
      [=](const actors::world_set_msg& m) {
        auto& st = self->state;
        if (st.world)
          self->send(st.world, m);
        else
          st.waiting.push_back(m);
      },
      [=](const actors::world_value_msg& m) {
        auto& st = self->state;
        if (st.world)
          self->send(st.world, m);
        else
          st.waiting.push_back(m);
      },
      [=](const actors::world_subscribe_msg& m) {
        // Also again (after a freeze): the world answers with its whole state each time.
        auto& st = self->state;
        st.subscriber = m.subscriber;
        if (st.world) self->send(st.world, m);  // else sent on reconnecting
      },
      [=](reconnect_atom) { reconnect(self); },
  };
}

}  // namespace

actors::world_api spawn_world_proxy(caf::actor_system& sys, std::string team, std::string host,
                                    std::uint16_t port, sim::world_actor_type world) {
  return sys.spawn(world_proxy, std::move(team), std::move(host), port, std::move(world));
}

}  // namespace teamtree::net
