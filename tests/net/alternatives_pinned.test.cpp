// The `teamtree` binary pinned to one core beside a busy loop, so that the machine runs its
// actors late (docs/design-notes.md, "A team in one process past what the machine follows" and
// "Two robots on two alternatives of one OR, each unaware"): OR-heavy trees and bursts of ORs,
// real clock, high speed. Once as a team in one process (`teamtree run`: 300 robots, the case a
// helper wrote with tests/team/alternatives_load.test.cpp), once as a team of robot processes
// (`teamtree launch`: every process inherits the launcher's one core, so claims, their answers
// and OR choices cross between processes that all run late). Judged from the trace alone by
// tests/team/alternatives_checks.hpp: an OR completes one alternative and keeps to the one it
// has begun, no exclusive behavior is completed twice, no THEN step starts early, every run
// closed; the exit code is 0 (3 would be a duplicate the runtime counted itself), the outcome
// done. Every run has a deadline; the busy loop and the team are killed when the test ends.

#include <sched.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <set>
#include <string>
#include <vector>

#include "../team/alternatives_checks.hpp"
#include "../team/alternatives_tasks.hpp"
#include "net_support.hpp"

using namespace teamtree::testing;
namespace alt = teamtree::testing::team::alternatives;

namespace {

// The first CPU this process may run on: a container may not allow CPU 0.
std::string first_allowed_cpu() {
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof set, &set) == 0)
    for (int c = 0; c < CPU_SETSIZE; ++c)
      if (CPU_ISSET(c, &set)) return std::to_string(c);
  return "0";
}

// A shell loop on `cpu`, killed with the returned process.
std::unique_ptr<process> busy_loop(const std::string& cpu, const fs::path& dir) {
  return std::make_unique<process>(
      std::vector<std::string>{"/usr/bin/taskset", "-c", cpu, "/bin/sh", "-c", "while :; do :; done"},
      dir / "busy.out", dir / "busy.err");
}

// What every run must show: exit 0, done, no duplicate, and the trace's checks.
void check_pinned_run(const std::optional<int>& code, const fs::path& json, const fs::path& trace,
                      size_t robots, const std::set<std::string>& maintenance, const std::string& output) {
  INFO(output);
  REQUIRE(code.has_value());  // none: a hang, past its deadline
  CHECK(*code == 0);          // 3: the runtime itself counted a duplicate completion
  auto report = read_json(json);
  REQUIRE(report.is_object());
  CHECK(report.value("outcome", "") == "done");
  CHECK(report.value("duplicates", -1) == 0);
  auto tr = alt::parse_trace(slurp(trace));
  CHECK(tr.robots.size() == robots);
  alt::check_options o;
  o.done = report.value("outcome", "") == "done";
  o.maintenance = maintenance;
  CHECK(alt::check_alternatives(tr, o) > 0);
}

}  // namespace

SCENARIO("the teamtree binary pinned to one core beside a busy loop: ORs and jobs still done once",
         "[net][or][alternatives][real][overload][cli]") {
  // Under this load (300 robots, 2 threads on one core beside a busy loop) one robot completed
  // all three alternatives of an OR one after another, and a job was completed twice; the two
  // guards and the OR choices were made for it. Bounded (at most 40 s): at most 12 runs (about
  // 1.5 s each), none begun after 25 s, each killed at 15 s (a hang).
  temp_dir dir;
  const std::string hetero = dir.write("burst_hetero.yaml", alt::burst_yaml(300));
  const std::string uniform = dir.write("burst_uniform.yaml", alt::burst_yaml(1, true));
  const std::string heavy = dir.write("heavy.yaml", alt::or_heavy_yaml(4, 300, 7, true));
  struct variant {
    std::string file;
    int robots;  // 0: the file's team
    double speed;
    std::set<std::string> maintenance;
  };
  std::vector<variant> variants;
  for (int round = 0; round < 2; ++round)
    for (const auto& v : std::vector<variant>{{heavy, 0, 200, alt::keeps(4)},
                                              {hetero, 0, 200, {}},
                                              {uniform, 300, 200, {}},
                                              {heavy, 0, 100, alt::keeps(4)},
                                              {hetero, 0, 50, {}},
                                              {uniform, 300, 50, {}}})
      variants.push_back(v);
  const std::string cpu = first_allowed_cpu();
  auto busy = busy_loop(cpu, dir.path());
  const auto began = clock_type::now();
  int k = 0;
  for (const auto& v : variants) {
    if (clock_type::now() - began > std::chrono::seconds(25)) {
      WARN("overload runs stopped after " << k << " of " << variants.size() << " (40-s budget)");
      break;
    }
    const auto trace = dir.path() / ("trace" + std::to_string(k) + ".jsonl");
    const auto json = dir.path() / ("report" + std::to_string(k) + ".json");
    std::vector<std::string> args{
        "/usr/bin/taskset", "-c",           cpu,       TEAMTREE_BINARY,         "run", v.file,
        "--clock",          "real",         "--speed", std::to_string(v.speed), "-t",  "2",
        "--trace",          trace.string(), "--json",  json.string(),           "-q"};
    if (v.robots > 0) {
      args.push_back("-n");
      args.push_back(std::to_string(v.robots));
    }
    process run(args, dir.path() / ("stdout" + std::to_string(k)),
                dir.path() / ("stderr" + std::to_string(k)));
    auto code = run.wait(seconds_d(15));
    ++k;
    check_pinned_run(code, json, trace, 300, v.maintenance,
                     "run " + std::to_string(k) + ": " + v.file +
                         (v.robots ? " -n " + std::to_string(v.robots) : std::string()) + " --speed " +
                         std::to_string(v.speed) + " on one core beside a busy loop\n" + run.err());
  }
}

SCENARIO("a team of robot processes pinned to one core beside a busy loop: ORs and jobs still done once",
         "[net][or][alternatives][real][overload][launch]") {
  // Eight robot processes and the world, all on one core with a busy loop, on four OR-heavy
  // copies that wait for `go` (a burst at t = 0.5): teammates prefer different alternatives of
  // one OR and reach for them at the same instant, each claim, answer and choice crossing
  // between processes that run late. Plain TCP: the TLS handshakes would only slow the start.
  // 12 launches of about a second (speeds 10, 25 and 50, four rounds), none begun after 60 s,
  // each stopped at 40 s by its own --timeout and killed at 50 s. Claims must have met in
  // conflicts (15–40 a launch when written), or the load tested nothing.
  const int robots = 8;
  int conflicts = 0;
  const std::string cpu = first_allowed_cpu();
  temp_dir scratch;
  auto busy = busy_loop(cpu, scratch.path());
  const auto began = clock_type::now();
  int k = 0;
  for (int round = 0; round < 4; ++round)
    for (double speed : {10.0, 25.0, 50.0}) {
      if (clock_type::now() - began > std::chrono::seconds(60)) {
        WARN("launches stopped after " << k << " of 12 (60-s budget)");
        break;
      }
      ++k;
      net_team t(1 + robots);
      const std::string team = t.write(
          "team.yaml",
          alt::or_heavy_yaml(4, robots, static_cast<std::uint32_t>(7 + k), true, "team: or_heavy_across",
                             "host: 127.0.0.1, port: " + std::to_string(t.world_port()) + ", ") +
              "clock: {kind: real, speed: " + std::to_string(speed) + "}\nseed: 1\n");
      const auto json = t.dir() / "report.json";
      const auto trace = t.dir() / "trace.jsonl";
      process launch({"/usr/bin/taskset", "-c", cpu, TEAMTREE_BINARY, "launch", team, "--insecure", "--json",
                      json.string(), "--trace", trace.string(), "--timeout", "40", "-q"},
                     t.dir() / "launch.out", t.dir() / "launch.err");
      auto code = launch.wait(seconds_d(50));
      conflicts += read_json(json).value("conflicts", 0);
      check_pinned_run(code, json, trace, robots, alt::keeps(4),
                       "launch " + std::to_string(k) + ": " + std::to_string(robots) +
                           " robot processes, speed " + std::to_string(speed) +
                           ", on one core beside a busy loop\n" + launch.out() + launch.err());
    }
  CHECK(conflicts > 0);
}
