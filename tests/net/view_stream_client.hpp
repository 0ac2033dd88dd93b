#pragma once
// Boost.Beast clients of the live view (docs/live-view.md), written from the document for the
// tests: a plain HTTP GET, and a browser of /ws/view on a thread of its own that keeps every
// message with the instant it came and applies snapshots and frames to its own model of the
// view, as a page does, noting every breach of the protocol it sees; options make it a slow
// reader (a small receive buffer, a pause after each message) or one that never reads.

#include <boost/asio.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>
#include <condition_variable>
#include <deque>
#include <functional>
#include <future>
#include <mutex>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "process_helper.hpp"

namespace teamtree::testing {

namespace beast = boost::beast;
namespace asio = boost::asio;
namespace websocket = beast::websocket;
namespace http = beast::http;
using tcp = asio::ip::tcp;
using json = nlohmann::json;

struct http_reply {
  int status = 0;  // 0: no answer
  std::string content_type;
  std::string body;
  std::string error;
};

/// GET `target` on 127.0.0.1:port with Beast, within `timeout`.
inline http_reply beast_get(int port, const std::string& target, seconds_d timeout = seconds_d(10)) {
  asio::io_context io;
  beast::tcp_stream s(io);
  http::request<http::empty_body> req{http::verb::get, target, 11};
  req.set(http::field::host, "127.0.0.1:" + std::to_string(port));
  req.set(http::field::user_agent, "teamtree-test");
  http::response_parser<http::string_body> parser;
  parser.body_limit(64u << 20);
  beast::flat_buffer buf;
  http_reply r;
  s.expires_after(std::chrono::duration_cast<std::chrono::steady_clock::duration>(timeout));
  s.async_connect(tcp::endpoint(asio::ip::make_address("127.0.0.1"), static_cast<unsigned short>(port)),
                  [&](beast::error_code ec) {
                    if (ec) return void(r.error = "connect: " + ec.message());
                    http::async_write(s, req, [&](beast::error_code ec, std::size_t) {
                      if (ec) return void(r.error = "write: " + ec.message());
                      http::async_read(s, buf, parser, [&](beast::error_code ec, std::size_t) {
                        if (ec) return void(r.error = "read: " + ec.message());
                        const auto& res = parser.get();
                        r.status = static_cast<int>(res.result_int());
                        r.content_type = std::string(res[http::field::content_type]);
                        r.body = res.body();
                      });
                    });
                  });
  io.run();
  return r;
}

/// A JSON body, or discarded.
inline json parsed(const http_reply& r) {
  return json::parse(r.body, nullptr, false);
}

inline bool one_of(const json& v, std::initializer_list<const char*> names) {
  if (!v.is_string()) return false;
  for (const char* n : names)
    if (v == n) return true;
  return false;
}

/// What is wrong with a cell [status, level, holds, achieved] ("" when nothing).
inline std::string bad_cell(const json& c) {
  if (!c.is_array() || c.size() != 4) return "not 4 values";
  if (!one_of(c[0], {"inactive", "active", "done", "failed"})) return "status " + c[0].dump();
  if (!c[1].is_null() && !(c[1].is_number() && c[1].get<double>() >= 0)) return "level " + c[1].dump();
  if (!(c[2] == 0 || c[2] == 1) || !c[2].is_number_integer()) return "holds " + c[2].dump();
  if (!(c[3] == 0 || c[3] == 1) || !c[3].is_number_integer()) return "achieved " + c[3].dump();
  return "";
}

/// What is wrong with a snapshot's shape (docs/live-view.md "Snapshot"), one line a breach.
inline std::vector<std::string> snapshot_breaches(const json& s) {
  std::vector<std::string> out;
  auto need = [&](bool ok, const std::string& what) {
    if (!ok) out.push_back(what);
    return ok;
  };
  if (!need(s.is_object(), "not an object")) return out;
  need(s.value("type", "") == "snapshot", "type is not snapshot");
  need(s.contains("view") && s["view"] == 1, "view is not 1");
  need(s.contains("mode") && one_of(s["mode"], {"live", "replay"}), "mode");
  need(s.contains("task") && s["task"].is_string(), "task");
  need(s.contains("t") && s["t"].is_number(), "t");
  need(s.contains("ended") && s["ended"].is_boolean(), "ended");
  need(s.contains("events_from") && s["events_from"].is_number_unsigned(), "events_from");
  need(s.contains("events") && s["events"].is_array() && s["events"].size() <= 2000, "events (≤ 2,000)");
  need(s.contains("report") && (s["report"].is_null() || s["report"].is_object()), "report");
  need(s.contains("replay") && (s["replay"].is_null() || s["replay"].is_object()), "replay");
  if (!need(s.contains("nodes") && s["nodes"].is_array(), "nodes")) return out;
  if (!need(s.contains("robots") && s["robots"].is_array(), "robots")) return out;
  if (!need(s.contains("cells") && s["cells"].is_array(), "cells")) return out;
  const auto& nodes = s["nodes"];
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const auto& n = nodes[i];
    const std::string at = "nodes[" + std::to_string(i) + "] ";
    if (!need(n.is_object(), at + "not an object")) continue;
    need(n.contains("id") && n["id"].is_string(), at + "id");
    need(n.contains("label") && n["label"].is_string(), at + "label");
    need(n.contains("kind") && one_of(n["kind"], {"then", "or", "and", "while", "behavior"}), at + "kind");
    need(n.contains("collab") && one_of(n["collab"], {"shared", "exclusive", "joint"}), at + "collab");
    need(n.contains("duration") && n["duration"].is_number(), at + "duration");
    if (!need(n.contains("parent") && n["parent"].is_number_integer(), at + "parent")) continue;
    const int p = n["parent"].get<int>();
    need(p >= -1 && p < static_cast<int>(i), at + "parent not an earlier index (pre-order)");
    if (!need(n.contains("children") && n["children"].is_array(), at + "children")) continue;
    for (const auto& c : n["children"]) {
      bool ok = c.is_number_unsigned() && c.get<std::size_t>() < nodes.size() &&
                nodes[c.get<std::size_t>()].value("parent", -2) == static_cast<int>(i);
      need(ok, at + "child " + c.dump() + " whose parent is not it");
    }
  }
  for (const auto& r : s["robots"])
    need(r.is_object() && r.contains("id") && r["id"].is_string() && r.contains("present") &&
             r["present"].is_boolean() && r.contains("busy") && r["busy"].is_boolean(),
         "robot " + r.dump());
  if (need(s["cells"].size() == s["robots"].size(), "a row of cells a robot"))
    for (std::size_t r = 0; r < s["cells"].size(); ++r) {
      const auto& row = s["cells"][r];
      if (!need(row.is_array() && row.size() == nodes.size(),
                "cells[" + std::to_string(r) + "]: a cell a node"))
        continue;
      for (std::size_t n = 0; n < row.size(); ++n) {
        std::string why = bad_cell(row[n]);
        need(why.empty(), "cells[" + std::to_string(r) + "][" + std::to_string(n) + "]: " + why);
      }
    }
  return out;
}

/// The view as a browser has it: a snapshot with the frames since applied.
struct view_model {
  int snapshots = 0, frames = 0;
  std::vector<std::string> errors;    // the text of {"type": "error"} messages
  std::vector<std::string> breaches;  // what broke the protocol
  std::string mode, task;
  double t = 0;
  bool ended = false;
  json nodes = json::array(), robots = json::array();
  std::vector<std::vector<json>> cells;
  json report = nullptr, replay = nullptr;
  std::vector<json> events;        // every event got, since the first snapshot's first
  std::size_t events_first = 0;    // index of events[0] (its snapshot's events_from)
  std::size_t events_next = 0;     // index of the next one expected
  std::size_t gaps = 0;            // times some were left out
  std::size_t idle_frames = 0;     // frames that changed nothing the model holds
  std::size_t max_holders = 0;     // most robots seen holding one leaf at once
  std::set<std::size_t> achieved;  // leaves seen with achieved = 1
  std::set<std::size_t> lost;      // robots seen not present
  std::vector<double> snapshot_t;  // t of each snapshot
  std::vector<double> frame_t;     // t of each frame: the world time the server made it at

  void apply(const std::string& text) {
    json m = json::parse(text, nullptr, false);
    if (!m.is_object() || !m.contains("type"))
      return breach("not a JSON object with a type: " + text.substr(0, 200));
    const std::string type = m["type"].is_string() ? m["type"].get<std::string>() : "";
    if (type == "snapshot") return on_snapshot(m);
    if (type == "frame") return on_frame(m);
    if (type == "error") {
      if (!m.contains("message") || !m["message"].is_string()) breach("an error without a message");
      return errors.push_back(m.value("message", ""));
    }
    breach("a message of type " + m["type"].dump());
  }

  /// The status of node n in robot r's copy ("" when there is no such cell).
  std::string status(std::size_t r, std::size_t n) const {
    if (r >= cells.size() || n >= cells[r].size()) return "";
    return cells[r][n][0].get<std::string>();
  }
  /// Every robot's copy of the root is done.
  bool root_done() const {
    if (cells.empty()) return false;
    for (std::size_t r = 0; r < cells.size(); ++r)
      if (status(r, 0) != "done") return false;
    return true;
  }
  std::size_t holders(std::size_t n) const {
    std::size_t k = 0;
    for (const auto& row : cells)
      if (n < row.size() && row[n][2] == 1) ++k;
    return k;
  }

 private:
  void breach(const std::string& what) {
    if (breaches.size() < 50) breaches.push_back(what);
  }
  void on_snapshot(const json& s) {
    for (const auto& b : snapshot_breaches(s)) breach("snapshot: " + b);
    if (!s.contains("cells") || !s["cells"].is_array() || !s.contains("events") || !s["events"].is_array())
      return;
    ++snapshots;
    mode = s.value("mode", "");
    task = s.value("task", "");
    t = s.value("t", 0.0);
    snapshot_t.push_back(t);
    ended = s.value("ended", false);
    nodes = s["nodes"];
    robots = s["robots"];
    cells.clear();
    for (const auto& row : s["cells"]) cells.emplace_back(row.begin(), row.end());
    report = s.value("report", json());
    replay = s.value("replay", json());
    // A new snapshot (the first, or after a seek) starts the events over.
    events.assign(s["events"].begin(), s["events"].end());
    events_first = s.value("events_from", std::size_t{0});
    events_next = events_first + events.size();
    observe();
  }
  void on_frame(const json& f) {
    if (!snapshots) return breach("a frame before any snapshot");
    ++frames;
    bool news = false;
    if (!f.contains("t") || !f["t"].is_number()) {
      breach("frame: t");
    } else {
      const double ft = f["t"].get<double>();
      if (ft < t) breach("frame: t went back from " + std::to_string(t) + " to " + std::to_string(ft));
      news = news || ft != t;
      t = ft;
      frame_t.push_back(ft);
    }
    if (!f.contains("ended") || !f["ended"].is_boolean()) {
      breach("frame: ended");
    } else {
      news = news || f["ended"].get<bool>() != ended;
      ended = f["ended"].get<bool>();
    }
    for (const char* k : {"cells", "robots", "events"})
      if (!f.contains(k) || !f[k].is_array()) return breach(std::string("frame: ") + k);
    for (const auto& c : f["cells"]) {
      if (!c.is_array() || c.size() != 6 || !c[0].is_number_unsigned() || !c[1].is_number_unsigned() ||
          c[0].get<std::size_t>() >= cells.size() || c[1].get<std::size_t>() >= nodes.size()) {
        breach("frame: cell " + c.dump());
        continue;
      }
      json v = json::array({c[2], c[3], c[4], c[5]});
      if (auto why = bad_cell(v); !why.empty()) breach("frame: cell " + c.dump() + ": " + why);
      cells[c[0].get<std::size_t>()][c[1].get<std::size_t>()] = v;
      news = true;
    }
    for (const auto& r : f["robots"]) {
      if (!r.is_array() || r.size() != 3 || !r[0].is_number_unsigned() ||
          r[0].get<std::size_t>() >= robots.size() || !r[1].is_boolean() || !r[2].is_boolean()) {
        breach("frame: robot " + r.dump());
        continue;
      }
      robots[r[0].get<std::size_t>()]["present"] = r[1];
      robots[r[0].get<std::size_t>()]["busy"] = r[2];
      news = true;
    }
    const auto& ev = f["events"];
    if (ev.size() > 500) breach("frame: more than 500 events");
    if (!f.contains("events_from") || !f["events_from"].is_number_unsigned()) {
      if (!ev.empty()) breach("frame: events without events_from");
    } else if (!ev.empty()) {
      const std::size_t from = f["events_from"].get<std::size_t>();
      if (from < events_next)
        breach("frame: events from " + std::to_string(from) + " again (had up to " +
               std::to_string(events_next) + ")");
      if (from > events_next) ++gaps;
      for (const auto& e : ev) events.push_back(e);
      events_next = from + ev.size();
      news = true;
    }
    // Absent: unchanged (the server leaves them out when they did not change).
    if (f.contains("report")) {
      news = news || f["report"] != report;
      report = f["report"];
    }
    if (f.contains("replay")) {
      news = news || f["replay"] != replay;
      replay = f["replay"];
    }
    if (!news) ++idle_frames;
    observe();
  }
  // What a browser would draw now: busy agrees with holds; joint engagement, WHILE conditions,
  // robots lost, as they were seen.
  void observe() {
    for (std::size_t r = 0; r < cells.size() && r < robots.size(); ++r) {
      bool holds = false;
      for (const auto& c : cells[r]) holds = holds || c[2] == 1;
      if (robots[r].value("busy", false) != holds)
        breach("robot " + std::to_string(r) + " busy is " + robots[r]["busy"].dump() + " but it holds " +
               (holds ? "a behavior" : "nothing"));
      if (!robots[r].value("present", true)) lost.insert(r);
    }
    for (std::size_t n = 0; n < nodes.size(); ++n) {
      max_holders = std::max(max_holders, holders(n));
      for (const auto& row : cells)
        if (n < row.size() && row[n][3] == 1) achieved.insert(n);
    }
  }
};

/// One browser on ws://127.0.0.1:port/ws/view, on its own thread.
class view_browser {
 public:
  struct options {
    int rcvbuf = 0;                           // > 0: this small a receive buffer
    std::chrono::milliseconds read_pause{0};  // waits this long after each message
    bool read = true;                         // false: never reads after the handshake
    bool ack = true;                          // acks each snapshot and frame once applied (flow control)
    std::chrono::milliseconds ack_delay{0};   // acks this long after it came, reading on meanwhile
    std::string target = "/ws/view";
    seconds_d handshake_timeout = seconds_d(10);
  };
  struct message {
    std::string text;
    clock_type::time_point at;
    std::string type;
  };

  explicit view_browser(int port) : view_browser(port, options{}) {}
  view_browser(int port, options o) : o_(std::move(o)), ws_(io_), work_(asio::make_work_guard(io_)) {
    auto& sock = beast::get_lowest_layer(ws_).socket();
    beast::error_code ec;
    sock.open(tcp::v4(), ec);
    if (!ec && o_.rcvbuf > 0) sock.set_option(asio::socket_base::receive_buffer_size(o_.rcvbuf), ec);
    ws_.read_message_max(64u << 20);
    beast::get_lowest_layer(ws_).expires_after(
        std::chrono::duration_cast<std::chrono::steady_clock::duration>(o_.handshake_timeout));
    beast::get_lowest_layer(ws_).async_connect(
        tcp::endpoint(asio::ip::make_address("127.0.0.1"), static_cast<unsigned short>(port)),
        [this, port](beast::error_code ec) {
          if (ec) return fail("connect: " + ec.message());
          ws_.async_handshake("127.0.0.1:" + std::to_string(port), target(), [this](beast::error_code ec) {
            if (ec) return fail("handshake: " + ec.message());
            beast::get_lowest_layer(ws_).expires_never();
            {
              std::lock_guard<std::mutex> l(m_);
              open_ = true;
              settled_ = true;
            }
            cv_.notify_all();
            if (o_.read) read();
          });
        });
    thread_ = std::thread([this] { io_.run(); });
  }
  ~view_browser() {
    work_.reset();
    asio::post(io_, [this] {
      beast::error_code ec;
      beast::get_lowest_layer(ws_).socket().close(ec);
    });
    io_.stop();
    if (thread_.joinable()) thread_.join();
  }
  view_browser(const view_browser&) = delete;
  view_browser& operator=(const view_browser&) = delete;

  /// Whether the handshake was taken, once it was settled either way within its timeout.
  bool opened() {
    std::unique_lock<std::mutex> l(m_);
    cv_.wait_for(l, o_.handshake_timeout + seconds_d(1), [&] { return settled_; });
    return open_;
  }
  /// The connection ended (the server closed it or it broke); why.
  bool closed() const {
    std::lock_guard<std::mutex> l(m_);
    return closed_;
  }
  std::string why() const {
    std::lock_guard<std::mutex> l(m_);
    return why_;
  }
  /// The close code the server sent (0: none).
  int close_code() const {
    std::lock_guard<std::mutex> l(m_);
    return close_code_;
  }

  /// Sends a text message (queued on the browser's thread; one write at a time).
  void send(std::string text, bool binary = false) {
    asio::post(io_, [this, text = std::move(text), binary]() mutable {
      out_.push_back({std::move(text), binary});
      if (out_.size() == 1) write_next();
    });
  }
  void send(const json& m) { send(m.dump()); }
  /// Messages queued and not yet written.
  std::size_t unsent() {
    std::promise<std::size_t> p;
    auto f = p.get_future();
    asio::post(io_, [&] { p.set_value(out_.size()); });
    return f.wait_for(std::chrono::seconds(5)) == std::future_status::ready ? f.get() : 9999;
  }

  /// Waits until `pred` holds for the model (true) or `timeout` passed (false).
  bool wait(const std::function<bool(const view_model&)>& pred, seconds_d timeout) const {
    std::unique_lock<std::mutex> l(m_);
    cv_.wait_for(l, timeout, [&] { return pred(model_) || closed_; });
    return pred(model_);
  }
  /// Until the view has ended (report there) and its root is done for every robot.
  bool wait_end(seconds_d timeout) const {
    return wait([](const view_model& m) { return m.ended && !m.report.is_null(); }, timeout);
  }
  view_model model() const {
    std::lock_guard<std::mutex> l(m_);
    return model_;
  }
  std::vector<message> messages() const {
    std::lock_guard<std::mutex> l(m_);
    return messages_;
  }
  /// The most snapshots and frames that came between two acks of this browser (with acks: 1).
  int most_unacked() const {
    std::lock_guard<std::mutex> l(m_);
    return most_unacked_;
  }
  std::size_t count() const {
    std::lock_guard<std::mutex> l(m_);
    return messages_.size();
  }
  /// The instants frames (and snapshots) came.
  std::vector<clock_type::time_point> arrivals(const std::string& type = "frame") const {
    std::lock_guard<std::mutex> l(m_);
    std::vector<clock_type::time_point> out;
    for (const auto& m : messages_)
      if (type.empty() || m.type == type) out.push_back(m.at);
    return out;
  }

 private:
  void fail(const std::string& why) {
    {
      std::lock_guard<std::mutex> l(m_);
      if (why_.empty()) why_ = why;
      settled_ = true;
      closed_ = true;
      close_code_ = static_cast<int>(ws_.reason().code);
    }
    cv_.notify_all();
  }
  // An acking browser says so as it connects, as the page does (docs/live-view.md).
  std::string target() const { return o_.ack && o_.target == "/ws/view" ? "/ws/view?ack=1" : o_.target; }
  void read() {
    ws_.async_read(in_, [this](beast::error_code ec, std::size_t) {
      if (ec) return fail("read: " + ec.message());
      std::string text = beast::buffers_to_string(in_.data());
      in_.consume(in_.size());
      json j = json::parse(text, nullptr, false);
      const std::string type =
          j.is_object() && j.contains("type") && j["type"].is_string() ? j["type"].get<std::string>() : "";
      {
        std::lock_guard<std::mutex> l(m_);
        messages_.push_back({text, clock_type::now(), type});
        model_.apply(text);
        if (type == "frame" || type == "snapshot") most_unacked_ = std::max(most_unacked_, ++unacked_);
      }
      cv_.notify_all();
      const bool ack = o_.ack && (type == "frame" || type == "snapshot");
      if (ack && o_.ack_delay.count() > 0) {
        // Late acks while reading on: anything that comes before the ack came unasked.
        auto timer = std::make_shared<asio::steady_timer>(io_, o_.ack_delay);
        timer->async_wait([this, timer](beast::error_code) { send_ack(); });
        read();
      } else if (o_.read_pause.count() > 0) {
        pause_.expires_after(o_.read_pause);
        pause_.async_wait([this, ack](beast::error_code) {
          if (ack) send_ack();
          read();
        });
      } else {
        if (ack) send_ack();
        read();
      }
    });
  }
  void send_ack() {
    {
      std::lock_guard<std::mutex> l(m_);
      unacked_ = 0;
    }
    send(std::string(R"({"type":"ack"})"));
  }
  void write_next() {
    ws_.binary(out_.front().second);
    ws_.async_write(asio::buffer(out_.front().first), [this](beast::error_code ec, std::size_t) {
      if (ec) {
        out_.clear();
        return fail("write: " + ec.message());
      }
      out_.pop_front();
      if (!out_.empty()) write_next();
    });
  }

  options o_;
  asio::io_context io_;
  websocket::stream<beast::tcp_stream> ws_;
  asio::executor_work_guard<asio::io_context::executor_type> work_;
  asio::steady_timer pause_{io_};
  beast::flat_buffer in_;
  std::deque<std::pair<std::string, bool>> out_;  // on the browser's thread only
  std::thread thread_;
  mutable std::mutex m_;
  mutable std::condition_variable cv_;
  bool open_ = false, settled_ = false, closed_ = false;
  std::string why_;
  int close_code_ = 0;
  int unacked_ = 0, most_unacked_ = 0;  // snapshots and frames since the last ack sent
  view_model model_;
  std::vector<message> messages_;
};

/// The most frames made within any `world_window` world seconds, by the t each carries: on the
/// real clock at speed s, s world seconds are a wall second of the server's, whatever delays
/// the browser's own reading.
inline std::size_t most_within_world(const std::vector<double>& t, double world_window) {
  std::size_t best = 0, lo = 0;
  for (std::size_t hi = 0; hi < t.size(); ++hi) {
    while (t[hi] - t[lo] >= world_window) ++lo;
    best = std::max(best, hi - lo + 1);
  }
  return best;
}

/// How the browser's model differs from a snapshot got now (GET /state): "" when it is the same
/// view (t, ended, robots, cells, report, and the events both have).
inline std::string differences(const view_model& m, const json& state) {
  std::string d;
  auto note = [&](const std::string& what) { d += what + "\n"; };
  if (state.value("t", -1.0) != m.t) note("t: " + std::to_string(m.t) + " against " + state["t"].dump());
  if (state.value("ended", false) != m.ended) note("ended");
  if (state["robots"] != m.robots) note("robots: " + m.robots.dump() + " against " + state["robots"].dump());
  if (state["report"] != m.report) note("report");
  if (state["nodes"] != m.nodes) note("nodes");
  for (std::size_t r = 0; r < m.cells.size() && r < state["cells"].size(); ++r)
    for (std::size_t n = 0; n < m.cells[r].size() && n < state["cells"][r].size(); ++n)
      if (state["cells"][r][n] != m.cells[r][n])
        note("cells[" + std::to_string(r) + "][" + std::to_string(n) + "]: " + m.cells[r][n].dump() +
             " against " + state["cells"][r][n].dump());
  if (state["cells"].size() != m.cells.size()) note("rows of cells");
  const std::size_t from = state.value("events_from", std::size_t{0});
  const std::size_t next = from + state["events"].size();
  if (next != m.events_next)
    note("events: " + std::to_string(m.events_next) + " against " + std::to_string(next));
  for (std::size_t i = std::max(from, m.events_first); i < std::min(next, m.events_next); ++i)
    if (state["events"][i - from] != m.events[i - m.events_first]) {
      note("event " + std::to_string(i) + ": " + m.events[i - m.events_first].dump() + " against " +
           state["events"][i - from].dump());
      break;
    }
  return d;
}

}  // namespace teamtree::testing
