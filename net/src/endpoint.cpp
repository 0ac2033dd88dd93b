// The endpoint (docs/controller-protocol.md): Asio accepts, each connection is a session that
// speaks JSON lines, or HTTP (a person's page) and WebSocket on GET /ws. One I/O thread; the
// run is reached only through the hub, which never blocks it.

#include "teamtree/net/endpoint.hpp"

#include <spdlog/spdlog.h>

#include <atomic>
#include <boost/asio.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>
#include <deque>
#include <map>
#include <optional>
#include <stdexcept>
#include <thread>

#include "person_page.hpp"
#include "teamtree/behaviors/reports.hpp"
#include "teamtree/view/xml_escape.hpp"
#include "view_page.hpp"
#include "view_server.hpp"

namespace teamtree::net {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
using tcp = asio::ip::tcp;

namespace {

constexpr std::size_t max_connections = 64;
constexpr std::size_t max_queue = 1000;
constexpr auto hello_deadline = std::chrono::seconds(10);

std::string shortened(std::string_view s) {
  std::string out(s.substr(0, 120));
  if (s.size() > 120) out += "…";
  return out;
}

std::string html_escape(const std::string& s) {
  return view::xml_escape(s);
}

}  // namespace

class session;

struct endpoint::impl {
  impl(behaviors::controller_hub& h, endpoint_info i) : hub(h), info(std::move(i)), acceptor(io) {}
  behaviors::controller_hub& hub;
  endpoint_info info;
  asio::io_context io;
  tcp::acceptor acceptor;
  std::thread thread;
  std::atomic<std::size_t> open{0};
  std::map<session*, std::weak_ptr<session>> sessions;  // the I/O thread's
  std::shared_ptr<detail::view_server> views;           // when the live view is served
  void accept();
};

namespace {

// A controller's port: what the hub sends goes onto the session's queue, on the I/O thread.
class session_port : public behaviors::controller_port {
 public:
  session_port(asio::io_context& io, std::weak_ptr<session> s) : io_(io), s_(std::move(s)) {}
  void send(const task::value& message) override;

 private:
  asio::io_context& io_;
  std::weak_ptr<session> s_;
};

}  // namespace

class session : public std::enable_shared_from_this<session> {
 public:
  session(endpoint::impl& ep, tcp::socket sock)
      : ep_(ep), sock_(std::move(sock)), buf_(behaviors::max_report_bytes + 1), hello_timer_(ep.io) {}
  ~session() { detach(); }

  void start() {
    ++ep_.open;
    ep_.sessions[this] = weak_from_this();
    hello_timer_.expires_after(hello_deadline);
    hello_timer_.async_wait([self = shared_from_this()](beast::error_code ec) {
      if (!ec && self->controller_ == 0 && !self->http_only_) self->close("no hello within 10 s");
    });
    read_first_line();
  }

  void enqueue(std::string text) {
    if (closed_) return;
    if (queue_.size() >= max_queue)
      return close("its queue is full (" + std::to_string(max_queue) + " messages unread)");
    queue_.push_back(std::move(text));
    if (!writing_) write_next();
  }

  // Its socket was moved to the live view: nothing to shut down here.
  void handed_over() {
    closed_ = true;
    hello_timer_.cancel();
    ep_.sessions.erase(this);
    --ep_.open;
  }

  void close(const std::string& why) {
    if (closed_) return;
    closed_ = true;
    if (!why.empty()) spdlog::info("endpoint: closing {}: {}", who(), why);
    hello_timer_.cancel();
    detach();
    beast::error_code ec;
    if (ws_) {
      ws_->next_layer().shutdown(tcp::socket::shutdown_both, ec);
      ws_->next_layer().close(ec);
    } else {
      sock_.shutdown(tcp::socket::shutdown_both, ec);
      sock_.close(ec);
    }
    ep_.sessions.erase(this);
    --ep_.open;
  }

 private:
  std::string who() const {
    return controller_ ? "controller '" + name_ + "' of " + robot_ : std::string("a connection");
  }
  void detach() {
    if (controller_) ep_.hub.detach(std::exchange(controller_, 0));
  }

  // The first line tells JSON lines from HTTP.
  void read_first_line() {
    asio::async_read_until(sock_, asio::dynamic_buffer(lines_, behaviors::max_report_bytes + 1), '\n',
                           [self = shared_from_this()](beast::error_code ec, std::size_t n) {
                             if (ec) return self->read_failed(ec);
                             for (const char* m : {"GET ", "HEAD ", "POST ", "PUT ", "OPTIONS ", "DELETE "})
                               if (self->lines_.rfind(m, 0) == 0) return self->read_http();
                             self->on_line(n);
                           });
  }
  void read_line() {
    asio::async_read_until(sock_, asio::dynamic_buffer(lines_, behaviors::max_report_bytes + 1), '\n',
                           [self = shared_from_this()](beast::error_code ec, std::size_t n) {
                             if (ec) return self->read_failed(ec);
                             self->on_line(n);
                           });
  }
  void on_line(std::size_t n) {
    std::string line = lines_.substr(0, n);
    lines_.erase(0, n);
    while (!line.empty() && (line.back() == '\n' || line.back() == '\r')) line.pop_back();
    if (!line.empty()) on_message(line);
    if (!closed_) read_line();
  }
  void read_failed(beast::error_code ec) {
    if (ec == asio::error::not_found || ec == http::error::buffer_overflow ||
        ec == websocket::error::message_too_big)
      send_error("message longer than " + std::to_string(behaviors::max_report_bytes) + " bytes", "");
    close(ec == asio::error::eof || ec == websocket::error::closed ? "" : ec.message());
  }

  void read_http() {
    // What was read so far is the request's start: the parser reads it from the buffer.
    buf_.commit(asio::buffer_copy(buf_.prepare(lines_.size()), asio::buffer(lines_)));
    lines_.clear();
    req_.emplace();
    req_->body_limit(behaviors::max_report_bytes);
    http::async_read(sock_, buf_, *req_, [self = shared_from_this()](beast::error_code ec, std::size_t) {
      if (ec) return self->close(ec.message());
      self->on_request();
    });
  }
  void on_request() {
    const auto& req = req_->get();
    std::string target(req.target());
    if (websocket::is_upgrade(req) && ep_.views &&
        (target == "/ws/view" || target.rfind("/ws/view?", 0) == 0)) {
      // The browser's socket is the view's from now on: this session ends, the socket lives on.
      auto& views = *ep_.views;
      handed_over();
      views.accept(std::move(sock_), std::move(req_->release()));
      return;
    }
    if (websocket::is_upgrade(req) && (target == "/ws" || target.rfind("/ws?", 0) == 0)) {
      ws_.emplace(std::move(sock_));
      ws_->read_message_max(behaviors::max_report_bytes);
      ws_->async_accept(req, [self = shared_from_this()](beast::error_code ec) {
        if (ec) return self->close(ec.message());
        self->read_frame();
      });
      return;
    }
    http_only_ = true;
    auto res = std::make_shared<http::response<http::string_body>>(http::status::ok, req.version());
    res->set(http::field::server, "teamtree");
    res->set(http::field::cache_control, "no-store");
    res->keep_alive(false);
    if (req.method() != http::verb::get && req.method() != http::verb::head) {
      res->result(http::status::method_not_allowed);
      res->set(http::field::content_type, "text/plain");
      res->body() = "only GET\n";
    } else if (target.rfind("/people/", 0) == 0 && target.size() > 8) {
      res->set(http::field::content_type, "text/html; charset=utf-8");
      res->body() = detail::person_page_html;
    } else if (ep_.views && (target == "/view" || target.rfind("/view?", 0) == 0)) {
      res->set(http::field::content_type, "text/html; charset=utf-8");
      res->body() = detail::view_page_html;
    } else if (ep_.views && target == "/state") {
      res->set(http::field::content_type, "application/json");
      res->body() = ep_.views->state_json();
    } else if (target == "/metrics" || target.rfind("/metrics?", 0) == 0) {
      if (ep_.info.metrics) {
        res->set(http::field::content_type, "text/plain; version=0.0.4; charset=utf-8");
        res->body() = ep_.info.metrics();
      } else {
        res->result(http::status::not_found);
        res->set(http::field::content_type, "text/plain");
        res->body() = "no metrics on this endpoint\n";
      }
    } else if (target == "/" || target == "/people" || target == "/people/") {
      res->set(http::field::content_type, "text/html; charset=utf-8");
      std::string body = "<!doctype html><meta charset=utf-8><title>teamtree</title><h1>teamtree: " +
                         html_escape(ep_.info.task) + "</h1><ul>";
      if (ep_.views) body += "<li><a href=\"/view\">the live view</a></li>";
      for (const auto& p : ep_.info.people)
        body += "<li><a href=\"/people/" + html_escape(p) + "\">" + html_escape(p) + "</a></li>";
      res->body() = body + "</ul>";
    } else {
      res->result(http::status::not_found);
      res->set(http::field::content_type, "text/plain");
      res->body() = ep_.views ? "not found: try /view or /people/ID\n" : "not found: try /people/ID\n";
    }
    res->prepare_payload();
    http::async_write(sock_, *res,
                      [self = shared_from_this(), res](beast::error_code, std::size_t) { self->close(""); });
  }
  void read_frame() {
    ws_->async_read(buf_, [self = shared_from_this()](beast::error_code ec, std::size_t) {
      if (ec) return self->read_failed(ec);
      std::string text = beast::buffers_to_string(self->buf_.data());
      self->buf_.consume(self->buf_.size());
      self->on_message(text);
      if (!self->closed_) self->read_frame();
    });
  }

  void write_next() {
    if (queue_.empty() || closed_) {
      writing_ = false;
      return;
    }
    writing_ = true;
    auto done = [self = shared_from_this()](beast::error_code ec, std::size_t) {
      if (ec) return self->close(ec.message());
      self->queue_.pop_front();
      self->write_next();
    };
    if (ws_) {
      ws_->text(true);
      ws_->async_write(asio::buffer(queue_.front()), done);
    } else {
      queue_.front() += '\n';
      asio::async_write(sock_, asio::buffer(queue_.front()), done);
    }
  }

  void send(const task::value& m) { enqueue(m.dump(-1, ' ', false, task::value::error_handler_t::replace)); }
  void send_error(const std::string& message, std::string_view line) {
    send({{"type", "error"}, {"message", message}, {"line", shortened(line)}});
  }

  void on_message(const std::string& text) {
    std::string error;
    auto r = behaviors::parse_report(text, error);
    if (!r) return send_error(error, text);
    if (r->kind == behaviors::report_kind::ping) return send({{"type", "pong"}});
    if (r->kind == behaviors::report_kind::hello) return on_hello(*r, text);
    if (!controller_) return send_error("say hello first", text);
    if (!ep_.hub.deliver(controller_, *r, error)) send_error(error, text);
  }

  void on_hello(const behaviors::report& r, const std::string& text) {
    if (controller_) return send_error("hello again: this connection is attached already", text);
    if (r.protocol != behaviors::protocol_version) {
      send_error("protocol " + std::to_string(r.protocol) + " is not spoken here: this runtime speaks " +
                     std::to_string(behaviors::protocol_version),
                 text);
      return close_after_queue();
    }
    const auto& robots = ep_.info.robots;
    if (std::find(robots.begin(), robots.end(), r.text) == robots.end()) {
      std::string held;
      for (const auto& id : robots) held += (held.empty() ? "" : ", ") + id;
      send_error("robot '" + shortened(r.text) + "' is not run by this process (it runs " + held + ")", text);
      return close_after_queue();
    }
    std::vector<std::string> kinds;
    for (const auto& k : r.val) kinds.push_back(k.get<std::string>());
    robot_ = r.text;
    name_ = r.name.empty() ? "anonymous" : r.name;
    hello_timer_.cancel();
    // The welcome is queued before any start the hub may send at once.
    task::value team = task::value::array();
    for (const auto& id : ep_.info.team) team.push_back(id);
    send({{"type", "welcome"},
          {"protocol", behaviors::protocol_version},
          {"robot", robot_},
          {"kinds", r.val},
          {"task", ep_.info.task},
          {"team", team}});
    auto port = std::make_shared<session_port>(ep_.io, weak_from_this());
    controller_ = ep_.hub.attach(robot_, std::move(kinds), name_, port, r.wants_state);
    spdlog::info("endpoint: controller '{}' serves {} on {}", name_, r.val.dump(), robot_);
  }
  // Refused: the error goes out, then the connection closes.
  void close_after_queue() {
    asio::post(ep_.io, [self = shared_from_this()] { self->close_when_written(); });
  }
  void close_when_written() {
    if (closed_) return;
    if (writing_) {
      asio::post(ep_.io, [self = shared_from_this()] { self->close_when_written(); });
      return;
    }
    close("refused");
  }

  endpoint::impl& ep_;
  tcp::socket sock_;
  std::optional<websocket::stream<tcp::socket>> ws_;
  std::string lines_;       // JSON lines: what is read and not yet taken
  beast::flat_buffer buf_;  // HTTP and WebSocket
  std::optional<http::request_parser<http::string_body>> req_;
  asio::steady_timer hello_timer_;
  std::deque<std::string> queue_;
  bool writing_ = false;
  bool closed_ = false;
  bool http_only_ = false;
  int controller_ = 0;
  std::string robot_, name_;
};

void session_port::send(const task::value& message) {
  asio::post(io_,
             [s = s_, text = message.dump(-1, ' ', false, task::value::error_handler_t::replace)]() mutable {
               if (auto strong = s.lock()) strong->enqueue(std::move(text));
             });
}

void endpoint::impl::accept() {
  acceptor.async_accept([this](beast::error_code ec, tcp::socket sock) {
    if (ec == asio::error::operation_aborted || !acceptor.is_open()) return;
    if (!ec) {
      if (open.load() >= max_connections) {
        beast::error_code ignored;
        const std::string refusal = task::value{{"type", "error"},
                                                {"message", "too many connections (the limit is " +
                                                                std::to_string(max_connections) + ")"},
                                                {"line", ""}}
                                        .dump() +
                                    "\n";
        asio::write(sock, asio::buffer(refusal), ignored);
        sock.close(ignored);
      } else {
        std::make_shared<session>(*this, std::move(sock))->start();
      }
    }
    accept();
  });
}

std::pair<std::string, std::uint16_t> parse_serve_address(const std::string& text) {
  std::string host = "127.0.0.1", port = text;
  if (!text.empty() && text[0] == '[') {
    auto close = text.find("]:");
    if (close == std::string::npos)
      throw std::invalid_argument("expected [ADDRESS]:PORT, got '" + text + "'");
    host = text.substr(1, close - 1);
    port = text.substr(close + 2);
  } else if (auto colon = text.rfind(':'); colon != std::string::npos) {
    host = text.substr(0, colon);
    port = text.substr(colon + 1);
  }
  if (host == "localhost") host = "127.0.0.1";
  boost::system::error_code ec;
  asio::ip::make_address(host, ec);
  if (ec) throw std::invalid_argument("'" + host + "' is not an IP address (in '" + text + "')");
  if (port.empty() || port.size() > 5 || port.find_first_not_of("0123456789") != std::string::npos ||
      std::stoul(port) > 65535)
    throw std::invalid_argument("'" + port + "' is not a port number (0 to 65535, in '" + text + "')");
  return {host, static_cast<std::uint16_t>(std::stoul(port))};
}

endpoint::endpoint(behaviors::controller_hub& hub, const std::string& address, std::uint16_t port,
                   endpoint_info info)
    : impl_(std::make_shared<impl>(hub, std::move(info))) {
  if (impl_->info.view) impl_->views = std::make_shared<detail::view_server>(impl_->io, impl_->info.view);
  beast::error_code ec;
  tcp::endpoint at(asio::ip::make_address(address, ec), port);
  if (ec) throw std::runtime_error("endpoint: '" + address + "' is not an IP address");
  auto& a = impl_->acceptor;
  a.open(at.protocol(), ec);
  if (!ec) a.set_option(asio::socket_base::reuse_address(true), ec);
  if (!ec) a.bind(at, ec);
  if (!ec) a.listen(asio::socket_base::max_listen_connections, ec);
  if (ec)
    throw std::runtime_error("endpoint: cannot listen on " + address + ":" + std::to_string(port) + ": " +
                             ec.message());
  impl_->accept();
  impl_->thread = std::thread([i = impl_.get()] { i->io.run(); });
}

endpoint::~endpoint() {
  asio::post(impl_->io, [i = impl_.get()] {
    beast::error_code ec;
    i->acceptor.close(ec);
    auto sessions = i->sessions;
    for (auto& [p, w] : sessions)
      if (auto s = w.lock()) s->close("");
    if (i->views) i->views->close_all();
  });
  impl_->thread.join();
}

std::uint16_t endpoint::port() const {
  return impl_->acceptor.local_endpoint().port();
}

std::size_t endpoint::connections() const {
  return impl_->open.load();
}

std::size_t endpoint::viewers() const {
  return impl_->views ? impl_->views->viewers() : 0;
}

}  // namespace teamtree::net
