#include "teamtree/net/robot_process.hpp"

#include <spdlog/spdlog.h>

#include <set>
#include <thread>

#include "teamtree/actors/deadlines.hpp"
#include "teamtree/actors/robot.hpp"
#include "teamtree/net/link.hpp"
#include "teamtree/net/transport.hpp"
#include "teamtree/net/world_proxy.hpp"
#include "teamtree/sim/run_driver.hpp"
#include "teamtree/sim/world_actor.hpp"
#include "teamtree/task/fingerprint.hpp"

namespace teamtree::net {

using namespace actors;  // the deadlines

world_found connect_world(caf::scoped_actor& self, const task::scenario_spec& team, double deadline_s) {
  auto port = static_cast<std::uint16_t>(team.world_port);
  auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(deadline_s);
  auto backoff = world_retry_min;
  int refusals = 0;  // handshakes that failed in a row: something answers, and refuses us
  std::string last;
  while (std::chrono::steady_clock::now() < deadline) {
    auto found = connect_to(self, team.world_host, port);
    bool handshake_failed = !found && found.error() == caf::sec::disconnect_during_handshake;
    if (found && found->handle) {
      auto world = caf::actor_cast<sim::world_actor_type>(found->handle);
      auto why = check_peer(self, world.node(), cert_identity::world(team.team));
      if (why.empty()) why = interface_mismatch<sim::world_actor_type>(self->system(), *found);
      if (why.empty()) return {world, {}};
      handshake_failed = true;
      last = "it is not the world: " + why;
    } else if (handshake_failed) {
      auto tls = tls_refusal(port);
      last = tls ? *tls
             : uses_tls(self->system())
                 ? "the connection closed during the handshake"
                 : "the connection closed during the handshake: a world that speaks TLS? (this process runs "
                   "--insecure)";
    }
    refusals = handshake_failed ? refusals + 1 : 0;
    if (refusals >= 3) return {std::nullopt, last};
    // The main thread, not a scheduler thread: waiting here blocks no actor.
    std::this_thread::sleep_for(backoff);
    backoff = std::min(backoff * 2, world_retry_max);
  }
  return {std::nullopt, {}};
}

namespace {

void tell(const std::function<void(const std::string&)>& f, const std::string& line) {
  if (f) f(line);
}

// A port in the ephemeral range may be held by any outgoing connection on the machine.
std::string ephemeral_hint(int port) {
  auto r = ephemeral_ports();
  if (!r || port < r->first || port > r->second) return "";
  return " Or an outgoing connection holds it: it lies in this machine's ephemeral range " +
         std::to_string(r->first) + "–" + std::to_string(r->second) + " (choose team ports outside it).";
}

}  // namespace

robot_process_result run_robot_process(caf::actor_system_config& cfg, const robot_process_config& c) {
  const auto& team = c.team;
  const auto& robots = c.robots;
  const auto& me_spec = robots[static_cast<size_t>(c.me)];
  const std::string& my_id = me_spec.id;
  const std::string who = "robot '" + my_id + "'";
  auto tree = std::make_shared<const task::task_tree>(task::task_tree::build(team.task));
  std::vector<int> ports;
  for (size_t i = 0; i < robots.size(); ++i) ports.push_back(port_of(team, robots, i));

  robot_process_result res;
  auto fail = [&](robot_process_status s, std::string why) {
    res.status = s;
    res.error = std::move(why);
    if (!res.error.empty()) tell(c.error, res.error);  // at once: the shutdown may take a while
    return res;
  };
  run_env env(false, team.clock.speed, run_env::counting::this_process);
  // Frozen for half the loss timeout, teammates may already count us lost (their heartbeat
  // clock started before ours stopped): be safe, quarantine.
  env.freeze_after_s = c.loss_timeout_s / 2;
  env.set_claim_window(default_remote_claim_window_s * team.clock.speed);
  if (c.on_event) env.log().observe(c.on_event);
  env_watch watched(c.on_env, env);  // the actor system below goes first: see env_watch.hpp
  auto start_wall = std::chrono::steady_clock::now();
  sim::run_end end;
  {
    caf::actor_system sys{cfg};
    caf::scoped_actor self{sys};
    auto found = connect_world(self, team, c.world_timeout_s);
    if (!found.refused.empty())
      return fail(robot_process_status::bad_input,
                  who + ": the world of team '" + team.team + "' at " + team.world_host + ":" +
                      std::to_string(team.world_port) +
                      " refused this robot, or what answers there is not it: " + found.refused);
    if (!found.world)
      return fail(robot_process_status::unreachable, who + ": cannot reach the world of team '" + team.team +
                                                         "' at " + team.world_host + ":" +
                                                         std::to_string(team.world_port));
    auto world = *found.world;
    std::int64_t epoch = 0;
    std::string world_team;
    self->request(world, world_answer_deadline, sim::epoch_atom::value)
        .receive(
            [&](const std::string& t, std::int64_t ns) {
              world_team = t;
              epoch = ns;
            },
            [&](caf::error& e) { world_team = sys.render(e); });
    if (epoch == 0)
      return fail(robot_process_status::unreachable, who + ": the world did not answer (" + world_team + ")");
    if (world_team != team.team)
      return fail(robot_process_status::bad_input,
                  who + ": the world at " + team.world_host + ":" + std::to_string(team.world_port) +
                      " belongs to team '" + world_team + "', not '" + team.team + "'");
    env.set_epoch_ns(epoch);
    // Robots talk to the world through a local proxy that finds it again after a loss.
    auto proxy = spawn_world_proxy(sys, team.team, team.world_host,
                                   static_cast<std::uint16_t>(team.world_port), world);

    auto rc = sim::robot_config_for(team, tree, std::make_shared<const std::vector<task::robot_spec>>(robots),
                                    c.me, team.seed, *c.registry);
    rc.env = &env;
    rc.world_actor = proxy;
    rc.hub = c.hub;
    rc.driver = caf::actor_cast<caf::actor>(self);
    rc.in_process_team = false;
    auto robot = spawn_robot(sys, std::move(rc));
    self->monitor(robot);
    if (c.hub) c.hub->on_world_write([proxy](const behaviors::report& r) { sim::write_world(proxy, r); });
    auto shutdown_actors = [&] {
      if (c.hub) c.hub->end_run();
      self->send_exit(robot, caf::exit_reason::kill);
      self->send_exit(proxy, caf::exit_reason::kill);
    };
    // Every node initialized before anyone can reach them.
    bool ready = false;
    self->receive([&](ready_atom) { ready = true; }, caf::after(spawn_deadline) >> [] {});
    caf::actor courier;
    std::string no_nodes =
        "its node actors were not ready within " + std::to_string(spawn_deadline.count()) + " s";
    if (ready)
      self->request(robot, courier_deadline, courier_atom::value)
          .receive([&](caf::actor& a) { courier = std::move(a); },
                   [&](caf::error& e) { no_nodes = "no courier: " + sys.render(e); });
    if (!courier) {
      shutdown_actors();
      return fail(robot_process_status::not_started, who + ": " + no_nodes);
    }
    self->send(proxy, world_subscribe_msg{robot});

    link_config lc{team.team,
                   task::fingerprint(team.task),
                   c.me,
                   robots,
                   ports,
                   robot,
                   courier,
                   caf::actor_cast<caf::actor>(self),
                   c.join_timeout_s};
    auto link = spawn_link(sys, std::move(lc));
    const auto& host = me_spec.host;
    // reuse: a robot that restarts must get its port back while old connections linger.
    auto port = publish(link, static_cast<std::uint16_t>(ports[static_cast<size_t>(c.me)]), host);
    auto shutdown = [&] {
      if (port) unpublish(self, link.address(), *port);
      self->send_exit(link, caf::exit_reason::kill);
      shutdown_actors();
    };
    if (!port) {
      std::string why = sys.render(port.error());
      shutdown();
      return fail(robot_process_status::bad_input, who + ": cannot listen on " + host + ":" +
                                                       std::to_string(ports[static_cast<size_t>(c.me)]) +
                                                       " (" + why + "): is another robot '" + my_id +
                                                       "' running?" +
                                                       ephemeral_hint(ports[static_cast<size_t>(c.me)]));
    }
    tell(c.info, who + " of team '" + team.team + "' listening on " + host + ":" + std::to_string(*port));
    if (!uses_tls(sys))
      tell(c.warning,
           "warning: " + who + ": plain TCP (--insecure): anyone who can reach its port can join the team");

    // Team news, the same while meeting the team and while working.
    std::set<int> live;
    std::set<int> working;  // of those, the ones that had met their team: they hold state
    auto on_linked = [&](const linked_msg& m) {
      live.insert(m.robot);
      if (m.working) working.insert(m.robot);
    };
    // While meeting the team a loss is a warning (the run starts without that teammate).
    auto on_lost = [&](const lost_msg& m, const std::function<void(const std::string&)>& say) {
      live.erase(m.robot);
      working.erase(m.robot);
      tell(say, who + ": lost robot '" + robots[static_cast<size_t>(m.robot)].id + "': " + m.why);
    };
    // Logs a refusal; true when it ends this robot (refusal_kind): while it meets its team
    // (`started` false) also a mismatch with a teammate.
    auto refusal = [&](const refused_msg& m, bool started) {
      bool fatal = m.kind == refusal_kind::us || (m.kind == refusal_kind::mismatch && !started);
      tell(c.warning, (fatal ? "error: " : "") + who + ": " + m.reason);
      return fatal;
    };
    auto stop_signal = [&] { return c.stop_requested ? c.stop_requested() : 0; };

    // Meet the team before working, so nothing done is redone (a late joiner learns it here).
    // Freeze detection is armed first: a freeze right after the start must not let an overdue
    // timer complete before we notice.
    // The team starts together: each robot once every teammate has linked with the whole team
    // (team_ready_msg), so that no robot works while others still make their links — but a
    // robot linked with everyone waits for the others' word only team_ready_grace: one slow
    // link between two teammates must not hold the whole team for the join timeout.
    bool refused = false;
    std::set<int> team_ready;  // teammates linked with the whole team
    bool said_ready = false;
    auto join_deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(c.join_timeout_s);
    env.alive();
    while (!refused && (live.size() + 1 < robots.size() || team_ready.size() + 1 < robots.size()) &&
           std::chrono::steady_clock::now() < join_deadline && stop_signal() == 0) {
      if (!said_ready && live.size() + 1 == robots.size()) {
        said_ready = true;
        self->send(link, linked_all_atom::value);
        auto grace_end = std::chrono::steady_clock::now() + team_ready_grace;
        if (grace_end < join_deadline) join_deadline = grace_end;
      }
      self->receive(
          on_linked, [&](const lost_msg& m) { on_lost(m, c.notice); },
          [&](const refused_msg& m) { refused = refusal(m, false) || refused; },
          [&](const team_ready_msg& m) { team_ready.insert(m.robot); }, caf::after(watchdog_period) >> [] {});
      env.alive();
    }
    // Linked with the whole team only now (a late teammate), or at the deadline with some
    // missing: those that link later hear it from the link.
    if (!said_ready) self->send(link, linked_all_atom::value);
    if (refused) {
      shutdown();
      return fail(robot_process_status::bad_input, "");  // the refusal was told
    }
    if (c.hub && c.wait_controllers > 0) {
      // Its controllers connect on the endpoint's thread; the link's news waits meanwhile.
      auto until =
          std::chrono::steady_clock::now() + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                                 std::chrono::duration<double>(c.controllers_timeout_s));
      if (!c.hub->wait_for_controllers(static_cast<size_t>(c.wait_controllers), until)) {
        shutdown();
        return fail(robot_process_status::not_started,
                    who + ": only " + std::to_string(c.hub->controllers()) + " of " +
                        std::to_string(c.wait_controllers) + " controllers connected within " +
                        std::to_string(c.controllers_timeout_s) + " s");
      }
    }
    spdlog::info("robot '{}' starts with {} of {} teammates, waiting for the state of {} at work", my_id,
                 live.size(), robots.size() - 1, working.size());
    self->send(robot, team_ready_robots_msg{std::vector<std::int32_t>(team_ready.begin(), team_ready.end())});
    // Those linked that were working are telling our nodes their whole state: our leaves wait
    // for it, and the robot for the world's, before anything starts.
    self->send(robot, await_state_msg{std::vector<std::int32_t>(working.begin(), working.end())});
    env.send(self.ptr(), robot, go_atom::value);

    res.ran = true;
    sim::run_driver driver(self.ptr(), env, *tree, robots, {robot}, c.stall_timeout_s,
                           sim::last_event_at(team), sim::run_driver::end_wait::at_once);
    end = driver.run(
        [&] {
          int sig = stop_signal();
          if (sig == 0) return;
          res.status = robot_process_status::stopped;
          driver.stop(sim::outcome::stalled, "stopped by signal " + std::to_string(sig));
          if (c.on_stop) c.on_stop();
        },
        on_linked, [&](const lost_msg& m) { on_lost(m, c.notice); },
        [&](const team_ready_msg& m) { self->send(robot, team_ready_robots_msg{{m.robot}}); },
        [&](frozen_atom, double gap) {
          tell(c.notice, who + ": this process was frozen for " + std::to_string(gap) +
                             " s: holding completions until the team's state is known");
          self->send(link, resync_atom::value);
        },
        [&](const refused_msg& m) {
          if (!refusal(m, true)) return;                 // a stranger or a newcomer: logged, we go on
          res.status = robot_process_status::bad_input;  // the refusal was told
          driver.stop(sim::outcome::failed, m.reason);
        });
    // Stop working (claims withdrawn), say bye (we leave, we are not lost), and let the last
    // messages leave before we do.
    self->send(robot, halt_atom::value);
    auto flush = [&](std::chrono::milliseconds how_long) {
      auto until = std::chrono::steady_clock::now() + how_long;
      while (std::chrono::steady_clock::now() < until)
        self->receive([&](const linked_msg&) {}, [&](const lost_msg&) {}, [&](const refused_msg&) {},
                      [](const team_ready_msg&) {}, [&](const task_end_msg&) {},
                      caf::after(flush_period) >> [] {});
    };
    flush(halt_flush);
    self->send(link, leave_atom::value);
    flush(leave_flush);
    res.report = sim::make_report(env, *tree, robots, end.result, end.reason);
    res.blocks = end.blocks;
    shutdown();
  }
  res.report.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_wall).count();
  return res;
}

}  // namespace teamtree::net
