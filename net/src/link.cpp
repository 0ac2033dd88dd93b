#include "teamtree/net/link.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <caf/io/all.hpp>
#include <cstdlib>
#include <deque>
#include <map>
#include <random>

#include "teamtree/actors/deadlines.hpp"
#include "teamtree/actors/drop_unexpected.hpp"
#include "teamtree/actors/messages.hpp"
#include "teamtree/actors/run_env.hpp"
#include "teamtree/net/transport.hpp"

namespace teamtree::net {

namespace {

using retry_atom = caf::atom_constant<caf::atom("tt_retry")>;
// The link with its own retries of a dial.
/// A lower rank that has not dialed us is dialed once (dials()).
using fallback_atom = caf::atom_constant<caf::atom("tt_fallbk")>;
using link_self_type = link_actor_type::extend<caf::reacts_to<retry_atom, std::int32_t>,
                                               caf::reacts_to<fallback_atom, std::int32_t>>;

struct link_state {
  static inline const char* name = "teamtree.link";
  link_config cfg;
  struct peer {
    caf::actor link;
    caf::actor robot_actor;  // its robot and courier, from its hello
    caf::actor courier;
    bool alive = false;
    bool confirmed = false;  // it accepted us too: told to the driver as linked
    bool working = false;    // its hello said it had met its team: it sends us its whole state
    bool left = false;       // said bye: its task was done; not knocked on again
    bool connecting = false;
    int attempt = 0;          // which connect() the callbacks in flight belong to
    caf::actor dialed;        // its link while our hello is on the way (monitored)
    bool holds_slot = false;  // one of the dials in flight
    std::chrono::milliseconds backoff = actors::link_retry_min;
  };
  std::map<std::int32_t, peer> peers;
  std::minstd_rand jitter;  // spreads retries, so that a team's dials do not come in waves
  int dials_in_flight = 0;  // at most max_dials: a TLS handshake costs milliseconds of CPU
  bool was_frozen = false;  // our hellos ask for the whole state (hello_msg::wants_state)
  bool linked_all = false;  // we have linked with every teammate once: each hears it (team_ready_msg)
  std::deque<std::int32_t> dial_queue;
};

using link_ptr = link_self_type::stateful_pointer<link_state>;

// A teammate's link: hello handles travel dynamically typed, the link speaks link_api.
link_api as_link(const caf::actor& a) {
  return caf::actor_cast<link_api>(a);
}

// To our robot and our driver (dynamically typed; neither looks at the sender): anonymous,
// as a typed actor must (run_env::tell).
template <class... Ts>
void tell(link_ptr self, const caf::actor& to, Ts&&... xs) {
  actors::run_env::tell(self, to, std::forward<Ts>(xs)...);
}

// Dials at once. Each is a TLS handshake that costs a few milliseconds of CPU on both sides; a
// whole team dialing everyone at once on two cores takes longer than CAF gives a dial (the
// loss timeout), and the retries make it worse.
constexpr int max_dials = 2;

// Whether robot `me` dials teammate `other`: the lower rank of each pair. When both dialed,
// CAF 0.17 closed one of the two connections as redundant, and the side that closed reused the
// socket's number for its next connection before the other side had dropped its route for it;
// until then, messages on the new connection were taken for the old teammate's (a hello reply
// delivered to another robot's link, hellos whose sender was another process;
// docs/design-notes.md, "Scale and speed"). The higher rank dials only once, late, a lower rank
// that has not dialed it (it may not know us: another team file), so that a refusal reaches it.
bool dials(std::int32_t me, std::int32_t other) {
  return me < other;
}

void connect(link_ptr self, std::int32_t robot, bool fallback = false);

// The dial for `robot` is over (answered, failed or overtaken): the next waiting one goes.
void release_slot(link_ptr self, std::int32_t robot) {
  auto& st = self->state;
  auto& p = st.peers[robot];
  if (!p.holds_slot) return;
  p.holds_slot = false;
  --st.dials_in_flight;
  while (st.dials_in_flight < max_dials && !st.dial_queue.empty()) {
    auto next = st.dial_queue.front();
    st.dial_queue.pop_front();
    connect(self, next);
  }
}

hello_msg my_hello(link_ptr self) {
  const auto& c = self->state.cfg;
  return hello_msg{protocol_version,
                   c.team,
                   c.robots[static_cast<size_t>(c.me)].id,
                   c.me,
                   c.fingerprint,
                   caf::actor_cast<caf::actor>(self),
                   c.robot,
                   c.courier,
                   self->state.was_frozen,
                   self->state.linked_all};
}

// Tells teammate p that we have linked with the whole team (once we have): also one that links
// later (it came back, or joins late).
void say_ready(link_ptr self, const link_state::peer& p) {
  if (self->state.linked_all && p.link) self->send(as_link(p.link), team_ready_msg{self->state.cfg.me});
}

// A teammate passed the handshake: its node actors and ours now talk directly. `confirmed`: it
// accepted us too (its nodes are telling ours their state), so the driver may count it linked.
void accept(link_ptr self, const hello_msg& h, bool confirmed) {
  auto& p = self->state.peers[h.robot];
  auto confirm = [&] {
    if (!confirmed || p.confirmed) return;
    p.confirmed = true;
    tell(self, self->state.cfg.driver, linked_msg{h.robot, p.working});
    say_ready(self, p);
  };
  if (p.alive && p.link == h.link) return confirm();
  // Linked before (it comes back, or we do after a freeze), or it asks: both sides may hold a
  // stale view, so every node tells all. So does a working robot to one still meeting its team
  // (a restart, a late joiner), which waits for it. Else only what is not INACTIVE is news.
  const bool full = p.link || h.wants_state || (self->state.linked_all && !h.working);
  if (p.dialed && p.dialed != h.link) self->demonitor(p.dialed);
  if (p.dialed != h.link) self->monitor(h.link);
  p.dialed = nullptr;
  p.link = h.link;
  p.robot_actor = h.robot_actor;
  p.courier = h.courier;
  p.alive = true;
  p.left = false;
  p.connecting = false;
  ++p.attempt;  // whatever is still in flight for this robot is moot
  release_slot(self, h.robot);
  p.backoff = actors::link_retry_min;
  p.confirmed = false;
  p.working = h.working;
  tell(self, self->state.cfg.robot, actors::team_link_msg{h.robot, h.robot_actor, h.courier, full});
  confirm();
}

void retry_later(link_ptr self, std::int32_t robot, const std::string& why = "") {
  auto& p = self->state.peers[robot];
  p.connecting = false;
  ++p.attempt;
  release_slot(self, robot);
  if (p.dialed) self->demonitor(p.dialed);
  p.dialed = nullptr;
  if (p.left || !dials(self->state.cfg.me, robot)) return;  // it dials us again
  // ±25 %: a team's retries spread.
  auto b = static_cast<int>(p.backoff.count());
  int ms = std::uniform_int_distribution<int>(b * 3 / 4, b * 5 / 4)(self->state.jitter);
  spdlog::debug("link: robot #{} not linked ({}), next try in {} ms", robot, why, ms);
  self->delayed_send(self, std::chrono::milliseconds(ms), retry_atom::value, robot);
  p.backoff = std::min(p.backoff * 2, std::chrono::milliseconds(actors::link_retry_max));
}

// Why the actors a hello names are not all of the process that sent it, or "".
std::string foreign_actors(const hello_msg& h, const caf::node_id& sender) {
  bool mine = h.link && h.link.node() == sender && h.robot_actor && h.robot_actor.node() == sender;
  mine = mine && h.courier && h.courier.node() == sender;
  return mine ? "" : "robot '" + h.robot_id + "' names actors of another process than its own in its hello";
}

// We refuse `h`: our driver logs it, the other side is told why. `mismatch`: its task, team or
// protocol is not ours, so we cannot team up either (refusal_kind::mismatch: a higher rank,
// which never dials, learns it so); else it is a stranger.
hello_reply refuse(link_ptr self, const hello_msg& h, const std::string& why, bool mismatch = false) {
  tell(self, self->state.cfg.driver,
       refused_msg{"refused a process claiming to be '" + h.robot_id + "': " + why,
                   mismatch ? refusal_kind::mismatch : refusal_kind::stranger});
  return hello_reply{false, why, my_hello(self), h.robot};
}

void connect(link_ptr self, std::int32_t robot, bool fallback) {
  auto& p = self->state.peers[robot];
  if (p.alive || p.connecting || !(fallback || dials(self->state.cfg.me, robot))) return;
  auto& st = self->state;
  if (st.dials_in_flight >= max_dials) {
    if (std::find(st.dial_queue.begin(), st.dial_queue.end(), robot) == st.dial_queue.end())
      st.dial_queue.push_back(robot);
    return;
  }
  ++st.dials_in_flight;
  p.holds_slot = true;
  p.connecting = true;
  const int attempt = ++p.attempt;
  // A callback of an attempt given up or overtaken does nothing.
  auto current = [=] { return self->state.peers[robot].attempt == attempt; };
  const auto& c = self->state.cfg;
  const auto& spec = c.robots[static_cast<size_t>(robot)];
  connect_to(
      self, spec.host, static_cast<std::uint16_t>(c.ports[static_cast<size_t>(robot)]),
      [=](caf::expected<remote_actor> found) {
        if (!current()) return;
        if (!found) return retry_later(self, robot, "connect: " + self->system().render(found.error()));
        auto peer = caf::actor_cast<caf::actor>(found->handle);
        if (!peer) return retry_later(self, robot, "no actor on its port");
        auto not_link = interface_mismatch<link_api>(self->system(), *found);
        if (!not_link.empty()) {
          tell(self, self->state.cfg.driver,
               refused_msg{"refusing the process on the port of robot '" + spec.id + "': " + not_link,
                           refusal_kind::stranger});
          self->state.peers[robot].backoff = actors::link_retry_max;
          return retry_later(self, robot);
        }
        spdlog::debug("link: connected to robot #{}, hello sent", robot);
        // Watched while the hello is on the way: its connection may close under it.
        self->state.peers[robot].dialed = peer;
        self->monitor(peer);
        self->request(as_link(peer), actors::hello_deadline, my_hello(self))
            .then(
                [=](const hello_reply& r) {
                  if (!current()) {
                    // Our late dial crossed the teammate's: we accepted its hello meanwhile,
                    // which made this dial moot. Its acceptance of ours still confirms the
                    // link, and it waits for our hello_done as we wait for its.
                    auto& p = self->state.peers[robot];
                    if (r.accepted && p.alive && p.link == r.me.link && !p.confirmed) {
                      accept(self, r.me, true);
                      self->send(as_link(peer), hello_done_msg{self->state.cfg.me});
                    }
                    return;
                  }
                  self->state.peers[robot].connecting = false;
                  release_slot(self, robot);
                  if (!r.accepted) {
                    if (!refusal_about(r, self->state.cfg.me)) {
                      // Another robot's refusal, delivered here: our own hello is unanswered.
                      spdlog::warn(
                          "link: robot '{}' answered with a refusal of another robot's hello ({}): "
                          "trying again",
                          spec.id, r.reason);
                      return retry_later(self, robot, "a misdelivered refusal");
                    }
                    const auto& c1 = self->state.cfg;
                    bool mismatch = !check_hello(r.me, c1.team, c1.fingerprint, c1.robots, c1.me).empty();
                    tell(self, self->state.cfg.driver,
                         refused_msg{"refused by robot '" + spec.id + "': " + r.reason,
                                     mismatch ? refusal_kind::mismatch : refusal_kind::us});
                    return;
                  }
                  const auto& c2 = self->state.cfg;
                  auto why = check_hello(r.me, c2.team, c2.fingerprint, c2.robots, c2.me);
                  if (!why.empty()) {
                    tell(self, self->state.cfg.driver,
                         refused_msg{"refusing robot '" + spec.id + "': " + why, refusal_kind::mismatch});
                    return;
                  }
                  // Whoever listens on robot's port must be robot, speaking from its own
                  // process, with robot's certificate: else it is not our teammate (yet).
                  why = r.me.robot != robot
                            ? "robot '" + r.me.robot_id + "' answered on the port of robot '" + spec.id + "'"
                            : foreign_actors(r.me, peer.node());
                  auto impostor = [=](const std::string& w) {
                    tell(self, self->state.cfg.driver,
                         refused_msg{"refusing the process on the port of robot '" + spec.id + "': " + w,
                                     refusal_kind::stranger});
                    self->state.peers[robot].backoff = actors::link_retry_max;
                    retry_later(self, robot);
                  };
                  if (!why.empty()) return impostor(why);
                  self->state.peers[robot].connecting = true;  // until the check is done
                  check_peer(self, peer.node(), cert_identity::robot(c2.team, spec.id),
                             [=](const std::string& w) {
                               if (!current()) return;
                               self->state.peers[robot].connecting = false;
                               if (!w.empty()) return impostor("robot '" + spec.id + "': " + w);
                               accept(self, r.me, true);
                               self->send(as_link(peer), hello_done_msg{self->state.cfg.me});
                             });
                },
                [=](caf::error& e) {
                  if (current()) retry_later(self, robot, "hello: " + self->system().render(e));
                });
      });
}

link_self_type::behavior_type link_actor(link_ptr self, link_config cfg) {
  self->state.cfg = std::move(cfg);
  actors::drop_unexpected(self, "link");
  const auto me = self->state.cfg.me;
  self->state.jitter.seed(static_cast<unsigned>(me) * 7919u +
                          static_cast<unsigned>(std::chrono::steady_clock::now().time_since_epoch().count()));
  // Each pair is linked by one connection, which the lower rank dials (dials()). The dials are
  // spread, link_rank_stagger apart by distance in rank, so that no process has a whole team's
  // TLS handshakes at once (each costs milliseconds of CPU; CAF drops a connection that has
  // not finished its handshakes within the loss timeout).
  const auto fallback = std::max<caf::timespan>(
      std::chrono::seconds(1), std::chrono::duration_cast<caf::timespan>(
                                   std::chrono::duration<double>(self->state.cfg.join_timeout_s / 2)));
  for (size_t r = 0; r < self->state.cfg.robots.size(); ++r) {
    auto rank = static_cast<std::int32_t>(r);
    if (rank == me) continue;
    if (!dials(me, rank)) {
      self->delayed_send(self, fallback, fallback_atom::value, rank);
      continue;
    }
    auto gap = actors::link_rank_stagger * (rank - me - 1);
    if (gap.count() == 0)
      connect(self, rank);
    else
      self->delayed_send(self, gap, retry_atom::value, rank);
  }
  self->set_down_handler([=](caf::down_msg& dm) {
    for (auto& [r, p] : self->state.peers) {
      if (!p.alive && p.dialed && p.dialed.address() == dm.source) {
        retry_later(self, r, "its connection closed during the hello");
        continue;
      }
      if (!p.alive || p.link.address() != dm.source) continue;
      p.alive = false;
      p.confirmed = false;
      bool finished = !dm.reason;  // a normal exit: its task was done
      std::string why = finished ? "it finished" : self->system().render(dm.reason);
      tell(self, self->state.cfg.robot, actors::peer_lost_msg{r, finished});
      if (!finished) tell(self, self->state.cfg.driver, lost_msg{r, why});
      // It may come back (SIGCONT, a restart with the same id): keep knocking (a lower rank
      // knocks on us: retry_later does nothing).
      self->state.peers[r].backoff = actors::link_retry_rejoin;
      retry_later(self, r);
    }
  });
  return {
      [=](const hello_msg& h) {
        // The sender first: the promise takes it over.
        auto sender = self->current_sender();
        caf::node_id from = sender ? sender->node() : caf::node_id{};
        auto rp = self->make_response_promise<hello_reply>();
        const auto& c = self->state.cfg;
        auto why = check_hello(h, c.team, c.fingerprint, c.robots, c.me);
        if (!why.empty()) return rp.deliver(refuse(self, h, why, true));
        auto duplicate = [=] {
          auto it = self->state.peers.find(h.robot);
          return it != self->state.peers.end() && it->second.alive && it->second.link != h.link
                     ? "duplicate robot id '" + h.robot_id + "': a live process already is '" + h.robot_id +
                           "'"
                     : std::string();
        };
        why = duplicate();
        if (why.empty()) why = foreign_actors(h, from);
        // Logged here, and the other side is told: both say which robot and why.
        if (!why.empty()) return rp.deliver(refuse(self, h, why));
        // With TLS: the certificate on the connection it speaks from must be robot h.robot_id's.
        spdlog::debug("link: hello from robot '{}'", h.robot_id);
        check_peer(self, from, cert_identity::robot(c.team, h.robot_id), [=](const std::string& w) mutable {
          spdlog::debug("link: hello from robot '{}': certificate {}", h.robot_id, w.empty() ? "ok" : w);
          auto again = w.empty() ? duplicate() : "robot '" + h.robot_id + "': " + w;
          if (!again.empty()) {
            rp.deliver(refuse(self, h, again));
            return;
          }
          accept(self, h, false);  // linked for the driver once it says hello_done
          rp.deliver(hello_reply{true, {}, my_hello(self)});
        });
        return rp;
      },
      [=](const hello_done_msg& m) {
        auto it = self->state.peers.find(m.robot);
        auto sender = self->current_sender();
        if (it == self->state.peers.end() || !it->second.alive || !sender ||
            sender->address() != it->second.link.address())
          return;
        auto& p = it->second;
        if (p.confirmed) return;
        p.confirmed = true;
        tell(self, self->state.cfg.driver, linked_msg{m.robot, p.working});
        say_ready(self, p);
      },
      [=](linked_all_atom) {
        if (self->state.linked_all) return;
        self->state.linked_all = true;
        for (auto& [r, p] : self->state.peers)
          if (p.alive && p.confirmed) say_ready(self, p);
      },
      [=](const team_ready_msg& m) {
        auto it = self->state.peers.find(m.robot);
        auto sender = self->current_sender();
        if (it == self->state.peers.end() || !it->second.alive || !sender ||
            sender->address() != it->second.link.address())
          return;  // not from that teammate's link
        tell(self, self->state.cfg.driver, team_ready_msg{m.robot});
      },
      [=](retry_atom, std::int32_t robot) { connect(self, robot); },
      [=](fallback_atom, std::int32_t robot) { connect(self, robot, true); },
      [=](leave_atom) {
        // Every teammate we ever linked, also those that left before us: they may still be
        // finishing and would take our exit for a loss.
        for (auto& [r, p] : self->state.peers)
          if (p.link) self->send(as_link(p.link), bye_msg{self->state.cfg.me});
      },
      [=](resync_atom) {
        self->state.was_frozen = true;
        // After our freeze: every teammate whose connection survived exchanges its state with
        // us again (the others link anew, which does the same).
        for (auto& [r, p] : self->state.peers) {
          if (!p.alive) continue;
          self->send(as_link(p.link), resync_msg{self->state.cfg.me});
          tell(self, self->state.cfg.robot, actors::team_link_msg{r, p.robot_actor, p.courier, true});
        }
      },
      [=](const resync_msg& m) {
        auto it = self->state.peers.find(m.robot);
        if (it == self->state.peers.end() || !it->second.alive) return;  // it will link anew
        tell(self, self->state.cfg.robot,
             actors::team_link_msg{m.robot, it->second.robot_actor, it->second.courier, true});
      },
      [=](const bye_msg& m) {
        auto it = self->state.peers.find(m.robot);
        if (it == self->state.peers.end() || !it->second.alive) return;
        it->second.alive = false;
        it->second.confirmed = false;
        it->second.left = true;
        self->demonitor(it->second.link);
        tell(self, self->state.cfg.robot, actors::peer_lost_msg{m.robot, true});
      },
  };
}

}  // namespace

link_actor_type spawn_link(caf::actor_system& sys, link_config cfg) {
  return sys.spawn(link_actor, std::move(cfg));
}

}  // namespace teamtree::net
