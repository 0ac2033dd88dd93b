#pragma once
// Internal: the guard on every TLS connection of this process. caf_openssl 0.17.6 makes a new
// SSL_CTX for each connection, inside CAF, with no hook; OpenSSL calls back every function
// registered for new SSL_CTXs (CRYPTO_get_ex_new_index), and that is where the guard attaches:
//
// - the peer's certificate is verified against the team's CA (parsed once: CAF is given no CA
//   file, which it would read again for every connection), and must then be one of
//   ours for this team (robot or world); who it is, by the connection's address and port, for
//   the handshake to check the robot id a peer claims (authenticated_peer);
// - a handshake not complete within the timeout is shut down (a stalled one makes CAF's
//   network thread spin, see docs/design-notes.md), and past `max_pending` handshakes at once
//   new connections are shut down at once;
// - a connection dropped before its handshake completed is logged (spdlog warn), the first of
//   each kind from each address, the rest counted in a summary every 10 s;
// - OpenSSL's per-thread error queue is emptied after each failed handshake or fatal alert,
//   and a peer that closes without close_notify (every CAF peer) is a clean close: caf_openssl
//   never empties that queue, and an error left in it made CAF drop the next healthy
//   connection it read from.

#include <chrono>
#include <cstdint>
#include <optional>
#include <string>

#include "teamtree/net/certs.hpp"

namespace teamtree::net::detail {

struct guard_settings {
  std::string team;
  std::string ca_pem;  // the team's CA certificate: peers are verified against it alone
  std::chrono::milliseconds handshake_timeout{1000};
  std::size_t max_pending = 32;
};

/// Installs the guard for this process (once; a second call changes the settings). Must come
/// before the first SSL_CTX is made, i.e. before the actor system starts.
void install_tls_guard(const guard_settings& s);

/// Who the peer at addr:port proved to be in a completed TLS handshake, while the connection lasts.
std::optional<cert_identity> authenticated_peer(const std::string& addr, std::uint16_t port);

/// Why the last TLS handshake of a connection this process made to `port` failed, if the last
/// one did (cleared by one that succeeds).
std::optional<std::string> failed_connect(std::uint16_t port);

}  // namespace teamtree::net::detail
