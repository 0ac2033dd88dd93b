// `teamtree world --team TEAM.yaml`: the world of a team across processes (net::run_world_process):
// options in, lines and the trace out.

#include <fstream>
#include <iostream>

#include "commands.hpp"
#include "line_writer.hpp"
#include "live_output.hpp"
#include "net_setup.hpp"
#include "task_input.hpp"
#include "teamtree/net/world_process.hpp"
#include "teamtree/sim/run_report.hpp"
#include "teamtree/sim/team_run.hpp"

namespace teamtree::cli {

namespace {

struct world_options : team_options {
  bool verbose = false;
  std::string trace;
};

int run_world(const world_options& o) {
  auto loaded = load_team_or_say(o);
  if (!loaded) return bad_input;
  task::scenario_spec team = std::move(*loaded);
  caf::actor_system_config cfg;
  if (!configure_for_team(cfg, o, net::cert_identity::world(team.team), sim::team_of(team, o.robots).size(),
                          "world of team '" + team.team + "'"))
    return bad_input;
  task::task_tree tree = task::task_tree::build(team.task);
  net::world_process_config c;
  c.team = team;
  c.info = [](const std::string& line) { std::cout << line << std::endl; };
  c.warning = [](const std::string& line) { std::cerr << line << std::endl; };
  c.error = [](const std::string& line) { std::cerr << "error: " << line << "\n"; };
  line_writer live(std::cout);  // the world actor's lines, written off its thread
  c.on_event = [&](const actors::trace_event& e) {
    std::string line = live_line(e, "world", tree, o.verbose);
    if (!line.empty()) live.write(line + "\n");
  };
  install_stop_handlers();
  c.wait_for_stop = [] { wait_for_stop_signal(); };
  // Nothing to save: if CAF's network thread is stuck, do not wait for it.
  c.on_stop = [&] { exit_within(1.0, ok, "world of team '" + team.team + "'"); };
  auto res = net::run_world_process(cfg, c);
  live.flush();
  if (!res.ran) return run_failed;
  if (!o.trace.empty()) {
    // The world's own events (world changes), in the same JSON lines as a robot's trace.
    sim::run_report r;
    r.trace = res.trace;
    std::ofstream(o.trace) << sim::trace_jsonl(r, tree);
  }
  return ok;
}

}  // namespace

command add_world_command(CLI::App& app) {
  auto o = std::make_shared<world_options>();
  CLI::App* sub =
      app.add_subcommand("world", "Hold the world of a team across processes (until SIGINT/SIGTERM)");
  sub->add_option("--team", o->team_file, "Team file: a scenario with robots' ports and the world's port")
      ->required();
  sub->add_option("--speed", o->speed, "World seconds per wall second (default: the file's clock speed)")
      ->check(CLI::PositiveNumber);
  sub->add_option("--loss-timeout", o->loss_timeout,
                  "Seconds without heartbeats before a peer counts as lost")
      ->check(CLI::PositiveNumber);
  sub->add_option("--scheduler", o->scheduler, "CAF scheduler policy: sharing (default) or stealing")
      ->check(CLI::IsMember({"sharing", "stealing"}));
  sub->add_option("--robots,-n", o->robots,
                  "The team is N identical robots r01… (sizes the TLS handshake limit)")
      ->check(CLI::Range(1, 10000));
  add_transport_options(sub, *o);
  sub->add_flag("--verbose,-v", o->verbose, "Print every world change");
  sub->add_option("--trace", o->trace, "Write the world's events as JSON lines to this file at exit");
  return [o] { return run_world(*o); };
}

}  // namespace teamtree::cli
