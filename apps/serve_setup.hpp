#pragma once
// --serve [ADDR:]PORT for `teamtree run` and `teamtree robot`: the endpoint for controllers
// and people (docs/controller-protocol.md).

#include <CLI/CLI.hpp>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "teamtree/behaviors/controller_hub.hpp"
#include "teamtree/net/endpoint.hpp"
#include "teamtree/task/scenario_spec.hpp"

namespace teamtree::cli {

/// Starts the endpoint for `robots` (ids) of `team` on `serve` and says where; nothing when
/// `serve` is empty. `metrics` makes GET /metrics (run_metrics::text); `view` is the live view (/view).
/// Throws std::invalid_argument / std::runtime_error with what is wrong.
std::unique_ptr<net::endpoint> start_endpoint(behaviors::controller_hub& hub, const std::string& serve,
                                              const task::scenario_spec& scenario,
                                              const std::vector<task::robot_spec>& team,
                                              const std::vector<std::string>& robots, bool quiet,
                                              std::function<std::string()> metrics = {},
                                              std::shared_ptr<view::view_feed> view = {});

/// What --serve, --wait-controllers and --linger set.
struct serve_options {
  std::string serve;
  int wait_controllers = 0;
  double linger = 0;
};
/// Declares them on `sub`; `what` says what is served ("every robot's controllers", ...).
void add_serve_options(CLI::App* sub, serve_options& o, const std::string& what);

/// --linger: after the run, keeps the caller's endpoint up for `seconds` or until SIGINT or
/// SIGTERM (a last scrape of /metrics, a last look at the view), saying so unless `quiet`.
void linger_serving(double seconds, bool quiet);

}  // namespace teamtree::cli
