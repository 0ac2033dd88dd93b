#pragma once
// What a stranger can do to a port of a team, for the TLS tests: raw TCP connections that send
// random garbage, a BASP header announcing 2 GB, half a TLS ClientHello, or nothing; and a TLS
// client (OpenSSL) with a certificate of its choosing, which says whether the server let it
// through to CAF (a CAF server sends its BASP handshake at once to a client it accepted).

#include <netinet/in.h>
#include <openssl/err.h>
#include <openssl/ssl.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <random>
#include <stdexcept>
#include <string>

#include "process_helper.hpp"

namespace teamtree::testing {

/// A blocking TCP connection to 127.0.0.1:port.
class raw_conn {
 public:
  explicit raw_conn(int port) : fd_(::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0)) {
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(static_cast<uint16_t>(port));
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    if (fd_ < 0 || ::connect(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0)
      throw std::runtime_error("raw_conn: cannot connect to port " + std::to_string(port));
  }
  ~raw_conn() {
    if (fd_ >= 0) ::close(fd_);
  }
  raw_conn(const raw_conn&) = delete;
  raw_conn& operator=(const raw_conn&) = delete;

  int fd() const { return fd_; }

  /// Sends all of `bytes` (false if the server closed first).
  bool send(const std::string& bytes) {
    size_t off = 0;
    while (off < bytes.size()) {
      ssize_t n = ::send(fd_, bytes.data() + off, bytes.size() - off, MSG_NOSIGNAL);
      if (n <= 0) return false;
      off += static_cast<size_t>(n);
    }
    return true;
  }

  /// Whether the server has closed the connection (EOF or reset), reading and dropping
  /// whatever it sent, waiting at most `timeout`.
  bool closed_within(seconds_d timeout) {
    if (closed_) return true;
    auto deadline = clock_type::now() + std::chrono::duration_cast<clock_type::duration>(timeout);
    for (;;) {
      auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - clock_type::now()).count();
      pollfd p{fd_, POLLIN, 0};
      int r = ::poll(&p, 1, static_cast<int>(std::max<long>(0, left)));
      if (r > 0) {
        char buf[4096];
        ssize_t n = ::recv(fd_, buf, sizeof buf, 0);
        if (n <= 0) return closed_ = true;
        continue;
      }
      if (left <= 0) return false;
    }
  }

 private:
  int fd_;
  bool closed_ = false;
};

inline std::string random_bytes(size_t n, unsigned seed) {
  std::mt19937 gen(seed);
  std::string s(n, '\0');
  for (auto& c : s) c = static_cast<char>(gen());
  return s;
}

/// A CAF 0.17 BASP header (32 bytes, network order): a direct message to actor 1 whose payload
/// is 2 GB long. A plain-TCP CAF port allocates the whole payload before reading it.
inline std::string basp_header_2gb() {
  std::string h(32, '\0');
  h[0] = 2;                        // operation: direct_message
  h[4] = static_cast<char>(0x80);  // payload_len = 0x80000000
  h[31] = 1;                       // dest_actor = 1
  return h;
}

/// The first 43 bytes of a TLS record announcing a 512-byte ClientHello.
inline std::string partial_client_hello() {
  std::string h{'\x16', '\x03', '\x01', '\x02', '\x00', '\x01', '\x00', '\x01', '\xfc', '\x03', '\x03'};
  return h + random_bytes(32, 7);
}

struct tls_probe {
  bool handshake = false;  // SSL_connect succeeded (in TLS 1.3 the server checks our certificate after)
  size_t app_bytes = 0;    // application data the server sent: CAF's BASP handshake if it accepted us
  std::string error;
};

/// A TLS client to 127.0.0.1:port presenting cert/key (none if empty), not checking the server.
inline tls_probe probe_tls(int port, const std::string& cert, const std::string& key, seconds_d timeout) {
  tls_probe out;
  SSL_CTX* ctx = SSL_CTX_new(TLS_client_method());
  SSL_CTX_set_verify(ctx, SSL_VERIFY_NONE, nullptr);
  if (!cert.empty() && (SSL_CTX_use_certificate_chain_file(ctx, cert.c_str()) != 1 ||
                        SSL_CTX_use_PrivateKey_file(ctx, key.c_str(), SSL_FILETYPE_PEM) != 1)) {
    out.error = "cannot load the client's certificate";
    SSL_CTX_free(ctx);
    return out;
  }
  raw_conn c(port);
  timeval tv{static_cast<time_t>(timeout.count()), 0};
  ::setsockopt(c.fd(), SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
  SSL* ssl = SSL_new(ctx);
  SSL_set_fd(ssl, c.fd());
  out.handshake = SSL_connect(ssl) == 1;
  char buf[4096];
  while (out.handshake) {
    int n = SSL_read(ssl, buf, sizeof buf);
    if (n <= 0) break;
    out.app_bytes += static_cast<size_t>(n);
    if (out.app_bytes >= 32) break;  // a BASP header: we are through
  }
  unsigned long e = ERR_peek_last_error();
  if (e) {
    char msg[256];
    ERR_error_string_n(e, msg, sizeof msg);
    out.error = msg;
  }
  ERR_clear_error();
  SSL_free(ssl);
  SSL_CTX_free(ctx);
  return out;
}

/// A value from /proc/PID/status in KiB ("VmHWM", "VmRSS"), 0 if gone.
inline long proc_status_kib(pid_t pid, const std::string& key) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/status");
  for (std::string line; std::getline(in, line);)
    if (line.rfind(key + ":", 0) == 0) return std::stol(line.substr(key.size() + 1));
  return 0;
}

}  // namespace teamtree::testing
