#pragma once
// The endpoint where controllers and people join a run (docs/controller-protocol.md): one port,
// JSON lines over TCP, the same messages over WebSocket (GET /ws), and people's pages over HTTP
// (GET /people/ID). Boost.Asio and Beast on one I/O thread of its own; it talks to the run only
// through the controller hub. Bounded: connections, line length, each connection's queue, the
// time to say hello.

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "teamtree/behaviors/controller_hub.hpp"
#include "teamtree/view/view_feed.hpp"

namespace teamtree::net {

struct endpoint_info {
  std::string task;                 // for `welcome`
  std::vector<std::string> team;    // robot ids, for `welcome`
  std::vector<std::string> robots;  // the robots this process holds: a hello for another is refused
  std::vector<std::string> people;  // of those, the people: the index page links to their pages
  /// The live view (docs/live-view.md): GET /view, /state and the WebSocket /ws/view; none
  /// when null.
  std::shared_ptr<view::view_feed> view;
  /// GET /metrics: the Prometheus text (docs/user-guide.md#metrics), made on the endpoint's
  /// I/O thread at each scrape; 404 when empty.
  std::function<std::string()> metrics;
};

/// "PORT", "ADDR:PORT" or "[V6ADDR]:PORT" → address (loopback by default) and port; throws
/// std::invalid_argument naming what is wrong.
std::pair<std::string, std::uint16_t> parse_serve_address(const std::string& text);

class endpoint {
 public:
  /// Listens on address:port (port 0: any free one) and serves on a thread of its own; throws
  /// std::runtime_error when it cannot listen.
  endpoint(behaviors::controller_hub& hub, const std::string& address, std::uint16_t port,
           endpoint_info info);
  ~endpoint();  // closes every connection (their controllers are detached) and stops
  endpoint(const endpoint&) = delete;
  endpoint& operator=(const endpoint&) = delete;

  std::uint16_t port() const;
  /// Connections open now (controllers and pages; browsers of the live view not counted).
  std::size_t connections() const;
  /// Browsers watching the live view now.
  std::size_t viewers() const;

  struct impl;

 private:
  std::shared_ptr<impl> impl_;
};

}  // namespace teamtree::net
