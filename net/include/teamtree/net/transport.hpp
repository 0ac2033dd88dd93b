#pragma once
// How the processes of a team reach each other, the same calls with TLS (enable_tls) or plain
// TCP (--insecure): publishing an actor, the middleman that connects, closing a port without
// waiting on a busy network thread, and checking that the peer process behind a node proved,
// in its TLS handshake, to be whom it claims.

#include <caf/all.hpp>
#include <caf/io/middleman_actor.hpp>
#include <chrono>
#include <functional>
#include <optional>
#include <string>

#include "teamtree/net/certs.hpp"

namespace teamtree::net {

/// Whether this actor system speaks TLS.
bool uses_tls(const caf::actor_system& sys);

/// The middleman actor to ask for connections (connect_atom): caf_openssl's with TLS.
caf::io::middleman_actor connector(caf::actor_system& sys);

/// Publishes `a` on host:port (reusing the port), over TLS when it is on.
caf::expected<std::uint16_t> publish(const caf::actor& a, std::uint16_t port, const std::string& host);

/// Closes the port of `a`, waiting at most `timeout` for CAF's network thread.
void unpublish(caf::scoped_actor& self, const caf::actor& a, std::uint16_t port,
               std::chrono::milliseconds timeout = std::chrono::milliseconds(1000));

/// Whether the process of `node` proved to be `want` in the TLS handshake of its connection:
/// `done` gets "" when it did (or without TLS), or why not.
void check_peer(caf::event_based_actor* self, const caf::node_id& node, const cert_identity& want,
                std::function<void(const std::string&)> done);
/// The same from a blocking actor.
std::string check_peer(caf::scoped_actor& self, const caf::node_id& node, const cert_identity& want);

/// Why the last TLS handshake of a connection to `port` failed, if the last one did.
std::optional<std::string> tls_refusal(std::uint16_t port);

}  // namespace teamtree::net
