#pragma once
// The tests' own controller clients for the controller protocol (docs/controller-protocol.md),
// written from the document: a blocking TCP JSON-lines connection and a minimal WebSocket
// client (RFC 6455: the handshake, masked text frames, fragments, ping/pong, close), both with
// read timeouts; a plain HTTP GET; and `bot`, a controller on its own thread that says hello and
// answers every `start` the way a test tells it to.

#include <arpa/inet.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <openssl/evp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <random>
#include <string>
#include <thread>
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

inline std::string base64(const unsigned char* data, size_t n) {
  static const char* t = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (size_t i = 0; i < n; i += 3) {
    uint32_t v = static_cast<uint32_t>(data[i]) << 16;
    if (i + 1 < n) v |= static_cast<uint32_t>(data[i + 1]) << 8;
    if (i + 2 < n) v |= data[i + 2];
    out += t[(v >> 18) & 63];
    out += t[(v >> 12) & 63];
    out += i + 1 < n ? t[(v >> 6) & 63] : '=';
    out += i + 2 < n ? t[v & 63] : '=';
  }
  return out;
}

/// Sec-WebSocket-Accept for a key (RFC 6455 §4.2.2).
inline std::string websocket_accept(const std::string& key) {
  const std::string s = key + "258EAFA5-E914-47DA-95CA-C5AB0DC85B11";
  unsigned char md[EVP_MAX_MD_SIZE];
  unsigned int len = 0;
  EVP_Digest(s.data(), s.size(), md, &len, EVP_sha1(), nullptr);
  return base64(md, len);
}

inline std::mt19937& test_rng() {
  static std::mt19937 g(std::random_device{}());
  return g;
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

/// JSON lines over TCP.
class line_conn : public conn {
 public:
  explicit line_conn(int port, int rcvbuf = 0) {
    fd_ = tcp_connect(port, rcvbuf);
    up_ = fd_ >= 0;
    if (!up_) eof_ = true;
  }
  bool send_text(const std::string& text) override { return write_raw(text + "\n"); }
  std::optional<std::string> recv_text(seconds_d timeout) override {
    auto deadline = deadline_after(timeout);
    for (;;) {
      auto nl = buf_.find('\n');
      if (nl != std::string::npos) {
        std::string line = buf_.substr(0, nl);
        buf_.erase(0, nl + 1);
        if (!line.empty() && line.back() == '\r') line.pop_back();
        return line;
      }
      if (!fill(deadline)) return std::nullopt;
    }
  }
};

/// A WebSocket client: one text frame a message (fragments reassembled), pings answered.
class ws_conn : public conn {
 public:
  struct frame {
    int op = 0;
    bool fin = true;
    std::string payload;
  };

  ws_conn(int port, const std::string& path = "/ws", seconds_d timeout = seconds_d(5)) {
    fd_ = tcp_connect(port);
    if (fd_ < 0) {
      eof_ = true;
      return;
    }
    unsigned char raw[16];
    for (auto& b : raw) b = static_cast<unsigned char>(test_rng()() & 0xff);
    const std::string key = base64(raw, sizeof raw);
    std::string req = "GET " + path + " HTTP/1.1\r\nHost: 127.0.0.1:" + std::to_string(port) +
                      "\r\nUpgrade: websocket\r\nConnection: Upgrade\r\nSec-WebSocket-Key: " + key +
                      "\r\nSec-WebSocket-Version: 13\r\n\r\n";
    if (!write_raw(req)) return;
    auto deadline = deadline_after(timeout);
    size_t end = std::string::npos;
    while ((end = buf_.find("\r\n\r\n")) == std::string::npos)
      if (!fill(deadline)) return;
    response_ = buf_.substr(0, end);
    buf_.erase(0, end + 4);
    std::string lower = response_;
    for (auto& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    const std::string accept = websocket_accept(key);
    up_ = response_.rfind("HTTP/1.1 101", 0) == 0 && lower.find("sec-websocket-accept: " + [&] {
      std::string a = accept;
      for (auto& c : a) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
      return a;
    }()) != std::string::npos;
  }

  /// The server's handshake response (status line and headers).
  const std::string& response() const { return response_; }

  /// One frame; masked as a client must unless `masked` is false (a protocol error).
  bool send_frame(int op, const std::string& payload, bool fin = true, bool masked = true) {
    std::string f;
    f += static_cast<char>((fin ? 0x80 : 0) | (op & 0x0f));
    const size_t n = payload.size();
    const char mbit = masked ? static_cast<char>(0x80) : 0;
    if (n < 126) {
      f += static_cast<char>(mbit | static_cast<char>(n));
    } else if (n < 65536) {
      f += static_cast<char>(mbit | 126);
      f += static_cast<char>((n >> 8) & 0xff);
      f += static_cast<char>(n & 0xff);
    } else {
      f += static_cast<char>(mbit | 127);
      for (int i = 7; i >= 0; --i) f += static_cast<char>((static_cast<uint64_t>(n) >> (8 * i)) & 0xff);
    }
    if (masked) {
      unsigned char key[4];
      for (auto& b : key) b = static_cast<unsigned char>(test_rng()() & 0xff);
      f.append(reinterpret_cast<char*>(key), 4);
      std::string body = payload;
      for (size_t i = 0; i < body.size(); ++i) body[i] = static_cast<char>(body[i] ^ key[i % 4]);
      f += body;
    } else {
      f += payload;
    }
    return write_raw(f);
  }

  bool send_text(const std::string& text) override { return send_frame(0x1, text); }

  /// The next frame as it came (control frames too), within `timeout`.
  std::optional<frame> recv_frame(seconds_d timeout) {
    auto deadline = deadline_after(timeout);
    if (!need(2, deadline)) return std::nullopt;
    const auto b0 = static_cast<unsigned char>(buf_[0]), b1 = static_cast<unsigned char>(buf_[1]);
    frame f;
    f.fin = (b0 & 0x80) != 0;
    f.op = b0 & 0x0f;
    const bool masked = (b1 & 0x80) != 0;
    uint64_t len = b1 & 0x7f;
    size_t hdr = 2;
    if (len == 126) {
      if (!need(4, deadline)) return std::nullopt;
      len = (static_cast<uint64_t>(static_cast<unsigned char>(buf_[2])) << 8) |
            static_cast<unsigned char>(buf_[3]);
      hdr = 4;
    } else if (len == 127) {
      if (!need(10, deadline)) return std::nullopt;
      len = 0;
      for (int i = 0; i < 8; ++i) len = (len << 8) | static_cast<unsigned char>(buf_[2 + i]);
      hdr = 10;
    }
    if (masked) server_masked_ = true;
    const size_t mask_at = hdr;
    if (masked) hdr += 4;
    if (len > (64u << 20)) {  // nonsense from the server: give up on it
      eof_ = true;
      return std::nullopt;
    }
    if (!need(hdr + len, deadline)) return std::nullopt;
    f.payload = buf_.substr(hdr, len);
    if (masked)
      for (size_t i = 0; i < f.payload.size(); ++i)
        f.payload[i] = static_cast<char>(f.payload[i] ^ buf_[mask_at + i % 4]);
    buf_.erase(0, hdr + len);
    return f;
  }

  std::optional<std::string> recv_text(seconds_d timeout) override {
    auto deadline = deadline_after(timeout);
    std::string msg;
    for (;;) {
      auto f = recv_frame(seconds_d(deadline - clock_type::now()));
      if (!f) return std::nullopt;
      switch (f->op) {
        case 0x1:
        case 0x2:
          if (f->op == 0x2) ++binary_frames_;
          msg = f->payload;
          if (f->fin) return msg;
          break;
        case 0x0:
          msg += f->payload;
          if (f->fin) return msg;
          break;
        case 0x8:
          if (f->payload.size() >= 2)
            close_code_ =
                (static_cast<unsigned char>(f->payload[0]) << 8) | static_cast<unsigned char>(f->payload[1]);
          else
            close_code_ = 1005;
          send_frame(0x8, f->payload.substr(0, 2));
          eof_ = true;
          return std::nullopt;
        case 0x9:
          send_frame(0xA, f->payload);
          break;
        case 0xA:
          pongs_.push_back(f->payload);
          break;
        default:
          break;
      }
    }
  }

  int close_code() const { return close_code_; }
  const std::vector<std::string>& pongs() const { return pongs_; }
  bool server_masked() const { return server_masked_; }
  int binary_frames() const { return binary_frames_; }

 private:
  std::string response_;
  int close_code_ = 0;
  std::vector<std::string> pongs_;
  bool server_masked_ = false;
  int binary_frames_ = 0;
};

struct http_response {
  int status = 0;
  std::string headers;  // lower-cased
  std::string body;
};

/// Raw bytes over TCP (HTTP by hand).
class raw_conn : public conn {
 public:
  explicit raw_conn(int port) {
    fd_ = tcp_connect(port);
    up_ = fd_ >= 0;
    if (!up_) eof_ = true;
  }
  bool send_text(const std::string& text) override { return write_raw(text); }
  /// Whatever bytes come next within `timeout`.
  std::optional<std::string> recv_text(seconds_d timeout) override {
    if (buf_.empty() && !fill(deadline_after(timeout))) return std::nullopt;
    std::string out;
    out.swap(buf_);
    return out;
  }
};

/// GET `path` on 127.0.0.1:port (Connection: close), read to the end or Content-Length.
inline http_response http_get(int port, const std::string& path, seconds_d timeout = seconds_d(5),
                              const std::string& extra_headers = "") {
  http_response r;
  raw_conn c(port);
  if (!c.connected()) return r;
  c.write_raw("GET " + path + " HTTP/1.1\r\nHost: 127.0.0.1:" + std::to_string(port) +
              "\r\nConnection: close\r\n" + extra_headers + "\r\n");
  std::string all;
  auto deadline = clock_type::now() + std::chrono::duration_cast<clock_type::duration>(timeout);
  size_t header_end = std::string::npos;
  long content_length = -1;
  for (;;) {
    auto left = seconds_d(deadline - clock_type::now());
    if (left.count() <= 0) break;
    auto bytes = c.recv_text(left);
    if (!bytes) break;
    all += *bytes;
    if (header_end == std::string::npos && (header_end = all.find("\r\n\r\n")) != std::string::npos) {
      std::string h = all.substr(0, header_end);
      for (auto& ch : h) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
      auto at = h.find("content-length:");
      if (at != std::string::npos) content_length = std::stol(h.substr(at + 15));
    }
    if (header_end != std::string::npos && content_length >= 0 &&
        static_cast<long>(all.size() - header_end - 4) >= content_length)
      break;
  }
  if (header_end == std::string::npos) return r;
  r.headers = all.substr(0, header_end);
  for (auto& ch : r.headers) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  r.body = all.substr(header_end + 4);
  if (r.headers.rfind("http/1.", 0) == 0 && r.headers.size() > 12)
    r.status = std::atoi(r.headers.c_str() + 9);
  return r;
}

/// A controller on its own thread: hello for `robot` serving `kinds`, then every `start` is
/// answered as `on_start` says: "succeed" (progress, then succeeded after `delay`), "hold"
/// (the test answers with send()), "drop" (disconnect at once), "fail:REASON".
class bot {
 public:
  struct options {
    std::string robot;
    json kinds = json::array();
    bool websocket = false;
    std::string name = "test-bot";
    bool state = false;
    std::chrono::milliseconds delay{0};
    std::function<std::string(const json&)> on_start;
  };
  struct stamped {
    json msg;
    clock_type::time_point at;
  };

  bot(int port, options o) : o_(std::move(o)) {
    if (o_.websocket)
      c_ = std::make_unique<ws_conn>(port);
    else
      c_ = std::make_unique<line_conn>(port);
    if (!c_->connected()) {
      gone_ = true;
      return;
    }
    json hello{
        {"type", "hello"}, {"protocol", 1}, {"robot", o_.robot}, {"kinds", o_.kinds}, {"name", o_.name}};
    if (o_.state) hello["state"] = true;
    c_->send(hello);
    thread_ = std::thread([this] { loop(); });
  }
  ~bot() { stop(); }
  bot(const bot&) = delete;
  bot& operator=(const bot&) = delete;

  void stop() {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
  }

  const options& opts() const { return o_; }
  bool connected() const { return c_ && c_->connected(); }

  /// The welcome within `timeout` (null when refused or gone).
  json wait_welcome(seconds_d timeout) {
    wait_until(
        [&] {
          std::lock_guard<std::mutex> l(m_);
          return !welcome_.is_null() || gone_ || refused_;
        },
        timeout);
    std::lock_guard<std::mutex> l(m_);
    return welcome_;
  }

  /// The `i`th start (0-based) within `timeout`.
  std::optional<json> wait_start(size_t i, seconds_d timeout) {
    std::optional<json> s;
    wait_until(
        [&] {
          std::lock_guard<std::mutex> l(m_);
          if (starts_.size() > i) s = starts_[i].msg;
          return s.has_value() || gone_;
        },
        timeout);
    return s;
  }
  /// A message of `type` received after `from` messages (0: any), within `timeout`.
  std::optional<json> wait_message(const std::string& type, size_t from, seconds_d timeout) {
    std::optional<json> found;
    wait_until(
        [&] {
          std::lock_guard<std::mutex> l(m_);
          for (size_t k = from; k < received_.size(); ++k)
            if (received_[k].msg.value("type", "") == type) {
              found = received_[k].msg;
              return true;
            }
          return gone_;
        },
        timeout);
    return found;
  }

  std::vector<stamped> starts() const {
    std::lock_guard<std::mutex> l(m_);
    return starts_;
  }
  std::vector<stamped> received() const {
    std::lock_guard<std::mutex> l(m_);
    return received_;
  }
  size_t received_count() const {
    std::lock_guard<std::mutex> l(m_);
    return received_.size();
  }
  std::vector<json> of_type(const std::string& type) const {
    std::lock_guard<std::mutex> l(m_);
    std::vector<json> out;
    for (const auto& r : received_)
      if (r.msg.value("type", "") == type) out.push_back(r.msg);
    return out;
  }
  /// When this controller answered a run (succeeded / failed), by run id.
  std::map<std::string, clock_type::time_point> answered() const {
    std::lock_guard<std::mutex> l(m_);
    return answered_;
  }
  std::map<std::string, std::string> answers() const {
    std::lock_guard<std::mutex> l(m_);
    return answer_kind_;
  }
  bool gone() const {
    std::lock_guard<std::mutex> l(m_);
    return gone_;
  }
  bool dropped() const { return dropped_; }

  /// Sends `m` (from the test's thread); a succeeded/failed is recorded as an answer.
  bool send(const json& m) {
    note_answer(m);
    return c_->send(m);
  }
  bool succeed(const std::string& run) { return send({{"type", "succeeded"}, {"run", run}}); }

  /// All messages as text, for failure messages.
  std::string transcript() const {
    std::lock_guard<std::mutex> l(m_);
    std::string s = "--- bot " + o_.name + " (" + o_.robot + ") received:\n";
    for (const auto& r : received_) s += "  " + r.msg.dump() + "\n";
    if (gone_) s += "  (connection ended)\n";
    return s;
  }

 private:
  void note_answer(const json& m) {
    const std::string t = m.value("type", "");
    if ((t == "succeeded" || t == "failed") && m.contains("run") && m["run"].is_string()) {
      std::lock_guard<std::mutex> l(m_);
      answered_[m["run"].get<std::string>()] = clock_type::now();
      answer_kind_[m["run"].get<std::string>()] = t;
    }
  }

  void loop() {
    std::vector<std::pair<clock_type::time_point, std::string>> due;  // succeed these then
    while (!stop_) {
      auto now = clock_type::now();
      for (auto it = due.begin(); it != due.end();) {
        if (it->first <= now) {
          send({{"type", "succeeded"}, {"run", it->second}});
          it = due.erase(it);
        } else {
          ++it;
        }
      }
      auto m = c_->recv(seconds_d(0.02));
      if (!m) {
        if (c_->eof()) break;
        continue;
      }
      const std::string type = m->value("type", "");
      {
        std::lock_guard<std::mutex> l(m_);
        received_.push_back({*m, clock_type::now()});
        if (type == "welcome") welcome_ = *m;
        if (type == "error" && welcome_.is_null()) refused_ = true;
        if (type == "start") starts_.push_back({*m, clock_type::now()});
      }
      if (type != "start" || !(*m)["run"].is_string()) continue;
      const std::string run = (*m)["run"].get<std::string>();
      const std::string what = o_.on_start ? o_.on_start(*m) : "succeed";
      if (what == "drop") {
        dropped_ = true;
        c_->shutdown();
        break;
      }
      if (what == "hold") continue;
      if (what.rfind("fail:", 0) == 0) {
        send({{"type", "failed"}, {"run", run}, {"reason", what.substr(5)}});
        continue;
      }
      send({{"type", "progress"}, {"run", run}, {"fraction", 0.5}, {"note", "on my way"}});
      due.emplace_back(clock_type::now() + o_.delay, run);
    }
    std::lock_guard<std::mutex> l(m_);
    gone_ = true;
  }

  options o_;
  std::unique_ptr<conn> c_;
  std::thread thread_;
  std::atomic<bool> stop_{false};
  std::atomic<bool> dropped_{false};
  mutable std::mutex m_;
  json welcome_;
  bool refused_ = false;
  bool gone_ = false;
  std::vector<stamped> starts_, received_;
  std::map<std::string, clock_type::time_point> answered_;
  std::map<std::string, std::string> answer_kind_;
};

}  // namespace teamtree::testing
