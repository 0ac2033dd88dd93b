#include "teamtree/net/world_process.hpp"

#include <algorithm>

#include "teamtree/actors/messages.hpp"
#include "teamtree/actors/run_env.hpp"
#include "teamtree/net/transport.hpp"
#include "teamtree/sim/world_actor.hpp"

namespace teamtree::net {

world_process_result run_world_process(caf::actor_system_config& cfg, const world_process_config& c) {
  const auto& team = c.team;
  const std::string who = "world of team '" + team.team + "'";
  world_process_result res;
  actors::run_env env(false, team.clock.speed, actors::run_env::counting::off);
  // World time 0 is now: robots ask for it (epoch_atom) and share it.
  env.set_epoch_ns(std::chrono::duration_cast<std::chrono::nanoseconds>(
                       std::chrono::system_clock::now().time_since_epoch())
                       .count());
  if (c.on_event) env.log().observe(c.on_event);
  {
    caf::actor_system sys{cfg};
    caf::scoped_actor self{sys};
    auto world = sim::spawn_world(sys, &env, team.predicates, team.values, team.events, true, team.team);
    auto port = publish(world, static_cast<std::uint16_t>(team.world_port), team.world_host);
    if (!port) {
      res.error = who + ": cannot listen on " + team.world_host + ":" + std::to_string(team.world_port) +
                  ": " + sys.render(port.error());
      if (c.error) c.error(res.error);
      self->send_exit(world, caf::exit_reason::kill);
      return res;
    }
    for (size_t i = 0; i < team.events.size(); ++i)
      // Anonymous: a pending event must not keep this scoped actor alive at exit.
      // At world time `at` from the epoch, not from now: starting up took a while.
      caf::delayed_anon_send(world, env.wall_for(std::max(0.0, team.events[i].at - env.now())),
                             actors::timer_msg{i});
    if (c.info) c.info(who + " listening on " + team.world_host + ":" + std::to_string(*port));
    if (!uses_tls(sys) && c.warning)
      c.warning("warning: " + who +
                ": plain TCP (--insecure): anyone who can reach this port can talk to the world");
    res.ran = true;
    if (c.wait_for_stop) c.wait_for_stop();
    if (c.on_stop) c.on_stop();
    unpublish(self, world.address(), *port);
    self->send_exit(world, caf::exit_reason::kill);
  }
  res.trace = env.log().sorted();
  return res;
}

}  // namespace teamtree::net
