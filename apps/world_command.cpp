// `teamtree world --team TEAM.yaml`: the world of a team across processes. Robots read and
// write it over the network; its events fire on the real clock, from its start.

#include <fstream>
#include <iostream>
#include <thread>

#include "commands.hpp"
#include "live_output.hpp"
#include "net_setup.hpp"
#include "task_input.hpp"
#include "teamtree/actors/messages.hpp"
#include "teamtree/net/transport.hpp"
#include "teamtree/sim/run_report.hpp"
#include "teamtree/sim/team_run.hpp"
#include "teamtree/sim/world_actor.hpp"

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
  actors::run_env env(false, team.clock.speed, actors::run_env::counting::off);
  env.set_epoch_ns(std::chrono::duration_cast<std::chrono::nanoseconds>(
                       std::chrono::system_clock::now().time_since_epoch())
                       .count());
  task::task_tree tree = task::task_tree::build(team.task);
  env.log().observe([&](const actors::trace_event& e) {
    std::string line = live_line(e, "world", tree, o.verbose);
    if (!line.empty()) std::cout << line << std::endl;
  });
  int rc = ok;
  {
    caf::actor_system sys{cfg};
    caf::scoped_actor self{sys};
    auto world = sim::spawn_world(sys, &env, team.predicates, team.events, true, team.team);
    auto port = net::publish(world, static_cast<std::uint16_t>(team.world_port), team.world_host);
    if (!port) {
      std::cerr << "error: world of team '" << team.team << "': cannot listen on " << team.world_host << ":"
                << team.world_port << ": " << sys.render(port.error()) << "\n";
      self->send_exit(world, caf::exit_reason::kill);
      return run_failed;
    }
    for (size_t i = 0; i < team.events.size(); ++i)
      // Anonymous: a pending event must not keep this scoped actor alive at exit.
      // At world time `at` from the epoch, not from now: starting up took a while.
      caf::delayed_anon_send(world, env.wall_for(std::max(0.0, team.events[i].at - env.now())),
                             actors::timer_msg{i});
    std::cout << "world of team '" << team.team << "' listening on " << team.world_host << ":" << *port
              << std::endl;
    if (!net::uses_tls(sys))
      std::cerr << "warning: world of team '" << team.team
                << "': plain TCP (--insecure): anyone who can reach this port can talk to the world"
                << std::endl;
    install_stop_handlers();
    wait_for_stop_signal();
    // Nothing to save: if CAF's network thread is stuck, do not wait for it.
    exit_within(1.0, rc, "world of team '" + team.team + "'");
    net::unpublish(self, world.address(), *port);
    self->send_exit(world, caf::exit_reason::kill);
  }
  if (!o.trace.empty()) {
    // The world's own events (world changes), in the same JSON lines as a robot's trace.
    sim::run_report r;
    r.trace = env.log().sorted();
    std::ofstream(o.trace) << sim::trace_jsonl(r, tree);
  }
  return rc;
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
