#pragma once
// The tests' own controller clients for the controller protocol (docs/controller-protocol.md),
// written from the document: a blocking TCP JSON-lines connection and the WebSocket client of
// websocket_client.hpp, both with read timeouts; a plain HTTP GET; and `bot`, a controller on
// its own thread that says hello and answers every `start` the way a test tells it to.

#include <atomic>
#include <chrono>
#include <cstring>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "process_helper.hpp"
#include "tcp_conn.hpp"
#include "websocket_client.hpp"

namespace teamtree::testing {

using json = nlohmann::json;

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
