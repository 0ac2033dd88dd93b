#pragma once
// How the processes of a team reach each other, the same calls with TLS (enable_tls) or plain
// TCP (--insecure): publishing an actor, the middleman that connects, closing a port without
// waiting on a busy network thread, and checking that the peer process behind a node proved,
// in its TLS handshake, to be whom it claims.

#include <caf/all.hpp>
#include <caf/io/all.hpp>
#include <caf/io/middleman_actor.hpp>
#include <caf/openssl/all.hpp>
#include <chrono>
#include <functional>
#include <optional>
#include <set>
#include <string>

#include "teamtree/actors/deadlines.hpp"
#include "teamtree/net/certs.hpp"

namespace teamtree::net {

/// Whether this actor system speaks TLS.
bool uses_tls(const caf::actor_system& sys);

/// The middleman actor to ask for connections (connect_atom): caf_openssl's with TLS.
caf::io::middleman_actor connector(caf::actor_system& sys);

/// Publishes `a` on host:port (reusing the port), over TLS when it is on; a typed actor with
/// its interface, which whoever connects can check (interface_mismatch).
template <class Handle>
caf::expected<std::uint16_t> publish(const Handle& a, std::uint16_t port, const std::string& host) {
  if (uses_tls(a.home_system())) return caf::openssl::publish(a, port, host.c_str(), true);
  return a.home_system().middleman().publish(a, port, host.c_str(), true);
}

/// An actor published on a port, as the middleman found it: its handle (null when nothing is
/// published there) and the interface it was published with (empty: dynamically typed).
struct remote_actor {
  caf::strong_actor_ptr handle;
  std::set<std::string> interface;
};

/// "" when `r` was published with the interface of `Handle`, else why it is not one.
template <class Handle>
std::string interface_mismatch(caf::actor_system& sys, const remote_actor& r) {
  if (sys.assignable<Handle>(r.interface)) return {};
  return r.interface.empty()
             ? "it is an actor without a typed interface"
             : "its interface is another (" + std::to_string(r.interface.size()) + " message types)";
}

/// One attempt to reach the actor published on host:port, within actors::connect_deadline
/// (never remote_actor(), which has no timeout): the actor (null when none is published there)
/// or the error (caf::sec::disconnect_during_handshake: something answered, then closed —
/// a TLS refusal, say). Event-based: `done` is called with it; blocking: returned.
template <class Self>
void connect_to(Self* self, const std::string& host, std::uint16_t port,
                std::function<void(caf::expected<remote_actor>)> done) {
  self->request(connector(self->system()), actors::connect_deadline, caf::connect_atom::value, host, port)
      .then(
          [=](const caf::node_id&, caf::strong_actor_ptr& ptr, std::set<std::string>& ifs) {
            done(remote_actor{std::move(ptr), std::move(ifs)});
          },
          [=](caf::error& e) { done(std::move(e)); });
}
caf::expected<remote_actor> connect_to(caf::scoped_actor& self, const std::string& host, std::uint16_t port);

/// Closes the port of actor `a`, waiting at most `timeout` for CAF's network thread.
void unpublish(caf::scoped_actor& self, const caf::actor_addr& a, std::uint16_t port,
               std::chrono::milliseconds timeout = std::chrono::milliseconds(1000));

/// Whether the connection addr:port proved to be of `want` in its TLS handshake: "" or why not.
std::string peer_verdict(const std::string& addr, std::uint16_t port, const cert_identity& want);

/// Whether the process of `node` proved to be `want` in the TLS handshake of its connection:
/// `done` gets "" when it did (or without TLS), or why not.
template <class Self>
void check_peer(Self* self, const caf::node_id& node, const cert_identity& want,
                std::function<void(const std::string&)> done) {
  if (!uses_tls(self->system())) return done({});
  self->request(self->system().middleman().actor_handle(), actors::connect_deadline, caf::get_atom::value,
                node)
      .then([=](const caf::node_id&, const std::string& addr,
                std::uint16_t port) { done(peer_verdict(addr, port, want)); },
            [=](caf::error& e) {
              done("the middleman did not say where it is (" + self->system().render(e) + ")");
            });
}
/// The same from a blocking actor.
std::string check_peer(caf::scoped_actor& self, const caf::node_id& node, const cert_identity& want);

/// Why the last TLS handshake of a connection to `port` failed, if the last one did.
std::optional<std::string> tls_refusal(std::uint16_t port);

}  // namespace teamtree::net
