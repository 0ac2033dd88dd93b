// `teamtree robot --team TEAM.yaml --id ID`: one robot as its own process. It finds the world,
// publishes its link, links with every teammate (handshake: team, id, fingerprint, protocol),
// and its node actors then talk to their peers directly, as in one process.

#include <spdlog/spdlog.h>

#include <fstream>
#include <iostream>
#include <mutex>

#include "commands.hpp"
#include "live_output.hpp"
#include "net_setup.hpp"
#include "task_input.hpp"
#include "team_report.hpp"
#include "teamtree/actors/deadlines.hpp"
#include "teamtree/actors/robot.hpp"
#include "teamtree/behaviors/registry.hpp"
#include "teamtree/net/link.hpp"
#include "teamtree/net/transport.hpp"
#include "teamtree/net/world_proxy.hpp"
#include "teamtree/sim/run_report.hpp"
#include "teamtree/sim/team_run.hpp"
#include "teamtree/sim/world_actor.hpp"
#include "teamtree/task/fingerprint.hpp"

namespace teamtree::cli {

namespace {

// One line in one write: stderr is unbuffered, and `launch` reads it from the same pipe as the
// live lines, which other threads print meanwhile; a line written piecemeal is torn apart.
void say(std::ostream& out, const std::string& line) {
  out << (line + "\n") << std::flush;
}

struct robot_options : team_options {
  std::string id;
  std::string json;
  std::string trace;
  double join_timeout = 3.0;  // wait this long for teammates before starting
  double stall_timeout = -1;
  bool verbose = false;
  bool quiet = false;
};

int run_robot(const robot_options& o) {
  spdlog::set_level(o.verbose ? spdlog::level::debug : spdlog::level::warn);
  task::scenario_spec team;
  try {
    team = load_team(o);
  } catch (const std::exception& e) {
    print_errors(e);
    return bad_input;
  }
  auto robots = sim::team_of(team, o.robots);
  int me = -1;
  for (size_t i = 0; i < robots.size(); ++i)
    if (robots[i].id == o.id) me = static_cast<int>(i);
  if (me < 0) {
    std::string ids;
    for (const auto& r : robots) ids += " " + r.id;
    std::cerr << o.team_file << ": error: robot id '" << o.id << "' is not in team '" << team.team << "' (robots:" << ids
              << ")\n";
    return bad_input;
  }
  auto registry = behaviors::registry::with_builtins();
  try {
    sim::check_behavior_kinds(team, registry);
  } catch (const std::exception& e) {
    print_errors(e);
    return bad_input;
  }
  auto tree = std::make_shared<const task::task_tree>(task::task_tree::build(team.task));
  std::vector<int> ports;
  for (size_t i = 0; i < robots.size(); ++i) ports.push_back(net::port_of(team, robots, i));
  double stall_timeout = o.stall_timeout >= 0 ? o.stall_timeout : team.stall_timeout_s;

  const std::string& my_id = robots[static_cast<size_t>(me)].id;
  caf::actor_system_config cfg;
  if (!configure_for_team(cfg, o, net::cert_identity::robot(team.team, my_id), robots.size(), "robot '" + my_id + "'"))
    return bad_input;
  actors::run_env env(false, team.clock.speed, actors::run_env::counting::this_process);
  // Frozen for half the loss timeout, teammates may already count us lost (their heartbeat
  // clock started before ours stopped): be safe, quarantine.
  env.freeze_after_s = o.loss_timeout / 2;
  env.set_claim_window(actors::default_remote_claim_window_s * team.clock.speed);
  std::mutex out;
  if (!o.quiet)
    env.log().observe([&](const actors::trace_event& e) {
      std::string line = live_line(e, my_id, *tree, o.verbose);
      if (line.empty()) return;
      std::lock_guard<std::mutex> lock(out);
      std::cout << line << std::endl;
    });
  install_stop_handlers();
  auto start_wall = std::chrono::steady_clock::now();
  sim::outcome result = sim::outcome::stalled;
  std::string reason;
  std::vector<task::leaf_block> blocks;
  int rc = ok;
  sim::run_report report;
  {
    caf::actor_system sys{cfg};
    caf::scoped_actor self{sys};
    auto found = connect_world(self, team, 30.0);
    if (!found.refused.empty()) {
      std::cerr << "error: robot '" << my_id << "': the world of team '" << team.team << "' at " << team.world_host
                << ":" << team.world_port << " refused this robot, or what answers there is not it: " << found.refused
                << "\n";
      return bad_input;
    }
    if (!found.world) {
      std::cerr << "error: robot '" << my_id << "': cannot reach the world of team '" << team.team << "' at "
                << team.world_host << ":" << team.world_port << "\n";
      return run_failed;
    }
    auto world = found.world;
    std::int64_t epoch = 0;
    std::string world_team;
    self->request(*world, std::chrono::seconds(10), sim::epoch_atom::value)
        .receive(
            [&](const std::string& t, std::int64_t ns) {
              world_team = t;
              epoch = ns;
            },
            [&](caf::error& e) { world_team = sys.render(e); });
    if (epoch == 0) {
      std::cerr << "error: robot '" << my_id << "': the world did not answer (" << world_team << ")\n";
      return run_failed;
    }
    if (world_team != team.team) {
      std::cerr << "error: robot '" << my_id << "': the world at " << team.world_host << ":" << team.world_port
                << " belongs to team '" << world_team << "', not '" << team.team << "'\n";
      return bad_input;
    }
    env.set_epoch_ns(epoch);
    // Robots talk to the world through a local proxy that finds it again after a loss.
    auto proxy =
        sys.spawn(net::world_proxy, team.team, team.world_host, static_cast<std::uint16_t>(team.world_port), *world);

    actors::robot_config rc_cfg;
    rc_cfg.env = &env;
    rc_cfg.tree = tree;
    rc_cfg.index = me;
    rc_cfg.spec = robots[static_cast<size_t>(me)];
    rc_cfg.world = team.predicates;
    rc_cfg.objects = team.objects;
    rc_cfg.seed = team.seed;
    rc_cfg.registry = &registry;
    rc_cfg.world_actor = proxy;
    rc_cfg.driver = caf::actor_cast<caf::actor>(self);
    rc_cfg.team = robots;
    rc_cfg.in_process_team = false;
    auto robot = actors::spawn_robot(sys, std::move(rc_cfg));
    self->monitor(robot);
    // Every node initialized before anyone can reach them.
    self->receive([](actors::ready_atom) {}, caf::after(std::chrono::seconds(30)) >> [] {});
    self->send(proxy, actors::world_subscribe_msg{robot});
    std::vector<caf::actor> nodes;
    self->request(robot, std::chrono::seconds(5), actors::directory_atom::value)
        .receive([&](std::vector<caf::actor>& d) { nodes = std::move(d); }, [&](caf::error&) {});

    net::link_config lc{team.team, task::fingerprint(team.task), me, robots, ports, robot, nodes,
                        caf::actor_cast<caf::actor>(self)};
    auto link = sys.spawn(net::link_actor, std::move(lc));
    const auto& host = robots[static_cast<size_t>(me)].host;
    // reuse: a robot that restarts must get its port back while old connections linger.
    auto port = net::publish(link, static_cast<std::uint16_t>(ports[static_cast<size_t>(me)]), host);
    auto shutdown = [&] {
      if (port) net::unpublish(self, link, *port);
      self->send_exit(link, caf::exit_reason::kill);
      self->send_exit(robot, caf::exit_reason::kill);
      self->send_exit(proxy, caf::exit_reason::kill);
    };
    if (!port) {
      std::cerr << "error: robot '" << my_id << "': cannot listen on " << host << ":" << ports[static_cast<size_t>(me)]
                << " (" << sys.render(port.error()) << "): is another robot '" << my_id << "' running?\n";
      shutdown();
      return bad_input;
    }
    if (!o.quiet) std::cout << "robot '" << my_id << "' of team '" << team.team << "' listening on " << host << ":" << *port
                            << std::endl;
    if (!net::uses_tls(sys))
      std::cerr << "warning: robot '" << my_id
                << "': plain TCP (--insecure): anyone who can reach its port can join the team" << std::endl;

    // Team news, the same while meeting the team and while working.
    std::set<int> live;
    auto on_linked = [&](const net::linked_msg& m) { live.insert(m.robot); };
    auto lost = [&](const net::lost_msg& m, bool print) {
      live.erase(m.robot);
      if (print)
        say(std::cerr, "robot '" + my_id + "': lost robot '" + robots[static_cast<size_t>(m.robot)].id + "': " + m.why);
    };
    // Logs a refusal; true when it is this robot that was refused (fatal).
    auto refusal = [&](const net::refused_msg& m) {
      say(std::cerr, (m.fatal ? "error: robot '" : "robot '") + my_id + "': " + m.reason);
      return m.fatal;
    };

    // Meet the team before working, so nothing done is redone (a late joiner learns it here).
    bool refused = false;
    auto join_deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(o.join_timeout);
    // Freeze detection is armed before the first behavior starts: a freeze right after the
    // start must not let an overdue timer complete before we notice.
    env.alive();
    while (!refused && live.size() + 1 < robots.size() && std::chrono::steady_clock::now() < join_deadline &&
           stop_signal.load() == 0) {
      env.alive();
      self->receive(on_linked, [&](const net::lost_msg& m) { lost(m, true); },
                    [&](const net::refused_msg& m) { refused = refusal(m) || refused; },
                    caf::after(std::chrono::milliseconds(50)) >> [] {});
    }
    if (refused) {
      shutdown();
      return bad_input;
    }
    spdlog::info("robot '{}' starts with {} of {} teammates", my_id, live.size(), robots.size() - 1);
    env.send(self.ptr(), robot, actors::go_atom::value);

    bool running = true;
    double last_progress = -1;
    auto last_progress_wall = std::chrono::steady_clock::now();
    bool explaining = false;
    while (running) {
      self->receive(
          [&](const actors::task_end_msg& m) {
            result = m.outcome;
            reason = m.reason;
            running = false;
          },
          on_linked, [&](const net::lost_msg& m) { lost(m, !o.quiet); },
          [&](actors::frozen_atom, double gap) {
            if (!o.quiet)
              say(std::cerr, "robot '" + my_id + "': this process was frozen for " + std::to_string(gap) +
                                 " s: holding completions until the team's state is known");
            self->send(link, net::resync_atom::value);
          },
          [&](const net::refused_msg& m) {
            if (!refusal(m)) return;  // we refused a stranger: logged, we go on
            result = sim::outcome::failed;
            reason = m.reason;
            rc = bad_input;
            running = false;
          },
          [&](const actors::explanation_msg& m) {
            result = sim::outcome::stalled;
            reason = sim::stall_reason(m.blocks, *tree, robots);
            blocks = m.blocks;
            running = false;
          },
          [&](const caf::down_msg& dm) {
            result = sim::outcome::failed;
            reason = "the robot actor ended: " + sys.render(dm.reason);
            running = false;
          },
          caf::after(std::chrono::milliseconds(50)) >> [&] {
            if (stop_signal.load() != 0) {
              reason = "stopped by signal " + std::to_string(stop_signal.load());
              rc = 130;
              running = false;
              exit_within(2.0, rc, "robot '" + my_id + "'");
              return;
            }
            if (explaining) return;
            // Stalled: nothing runs anywhere in the team, and no progress for stall_timeout.
            double p = env.last_progress.load();
            auto now = std::chrono::steady_clock::now();
            if (p != last_progress || env.working_robots.load() > 0) {
              last_progress = p;
              last_progress_wall = now;
              return;
            }
            if (std::chrono::duration<double>(now - last_progress_wall).count() >= stall_timeout) {
              explaining = true;
              env.send(self.ptr(), robot, actors::explain_msg{});
            }
          });
      env.alive();  // a sign of life: a long gap since the last one was a freeze
    }
    // Stop working (claims withdrawn), say bye (we leave, we are not lost), and let the last
    // messages leave before we do.
    self->send(robot, actors::halt_atom::value);
    auto flush = [&](int ms) {
      auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(ms);
      while (std::chrono::steady_clock::now() < until)
      self->receive([&](const net::linked_msg&) {}, [&](const net::lost_msg&) {}, [&](const net::refused_msg&) {},
                    [&](const actors::task_end_msg&) {},
                    caf::after(std::chrono::milliseconds(20)) >> [] {});
    };
    flush(100);
    self->send(link, net::leave_atom::value);
    flush(200);
    report = sim::make_report(env, *tree, robots, result, reason);
    shutdown();
  }
  report.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_wall).count();
  if (!o.quiet) {
    std::cout << "robot '" << my_id << "': ";
    sim::print_summary(std::cout, report);
  }
  if (!o.json.empty()) {
    std::ofstream f(o.json);
    auto j = sim::to_json(report);
    j["robot"] = my_id;
    j["stall_blocks"] = sim::blocks_to_json(blocks, *tree, robots);  // the team's reason is merged from all
    // What it knows is DONE at its end (its own and its teammates' work): the team's final
    // state is the union over the robots' reports.
    auto d = done_state(report, *tree);
    j["done"] = d["done"];
    j["undone"] = d["undone"];
    f << j.dump(2) << "\n";
  }
  if (!o.trace.empty()) std::ofstream(o.trace) << sim::trace_jsonl(report, *tree);
  if (rc != ok) return rc;
  return run_exit_code(result == sim::outcome::done, report.duplicates);
}

}  // namespace

command add_robot_command(CLI::App& app) {
  auto o = std::make_shared<robot_options>();
  CLI::App* sub = app.add_subcommand("robot", "Run one robot of a team as its own process");
  sub->add_option("--team", o->team_file, "Team file: a scenario with robots' ports and the world's port")->required();
  sub->add_option("--id", o->id, "This robot's id in the team file")->required();
  sub->add_option("--robots,-n", o->robots, "The team is N identical robots r01… (ports: world port + 1 + rank)")
      ->check(CLI::Range(1, 10000));
  sub->add_option("--speed", o->speed, "World seconds per wall second (default: the file's clock speed)")
      ->check(CLI::PositiveNumber);
  sub->add_option("--json", o->json, "Write this robot's report as JSON to this file");
  sub->add_option("--trace", o->trace, "Write this robot's trace as JSON lines to this file");
  sub->add_option("--scheduler", o->scheduler, "CAF scheduler policy: sharing (default, lower latency across processes) or stealing")
      ->check(CLI::IsMember({"sharing", "stealing"}));
  sub->add_option("--loss-timeout", o->loss_timeout, "Seconds without heartbeats before a teammate counts as lost (default 1)")
      ->check(CLI::PositiveNumber);
  sub->add_option("--join-timeout", o->join_timeout, "Seconds to wait for teammates before starting (default 3)")
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--stall-timeout", o->stall_timeout, "Wall seconds without progress anywhere before 'stalled'")
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--threads,-t", o->threads, "CAF scheduler threads (default 2)")->check(CLI::Range(1, 256));
  add_transport_options(sub, *o);
  sub->add_flag("--verbose,-v", o->verbose, "Also print world changes and debug logs");
  sub->add_flag("--quiet,-q", o->quiet, "Print only errors");
  return [o] { return run_robot(*o); };
}

}  // namespace teamtree::cli
