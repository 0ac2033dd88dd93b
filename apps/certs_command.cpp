// `teamtree certs TEAM.yaml [-o DIR]`: the team's own CA and a key and certificate for the
// world and each robot, made with the OpenSSL library; what is there and good is kept.

#include <iostream>

#include "commands.hpp"
#include "net_setup.hpp"
#include "task_input.hpp"
#include "teamtree/net/certs.hpp"
#include "teamtree/sim/team_run.hpp"

namespace teamtree::cli {

namespace {

struct certs_options : team_options {
  std::string out;
  bool force = false;
};

int run_certs(const certs_options& o) {
  auto loaded = load_team_or_say(o);
  if (!loaded) return bad_input;
  task::scenario_spec team = std::move(*loaded);
  auto robots = sim::team_of(team, o.robots);
  std::string dir = o.out.empty() ? net::default_certs_dir(o.team_file).string() : o.out;
  if (!make_certs(dir, team, robots, o.force, false)) return bad_input;
  std::cout << "certificates of team '" << team.team << "' in " << dir << ": up to date (world";
  for (const auto& r : robots) std::cout << ", " << r.id;
  std::cout
      << ")\n"
      << "each process needs ca.crt and its own .crt and .key (ca.key only makes more certificates: keep it "
         "apart)\n";
  return ok;
}

}  // namespace

command add_certs_command(CLI::App& app) {
  auto o = std::make_shared<certs_options>();
  CLI::App* sub = app.add_subcommand("certs",
                                     "Make the team's own CA and a key and certificate for the world and "
                                     "each robot (TLS between processes)");
  sub->add_option("team", o->team_file, "Team file: a scenario with the team's robots")->required();
  sub->add_option("-o,--out", o->out,
                  "Directory of the certificates (default: beside the team file, TEAM.certs)");
  sub->add_option("--robots,-n", o->robots, "N identical robots r01… instead of the file's team")
      ->check(CLI::Range(1, 10000));
  sub->add_flag("--force", o->force, "Make a new CA and every certificate anew (the old ones stop working)");
  return [o] { return run_certs(*o); };
}

}  // namespace teamtree::cli
