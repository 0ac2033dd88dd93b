// `teamtree robot --team TEAM.yaml --id ID`: one robot as its own process (net::run_robot_process):
// options in, the live lines, the summary and the JSON report out.

#include <spdlog/spdlog.h>

#include <fstream>
#include <iostream>
#include <mutex>

#include "commands.hpp"
#include "line_writer.hpp"
#include "live_output.hpp"
#include "net_setup.hpp"
#include "run_metrics.hpp"
#include "serve_setup.hpp"
#include "task_input.hpp"
#include "team_report.hpp"
#include "teamtree/behaviors/registry.hpp"
#include "teamtree/net/robot_process.hpp"
#include "teamtree/net/run_view.hpp"
#include "teamtree/sim/run_report.hpp"
#include "teamtree/sim/team_run.hpp"
#include "view_lines.hpp"

namespace teamtree::cli {

namespace {

// One line in one write: stderr is unbuffered, and `launch` reads it from the same pipe as the
// live lines, which other threads print meanwhile; a line written piecemeal is torn apart.
void say(std::ostream& out, const std::string& line) {
  out << (line + "\n") << std::flush;
}

struct robot_options : team_options, serve_options {
  std::string id;
  std::string json;
  std::string trace;
  double join_timeout = 3.0;  // wait this long for teammates before starting
  double stall_timeout = -1;
  bool verbose = false;
  bool quiet = false;
  bool view_lines = false;
};

int run_robot(const robot_options& o) {
  spdlog::set_level(o.verbose ? spdlog::level::debug : spdlog::level::warn);
  auto loaded = load_team_or_say(o);
  if (!loaded) return bad_input;
  task::scenario_spec team = std::move(*loaded);
  auto robots = sim::team_of(team, o.robots);
  int me = -1;
  for (size_t i = 0; i < robots.size(); ++i)
    if (robots[i].id == o.id) me = static_cast<int>(i);
  if (me < 0) {
    std::string ids;
    for (const auto& r : robots) ids += " " + r.id;
    std::cerr << o.team_file << ": error: robot id '" << o.id << "' is not in team '" << team.team
              << "' (robots:" << ids << ")\n";
    return bad_input;
  }
  auto registry = behaviors::registry::with_builtins();
  try {
    sim::check_behavior_kinds(team, registry);
  } catch (const std::exception& e) {
    print_errors(e);
    return bad_input;
  }
  const std::string& my_id = robots[static_cast<size_t>(me)].id;
  caf::actor_system_config cfg;
  if (!configure_for_team(cfg, o, net::cert_identity::robot(team.team, my_id), robots.size(),
                          "robot '" + my_id + "'"))
    return bad_input;
  auto tree = std::make_shared<const task::task_tree>(task::task_tree::build(team.task));
  net::robot_process_config c;
  c.team = team;
  c.robots = robots;
  c.me = me;
  c.registry = &registry;
  behaviors::controller_hub hub;
  std::vector<std::string> ids;
  for (const auto& r : robots) ids.push_back(r.id);
  run_metrics metrics(*tree, ids, {me});
  std::unique_ptr<net::run_view> view;  // --serve or --view-lines: this robot's view
  if (!o.serve.empty() || o.view_lines) view = std::make_unique<net::run_view>(*tree, ids);
  c.on_env = [&metrics, v = view.get()](actors::run_env* env) {
    metrics.watch(env);
    if (v) v->watch(env);
  };
  std::mutex out;
  std::unique_ptr<level_lines> levels;  // after view, before endpoint: stops first
  if (o.view_lines) levels = std::make_unique<level_lines>(view->feed(), me, out);
  std::unique_ptr<net::endpoint> endpoint;  // after metrics: it reads them until it stops
  try {
    endpoint = start_endpoint(
        hub, o.serve, team, robots, {my_id}, o.quiet, [&metrics] { return metrics.text(); },
        view && !o.serve.empty() ? view->feed() : nullptr);
  } catch (const std::exception& e) {
    say(std::cerr, std::string("error: --serve: ") + e.what());
    return bad_input;
  }
  if (endpoint) c.hub = &hub;
  c.wait_controllers = o.wait_controllers;
  c.join_timeout_s = o.join_timeout;
  c.stall_timeout_s = o.stall_timeout >= 0 ? o.stall_timeout : team.stall_timeout_s;
  c.loss_timeout_s = o.loss_timeout;
  c.warning = [](const std::string& line) { say(std::cerr, line); };
  c.error = [](const std::string& line) { say(std::cerr, "error: " + line); };
  if (!o.quiet) {
    c.info = [](const std::string& line) { std::cout << line << std::endl; };
    c.notice = c.warning;
  }
  line_writer live(std::cout, &out);  // the actors' lines: written off their threads
  if (!o.quiet || o.view_lines)
    c.on_event = [&](const actors::trace_event& e) {
      std::string line = o.quiet ? "" : live_line(e, my_id, *tree, o.verbose);
      std::string event = o.view_lines ? view_line(e, ids, *tree) : "";
      if (line.empty() && event.empty()) return;
      live.write((event.empty() ? "" : event + "\n") + (line.empty() ? "" : line + "\n"));
    };
  install_stop_handlers();
  c.stop_requested = [] { return stop_signal.load(); };
  c.on_stop = [my_id] { exit_within(2.0, 130, "robot '" + my_id + "'"); };
  auto res = net::run_robot_process(cfg, c);
  if (levels) levels->stop();
  if (view) view->set_report(sim::to_json(res.report));
  if (!res.ran) return res.status == net::robot_process_status::bad_input ? bad_input : run_failed;
  const auto& report = res.report;
  live.flush();  // every live line before the summary
  if (!o.quiet) {
    std::cout << "robot '" << my_id << "': ";
    sim::print_summary(std::cout, report);
  }
  if (!o.json.empty()) {
    std::ofstream f(o.json);
    auto j = sim::to_json(report);
    j["robot"] = my_id;
    j["stall_blocks"] =
        sim::blocks_to_json(res.blocks, *tree, robots);  // the team's reason is merged from all
    // What it knows is DONE at its end (its own and its teammates' work): the team's final
    // state is the union over the robots' reports.
    auto d = done_state(report, *tree);
    j["done"] = d["done"];
    j["undone"] = d["undone"];
    f << j.dump(2) << "\n";
  }
  if (!o.trace.empty()) std::ofstream(o.trace) << sim::trace_jsonl(report, *tree);
  if (endpoint) linger_serving(o.linger, o.quiet);
  if (res.status == net::robot_process_status::stopped) return 130;
  if (res.status == net::robot_process_status::bad_input) return bad_input;
  return run_exit_code(report.result == sim::outcome::done, report.duplicates);
}

}  // namespace

command add_robot_command(CLI::App& app) {
  auto o = std::make_shared<robot_options>();
  CLI::App* sub = app.add_subcommand("robot", "Run one robot of a team as its own process");
  sub->add_option("--team", o->team_file, "Team file: a scenario with robots' ports and the world's port")
      ->required();
  sub->add_option("--id", o->id, "This robot's id in the team file")->required();
  sub->add_option("--robots,-n", o->robots,
                  "The team is N identical robots r01… (ports: world port + 1 + rank)")
      ->check(CLI::Range(1, 10000));
  sub->add_option("--speed", o->speed, "World seconds per wall second (default: the file's clock speed)")
      ->check(CLI::PositiveNumber);
  add_serve_options(sub, *o, "this robot's controllers (and a person's page)");
  sub->add_flag("--view-lines", o->view_lines,
                "Also print every trace event and this robot's activation levels as '@view' and '@levels' "
                "JSON lines on stdout (what `launch --serve` draws the team's live view from)");
  sub->add_option("--json", o->json, "Write this robot's report as JSON to this file");
  sub->add_option("--trace", o->trace, "Write this robot's trace as JSON lines to this file");
  sub->add_option("--scheduler", o->scheduler,
                  "CAF scheduler policy: sharing (default, lower latency across processes) or stealing")
      ->check(CLI::IsMember({"sharing", "stealing"}));
  sub->add_option("--loss-timeout", o->loss_timeout,
                  "Seconds without heartbeats before a teammate counts as lost (default 1)")
      ->check(CLI::PositiveNumber);
  sub->add_option("--join-timeout", o->join_timeout,
                  "Seconds to wait for teammates before starting (default 3)")
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--stall-timeout", o->stall_timeout,
                  "Wall seconds without progress anywhere before 'stalled'")
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--threads,-t", o->threads, "CAF scheduler threads (default 2)")->check(CLI::Range(1, 256));
  add_transport_options(sub, *o);
  sub->add_flag("--verbose,-v", o->verbose, "Also print world changes and debug logs");
  sub->add_flag("--quiet,-q", o->quiet, "Print only errors");
  return [o] { return run_robot(*o); };
}

}  // namespace teamtree::cli
