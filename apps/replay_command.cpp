// `teamtree replay TRACE.jsonl --serve [ADDR:]PORT`: a recorded trace (a run's, or a team of
// processes' merged one) played into the live view (docs/live-view.md), with pause and seek,
// until Ctrl-C.

#include <chrono>
#include <fstream>
#include <iostream>

#include "commands.hpp"
#include "live_output.hpp"
#include "teamtree/net/endpoint.hpp"
#include "teamtree/view/replay.hpp"

namespace teamtree::cli {

namespace {

struct replay_cli_options {
  std::string trace;
  std::string serve;
  std::string report;
  double speed = 1;
  bool paused = false;
  bool quiet = false;
};

double wall_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

int run_replay(const replay_cli_options& o) {
  std::shared_ptr<view::replay> player;
  std::pair<std::string, std::uint16_t> at;
  try {
    at = net::parse_serve_address(o.serve);
    player = std::make_shared<view::replay>(view::read_trace_file(o.trace), o.speed, !o.paused);
    if (!o.report.empty()) {
      std::ifstream f(o.report);
      auto j = nlohmann::json::parse(f, nullptr, false);
      if (!f || !j.is_object()) throw std::runtime_error(o.report + ": not a JSON report (a run's --json)");
      player->set_report(std::move(j));
    }
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return bad_input;
  }
  auto feed = std::make_shared<view::view_feed>(player->make_view());
  feed->set_puller([player](view::team_view& v) { player->advance(v, wall_seconds()); });
  feed->set_controller([player](const nlohmann::json& m, view::team_view& v) {
    return player->control(m, v, wall_seconds());
  });
  net::endpoint_info info;
  info.task = player->doc().task;
  info.team = player->doc().robots;
  info.view = feed;
  behaviors::controller_hub hub;  // a replay drives nothing: no controller is served
  install_stop_handlers();
  std::unique_ptr<net::endpoint> ep;
  try {
    ep = std::make_unique<net::endpoint>(hub, at.first, at.second, info);
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return run_failed;
  }
  if (!o.quiet) {
    const std::string host = at.first.find(':') != std::string::npos ? "[" + at.first + "]" : at.first;
    std::cout << "replaying " << o.trace << " (" << player->end_time() << " world seconds) on http://" << host
              << ":" << ep->port() << "/view; Ctrl-C ends it" << std::endl;
  }
  wait_for_stop_signal();
  return ok;
}

}  // namespace

command add_replay_command(CLI::App& app) {
  auto o = std::make_shared<replay_cli_options>();
  CLI::App* sub =
      app.add_subcommand("replay", "Play a recorded trace into the live view (docs/live-view.md)");
  sub->add_option("trace", o->trace, "A trace written by --trace (run, robot or launch)")->required();
  sub->add_option("--serve", o->serve, "[ADDR:]PORT to serve the view on (loopback by default)")->required();
  sub->add_option("--speed", o->speed, "World seconds per wall second (0.1 to 1000; default 1)")
      ->check(CLI::Range(view::replay::min_speed, view::replay::max_speed));
  sub->add_option("--report", o->report, "The run's --json report, shown when the replay reaches the end");
  sub->add_flag("--paused", o->paused, "Start paused at t = 0");
  sub->add_flag("--quiet,-q", o->quiet, "Print only errors");
  return [o] { return run_replay(*o); };
}

}  // namespace teamtree::cli
