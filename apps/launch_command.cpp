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
#include "task_input.hpp"
#include "team_processes.hpp"
#include "team_report.hpp"
#include "teamtree/sim/team_run.hpp"

namespace teamtree::cli {

namespace {

int run_launch(const launch_options& o) {
  auto loaded = load_team_or_say(o);
  if (!loaded) return bad_input;
  task::scenario_spec team = std::move(*loaded);
  auto robots = sim::team_of(team, o.robots);
  auto tree = task::task_tree::build(team.task);
  auto dir = std::filesystem::temp_directory_path() / ("teamtree-launch-" + std::to_string(getpid()));
  team_setup setup;
  if (!prepare_team(o, team, robots, dir, setup)) return bad_input;
  std::filesystem::create_directories(dir);
  line_sink print = [&](const child& c, const std::string& line) {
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
  add_launch_options(sub, *o);
  sub->add_flag("--quiet,-q", o->quiet, "Print only the launcher's own errors");
  return [o] { return run_launch(*o); };
}

}  // namespace teamtree::cli
