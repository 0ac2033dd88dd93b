#pragma once
// A minimal WebSocket client for the tests (RFC 6455: the handshake, masked text frames,
// fragments, ping/pong, close), written from the document over tcp_conn.hpp's blocking
// connection, with read timeouts; frames can also be sent as a client must not (unmasked).

#include <openssl/evp.h>

#include <cstdint>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "tcp_conn.hpp"

namespace teamtree::testing {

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

}  // namespace teamtree::testing
