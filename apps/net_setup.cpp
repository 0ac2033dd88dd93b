#include "net_setup.hpp"

#include <thread>

#include "teamtree/net/protocol.hpp"
#include "teamtree/task/loader.hpp"

namespace teamtree::cli {

task::scenario_spec load_team(const team_options& o) {
  auto team = task::load_scenario_file(o.team_file);
  team.clock.kind = task::clock_kind::real_clock;  // processes share the real clock
  if (o.speed > 0) team.clock.speed = o.speed;
  return team;
}

void configure_for_team(caf::actor_system_config& cfg, const team_options& o) {
  cfg.load<caf::io::middleman>();
  net::register_net_messages(cfg);
  cfg.set("scheduler.max-threads", static_cast<std::size_t>(std::max(1, o.threads)));
  cfg.set("logger.verbosity", caf::atom("quiet"));
  cfg.set("scheduler.policy", o.scheduler == "stealing" ? caf::atom("stealing") : caf::atom("sharing"));
  cfg.set("middleman.heartbeat-interval", caf::timespan{std::chrono::milliseconds(100)});
  cfg.set("middleman.connection-timeout",
          caf::timespan{std::chrono::milliseconds(static_cast<long>(o.loss_timeout * 1000))});
}

std::optional<caf::actor> connect_world(caf::scoped_actor& self, const task::scenario_spec& team, double deadline_s) {
  auto mm = self->system().middleman().actor_handle();
  auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(deadline_s);
  int backoff_ms = 20;
  while (std::chrono::steady_clock::now() < deadline) {
    std::optional<caf::actor> world;
    self->request(mm, std::chrono::seconds(2), caf::connect_atom::value, team.world_host,
                  static_cast<std::uint16_t>(team.world_port))
        .receive([&](const caf::node_id&, caf::strong_actor_ptr& ptr,
                     const std::set<std::string>&) { world = caf::actor_cast<caf::actor>(ptr); },
                 [&](caf::error&) {});
    if (world && *world) return world;
    // The main thread, not a scheduler thread: waiting here blocks no actor.
    std::this_thread::sleep_for(std::chrono::milliseconds(backoff_ms));
    backoff_ms = std::min(backoff_ms * 2, 500);
  }
  return std::nullopt;
}

}  // namespace teamtree::cli
