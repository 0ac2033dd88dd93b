// asio_controller: a robot controller for the teamtree controller protocol
// (docs/controller-protocol.md) on Boost.Asio, like fake_robot.py but smaller.
//
//   asio_controller --port P [--host 127.0.0.1] --robot ID --kinds a,b
//
// One io_context, one thread, no thread per run: every run is a steady_timer. For each `start`
// it sends one `progress` and, params.duration seconds later (default 0.2), `succeeded`.
// `cancel` and `release` stop a run (nothing more is sent for it); `pause` / `resume` hold its
// timer and go on. Exits 0 when the server closes the connection, 2 when it cannot connect or
// its hello is refused.
//
//   g++ -std=c++17 -Wall -Wextra -O1 asio_controller.cpp -o asio_controller -pthread
#include <algorithm>
#include <boost/asio.hpp>
#include <chrono>
#include <cstdlib>
#include <deque>
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

namespace asio = boost::asio;
using asio::ip::tcp;
using json = nlohmann::json;
using clock_type = std::chrono::steady_clock;

namespace {

constexpr std::size_t max_line = 64 * 1024;  // the protocol's bound on a line

struct Options {
  std::string host = "127.0.0.1";
  unsigned short port = 0;
  std::string robot;
  std::vector<std::string> kinds;
};

struct Run {
  explicit Run(asio::io_context& io) : timer(io) {}
  asio::steady_timer timer;
  std::string behavior;
  clock_type::duration left{};  // while paused: how much of the run is left
  bool paused = false;
};

class Controller {
 public:
  Controller(asio::io_context& io, Options opts) : io_(io), opts_(std::move(opts)), socket_(io), retry_(io) {}

  void start() {
    deadline_ = clock_type::now() + std::chrono::seconds(10);
    connect();
  }

  int exit_code() const { return exit_code_; }

 private:
  // Connecting, retried for up to 10 s (the server may still be starting).
  void connect() {
    tcp::endpoint to(asio::ip::make_address(opts_.host), opts_.port);
    socket_.async_connect(to, [this](const boost::system::error_code& ec) {
      if (!ec) {
        socket_.set_option(tcp::no_delay(true));
        json hello = {{"type", "hello"},
                      {"protocol", 1},
                      {"robot", opts_.robot},
                      {"kinds", opts_.kinds},
                      {"name", "asio_controller"}};
        send(hello);
        std::cout << "hello " << opts_.robot << " to " << opts_.host << ':' << opts_.port << std::endl;
        read();
        return;
      }
      boost::system::error_code ignored;
      socket_.close(ignored);
      if (clock_type::now() >= deadline_) {
        std::cout << "cannot connect to " << opts_.host << ':' << opts_.port << ": " << ec.message()
                  << std::endl;
        exit_code_ = 2;
        return;
      }
      retry_.expires_after(std::chrono::milliseconds(200));
      retry_.async_wait([this](const boost::system::error_code& e) {
        if (!e) connect();
      });
    });
  }

  void read() {
    asio::async_read_until(socket_, in_, '\n', [this](const boost::system::error_code& ec, std::size_t n) {
      if (ec) {  // eof, reset, or a line over max_line
        if (ec != asio::error::eof) std::cout << "read: " << ec.message() << std::endl;
        if (!welcomed_) {
          std::cout << "the connection closed before a welcome" << std::endl;
          exit_code_ = 2;
        } else {
          std::cout << "connection closed" << std::endl;
        }
        shut_down();
        return;
      }
      std::string line(asio::buffers_begin(in_.data()), asio::buffers_begin(in_.data()) + n);
      in_.consume(n);
      while (!line.empty() && (line.back() == '\n' || line.back() == '\r')) line.pop_back();
      if (!line.empty() && !handle(line)) {
        shut_down();
        return;
      }
      read();
    });
  }

  // One line from the server; false to stop (the hello was refused).
  bool handle(const std::string& line) {
    json msg = json::parse(line, nullptr, /*allow_exceptions=*/false);
    if (!msg.is_object() || !msg.contains("type") || !msg["type"].is_string()) {
      std::cout << "malformed line ignored: " << line.substr(0, 200) << std::endl;
      return true;
    }
    const std::string type = msg["type"].get<std::string>();
    if (!welcomed_) {
      if (type == "welcome") {
        welcomed_ = true;
        std::cout << "welcome " << msg.value("task", json()).dump() << std::endl;
        return true;
      }
      if (type == "error") {
        std::cout << "hello refused: " << msg.value("message", line) << std::endl;
        exit_code_ = 2;
        return false;
      }
    }
    const json run_field = msg.value("run", json());
    const std::string run_id = run_field.is_string() ? run_field.get<std::string>() : std::string();
    if (type == "start") {
      if (run_id.empty()) {
        std::cout << "start without a run ignored" << std::endl;
      } else {
        start_run(run_id, msg);
      }
    } else if (type == "cancel" || type == "release" || type == "pause" || type == "resume") {
      auto it = runs_.find(run_id);
      if (it == runs_.end()) {
        std::cout << type << " of unknown run " << run_id << " ignored" << std::endl;
        return true;
      }
      std::cout << type << ' ' << run_id << ' ' << it->second->behavior << std::endl;
      Run& run = *it->second;
      if (type == "cancel" || type == "release") {
        run.timer.cancel();
        runs_.erase(it);
      } else if (type == "pause" && !run.paused) {
        run.paused = true;
        run.left = std::max(clock_type::duration::zero(), run.timer.expiry() - clock_type::now());
        run.timer.cancel();
      } else if (type == "resume" && run.paused) {
        run.paused = false;
        arm(run_id, it->second, run.left);
      }
    } else if (type == "error") {
      std::cout << "error from server: " << msg.value("message", std::string()) << std::endl;
    } else {
      std::cout << type << " ignored" << std::endl;
    }
    return true;
  }

  void start_run(const std::string& run_id, const json& msg) {
    if (runs_.count(run_id)) {
      std::cout << "start of a run already running ignored: " << run_id << std::endl;
      return;
    }
    auto run = std::make_shared<Run>(io_);
    const json behavior = msg.value("behavior", json("?"));
    run->behavior = behavior.is_string() ? behavior.get<std::string>() : behavior.dump();
    const json params = msg.value("params", json::object());
    double seconds = 0.2;
    if (params.is_object() && params.contains("duration") && params["duration"].is_number())
      seconds = std::max(0.0, params["duration"].get<double>());
    runs_[run_id] = run;
    std::cout << "start " << run_id << ' ' << run->behavior << ' ' << params.dump() << std::endl;
    send({{"type", "progress"}, {"run", run_id}, {"fraction", 0.5}, {"note", "on my way"}});
    arm(run_id, run,
        std::chrono::duration_cast<clock_type::duration>(std::chrono::duration<double>(seconds)));
  }

  void arm(const std::string& run_id, const std::shared_ptr<Run>& run, clock_type::duration left) {
    run->timer.expires_after(left);
    run->timer.async_wait(
        [this, run_id, weak = std::weak_ptr<Run>(run)](const boost::system::error_code& ec) {
          auto self = weak.lock();
          if (ec || !self || self->paused) return;  // cancelled, released or paused
          auto it = runs_.find(run_id);
          if (it == runs_.end() || it->second != self) return;
          runs_.erase(it);
          send({{"type", "succeeded"}, {"run", run_id}});
          std::cout << "succeeded " << run_id << ' ' << self->behavior << std::endl;
        });
  }

  // Writing: one async_write at a time, the rest queued.
  void send(const json& msg) {
    if (!socket_.is_open()) return;
    out_.push_back(msg.dump() + "\n");
    if (out_.size() == 1) write();
  }

  void write() {
    asio::async_write(socket_, asio::buffer(out_.front()),
                      [this](const boost::system::error_code& ec, std::size_t) {
                        if (ec) {
                          out_.clear();
                          return;  // the read side sees the end of the connection
                        }
                        out_.pop_front();
                        if (!out_.empty()) write();
                      });
  }

  void shut_down() {
    for (auto& entry : runs_) entry.second->timer.cancel();
    runs_.clear();
    retry_.cancel();
    boost::system::error_code ignored;
    socket_.shutdown(tcp::socket::shutdown_both, ignored);
    socket_.close(ignored);
  }

  asio::io_context& io_;
  Options opts_;
  tcp::socket socket_;
  asio::steady_timer retry_;
  clock_type::time_point deadline_{};
  asio::streambuf in_{max_line};
  std::deque<std::string> out_;
  std::map<std::string, std::shared_ptr<Run>> runs_;
  bool welcomed_ = false;
  int exit_code_ = 0;
};

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> parts;
  std::istringstream in(s);
  for (std::string part; std::getline(in, part, sep);)
    if (!part.empty()) parts.push_back(part);
  return parts;
}

int usage(const char* why) {
  std::cerr << why << "\nusage: asio_controller --port P [--host 127.0.0.1] --robot ID --kinds a,b\n";
  return 64;
}

}  // namespace

int main(int argc, char** argv) {
  Options opts;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (i + 1 >= argc) return usage(("missing the value of " + arg).c_str());
    const std::string value = argv[++i];
    if (arg == "--port") {
      char* end = nullptr;
      const long port = std::strtol(value.c_str(), &end, 10);
      if (*end != '\0' || port <= 0 || port > 65535) return usage("--port wants 1..65535");
      opts.port = static_cast<unsigned short>(port);
    } else if (arg == "--host") {
      opts.host = value;
    } else if (arg == "--robot") {
      opts.robot = value;
    } else if (arg == "--kinds") {
      opts.kinds = split(value, ',');
    } else {
      return usage(("unknown option " + arg).c_str());
    }
  }
  if (opts.port == 0 || opts.robot.empty() || opts.kinds.empty())
    return usage("--port, --robot and --kinds are required");
  boost::system::error_code ec;
  asio::ip::make_address(opts.host, ec);
  if (ec) return usage("--host wants an IP address");

  asio::io_context io;
  Controller controller(io, opts);
  controller.start();
  io.run();
  return controller.exit_code();
}
