// Coordination cost of a team in one process, virtual clock, zero-duration behaviors (so that
// only coordination costs): wall time, messages, peak memory, against raw CAF in the same run.
//
//   bench/team_stress [--robots R] [--nodes N] [--seed S] [--threads T]   one run, JSON
//   bench/team_stress --table [--max-robots R] [--max-nodes N]   10/100/1,000(/10,000) grid,
//                                                                 up to a million node actors,
//                                                                 each row in a process of its own
//
// Memory: RSS growth while the team runs, per node actor, minus what a plain CAF actor costs
// (spawned in the same process). Throughput: the team's message rate against raw CAF's
// one-way flood rate.

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <caf/all.hpp>
#include <cstring>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "raw_caf.hpp"
#include "teamtree/behaviors/registry.hpp"
#include "teamtree/sim/team_run.hpp"
#include "teamtree/task/task_tree.hpp"
#include "tree_gen.hpp"

using namespace teamtree;

namespace {

struct options {
  int robots = 1000;
  int nodes = 100;
  std::uint64_t seed = 1;
  int threads = 2;
  bool table = false;
  bool raw = true;  // measure raw CAF too (a table's rows, run in children, do not)
  int max_robots = 1000;
  int max_nodes = 1000;
};

nlohmann::json run_once(int robots, int nodes, std::uint64_t seed, int threads) {
  auto registry = behaviors::registry::with_builtins();
  auto scenario =
      bench::scenario_for(bench::random_tree(nodes, seed), 0.0, robots, task::clock_kind::virtual_clock);
  auto tree = task::task_tree::build(scenario.task);
  sim::run_options opt;
  opt.threads = threads;
  auto report = sim::run_scenario(scenario, opt, registry);
  long before = report.rss_before_kib;
  double node_actors = static_cast<double>(tree.size()) * robots;
  double msgs = static_cast<double>(report.messages_local + report.messages_remote);
  double growth = static_cast<double>(report.peak_rss_kib - before);
  return {
      {"robots", robots},
      {"nodes", tree.size()},
      {"node_actors", node_actors},
      {"outcome", std::string(sim::to_string(report.result))},
      {"duplicates", report.duplicates},
      {"conflicts", report.conflicts},
      {"wall_s", report.wall_s},
      {"messages_local", report.messages_local},
      {"messages_between_robots", report.messages_remote},
      {"run_wall_s", report.run_wall_s},
      {"rounds", report.rounds},  // the virtual clock's decision rounds: each waits for the team
      {"messages_per_s", report.run_wall_s > 0 ? msgs / report.run_wall_s : 0},
      {"messages_per_node_and_robot", msgs / node_actors},
      {"peak_rss_kib", report.peak_rss_kib},
      {"rss_growth_per_node_actor_kib", growth / node_actors},
      {"rss_spawned_per_node_actor_kib", static_cast<double>(report.rss_spawned_kib - before) / node_actors}};
}

// One row of the table in a fresh process (this program, one run): its peak RSS and its time
// are its own, not what the rows before it left in the allocator. null when the run failed.
nlohmann::json run_in_child(int robots, int nodes, std::uint64_t seed, int threads) {
  std::vector<std::string> args{"/proc/self/exe",        "--robots", std::to_string(robots), "--nodes",
                                std::to_string(nodes),   "--seed",   std::to_string(seed),   "--threads",
                                std::to_string(threads), "--no-raw"};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  int out[2];
  if (pipe(out) != 0) return nullptr;
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_adddup2(&fa, out[1], STDOUT_FILENO);
  posix_spawn_file_actions_addclose(&fa, out[0]);
  pid_t pid = 0;
  int rc = posix_spawn(&pid, "/proc/self/exe", &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  close(out[1]);
  std::string text;
  char buf[4096];
  for (ssize_t n; rc == 0 && (n = read(out[0], buf, sizeof buf)) > 0;)
    text.append(buf, static_cast<size_t>(n));
  close(out[0]);
  int status = 0;
  if (rc != 0 || waitpid(pid, &status, 0) != pid || !WIFEXITED(status) || WEXITSTATUS(status) != 0)
    return nullptr;
  auto j = nlohmann::json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.contains("team")) return nullptr;
  return j["team"];
}

}  // namespace

int main(int argc, char** argv) {
  options o;
  for (int i = 1; i < argc; ++i) {
    auto arg = [&](const char* name) { return !std::strcmp(argv[i], name) && i + 1 < argc; };
    if (arg("--robots"))
      o.robots = std::atoi(argv[++i]);
    else if (arg("--nodes"))
      o.nodes = std::atoi(argv[++i]);
    else if (arg("--seed"))
      o.seed = std::strtoull(argv[++i], nullptr, 10);
    else if (arg("--threads"))
      o.threads = std::atoi(argv[++i]);
    else if (arg("--max-robots"))
      o.max_robots = std::atoi(argv[++i]);
    else if (arg("--max-nodes"))
      o.max_nodes = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--table"))
      o.table = true;
    else if (!std::strcmp(argv[i], "--no-raw"))
      o.raw = false;
    else {
      std::cerr
          << "usage: team_stress [--robots R] [--nodes N] [--seed S] [--threads T] [--no-raw] | --table "
             "[--max-robots R] [--max-nodes N]\n";
      return 2;
    }
  }
  nlohmann::json out;
  out["threads"] = o.threads;
  if (o.table) {
    out["runs"] = nlohmann::json::array();
    for (int r = 10; r <= o.max_robots; r *= 10)
      for (int n = 10; n <= o.max_nodes; n *= 10) {
        // The biggest teams on the smaller trees only: at most about a million node actors.
        if (static_cast<long>(r) * n > 1'000'000) continue;
        auto row = run_in_child(r, n, o.seed, o.threads);
        if (row.is_null()) {
          std::cerr << "team_stress: the run of " << r << " robots on " << n << " nodes failed\n";
          return 1;
        }
        out["runs"].push_back(row);
        std::cerr << row.dump() << "\n";
      }
  } else {
    out["team"] = run_once(o.robots, o.nodes, o.seed, o.threads);
  }
  if (o.raw) {
    // Raw CAF in the same process, after the team (so its RSS does not hide in ours).
    caf::actor_system_config cfg;
    cfg.set("scheduler.max-threads", static_cast<std::size_t>(o.threads));
    caf::actor_system sys{cfg};
    out["raw_caf_flood_msgs_per_s"] = bench::raw_flood_rate(sys, 2000000);
    out["raw_caf_actor_kib"] = bench::raw_actor_kib(sys, 100000);
  }
  if (!o.table && o.raw) {
    auto& t = out["team"];
    double raw_kib = out["raw_caf_actor_kib"];
    t["overhead_per_node_actor_kib"] = t["rss_spawned_per_node_actor_kib"].get<double>() - raw_kib;
    t["peak_overhead_per_node_actor_kib"] = t["rss_growth_per_node_actor_kib"].get<double>() - raw_kib;
    t["rate_vs_raw_flood"] =
        t["messages_per_s"].get<double>() / out["raw_caf_flood_msgs_per_s"].get<double>();
  }
  std::cout << out.dump(2) << "\n";
}
