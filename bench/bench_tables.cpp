// Turns the JSON that bench/run_all collected into the README's performance tables, so that
// no figure in the README is copied by hand:
//   bench_tables DIR
// DIR holds decision_latency.json, claim_latency.json, controller_latency.json, view_cost.json,
// team_stress.json, team_table.json, contest.json, process_team.json and machine.json (any of them may be
// missing: its table is left out).

#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

using nlohmann::json;

namespace {

std::optional<json> load(const std::string& dir, const char* name) {
  std::ifstream f(dir + "/" + name);
  if (!f) return std::nullopt;
  auto j = json::parse(f, nullptr, false);
  if (j.is_discarded()) {
    std::cerr << "bench_tables: " << dir << "/" << name << " is not JSON; its table is left out\n";
    return std::nullopt;
  }
  return j;
}

// A figure with as many digits as it needs to be read, not more.
std::string fig(double v) {
  char buf[64];
  double a = std::fabs(v);
  if (a >= 100)
    std::snprintf(buf, sizeof buf, "%.0f", v);
  else if (a >= 10)
    std::snprintf(buf, sizeof buf, "%.1f", v);
  else if (a >= 1)
    std::snprintf(buf, sizeof buf, "%.2f", v);
  else
    std::snprintf(buf, sizeof buf, "%.3f", v);
  return buf;
}

std::string num(const json& j, const char* key) {
  return j.contains(key) && j[key].is_number() ? fig(j[key].get<double>()) : "–";
}

std::string count(const json& j, const char* key) {
  if (!j.contains(key) || !j[key].is_number()) return "–";
  auto s = std::to_string(j[key].get<long long>());
  for (int i = static_cast<int>(s.size()) - 3; i > 0 && s[static_cast<size_t>(i - 1)] != '-'; i -= 3)
    s.insert(static_cast<size_t>(i), ",");
  return s;
}

void decision_latency(const json& d) {
  std::cout
      << "**Decision latency in one process** (`bench/decision_latency`, " << count(d, "threads")
      << " scheduler threads): from a behavior's `end` to the next behavior's `start`, against a ring of "
         "plain CAF actors passing a small struct over the same number of hops.\n\n"
         "| case | nodes | hops | teamtree median | max | the robot's own reaction | raw CAF, same hops | "
         "ratio |\n"
         "|---|---|---|---|---|---|---|---|\n";
  for (const auto& c : d["cases"])
    std::cout << "| " << c.value("case", "?") << " | " << count(c, "nodes") << " | " << num(c, "hops")
              << " | " << num(c, "latency_median_us") << " µs | " << num(c, "latency_max_us") << " µs | "
              << num(c, "robot_reaction_median_us") << " µs | " << num(c, "raw_caf_same_hops_us") << " µs | "
              << num(c, "ratio") << "× |\n";
  std::cout << "\n";
  for (const auto& c : d["cases"])
    if (c.contains("latency_cold_median_us"))
      std::cout << "Cold (each case's first run, on a machine idle before it; the table has the second): "
                << c.value("case", "?") << " " << num(c, "latency_cold_median_us") << " µs.\n";
  std::cout << "\n";
  if (d.contains("raw_caf_struct_hop_teamtree_scheduler_us"))
    std::cout << "A raw hop costs " << num(d, "raw_caf_struct_hop_us")
              << " µs on CAF's own scheduler (the ratio's "
              << "base) and " << num(d, "raw_caf_struct_hop_teamtree_scheduler_us")
              << " µs on teamtree's (`actors::configure_scheduler`: CAF's worker loop without its per-job "
                 "logger bookkeeping).\n\n";
}

void claim_latency(const json& d) {
  std::cout
      << "**A peer message across processes** (`bench/claim_latency`, scheduler " << d.value("scheduler", "?")
      << "): a claim or completion from a node at one robot process to its peer at another, against half "
         "of CAF's own remote round trip between two plain actors in two processes.\n\n"
         "| transport | samples | raw CAF one-way | teamtree median | p90 | ratio "
         "|\n|---|---|---|---|---|---|\n";
  for (const char* t : {"plain", "tls"}) {
    if (!d.contains(t)) continue;
    const auto& c = d[t];
    std::cout << "| " << (std::string(t) == "tls" ? "TLS (caf_openssl)" : "plain TCP (`--insecure`)") << " | "
              << count(c, "samples") << " | " << num(c, "raw_caf_one_way_us") << " µs | "
              << num(c, "peer_message_one_way_median_us") << " µs | " << num(c, "peer_message_one_way_p90_us")
              << " µs | " << num(c, "ratio_to_raw_one_way") << "× |\n";
  }
  std::cout << "\n";
}

void team_stress(const json& d) {
  const auto& t = d["team"];
  std::cout << "**A big team in one process** (`bench/team_stress --robots " << count(t, "robots")
            << " --nodes " << count(t, "nodes")
            << "`, virtual clock, zero-duration behaviors so that only coordination costs)\n\n"
            << "| figure | value |\n|---|---|\n"
            << "| outcome, duplicates | " << t.value("outcome", "?") << ", " << count(t, "duplicates")
            << " |\n"
            << "| node actors | " << count(t, "node_actors") << " |\n"
            << "| run (first activation → end), with spawn and teardown | " << num(t, "run_wall_s") << " s, "
            << num(t, "wall_s") << " s |\n"
            << "| messages within robots, between robots | " << count(t, "messages_local") << ", "
            << count(t, "messages_between_robots") << " |\n"
            << "| memory a node actor on top of CAF's own (" << num(d, "raw_caf_actor_kib")
            << " KiB): spawned, at the peak | " << num(t, "overhead_per_node_actor_kib") << " KiB, "
            << num(t, "peak_overhead_per_node_actor_kib") << " KiB |\n"
            << "| message rate, and against raw CAF's one-way flood | "
            << fig(t.value("messages_per_s", 0.0) / 1e6) << " M/s, " << num(t, "rate_vs_raw_flood")
            << "× |\n\n";
}

void team_table(const json& d) {
  std::cout << "**How cost grows** (`bench/team_stress --table`, each row a process of its own):\n\n"
               "| robots | nodes | outcome | duplicates | run (s) | with spawn and teardown (s) | messages "
               "within robots | "
               "between robots | a node copy | peak RSS (MiB) "
               "|\n|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& r : d["runs"])
    std::cout << "| " << count(r, "robots") << " | " << count(r, "nodes") << " | " << r.value("outcome", "?")
              << " | " << count(r, "duplicates") << " | " << num(r, "run_wall_s") << " | " << num(r, "wall_s")
              << " | " << count(r, "messages_local") << " | " << count(r, "messages_between_robots") << " | "
              << num(r, "messages_per_node_and_robot") << " | " << fig(r.value("peak_rss_kib", 0.0) / 1024.0)
              << " |\n";
  std::cout << "\n";
}

void contest(const json& d) {
  std::cout
      << "**Who gets a contested job, real clock** (`bench/contest`): two idle robots want one job; the "
         "better-placed robot should do it.\n\n"
         "| where | case | runs | done | better-placed robot did it | most conflicts in a run |\n"
         "|---|---|---|---|---|---|\n";
  for (const char* where : {"in_process", "processes"}) {
    if (!d.contains(where)) continue;
    for (const auto& [name, c] : d[where].items())
      std::cout << "| " << (std::string(where) == "in_process" ? "one process" : "a process a robot") << " | "
                << name << " | " << count(c, "runs") << " | " << count(c, "done") << " | "
                << count(c, "better_placed_did_it") << " | " << count(c, "max_conflicts") << " |\n";
  }
  std::cout << "\n";
}

void controller_latency(const json& d) {
  std::cout << "**Through a controller** (`bench/controller_latency`, " << count(d, "steps")
            << " steps of a THEN chain on " << count(d, "robots")
            << " robots, each robot's controller on the endpoint over loopback TCP, JSON lines): from a "
               "controller's `succeeded` to the next `start` any controller receives, against the same "
               "chain of simulated behaviors in the same run (end → next start).\n\n"
            << "| | median µs | p90 µs |\n|---|---|---|\n"
            << "| through the controllers (asked once the claim window of " << num(d, "claim_window_ms")
            << " ms has passed) | " << num(d, "controller_median_us") << " | " << num(d, "controller_p90_us")
            << " |\n"
            << "| through the controllers, claim window 0 (`--claim-window 0`) | "
            << num(d, "controller_no_window_median_us") << " | " << num(d, "controller_no_window_p90_us")
            << " |\n"
            << "| in the process | " << num(d, "in_process_median_us") << " | " << num(d, "in_process_p90_us")
            << " |\n"
            << "| ratio (median), with the window and without | " << num(d, "ratio") << "×, "
            << num(d, "no_window_ratio") << "× | |\n\n";
}

void view_cost(const json& d) {
  std::cout << "**What the live view costs** (`bench/view_cost`, median of " << count(d, "repeats")
            << " alternating runs): a run with `--serve` (a level board every node writes, the endpoint "
               "listening) against the same run without, and with one browser reading every frame.\n\n"
            << "| | without a view | served, no browser | one browser |\n|---|---|---|---|\n"
            << "| decision latency, " << count(d, "chain_steps") << "-step THEN chain, median µs | "
            << num(d, "plain_latency_median_us") << " | " << num(d, "served_latency_median_us") << " ("
            << num(d, "served_latency_ratio") << "×) | " << num(d, "watched_latency_median_us") << " ("
            << num(d, "watched_latency_ratio") << "×) |\n"
            << "| wall time, " << count(d, "robots") << " robots × " << count(d, "team_nodes")
            << " nodes (virtual clock), s | " << num(d, "plain_team_wall_s") << " | "
            << num(d, "served_team_wall_s") << " (" << num(d, "served_wall_ratio") << "×) | "
            << num(d, "watched_team_wall_s") << " (" << num(d, "watched_wall_ratio") << "×) |\n\n";
}

void process_team(const json& d) {
  const json runs = d.value("runs", json::array());
  std::cout << "**A team of robot processes on this machine** (`bench/process_team`: `teamtree launch` of "
            << count(d, "robots")
            << " identical robots, plain TCP, a full mesh of links, the 100-node task of "
               "`configs/team_16_processes.yaml` with the real clock; at speed 1 its behaviors take a wall "
               "second each, at speed 10 a tenth):\n\n"
            << "| figure |";
  for (const auto& r : runs) std::cout << " speed " << num(r, "speed") << " |";
  std::cout << "\n|---|";
  for (size_t i = 0; i < runs.size(); ++i) std::cout << "---|";
  auto row = [&](const std::string& name, const std::function<std::string(const json&)>& cell) {
    std::cout << "\n| " << name << " |";
    for (const auto& r : runs) std::cout << " " << cell(r) << " |";
  };
  row("outcome, duplicates, conflicts, the launch's exit code", [](const json& r) {
    return r.value("outcome", std::string("?")) + ", " + count(r, "duplicates") + ", " +
           count(r, "conflicts") + ", " + count(r, "launch_exit");
  });
  row("processes that reported", [](const json& r) { return count(r, "processes_reporting"); });
  row("the launch's wall time, the task's makespan (world s)",
      [](const json& r) { return num(r, "wall_s") + " s, " + num(r, "makespan"); });
  row("messages between robots", [](const json& r) { return count(r, "messages_between_robots"); });
  row("a robot process's peak RSS: median, max, all of them (MiB)", [](const json& r) {
    return fig(r.value("peak_rss_kib_median", 0.0) / 1024.0) + ", " +
           fig(r.value("peak_rss_kib_max", 0.0) / 1024.0) + ", " +
           fig(r.value("peak_rss_kib_total", 0.0) / 1024.0);
  });
  row("a robot process's CPU time: median, max, all of them (s)", [](const json& r) {
    return num(r, "cpu_s_median") + ", " + num(r, "cpu_s_max") + ", " + num(r, "cpu_s_total");
  });
  std::cout << "\n\n";
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: bench_tables DIR\n";
    return 2;
  }
  std::string dir = argv[1];
  if (auto m = load(dir, "machine.json"))
    std::cout << "Generated by `bench/run_all` on " << m->value("date", "?") << ", commit "
              << m->value("commit", "?") << ", " << m->value("cpu", "?") << " (" << m->value("cores", 0)
              << " cores), load average before the run " << m->value("load", "?")
              << ". Do not edit by hand: run `bench/run_all --readme README.md`.\n\n";
  if (auto d = load(dir, "decision_latency.json")) decision_latency(*d);
  if (auto d = load(dir, "claim_latency.json")) claim_latency(*d);
  if (auto d = load(dir, "controller_latency.json")) controller_latency(*d);
  if (auto d = load(dir, "view_cost.json")) view_cost(*d);
  if (auto d = load(dir, "team_stress.json")) team_stress(*d);
  if (auto d = load(dir, "team_table.json")) team_table(*d);
  if (auto d = load(dir, "contest.json")) contest(*d);
  if (auto d = load(dir, "process_team.json")) process_team(*d);
}
