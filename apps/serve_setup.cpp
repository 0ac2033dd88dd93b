#include "serve_setup.hpp"

#include <iostream>

namespace teamtree::cli {

std::unique_ptr<net::endpoint> start_endpoint(behaviors::controller_hub& hub, const std::string& serve,
                                              const task::scenario_spec& scenario,
                                              const std::vector<task::robot_spec>& team,
                                              const std::vector<std::string>& robots, bool quiet) {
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
  auto ep = std::make_unique<net::endpoint>(hub, address, port, info);
  if (!quiet) {
    const std::string host = address.find(':') != std::string::npos ? "[" + address + "]" : address;
    std::cout << "serving controllers on " << host << ":" << ep->port() << " (JSON lines, WebSocket /ws)";
    for (const auto& p : info.people)
      std::cout << "; " << p << ": http://" << host << ":" << ep->port() << "/people/" << p;
    std::cout << std::endl;
  }
  return ep;
}

}  // namespace teamtree::cli
