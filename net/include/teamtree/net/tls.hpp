#pragma once
// TLS between the processes of a team (caf_openssl, mutual certificates of the team's own CA).
// The files a process uses are checked before CAF sees them (on a file it cannot use, CAF
// throws from inside its network thread and the process aborts); its certificate and key are
// pinned in memory (CAF reads them again for every connection: a file removed or replaced
// while the process runs would abort it at the next connection) and given to caf_openssl; the
// CA goes to the guard on every TLS connection, which verifies peers against it
// (net/src/tls_guard.hpp, docs/design-notes.md "Authenticated teams").

#include <caf/actor_system_config.hpp>
#include <filesystem>
#include <string>

#include "teamtree/net/certs.hpp"

namespace teamtree::net {

struct tls_settings {
  std::filesystem::path dir;         // the team's certificate directory
  cert_identity me;                  // whom this process is
  double handshake_timeout_s = 1.0;  // a TLS handshake not complete by then is shut down
  std::size_t max_pending = 32;      // TLS handshakes at once; past it, new connections are shut down
};

/// Checks the files of `s.me` in `s.dir`, pins them, loads caf_openssl into `cfg` and installs
/// the guard. Returns what is wrong (naming the file), or "" when TLS is on.
std::string enable_tls(caf::actor_system_config& cfg, const tls_settings& s);

}  // namespace teamtree::net
