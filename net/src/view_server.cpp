#include "view_server.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <boost/beast/core.hpp>
#include <boost/beast/websocket.hpp>
#include <optional>

namespace teamtree::net::detail {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace websocket = beast::websocket;
using tcp = asio::ip::tcp;

// One browser: its socket, where it is in the view, and the frame it is being sent.
class viewer : public std::enable_shared_from_this<viewer> {
 public:
  viewer(view_server& server, tcp::socket sock) : server_(server), ws_(std::move(sock)) {}

  void start(beast::http::request<beast::http::string_body> req) {
    // /ws/view?ack=1: it acks every frame from the first (the page does); others from their first ack.
    acking_ = std::string(req.target()).find("ack=1") != std::string::npos;
    ws_.read_message_max(4096);  // controls are a few bytes
    ws_.async_accept(req, [self = shared_from_this()](beast::error_code ec) {
      if (ec) return self->close();
      self->accepted_ = true;
      self->read();  // the snapshot goes out at the next tick, within 33 ms
    });
  }
  // A browser that acks gets its next frame only once it has applied the last one.
  bool ready() const { return accepted_ && !writing_ && !closed_ && (!acking_ || unacked_ == 0); }
  bool stuck(std::chrono::steady_clock::time_point now) const {
    return writing_ && now - write_began_ > view_server::write_deadline;
  }
  view::team_view::cursor& cursor() { return cursor_; }
  bool has_snapshot() const { return has_snapshot_; }
  void got_snapshot() { has_snapshot_ = true; }

  void send(std::string text, bool frame = true) {
    if (frame) ++unacked_;
    writing_ = true;
    write_began_ = std::chrono::steady_clock::now();
    out_ = std::move(text);
    ws_.text(true);
    ws_.async_write(asio::buffer(out_), [self = shared_from_this()](beast::error_code ec, std::size_t) {
      self->writing_ = false;
      if (ec) self->close();
    });
  }
  void close() {
    if (closed_) return;
    closed_ = true;
    beast::error_code ec;
    ws_.next_layer().shutdown(tcp::socket::shutdown_both, ec);
    ws_.next_layer().close(ec);
    server_.gone(this);
  }

 private:
  void read() {
    ws_.async_read(in_, [self = shared_from_this()](beast::error_code ec, std::size_t) {
      if (ec) return self->close();
      std::string text = beast::buffers_to_string(self->in_.data());
      self->in_.consume(self->in_.size());
      self->on_message(text);
      if (!self->closed_) self->read();
    });
  }
  void on_message(const std::string& text) {
    auto j = nlohmann::json::parse(text, nullptr, false);
    if (j.is_object() && j.value("type", nlohmann::json()) == "ack") {
      // One ack a frame: frames sent before its first ack are drained too, not forgotten.
      acking_ = true;
      unacked_ = std::max(0, unacked_ - 1);
      return;
    }
    std::string error = !j.is_object() || !j.contains("type") || !j["type"].is_string()
                            ? "expected a JSON object with a \"type\""
                            : server_.feed_->control(j);
    if (!error.empty() && !writing_) {
      // Errors are rare and tiny; one that finds a frame in flight is dropped, never queued.
      send(nlohmann::json{{"type", "error"}, {"message", error}}.dump(
               -1, ' ', false, nlohmann::json::error_handler_t::replace),
           false);
    }
    // What a control changed goes out at the next tick: a flood of controls makes no more
    // frames than the period allows, for this browser or any other.
  }

  view_server& server_;
  websocket::stream<tcp::socket> ws_;
  beast::flat_buffer in_;
  std::string out_;
  view::team_view::cursor cursor_;
  std::chrono::steady_clock::time_point write_began_{};
  bool accepted_ = false, writing_ = false, closed_ = false, has_snapshot_ = false, acking_ = false;
  int unacked_ = 0;  // frames sent since its last ack
};

view_server::view_server(asio::io_context& io, std::shared_ptr<view::view_feed> feed)
    : io_(io), feed_(std::move(feed)), timer_(io) {}

void view_server::accept(tcp::socket sock, beast::http::request<beast::http::string_body> req) {
  if (viewers_.size() >= max_viewers) {
    spdlog::info("view: refusing a browser: {} are watching already", max_viewers);
    beast::error_code ec;
    sock.close(ec);
    return;
  }
  // A small send buffer: a browser that reads slowly fills it soon, its frame stays in flight,
  // and what changes meanwhile goes in its next frame instead of queueing in the kernel.
  beast::error_code ec;
  sock.set_option(asio::socket_base::send_buffer_size(send_buffer_bytes), ec);
  auto v = std::make_shared<viewer>(*this, std::move(sock));
  viewers_.push_back(v);
  count_ = viewers_.size();
  v->start(std::move(req));
  if (!ticking_) {
    ticking_ = true;
    timer_.expires_after(frame_period);
    timer_.async_wait([self = shared_from_this()](beast::error_code ec) {
      if (!ec) self->tick();
    });
  }
}

std::string view_server::state_json() {
  std::string out;
  feed_->read([&](const view::team_view& v) {
    view::team_view::cursor c;
    out = v.snapshot(c).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  });
  return out;
}

void view_server::tick() {
  auto now = std::chrono::steady_clock::now();
  for (auto& v : std::vector<std::shared_ptr<viewer>>(viewers_))
    if (v->stuck(now)) v->close();
  bool anyone = false;
  for (auto& v : viewers_) anyone = anyone || v->ready();
  if (anyone) {
    std::vector<std::pair<std::shared_ptr<viewer>, std::string>> out;
    feed_->read([&](const view::team_view& view) {
      for (auto& v : viewers_) {
        if (!v->ready()) continue;
        auto& c = v->cursor();
        if (!v->has_snapshot() || c.epoch != view.epoch()) {
          out.emplace_back(v,
                           view.snapshot(c).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace));
          v->got_snapshot();
        } else if (auto f = view.frame(c)) {
          out.emplace_back(v, f->dump(-1, ' ', false, nlohmann::json::error_handler_t::replace));
        }
      }
    });
    for (auto& [v, text] : out) v->send(std::move(text));  // outside the feed's lock
  }
  if (viewers_.empty()) {
    ticking_ = false;  // nobody watches: nothing is built until somebody does
    return;
  }
  if (timer_.expiry() <= now) {
    timer_.expires_after(frame_period);
    timer_.async_wait([self = shared_from_this()](beast::error_code ec) {
      if (!ec) self->tick();
    });
  }
}

void view_server::gone(viewer* v) {
  viewers_.erase(
      std::remove_if(viewers_.begin(), viewers_.end(), [v](const auto& p) { return p.get() == v; }),
      viewers_.end());
  count_ = viewers_.size();
}

void view_server::close_all() {
  timer_.cancel();
  for (auto& v : std::vector<std::shared_ptr<viewer>>(viewers_)) v->close();
}

}  // namespace teamtree::net::detail
