#include "teamtree/net/tls.hpp"

#include <fcntl.h>
#include <sys/mman.h>
#include <unistd.h>

#include <caf/io/middleman.hpp>
#include <caf/openssl/manager.hpp>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include "tls_guard.hpp"

namespace teamtree::net {

namespace {

// A copy of the file in memory that lives as long as the process, named by a path CAF can
// open: what was checked is what CAF reads, whatever happens to the file on disk later.
std::string pin(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  const std::string data = s.str();
  int fd = ::memfd_create(("teamtree-" + p.filename().string()).c_str(), MFD_CLOEXEC | MFD_ALLOW_SEALING);
  bool ok = fd >= 0;
  for (size_t off = 0; ok && off < data.size();) {
    ssize_t n = ::write(fd, data.data() + off, data.size() - off);
    ok = n > 0;
    off += n > 0 ? static_cast<size_t>(n) : 0;
  }
  ok = ok && ::fcntl(fd, F_ADD_SEALS, F_SEAL_SHRINK | F_SEAL_GROW | F_SEAL_WRITE | F_SEAL_SEAL) == 0;
  std::string path = "/proc/self/fd/" + std::to_string(fd);
  ok = ok && ::access(path.c_str(), R_OK) == 0;
  if (!ok) {
    // No memfd or no /proc: CAF reads the file itself (it must then stay where it is).
    if (fd >= 0) ::close(fd);
    return p.string();
  }
  return path;  // the descriptor stays open: CAF opens this path at every connection
}

}  // namespace

std::string enable_tls(caf::actor_system_config& cfg, const tls_settings& s) {
  auto files = files_for(s.dir, s.me);
  auto ca = ca_cert_path(s.dir);
  auto why = check_cert_files(ca, files, s.me);
  if (!why.empty()) return why;
  // No CA file for CAF: the guard verifies peers against the CA, parsed once (CAF would parse
  // the file for every connection). CAF still demands a peer certificate.
  cfg.openssl_certificate = pin(files.cert);
  cfg.openssl_key = pin(files.key);
  cfg.load<caf::openssl::manager>();
  std::ifstream in(ca, std::ios::binary);
  std::stringstream ca_pem;
  ca_pem << in.rdbuf();
  detail::install_tls_guard({s.me.team, ca_pem.str(),
                             std::chrono::milliseconds(static_cast<long>(s.handshake_timeout_s * 1000)),
                             s.max_pending});
  return {};
}

}  // namespace teamtree::net
