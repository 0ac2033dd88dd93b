#include "tls_guard.hpp"

#include <openssl/pem.h>
#include <openssl/ssl.h>
#include <spdlog/spdlog.h>
#include <sys/socket.h>

#include <algorithm>
#include <caf/io/network/native_socket.hpp>
#include <condition_variable>
#include <map>
#include <mutex>
#include <set>
#include <thread>
#include <vector>

#include "openssl_util.hpp"

namespace teamtree::net::detail {

namespace {

using clock_type = std::chrono::steady_clock;

// One TLS connection, from its first handshake callback to SSL_free.
struct conn {
  int fd = -1;
  bool server = false;
  std::string addr;
  std::uint16_t port = 0;
  clock_type::time_point start;
  enum class state { pending, established, failed } st = state::pending;
  bool counted = false;  // in the pending count
  std::optional<cert_identity> peer;
  std::string why;   // why it failed, when we know better than OpenSSL's error queue
  std::string kind;  // kind of failure, for the log summary
  std::uint64_t last_read = 0;
};

// What the log says about dropped connections: the first of a kind from an address in full,
// the others counted.
struct drop_log {
  std::set<std::pair<std::string, std::string>> seen;  // (address, kind)
  std::map<std::string, int> suppressed;               // kind → count since the last summary
  clock_type::time_point last_summary = clock_type::now();
};

struct guard {
  std::mutex m;
  std::condition_variable cv;
  guard_settings settings;
  STACK_OF(X509) * trusted = nullptr;  // the team's CA, parsed once
  int ssl_index = -1;
  std::set<conn*> conns;
  std::size_t pending = 0;
  std::map<std::uint16_t, std::string> failed_connects;  // port → why
  drop_log log;
  std::vector<std::string> lines;  // to log once the lock is released (stdout may block)
};

guard* the_guard = nullptr;  // made once, lives as long as the process (its thread never ends)

constexpr std::size_t max_seen = 1000;
constexpr auto summary_every = std::chrono::seconds(10);
// How long a thread rests when every handshake it polls is waiting (see rest_if_spinning): half
// a millisecond for each of them (one poll costs a few microseconds: the spin then takes about
// 1 % of a core however many handshakes wait), between 1 and 20 ms.
constexpr auto spin_rest_each = std::chrono::microseconds(500);
constexpr auto spin_rest_min = std::chrono::milliseconds(1);
constexpr auto spin_rest_max = std::chrono::milliseconds(20);

conn* conn_of(SSL* ssl) {
  guard& g = *the_guard;
  auto* c = static_cast<conn*>(SSL_get_ex_data(ssl, g.ssl_index));
  if (c) return c;
  c = new conn;
  c->fd = SSL_get_fd(ssl);
  c->server = SSL_is_server(ssl) != 0;
  c->start = clock_type::now();
  if (c->fd >= 0) {
    // The same text and port CAF's middleman gives for the node on this connection.
    if (auto a = caf::io::network::remote_addr_of_fd(c->fd)) c->addr = *a;
    if (auto p = caf::io::network::remote_port_of_fd(c->fd)) c->port = *p;
  }
  SSL_set_ex_data(ssl, g.ssl_index, c);
  std::lock_guard<std::mutex> lock(g.m);
  g.conns.insert(c);
  if (c->server) {
    if (g.pending >= g.settings.max_pending) {
      c->why = "more than " + std::to_string(g.settings.max_pending) + " TLS handshakes at once";
      c->kind = "too many handshakes";
      ::shutdown(c->fd, SHUT_RDWR);  // CAF's next read ends it
    } else {
      ++g.pending;
      c->counted = true;
    }
  }
  return c;
}

void log_drop(const conn& c, const std::string& why, const std::string& kind) {
  drop_log& l = the_guard->log;
  auto key = std::make_pair(c.addr, kind);
  if (l.seen.count(key) || l.seen.size() >= max_seen) {
    ++l.suppressed[kind];
    return;
  }
  l.seen.insert(key);
  auto where = c.addr + ":" + std::to_string(c.port);
  the_guard->lines.push_back(c.server ? "tls: dropped a connection from " + where +
                                            " before it could deliver a message: " + why
                                      : "tls: could not connect to " + where + ": " + why);
}

// Logs what the locked sections left to log (called without the lock).
void flush_lines() {
  std::vector<std::string> lines;
  {
    std::lock_guard<std::mutex> lock(the_guard->m);
    lines.swap(the_guard->lines);
  }
  for (const auto& l : lines) spdlog::warn("{}", l);
}

// The handshake of `c` failed (caller holds the lock).
void failed(SSL* ssl, conn& c, std::string why, std::string kind) {
  if (c.st != conn::state::pending) return;
  c.st = conn::state::failed;
  if (c.counted) --the_guard->pending;
  c.counted = false;
  if (!c.why.empty()) why = c.why;
  if (!c.kind.empty()) kind = c.kind;
  why += " (" + std::to_string(BIO_number_read(SSL_get_rbio(ssl))) + " bytes received)";
  if (!c.server) the_guard->failed_connects[c.port] = why;
  log_drop(c, why, kind);
}

// CAF polls a connection in handshake in a loop while its first BASP message waits to be
// written (the socket is writable, SSL wants to read): the thread would spin at 100 % for as
// long as a handshake lasts (a stalled one: until it is shut down). When a handshake comes
// round again without progress, every handshake of this thread has had its turn: the thread
// rests once a round, in proportion to the handshakes waiting, so that the spin costs little
// and no handshake waits long.
void rest_if_spinning(SSL* ssl, conn& c) {
  thread_local std::vector<const SSL*> this_round;
  std::uint64_t read = BIO_number_read(SSL_get_rbio(ssl));
  bool progress = read != c.last_read;
  c.last_read = read;
  if (progress) return;
  if (std::find(this_round.begin(), this_round.end(), ssl) != this_round.end()) {
    auto rest = std::chrono::duration_cast<std::chrono::microseconds>(spin_rest_each * this_round.size());
    std::this_thread::sleep_for(std::clamp<std::chrono::microseconds>(rest, spin_rest_min, spin_rest_max));
    this_round.clear();
  }
  if (this_round.size() < 4096) this_round.push_back(ssl);
}

void on_info(const SSL* s, int where, int ret) {
  SSL* ssl = const_cast<SSL*>(s);
  conn* c = conn_of(ssl);
  if (where & SSL_CB_ALERT) {
    const bool fatal = (ret >> 8) == SSL3_AL_FATAL;
    if (!fatal) return;
    std::string desc = SSL_alert_desc_string_long(ret);
    {
      std::lock_guard<std::mutex> lock(the_guard->m);
      if (c->why.empty()) {
        if (where & SSL_CB_READ) {
          c->why = c->server ? "the peer aborted the handshake (its alert: " + desc + ")"
                             : "the peer refused this process's certificate (its alert: " + desc + ")";
          c->kind = "alert from peer";
        } else {
          c->why = "not a TLS peer of this team (alert sent: " + desc + ")";
          c->kind = "not TLS";
        }
      }
    }
    // We sent a fatal alert: the error that made us is queued already. CAF never takes it off
    // the queue, and the next connection CAF reads from would fail with it. CAF still sees this
    // connection fail (SSL_get_error then says SSL_ERROR_SYSCALL).
    if (where & SSL_CB_WRITE) {
      std::string errors = take_openssl_errors();
      std::lock_guard<std::mutex> lock(the_guard->m);
      if (c->kind == "not TLS") c->why += ": " + errors;
    }
    return;
  }
  if (where & SSL_CB_HANDSHAKE_DONE) {
    double ms = -1;
    {
      std::lock_guard<std::mutex> lock(the_guard->m);
      if (c->st == conn::state::pending) {
        ms = std::chrono::duration<double, std::milli>(clock_type::now() - c->start).count();
        c->st = conn::state::established;
        if (c->counted) --the_guard->pending;
        c->counted = false;
        if (!c->server) the_guard->failed_connects.erase(c->port);
      }
    }
    if (ms >= 0)
      spdlog::debug("tls: handshake {} {}:{} in {:.1f} ms", c->server ? "from" : "to", c->addr, c->port, ms);
    return;
  }
  if ((where & SSL_CB_EXIT) && ret <= 0) {
    // The handshake empties the queue when it starts: an error queued now is its own. (SSL_want
    // may still say "reading" after a fatal error.)
    if (ret == 0 || ERR_peek_error() != 0 || SSL_want(ssl) == SSL_NOTHING) {
      // See above: the queue must be empty for CAF's next connection.
      std::string errors = ERR_peek_error() ? take_openssl_errors() : "";
      {
        std::lock_guard<std::mutex> lock(the_guard->m);
        if (ret == 0 || errors.empty())
          failed(ssl, *c, "the peer closed the connection during the TLS handshake", "closed");
        else
          failed(ssl, *c, "not a TLS peer of this team (OpenSSL: " + errors + ")", "not TLS");
      }
      flush_lines();
    } else if (SSL_in_init(ssl)) {
      rest_if_spinning(ssl, *c);
    }
  }
}

// OpenSSL's chain verification against the team's CA, then: the certificate is one of ours, of
// this team, a robot's or the world's.
int on_verify(X509_STORE_CTX* x, void*) {
  auto* ssl = static_cast<SSL*>(X509_STORE_CTX_get_ex_data(x, SSL_get_ex_data_X509_STORE_CTX_idx()));
  conn* c = conn_of(ssl);
  X509* leaf = X509_STORE_CTX_get0_cert(x);
  std::string subject = leaf ? subject_of(leaf) : "none";
  {
    // The team's CA, parsed once, instead of the file CAF would read again at every connection.
    std::lock_guard<std::mutex> lock(the_guard->m);
    X509_STORE_CTX_set0_trusted_stack(x, the_guard->trusted);
  }
  int ok = X509_verify_cert(x);
  std::lock_guard<std::mutex> lock(the_guard->m);
  if (ok <= 0) {
    c->why = "its certificate (" + subject +
             ") is not of this team's CA: " + X509_verify_cert_error_string(X509_STORE_CTX_get_error(x));
    c->kind = "certificate";
    return 0;
  }
  auto who = identity_of(leaf);
  const std::string& team = the_guard->settings.team;
  if (!who || who->role == "ca" || who->team != team) {
    c->why = "its certificate (" + subject + ") is not a robot's or the world's of team '" + team + "'";
    c->kind = "certificate";
    X509_STORE_CTX_set_error(x, X509_V_ERR_APPLICATION_VERIFICATION);
    return 0;
  }
  c->peer = who;
  return 1;
}

void on_new_ctx(void* parent, void*, CRYPTO_EX_DATA*, int, long, void*) {
  auto* ctx = static_cast<SSL_CTX*>(parent);
  // Every CAF peer closes with a TCP FIN and no close_notify: a clean close, not an error.
  SSL_CTX_set_options(ctx, SSL_OP_IGNORE_UNEXPECTED_EOF);
  SSL_CTX_set_info_callback(ctx, on_info);
  SSL_CTX_set_cert_verify_callback(ctx, on_verify, nullptr);
}

void on_free_ssl(void* parent, void* ptr, CRYPTO_EX_DATA*, int, long, void*) {
  auto* c = static_cast<conn*>(ptr);
  if (!c) return;
  {
    std::lock_guard<std::mutex> lock(the_guard->m);
    // Closed by CAF before a callback said the handshake failed.
    failed(static_cast<SSL*>(parent), *c, "the connection closed during the TLS handshake", "closed");
    the_guard->conns.erase(c);
    delete c;
  }
  flush_lines();
}

void summarize(drop_log& l) {
  if (l.suppressed.empty()) return;
  std::string parts;
  int total = 0;
  for (const auto& [kind, n] : l.suppressed) {
    parts += (parts.empty() ? "" : ", ") + std::to_string(n) + " " + kind;
    total += n;
  }
  auto secs = std::chrono::duration_cast<std::chrono::seconds>(clock_type::now() - l.last_summary).count();
  the_guard->lines.push_back("tls: dropped " + std::to_string(total) + " more connection(s) in the last " +
                             std::to_string(secs) + " s (" + parts + ")");
  l.suppressed.clear();
  l.last_summary = clock_type::now();
}

// Shuts down handshakes past their time (holding the lock, so the socket is still the
// connection's: CAF closes it only after SSL_free, which waits for the lock).
void watch() {
  guard& g = *the_guard;
  std::unique_lock<std::mutex> lock(g.m);
  for (;;) {
    g.cv.wait_for(lock, std::chrono::milliseconds(100));
    auto now = clock_type::now();
    for (conn* c : g.conns) {
      if (c->st != conn::state::pending || c->kind == "timeout" ||
          now - c->start < g.settings.handshake_timeout)
        continue;
      c->why =
          "no complete TLS handshake within " +
          std::to_string(std::chrono::duration<double>(g.settings.handshake_timeout).count()).substr(0, 4) +
          " s";
      c->kind = "timeout";
      ::shutdown(c->fd, SHUT_RDWR);
    }
    if (now - g.log.last_summary >= summary_every) summarize(g.log);
    if (!g.lines.empty()) {
      lock.unlock();
      flush_lines();
      lock.lock();
    }
  }
}

}  // namespace

void install_tls_guard(const guard_settings& s) {
  static std::once_flag once;
  std::call_once(once, [] {
    the_guard = new guard;
    the_guard->ssl_index =
        CRYPTO_get_ex_new_index(CRYPTO_EX_INDEX_SSL, 0, nullptr, nullptr, nullptr, on_free_ssl);
    CRYPTO_get_ex_new_index(CRYPTO_EX_INDEX_SSL_CTX, 0, nullptr, on_new_ctx, nullptr, nullptr);
    std::thread(watch).detach();
  });
  std::lock_guard<std::mutex> lock(the_guard->m);
  the_guard->settings = s;
  if (!the_guard->trusted) the_guard->trusted = sk_X509_new_null();
  while (sk_X509_num(the_guard->trusted) > 0) X509_free(sk_X509_pop(the_guard->trusted));
  ossl_ptr<BIO> bio(BIO_new_mem_buf(s.ca_pem.data(), static_cast<int>(s.ca_pem.size())));
  while (X509* ca = PEM_read_bio_X509(bio.get(), nullptr, nullptr, nullptr))
    sk_X509_push(the_guard->trusted, ca);
  ERR_clear_error();  // the end of the PEM data
}

std::optional<cert_identity> authenticated_peer(const std::string& addr, std::uint16_t port) {
  if (!the_guard) return std::nullopt;
  std::lock_guard<std::mutex> lock(the_guard->m);
  for (const conn* c : the_guard->conns)
    if (c->st == conn::state::established && c->port == port && c->addr == addr && c->peer) return c->peer;
  return std::nullopt;
}

std::optional<std::string> failed_connect(std::uint16_t port) {
  if (!the_guard) return std::nullopt;
  std::lock_guard<std::mutex> lock(the_guard->m);
  auto it = the_guard->failed_connects.find(port);
  if (it == the_guard->failed_connects.end()) return std::nullopt;
  return it->second;
}

}  // namespace teamtree::net::detail
