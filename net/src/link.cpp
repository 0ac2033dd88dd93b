#include "teamtree/net/link.hpp"

#include <caf/io/all.hpp>
#include <spdlog/spdlog.h>

#include "teamtree/actors/messages.hpp"

namespace teamtree::net {

namespace {

using retry_atom = caf::atom_constant<caf::atom("tt_retry")>;
using link_ptr = caf::stateful_actor<link_state>*;

hello_msg my_hello(link_ptr self) {
  const auto& c = self->state.cfg;
  return hello_msg{protocol_version, c.team, c.robots[static_cast<size_t>(c.me)].id, c.me, c.fingerprint,
                   caf::actor_cast<caf::actor>(self), c.robot, c.nodes};
}

// A teammate passed the handshake: its node actors and ours now talk directly.
void accept(link_ptr self, const hello_msg& h) {
  auto& p = self->state.peers[h.robot];
  if (p.alive && p.link == h.link) return;
  p.link = h.link;
  p.robot_actor = h.robot_actor;
  p.nodes = h.nodes;
  p.alive = true;
  p.left = false;
  p.backoff_ms = 50;
  self->monitor(h.link);
  self->send(self->state.cfg.robot, actors::team_link_msg{h.robot, h.robot_actor, h.nodes});
  self->send(self->state.cfg.driver, linked_msg{h.robot});
}

void retry_later(link_ptr self, std::int32_t robot) {
  auto& p = self->state.peers[robot];
  p.connecting = false;
  if (p.left) return;
  self->delayed_send(self, std::chrono::milliseconds(p.backoff_ms), retry_atom::value, robot);
  p.backoff_ms = std::min(p.backoff_ms * 2, 1000);
}

void connect(link_ptr self, std::int32_t robot) {
  auto& p = self->state.peers[robot];
  if (p.alive || p.connecting) return;
  p.connecting = true;
  const auto& c = self->state.cfg;
  const auto& spec = c.robots[static_cast<size_t>(robot)];
  auto mm = self->system().middleman().actor_handle();
  // Never remote_actor(): it has no timeout. Ask the middleman, with one.
  self->request(mm, std::chrono::seconds(2), caf::connect_atom::value, spec.host,
                static_cast<std::uint16_t>(c.ports[static_cast<size_t>(robot)]))
      .then(
          [=](const caf::node_id&, caf::strong_actor_ptr& ptr, const std::set<std::string>&) {
            auto peer = caf::actor_cast<caf::actor>(ptr);
            if (!peer) return retry_later(self, robot);
            self->request(peer, std::chrono::seconds(5), my_hello(self))
                .then(
                    [=](const hello_reply& r) {
                      self->state.peers[robot].connecting = false;
                      if (!r.accepted) {
                        self->send(self->state.cfg.driver, refused_msg{"refused by robot '" + spec.id + "': " + r.reason});
                        return;
                      }
                      const auto& c2 = self->state.cfg;
                      auto why = check_hello(r.me, c2.team, c2.fingerprint, c2.robots, c2.me);
                      if (!why.empty()) {
                        self->send(self->state.cfg.driver, refused_msg{"refusing robot '" + spec.id + "': " + why});
                        return;
                      }
                      accept(self, r.me);
                    },
                    [=](caf::error&) { retry_later(self, robot); });
          },
          [=](caf::error&) { retry_later(self, robot); });
}

}  // namespace

caf::behavior link_actor(caf::stateful_actor<link_state>* self, link_config cfg) {
  self->state.cfg = std::move(cfg);
  // Whatever else arrives from the network (another program, a garbled or unregistered type)
  // is logged and dropped; it changes nothing.
  self->set_default_handler([](caf::scheduled_actor* a, caf::message_view& x) -> caf::result<caf::message> {
    spdlog::warn("link: dropped an unexpected message {} from {}", to_string(x.content()),
                 a->current_sender() ? to_string(a->current_sender()->address()) : std::string("?"));
    return caf::sec::unexpected_message;
  });
  for (size_t r = 0; r < self->state.cfg.robots.size(); ++r)
    if (static_cast<std::int32_t>(r) != self->state.cfg.me) connect(self, static_cast<std::int32_t>(r));
  self->set_down_handler([=](caf::down_msg& dm) {
    for (auto& [r, p] : self->state.peers) {
      if (!p.alive || p.link.address() != dm.source) continue;
      p.alive = false;
      bool finished = !dm.reason;  // a normal exit: its task was done
      std::string why = finished ? "it finished" : self->system().render(dm.reason);
      self->send(self->state.cfg.robot, actors::peer_lost_msg{r, finished});
      if (!finished) self->send(self->state.cfg.driver, lost_msg{r, why});
      // It may come back (SIGCONT, a restart with the same id): keep knocking.
      self->state.peers[r].backoff_ms = 200;
      retry_later(self, r);
    }
  });
  return {
      [=](const hello_msg& h) -> hello_reply {
        const auto& c = self->state.cfg;
        auto why = check_hello(h, c.team, c.fingerprint, c.robots, c.me);
        auto it = self->state.peers.find(h.robot);
        if (why.empty() && it != self->state.peers.end() && it->second.alive && it->second.link != h.link)
          why = "duplicate robot id '" + h.robot_id + "': a live process already is '" + h.robot_id + "'";
        if (!why.empty()) {
          // Logged here, and the other side is told: both say which robot and why.
          self->send(c.driver, refused_msg{"refused a process claiming to be '" + h.robot_id + "': " + why, false});
          return hello_reply{false, why, my_hello(self)};
        }
        accept(self, h);
        return hello_reply{true, {}, my_hello(self)};
      },
      [=](retry_atom, std::int32_t robot) { connect(self, robot); },
      [=](leave_atom) {
        // Every teammate we ever linked, also those that left before us: they may still be
        // finishing and would take our exit for a loss.
        for (auto& [r, p] : self->state.peers)
          if (p.link) self->send(p.link, bye_msg{self->state.cfg.me});
      },
      [=](resync_atom) {
        // After our freeze: every teammate whose connection survived exchanges its state with
        // us again (the others link anew, which does the same).
        for (auto& [r, p] : self->state.peers) {
          if (!p.alive) continue;
          self->send(p.link, resync_msg{self->state.cfg.me});
          self->send(self->state.cfg.robot, actors::team_link_msg{r, p.robot_actor, p.nodes});
        }
      },
      [=](const resync_msg& m) {
        auto it = self->state.peers.find(m.robot);
        if (it == self->state.peers.end() || !it->second.alive) return;  // it will link anew
        self->send(self->state.cfg.robot, actors::team_link_msg{m.robot, it->second.robot_actor, it->second.nodes});
      },
      [=](const bye_msg& m) {
        auto it = self->state.peers.find(m.robot);
        if (it == self->state.peers.end() || !it->second.alive) return;
        it->second.alive = false;
        it->second.left = true;
        self->demonitor(it->second.link);
        self->send(self->state.cfg.robot, actors::peer_lost_msg{m.robot, true});
      },
  };
}

}  // namespace teamtree::net
