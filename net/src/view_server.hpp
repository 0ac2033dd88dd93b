#pragma once
// The live view's WebSocket side (docs/live-view.md): browsers on GET /ws/view get a snapshot,
// then a frame of what changed at most every 33 ms, built only while somebody watches. A
// browser has at most one frame in flight: one that reads slowly gets fewer, larger frames, and
// nothing of the team ever waits for it. On the endpoint's I/O thread.

#include <atomic>
#include <boost/asio.hpp>
#include <boost/beast/http.hpp>
#include <memory>
#include <string>

#include "teamtree/view/view_feed.hpp"

namespace teamtree::net::detail {

class viewer;

class view_server : public std::enable_shared_from_this<view_server> {
 public:
  static constexpr std::size_t max_viewers = 32;
  static constexpr int send_buffer_bytes = 16 * 1024;
  static constexpr auto frame_period = std::chrono::milliseconds(33);
  /// A frame not written within this long: the browser is gone or stuck, and is dropped.
  static constexpr auto write_deadline = std::chrono::seconds(20);

  view_server(boost::asio::io_context& io, std::shared_ptr<view::view_feed> feed);

  /// A WebSocket upgrade for /ws/view; refused (closed) beyond max_viewers.
  void accept(boost::asio::ip::tcp::socket sock,
              boost::beast::http::request<boost::beast::http::string_body> req);
  /// GET /state: the snapshot now.
  std::string state_json();
  void close_all();
  /// Browsers watching now; any thread.
  std::size_t viewers() const { return count_.load(); }

 private:
  friend class viewer;
  void tick();
  void gone(viewer* v);

  boost::asio::io_context& io_;
  std::shared_ptr<view::view_feed> feed_;
  boost::asio::steady_timer timer_;
  bool ticking_ = false;
  std::vector<std::shared_ptr<viewer>> viewers_;
  std::atomic<std::size_t> count_{0};
};

}  // namespace teamtree::net::detail
