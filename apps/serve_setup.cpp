#include "serve_setup.hpp"

#include <chrono>
#include <iostream>
#include <thread>

#include "live_output.hpp"

namespace teamtree::cli {

std::unique_ptr<net::endpoint> start_endpoint(behaviors::controller_hub& hub, const std::string& serve,
                                              const task::scenario_spec& scenario,
                                              const std::vector<task::robot_spec>& team,
                                              const std::vector<std::string>& robots, bool quiet,
                                              std::function<std::string()> metrics,
                                              std::shared_ptr<view::view_feed> view) {
  if (serve.empty()) return nullptr;
  auto [address, port] = net::parse_serve_address(serve);
  net::endpoint_info info;
  info.task = scenario.task.name;
  for (const auto& r : team) {
    info.team.push_back(r.id);
    bool mine = std::find(robots.begin(), robots.end(), r.id) != robots.end();
    if (mine) info.robots.push_back(r.id);
    if (mine && r.kind == "human") info.people.push_back(r.id);
  }
  info.metrics = std::move(metrics);
  info.view = std::move(view);
  auto ep = std::make_unique<net::endpoint>(hub, address, port, info);
  if (!quiet) {
    const std::string host = address.find(':') != std::string::npos ? "[" + address + "]" : address;
    std::cout << "serving controllers on " << host << ":" << ep->port() << " (JSON lines, WebSocket /ws)";
    if (info.view) std::cout << "; live view: http://" << host << ":" << ep->port() << "/view";
    for (const auto& p : info.people)
      std::cout << "; " << p << ": http://" << host << ":" << ep->port() << "/people/" << p;
    std::cout << std::endl;
  }
  return ep;
}

void linger_serving(double seconds, bool quiet) {
  if (seconds <= 0 || stop_signal.load() != 0) return;
  install_stop_handlers();
  if (!quiet)
    std::cout << "the run has ended; still serving for " << seconds << " s (Ctrl-C to stop)" << std::endl;
  auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  // The endpoint serves on its own thread: this one only waits (a signal sets the flag).
  while (stop_signal.load() == 0 && std::chrono::steady_clock::now() < until)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
}

void add_serve_options(CLI::App* sub, serve_options& o, const std::string& what) {
  sub->add_option("--serve", o.serve,
                  "[ADDR:]PORT: serve " + what +
                      ", the live view (/view) and /metrics there (loopback by default; "
                      "docs/controller-protocol.md, docs/live-view.md)");
  sub->add_option("--wait-controllers", o.wait_controllers,
                  "With --serve: start once N controllers (or pages) are connected; fail (exit 2) if they "
                  "are not within 30 s")
      ->check(CLI::Range(0, 64));
  sub->add_option("--linger", o.linger,
                  "With --serve: go on serving SECONDS after the run ended (a last look at the view, a last "
                  "scrape of /metrics); Ctrl-C ends it sooner")
      ->check(CLI::Range(0.0, 86400.0));
}

}  // namespace teamtree::cli
