#include "net_setup.hpp"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <iostream>
#include <thread>

#include "task_input.hpp"
#include "teamtree/actors/deadlines.hpp"
#include "teamtree/actors/scheduler.hpp"
#include "teamtree/net/protocol.hpp"
#include "teamtree/net/tls.hpp"
#include "teamtree/net/transport.hpp"
#include "teamtree/task/loader.hpp"

namespace teamtree::cli {

void add_transport_options(CLI::App* sub, team_options& o) {
  sub->add_option("--certs", o.certs,
                  "The team's certificate directory (default: beside the team file, TEAM.certs; make it with "
                  "`teamtree certs`)");
  sub->add_flag(
         "--insecure", o.insecure,
         "Plain TCP, no certificates: anyone who can reach a port can join the team or freeze a process")
      ->excludes(sub->get_option("--certs"));
}

task::scenario_spec load_team(const team_options& o) {
  auto team = task::load_scenario_file(o.team_file);
  team.clock.kind = task::clock_kind::real_clock;  // processes share the real clock
  if (o.speed > 0) team.clock.speed = o.speed;
  return team;
}

std::optional<task::scenario_spec> load_team_or_say(const team_options& o) {
  try {
    return load_team(o);
  } catch (const std::exception& e) {
    print_errors(e);
    return std::nullopt;
  }
}

std::string certs_dir(const team_options& o) {
  return o.certs.empty() ? net::default_certs_dir(o.team_file).string() : o.certs;
}

bool make_certs(const std::string& dir, const task::scenario_spec& team,
                const std::vector<task::robot_spec>& robots, bool force, bool quiet) {
  std::vector<std::string> ids;
  for (const auto& r : robots) ids.push_back(r.id);
  net::certs_made made;
  try {
    made = net::make_team_certs(dir, team.team, ids, force);
  } catch (const net::certs_error& e) {
    std::cerr << "error: certificates of team '" << team.team << "': " << e.what() << "\n";
    return false;
  }
  if (quiet || made.made.empty()) return true;
  std::cout << "certificates of team '" << team.team << "' in " << dir << ": made";
  for (const auto& f : made.made) std::cout << " " << f;
  if (!made.kept.empty()) std::cout << " (" << made.kept.size() << " files kept)";
  std::cout << std::endl;
  return true;
}

std::string missing_certs_message(const std::string& who, const std::string& dir, const std::string& why,
                                  const std::string& team_file) {
  return "error: " + who + ": no usable certificates in " + dir + " (" + why + ")\n" +
         "  make them with:  teamtree certs " + team_file +
         (dir == net::default_certs_dir(team_file).string() ? "" : " -o " + dir) +
         "\n  (teamtree launch makes them itself), or pass --certs DIR;\n" +
         "  --insecure runs on plain TCP instead: anyone who can reach the ports can then join the team,\n" +
         "  and one packet can freeze a process\n";
}

bool configure_for_team(caf::actor_system_config& cfg, const team_options& o, const net::cert_identity& me,
                        size_t team_size, const std::string& who) {
  cfg.load<caf::io::middleman>();
  net::register_net_messages(cfg);
  actors::configure_scheduler(
      cfg, o.scheduler == "stealing" ? actors::scheduler_policy::stealing : actors::scheduler_policy::sharing,
      static_cast<std::size_t>(std::max(1, o.threads)));
  cfg.set("logger.verbosity", caf::atom("quiet"));
  // A heartbeat on every link every interval: a team of 64 processes sends 40,000 a second at
  // 100 ms. Four to a loss timeout (CAF counts any traffic as a sign of life).
  auto heartbeat = std::max<caf::timespan>(
      actors::heartbeat_interval,
      std::chrono::duration_cast<caf::timespan>(std::chrono::duration<double>(o.loss_timeout / 4)));
  cfg.set("middleman.heartbeat-interval", heartbeat);
  cfg.set("middleman.connection-timeout",
          caf::timespan{std::chrono::milliseconds(static_cast<long>(o.loss_timeout * 1000))});
  if (o.insecure) return true;
  net::tls_settings tls;
  tls.dir = certs_dir(o);
  tls.me = me;
  // A handshake takes milliseconds, a few hundred when a whole team starts at once on two cores;
  // one that takes longer than this, or than a silent teammate needs to be counted lost, is
  // not a teammate's.
  tls.handshake_timeout_s = std::max(2.0, o.loss_timeout);
  // Every teammate may connect at once (and the world is reached by all).
  tls.max_pending = std::max<std::size_t>(32, 2 * team_size);
  auto why = net::enable_tls(cfg, tls);
  if (why.empty()) return true;
  std::error_code ec;
  bool missing = !std::filesystem::exists(net::ca_cert_path(tls.dir), ec) ||
                 !std::filesystem::exists(net::files_for(tls.dir, me).cert, ec);
  if (missing)
    std::cerr << missing_certs_message(who, tls.dir.string(), why, o.team_file);
  else
    std::cerr << "error: " << who << ": cannot use the certificates in " << tls.dir.string() << ": " << why
              << "\n";
  return false;
}

void exit_within(double seconds, int code, const std::string& who) {
  std::thread([=] {
    std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
    std::cerr << who << ": CAF did not stop within " << seconds
              << " s (its network thread is busy): exiting now" << std::endl;
    std::cout.flush();
    std::_Exit(code);
  }).detach();
}

}  // namespace teamtree::cli
