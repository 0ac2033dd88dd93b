// `teamtree launch TEAM.yaml`: the world and every robot as child processes on this machine,
// each robot's lines prefixed by its id, one team report at the end. Children die with the
// launcher (PR_SET_PDEATHSIG) and are stopped on Ctrl-C or when the task ends: no orphans.

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "live_output.hpp"
#include "serve_setup.hpp"
#include "task_input.hpp"
#include "team_processes.hpp"
#include "team_report.hpp"
#include "teamtree/net/protocol.hpp"
#include "teamtree/net/run_view.hpp"
#include "teamtree/sim/team_run.hpp"
#include "view_lines.hpp"

namespace teamtree::cli {

namespace {

int run_launch(const launch_options& o) {
  auto loaded = load_team_or_say(o);
  if (!loaded) return bad_input;
  task::scenario_spec team = std::move(*loaded);
  auto robots = sim::team_of(team, o.robots);
  if (auto range = net::ephemeral_ports(); range && !o.quiet)
    if (auto why = net::ports_in_ephemeral_range(team, robots, *range); !why.empty())
      std::cerr << "warning: launch: " << why << "\n";
  auto tree = task::task_tree::build(team.task);
  auto dir = std::filesystem::temp_directory_path() / ("teamtree-launch-" + std::to_string(getpid()));
  team_setup setup;
  if (!prepare_team(o, team, robots, dir, setup)) return bad_input;
  std::filesystem::create_directories(dir);
  // --serve: the team's live view, drawn from what every robot prints with --view-lines.
  std::shared_ptr<view::view_feed> feed;
  behaviors::controller_hub hub;  // no controller is served here: each robot serves its own
  std::unique_ptr<net::endpoint> endpoint;
  if (!o.serve.empty()) {
    std::vector<std::string> ids;
    for (const auto& r : robots) ids.push_back(r.id);
    feed = std::make_shared<view::view_feed>(view::team_view(tree.name(), net::view_nodes(tree), ids));
    net::endpoint_info info;
    info.task = team.task.name;
    info.team = ids;
    info.view = feed;
    try {
      auto [address, port] = net::parse_serve_address(o.serve);
      endpoint = std::make_unique<net::endpoint>(hub, address, port, info);
      if (!o.quiet)
        std::cout << "live view of the team: http://" << address << ":" << endpoint->port() << "/view"
                  << std::endl;
    } catch (const std::exception& e) {
      std::cerr << "error: --serve: " << e.what() << "\n";
      return bad_input;
    }
    setup.robot_extra.push_back("--view-lines");
  }
  const std::string first_robot = robots.empty() ? "" : robots.front().id;
  line_sink print = [&](const child& c, const std::string& line) {
    if (feed) {
      bool taken = false;
      feed->update([&](view::team_view& v) { taken = take_view_line(line, v, c.robot == first_robot); });
      if (taken) return;
    }
    if (!o.quiet) std::cout << "[" << c.name << "] " << line << "\n" << std::flush;
  };
  install_stop_handlers();
  auto start_wall = std::chrono::steady_clock::now();
  std::deque<child> cs;
  try {
    cs.push_back(start_world(setup));
    for (const auto& r : robots) cs.push_back(start_robot(setup, r.id, r.id));
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    stop_all(cs, print);
    return run_failed;
  }
  int rc = ok;
  switch (supervise(cs,
                    start_wall + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                     std::chrono::duration<double>(o.timeout)),
                    print)) {
    case team_end::robots_done:
      break;
    case team_end::signal:
      std::cerr << "launch: stopping the team (signal " << stop_signal.load() << ")\n";
      rc = 130;
      break;
    case team_end::timeout:
      std::cerr << "launch: the team did not finish within " << o.timeout << " s: stopping it\n";
      rc = run_failed;
      break;
    case team_end::world_ended:
      std::cerr << "launch: the world process ended (status " << cs[0].status << "): stopping the team\n";
      rc = run_failed;
      break;
  }
  // A robot process that died by itself (a signal, or bad input) is an error to report even
  // with -q: its teammates went on without it, and the team's outcome alone would not say why.
  for (size_t i = 1; i < cs.size(); ++i)
    if (cs[i].exited) {
      pump(cs[i], print);  // what it wrote just before it died
      auto why = abnormal_exit(cs[i].status);
      if (why.empty()) continue;
      std::cerr << "launch: the process of robot '" << cs[i].robot << "' " << why;
      std::cerr << (cs[i].last_lines.empty() ? ", having printed nothing\n" : "; its last lines:\n");
      for (const auto& line : cs[i].last_lines) std::cerr << "  [" << cs[i].name << "] " << line << "\n";
    }
  stop_all(cs, print);
  std::vector<robot_process> ps;
  for (size_t i = 1; i < cs.size(); ++i)
    ps.push_back({cs[i].robot, cs[i].name, read_report(cs[i].report_path), cs[i].ended});
  if (!o.trace.empty() && !write_merged_trace(o.trace, dir, tags_of(ps), robots, tree)) {
    std::cerr << "error: cannot write " << o.trace << "\n";
    rc = rc == ok ? run_failed : rc;
  }
  std::filesystem::remove_all(dir);
  double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_wall).count();
  auto t = merge_reports(ps, robots, tree, wall);
  if (!o.quiet) print_team_summary(std::cout, team.team, t);
  if (!o.json.empty()) std::ofstream(o.json) << t.dump(2) << "\n";
  if (feed) {
    feed->update([&](view::team_view& v) { v.set_report(t); });
    linger_serving(o.linger, o.quiet);
  }
  if (rc != ok) return rc;
  return run_exit_code(t["outcome"] == "done", t["duplicates"].get<int>());
}

}  // namespace

command add_launch_command(CLI::App& app) {
  auto o = std::make_shared<launch_options>();
  CLI::App* sub =
      app.add_subcommand("launch", "Start the world and every robot of a team as processes on this machine");
  sub->add_option("team", o->team_file, "Team file: a scenario with robots' ports and the world's port")
      ->required();
  sub->add_option("--json", o->json, "Write the team report as JSON to this file");
  sub->add_option("--trace", o->trace,
                  "Write the team's merged trace (every process's events) as JSON lines");
  sub->add_option("--serve", o->serve,
                  "[ADDR:]PORT: serve the team's live view there (loopback by default; docs/live-view.md)");
  sub->add_option("--linger", o->linger, "With --serve: go on serving SECONDS after the team ended")
      ->check(CLI::Range(0.0, 86400.0));
  add_launch_options(sub, *o);
  sub->add_flag("--quiet,-q", o->quiet, "Print only the launcher's own errors");
  return [o] { return run_launch(*o); };
}

}  // namespace teamtree::cli
