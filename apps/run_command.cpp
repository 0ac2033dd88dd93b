// `teamtree run SCENARIO`: a team of simulated robots on a task, in one process.

#include <spdlog/spdlog.h>

#include <fstream>
#include <iomanip>
#include <iostream>
#include <mutex>
#include <sstream>

#include "commands.hpp"
#include "gantt_command.hpp"
#include "line_writer.hpp"
#include "live_output.hpp"
#include "progress_line.hpp"
#include "run_metrics.hpp"
#include "serve_setup.hpp"
#include "task_input.hpp"
#include "teamtree/behaviors/registry.hpp"
#include "teamtree/net/run_view.hpp"
#include "teamtree/sim/team_run.hpp"
#include "teamtree/task/loader.hpp"

namespace teamtree::cli {

namespace {

struct run_cli_options : serve_options {
  std::string scenario;
  std::string clock;
  double speed = 0;
  int threads = 2;
  std::string scheduler = "stealing";
  int robots = 0;
  long long seed = -1;
  double stall_timeout = -1;
  double claim_window = -1;
  std::string json;
  std::string trace;
  std::string gantt;
  bool verbose = false;
  bool quiet = false;
};

int run_run(const run_cli_options& o) {
  spdlog::set_level(o.verbose ? spdlog::level::debug : spdlog::level::warn);
  task::scenario_spec scenario;
  try {
    task::task_or_scenario loaded = task::load_task_or_scenario_file(o.scenario);
    if (!loaded.scenario) {
      // A bare task file runs with one default robot.
      scenario.task = std::move(loaded.task);
      scenario.name = scenario.task.name;
      scenario.file = o.scenario;
    } else {
      scenario = std::move(*loaded.scenario);
    }
  } catch (const std::exception& e) {
    print_errors(e);
    return bad_input;
  }
  if (!o.quiet) print_warnings(scenario.task);

  sim::run_options opt;
  if (o.clock == "virtual") opt.clock = task::clock_kind::virtual_clock;
  if (o.clock == "real") opt.clock = task::clock_kind::real_clock;
  if (o.speed > 0) opt.speed = o.speed;
  if (o.seed >= 0) opt.seed = static_cast<std::uint64_t>(o.seed);
  if (o.stall_timeout >= 0) opt.stall_timeout_s = o.stall_timeout;
  if (o.claim_window >= 0) opt.claim_window_s = o.claim_window;
  opt.threads = o.threads;
  opt.scheduler =
      o.scheduler == "sharing" ? actors::scheduler_policy::sharing : actors::scheduler_policy::stealing;
  opt.robots = o.robots;
  std::mutex out_mutex;
  std::unique_ptr<progress_line> progress;  // a terminal's (progress_line.hpp)
  line_writer live(std::cout, &out_mutex);  // the actors' lines, written off their threads
  if (!o.quiet)
    opt.on_event = [&](const actors::trace_event& e, const std::string& robot, const task::task_tree& tree) {
      if (progress) progress->on_event(e);
      std::string line = live_line(e, robot, tree, o.verbose);
      if (line.empty()) return;
      if (!progress) return live.write(line + "\n");
      std::lock_guard<std::mutex> lock(out_mutex);
      progress->print_above(std::cout, line);
    };

  auto registry = behaviors::registry::with_builtins();
  sim::run_report report;
  behaviors::controller_hub hub;
  const auto tree = task::task_tree::build(scenario.task);
  std::unique_ptr<run_metrics> metrics;
  std::unique_ptr<net::run_view> view;      // --serve: the live view
  std::unique_ptr<net::endpoint> endpoint;  // after metrics: it reads them until it stops
  try {
    auto team = sim::team_of(scenario, o.robots);
    std::vector<std::string> ids;
    std::vector<int> ranks;
    for (const auto& r : team) {
      ranks.push_back(static_cast<int>(ids.size()));
      ids.push_back(r.id);
    }
    metrics = std::make_unique<run_metrics>(tree, ids, ranks);
    if (!o.serve.empty()) view = std::make_unique<net::run_view>(tree, ids);
    opt.on_env = [m = metrics.get(), v = view.get()](actors::run_env* env) {
      m->watch(env);
      if (v) v->watch(env);
    };
    endpoint = start_endpoint(
        hub, o.serve, scenario, team, ids, o.quiet, [m = metrics.get()] { return m->text(); },
        view ? view->feed() : nullptr);
    if (endpoint) opt.hub = &hub;
    opt.wait_controllers = o.wait_controllers;
    if (progress_wanted(o.quiet || o.verbose)) {  // -v: debug logs would write into it
      progress = std::make_unique<progress_line>(
          tree, static_cast<int>(team.size()), [m = metrics.get()] { return m->time_and_conflicts(); },
          out_mutex);
      progress->start();
    }
    report = sim::run_scenario(scenario, opt, registry);
    if (progress) progress->stop();  // before the summary
  } catch (const std::exception& e) {
    if (progress) progress->stop();
    live.flush();
    print_errors(e);
    return bad_input;
  }
  live.flush();  // every live line before the summary
  if (!o.quiet) sim::print_summary(std::cout, report);
  if (!o.json.empty()) {
    std::ofstream f(o.json);
    if (!f) {
      std::cerr << "error: cannot write " << o.json << "\n";
      return bad_input;
    }
    f << sim::to_json(report).dump(2) << "\n";
  }
  if (!o.trace.empty()) {
    std::ofstream f(o.trace);
    if (!f) {
      std::cerr << "error: cannot write " << o.trace << "\n";
      return bad_input;
    }
    f << sim::trace_jsonl(report, tree);
  }
  if (!o.gantt.empty()) {
    // Drawn from the trace read back, as `teamtree gantt` would: one way to a chart.
    std::istringstream text(sim::trace_jsonl(report, tree));
    try {
      if (int code = write_gantt(view::read_trace(text, "the run's trace"), o.gantt); code != ok) return code;
    } catch (const std::exception& e) {
      std::cerr << "error: " << e.what() << "\n";
      return run_failed;
    }
  }
  if (view) view->set_report(sim::to_json(report));
  if (endpoint) linger_serving(o.linger, o.quiet);
  return run_exit_code(report.result == sim::outcome::done, report.duplicates);
}

}  // namespace

command add_run_command(CLI::App& app) {
  auto o = std::make_shared<run_cli_options>();
  CLI::App* sub =
      app.add_subcommand("run", "Run a team of simulated robots on a scenario (or a task file, one robot)");
  sub->add_option("scenario", o->scenario, "Scenario YAML file (or a task file)")->required();
  sub->add_option("--clock", o->clock, "virtual (as fast as the machine allows, reproducible) or real")
      ->check(CLI::IsMember({"virtual", "real"}));
  sub->add_option("--speed", o->speed, "Real clock: world seconds per wall second")
      ->check(CLI::PositiveNumber);
  sub->add_option("--threads,-t", o->threads, "CAF scheduler threads (default 2)")->check(CLI::Range(1, 256));
  sub->add_option("--scheduler", o->scheduler,
                  "CAF scheduler policy: stealing (default) or sharing (one queue, a system call a hop)")
      ->check(CLI::IsMember({"sharing", "stealing"}));
  sub->add_option("--robots,-n", o->robots, "Run N identical robots instead of the scenario's team")
      ->check(CLI::Range(1, 1000000));
  sub->add_option("--seed", o->seed, "Random seed (default: the scenario's)")->check(CLI::NonNegativeNumber);
  sub->add_option("--stall-timeout", o->stall_timeout,
                  "Real clock: wall seconds without progress before the run is called stalled (default 5)")
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--claim-window", o->claim_window,
                  "Real clock: wall seconds within which a better-placed robot may still contest a claim "
                  "(default 0.01; 0: first come, first served)")
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--json", o->json, "Write the report as JSON to this file");
  sub->add_option("--trace", o->trace, "Write the trace as JSON lines to this file");
  sub->add_option("--gantt", o->gantt,
                  "Write the run's Gantt chart to this file (.svg, or .png with rsvg-convert)");
  add_serve_options(sub, *o, "controllers and people's pages");
  sub->add_flag("--verbose,-v", o->verbose, "Also print world changes and debug logs");
  sub->add_flag("--quiet,-q", o->quiet, "Print nothing; only the exit code (and --json/--trace files)");
  return [o] { return run_run(*o); };
}

}  // namespace teamtree::cli
