#pragma once
// A blocking TCP connection for the tests' own clients (controller_client.hpp,
// websocket_client.hpp): connecting to 127.0.0.1, and `conn`, the base of every transport, with
// buffered reads under a deadline, raw writes from any thread, and messages as JSON.

#include <arpa/inet.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "process_helper.hpp"

namespace teamtree::testing {

using json = nlohmann::json;

/// A TCP connection to 127.0.0.1:port (-1 when refused). `rcvbuf` > 0 sets a small receive
/// buffer before connecting (a controller that does not read fills up fast).
inline int tcp_connect(int port, int rcvbuf = 0, const std::string& host = "127.0.0.1") {
  int fd = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd < 0) return -1;
  if (rcvbuf > 0) ::setsockopt(fd, SOL_SOCKET, SO_RCVBUF, &rcvbuf, sizeof rcvbuf);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<uint16_t>(port));
  ::inet_pton(AF_INET, host.c_str(), &a.sin_addr);
  if (::connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) {
    ::close(fd);
    return -1;
  }
  int one = 1;
  ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
  return fd;
}

/// One connection, either transport. Sending is safe from any thread; receiving is for one.
class conn {
 public:
  virtual ~conn() {
    if (fd_ >= 0) ::close(fd_);
  }
  conn(const conn&) = delete;
  conn& operator=(const conn&) = delete;

  /// Connected (and, for WebSocket, upgraded).
  bool connected() const { return fd_ >= 0 && up_; }
  /// The peer closed the connection (or it broke).
  bool eof() const { return eof_; }
  int fd() const { return fd_; }

  virtual bool send_text(const std::string& text) = 0;
  /// The next message text within `timeout`; nullopt on timeout or at the end (see eof()).
  virtual std::optional<std::string> recv_text(seconds_d timeout) = 0;

  bool send(const json& m) { return send_text(m.dump()); }

  /// The next message parsed; text that is not JSON comes as {"type": "<not json>", "text": ...}.
  std::optional<json> recv(seconds_d timeout) {
    auto t = recv_text(timeout);
    if (!t) return std::nullopt;
    json m = json::parse(*t, nullptr, false);
    if (m.is_discarded()) m = json{{"type", "<not json>"}, {"text", *t}};
    return m;
  }

  /// Reads until a message of `type` arrives within `timeout` (the others go to `skipped`).
  std::optional<json> wait_for(const std::string& type, seconds_d timeout,
                               std::vector<json>* skipped = nullptr) {
    auto deadline = clock_type::now() + std::chrono::duration_cast<clock_type::duration>(timeout);
    for (;;) {
      auto left = seconds_d(deadline - clock_type::now());
      if (left.count() <= 0) return std::nullopt;
      auto m = recv(left);
      if (!m) return std::nullopt;
      if (m->is_object() && m->value("type", "") == type) return m;
      if (skipped) skipped->push_back(*m);
    }
  }

  /// Discards what comes until the peer closes, within `timeout`: true when it closed.
  bool wait_closed(seconds_d timeout, std::vector<std::string>* texts = nullptr) {
    auto deadline = clock_type::now() + std::chrono::duration_cast<clock_type::duration>(timeout);
    while (!eof_) {
      auto left = seconds_d(deadline - clock_type::now());
      if (left.count() <= 0) return false;
      auto t = recv_text(left);
      if (t && texts) texts->push_back(*t);
      if (!t && !eof_) return false;
    }
    return true;
  }

  /// Ends the connection from this side (the descriptor stays until destruction).
  void shutdown() {
    if (fd_ >= 0) ::shutdown(fd_, SHUT_RDWR);
    eof_ = true;
  }

  /// Writes raw bytes (no framing): true when all went out within 10 s.
  bool write_raw(const std::string& bytes) {
    std::lock_guard<std::mutex> lock(write_mutex_);
    size_t off = 0;
    auto deadline = clock_type::now() + std::chrono::seconds(10);
    while (off < bytes.size()) {
      if (fd_ < 0) return false;
      ssize_t n = ::send(fd_, bytes.data() + off, bytes.size() - off, MSG_NOSIGNAL | MSG_DONTWAIT);
      if (n > 0) {
        off += static_cast<size_t>(n);
        continue;
      }
      if (n < 0 && errno == EINTR) continue;
      if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) {
        if (clock_type::now() >= deadline) return false;
        pollfd p{fd_, POLLOUT, 0};
        ::poll(&p, 1, 50);
        continue;
      }
      write_failed_ = true;
      return false;
    }
    return true;
  }
  bool write_failed() const { return write_failed_; }

 protected:
  conn() = default;

  /// Reads more bytes into buf_ by `deadline`: false on timeout or at the end (eof_).
  bool fill(clock_type::time_point deadline) {
    if (eof_ || fd_ < 0) return false;
    for (;;) {
      auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - clock_type::now()).count();
      if (ms < 0) ms = 0;
      pollfd p{fd_, POLLIN, 0};
      int r = ::poll(&p, 1, static_cast<int>(ms));
      if (r < 0 && errno == EINTR) continue;
      if (r == 0) return false;
      char chunk[65536];
      ssize_t n = ::recv(fd_, chunk, sizeof chunk, 0);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) {
        eof_ = true;
        return false;
      }
      buf_.append(chunk, static_cast<size_t>(n));
      return true;
    }
  }
  bool need(size_t n, clock_type::time_point deadline) {
    while (buf_.size() < n)
      if (!fill(deadline)) return false;
    return true;
  }
  static clock_type::time_point deadline_after(seconds_d t) {
    return clock_type::now() + std::chrono::duration_cast<clock_type::duration>(t);
  }

  int fd_ = -1;
  bool up_ = false;
  bool eof_ = false;
  bool write_failed_ = false;
  std::string buf_;
  std::mutex write_mutex_;
};

}  // namespace teamtree::testing
