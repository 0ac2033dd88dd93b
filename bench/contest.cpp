// Who gets a job that two robots want, with the real clock (docs/semantics.md §5): the better
// placed robot should, whatever order the robots decide in.
//
//   bench/contest [--runs N] [--processes] [--teamtree PATH]
//
// Two scenarios, N real-clock runs each, in one process (and, with --processes, as a team of
// processes through `teamtree launch`):
//   both_idle  one job near r2, both robots idle at t=0: spreading sends r2, no conflict;
//   staggered  r1 becomes free (and makes the job ready) a moment before r2: r1 takes the job
//              first, r2 contests it within the claim window and wins, one conflict.
// Prints JSON: per scenario and mode, runs, how often the better-placed robot (r2) did the
// job, the most conflicts in a run, and done runs.

#include <sys/wait.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <random>

#include "teamtree/behaviors/registry.hpp"
#include "teamtree/sim/team_run.hpp"
#include "teamtree/task/loader.hpp"

using namespace teamtree;
namespace fs = std::filesystem;

namespace {

const char* task_both_idle = R"(task: contest_idle
tree: "job"
behaviors:
  job: {duration: 1, object: spot}
)";

// a (near r1) makes the job ready when it ends; b (near r2) ends 0.05 later.
const char* task_staggered = R"(task: contest_staggered
tree: "a AND b AND job"
behaviors:
  a: {duration: 1, object: spot_a, effects: [ready]}
  b: {duration: 1.05, object: spot_b}
  job: {duration: 1, object: spot, preconditions: [ready]}
)";

std::string scenario_text(const std::string& head, int port) {
  return head +
         "task: task.yaml\n"
         "robots:\n"
         "  - {id: r1, position: [5, 0]}\n"
         "  - {id: r2, position: [0, 0]}\n"
         "world:\n"
         "  host: 127.0.0.1\n"
         "  port: " +
         std::to_string(port) +
         "\n"
         "  objects: {spot: [0, 0], spot_a: [5, 0], spot_b: [0, 0]}\n"
         "clock: {kind: real, speed: 100}\n";
}

struct tally {
  int runs = 0, better = 0, done = 0, max_conflicts = 0;
  nlohmann::json json() const {
    return {
        {"runs", runs}, {"better_placed_did_it", better}, {"done", done}, {"max_conflicts", max_conflicts}};
  }
};

void write(const fs::path& p, const std::string& text) {
  std::ofstream(p) << text;
}

tally in_process(const char* task, int runs, const fs::path& dir) {
  write(dir / "task.yaml", task);
  write(dir / "scenario.yaml", scenario_text("scenario: contest\n", 47900));
  auto scenario = task::load_scenario_file((dir / "scenario.yaml").string());
  auto registry = behaviors::registry::with_builtins();
  tally t;
  for (int i = 0; i < runs; ++i) {
    auto r = sim::run_scenario(scenario, {}, registry);
    ++t.runs;
    t.done += r.result == sim::outcome::done;
    t.max_conflicts = std::max(t.max_conflicts, r.conflicts);
    const auto& b = r.robots.at(1).behaviors;
    t.better += std::find(b.begin(), b.end(), "job") != b.end();
  }
  return t;
}

tally processes(const char* task, int runs, const fs::path& dir, const std::string& teamtree) {
  write(dir / "task.yaml", task);
  std::mt19937 rng(std::random_device{}());
  tally t;
  for (int i = 0; i < runs; ++i) {
    // Below this machine's ephemeral range (32768 up on Linux): a port in it may be held by
    // any outgoing connection, and a robot that cannot listen makes a run that is not done.
    int port = 20000 + static_cast<int>(rng() % 10000);
    write(dir / "team.yaml", scenario_text("team: contest\n", port));
    auto json = (dir / "report.json").string();
    fs::remove(json);
    pid_t pid = fork();
    if (pid == 0) {
      std::string team = (dir / "team.yaml").string();
      execl(teamtree.c_str(), teamtree.c_str(), "launch", team.c_str(), "--json", json.c_str(), "-q",
            static_cast<char*>(nullptr));
      _exit(127);
    }
    int status = 0;
    waitpid(pid, &status, 0);
    ++t.runs;
    std::ifstream f(json);
    if (!f) continue;
    auto j = nlohmann::json::parse(f, nullptr, false);
    if (j.is_discarded()) continue;
    t.done += j.value("outcome", "") == "done";
    t.max_conflicts = std::max(t.max_conflicts, j.value("conflicts", 0));
    for (const auto& b : j["robots"]["r2"]["behaviors"]) t.better += b.get<std::string>() == "job";
  }
  return t;
}

}  // namespace

int main(int argc, char** argv) {
  int runs = 100;
  bool procs = false;
  std::string teamtree = TEAMTREE_BINARY;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--runs") && i + 1 < argc)
      runs = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--processes"))
      procs = true;
    else if (!std::strcmp(argv[i], "--teamtree") && i + 1 < argc)
      teamtree = argv[++i];
    else {
      std::cerr << "usage: contest [--runs N] [--processes] [--teamtree PATH]\n";
      return 2;
    }
  }
  auto dir = fs::temp_directory_path() / ("teamtree-contest-" + std::to_string(getpid()));
  fs::create_directories(dir);
  nlohmann::json out;
  out["in_process"]["both_idle"] = in_process(task_both_idle, runs, dir).json();
  out["in_process"]["staggered"] = in_process(task_staggered, runs, dir).json();
  if (procs) {
    out["processes"]["both_idle"] = processes(task_both_idle, runs, dir, teamtree).json();
    out["processes"]["staggered"] = processes(task_staggered, runs, dir, teamtree).json();
  }
  fs::remove_all(dir);
  std::cout << out.dump(2) << "\n";
  return 0;
}
