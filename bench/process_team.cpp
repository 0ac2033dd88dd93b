// A team of robot processes on this machine: `teamtree launch` of N identical robots (plain
// TCP: a full mesh of N·(N−1)/2 links) on the 100-node random task of
// configs/team_16_processes.yaml (real clock), once per speed: 1 (its 1-s behaviors take a
// wall second, as on robots) and 10 (100 ms: a stress test of the messages). Prints JSON, a run
// per speed: the outcome, duplicates, the launcher's wall time, and each robot process's peak
// RSS and CPU time (from the team report).
//
//   bench/process_team [--robots N] [--speeds 1,10] [--teamtree PATH] [--team FILE]

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}
// One launch of the team at `speed`: its figures, or {"outcome": "no report"}.
nlohmann::json run_team(const std::string& teamtree, const std::string& team, int robots, double speed) {
  auto dir = fs::temp_directory_path() / ("teamtree-process-team-" + std::to_string(getpid()));
  fs::create_directories(dir);
  auto json = (dir / "report.json").string();
  auto t0 = std::chrono::steady_clock::now();
  pid_t pid = fork();
  if (pid == 0) {
    std::string n = std::to_string(robots), s = std::to_string(speed);
    execl(teamtree.c_str(), teamtree.c_str(), "launch", team.c_str(), "--robots", n.c_str(), "--speed",
          s.c_str(), "--insecure", "--json", json.c_str(), "-q", static_cast<char*>(nullptr));
    _exit(127);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  nlohmann::json out{
      {"speed", speed}, {"launch_exit", WIFEXITED(status) ? WEXITSTATUS(status) : -1}, {"wall_s", wall}};
  std::ifstream f(json);
  auto j = f ? nlohmann::json::parse(f, nullptr, false) : nlohmann::json();
  fs::remove_all(dir);
  if (!j.is_object()) {
    out["outcome"] = "no report";
    return out;
  }
  std::vector<double> rss, cpu;
  const nlohmann::json team_robots = j.value("robots", nlohmann::json::object());
  for (const auto& [id, r] : team_robots.items()) {
    (void)id;
    rss.push_back(r.value("peak_rss_kib", 0.0));
    cpu.push_back(r.value("cpu_s", 0.0));
  }
  out["outcome"] = j.value("outcome", "");
  out["duplicates"] = j.value("duplicates", -1);
  out["conflicts"] = j.value("conflicts", 0);
  out["makespan"] = j.value("makespan", 0.0);
  out["messages_between_robots"] =
      j.contains("messages") && j["messages"].is_object() ? j["messages"].value("remote", 0) : 0;
  out["processes_reporting"] = rss.size();
  out["peak_rss_kib_median"] = median(rss);
  out["peak_rss_kib_max"] = rss.empty() ? 0 : *std::max_element(rss.begin(), rss.end());
  double total_rss = 0, total_cpu = 0;
  for (double v : rss) total_rss += v;
  for (double v : cpu) total_cpu += v;
  out["peak_rss_kib_total"] = total_rss;
  out["cpu_s_median"] = median(cpu);
  out["cpu_s_max"] = cpu.empty() ? 0 : *std::max_element(cpu.begin(), cpu.end());
  out["cpu_s_total"] = total_cpu;
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  int robots = 64;
  std::vector<double> speeds{1, 10};
  std::string teamtree = TEAMTREE_BINARY;
  std::string team = TEAMTREE_SOURCE_DIR "/configs/team_16_processes.yaml";
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--robots") && i + 1 < argc) {
      robots = std::max(1, std::atoi(argv[++i]));
    } else if (!std::strcmp(argv[i], "--speeds") && i + 1 < argc) {
      speeds.clear();
      std::stringstream list(argv[++i]);
      for (std::string s; std::getline(list, s, ',');)
        if (double v = std::atof(s.c_str()); v > 0) speeds.push_back(v);
    } else if (!std::strcmp(argv[i], "--teamtree") && i + 1 < argc) {
      teamtree = argv[++i];
    } else if (!std::strcmp(argv[i], "--team") && i + 1 < argc) {
      team = argv[++i];
    } else {
      std::cerr << "usage: process_team [--robots N] [--speeds 1,10] [--teamtree PATH] [--team FILE]\n";
      return 2;
    }
  }
  nlohmann::json out{{"robots", robots}, {"runs", nlohmann::json::array()}};
  bool all_done = !speeds.empty();
  for (double s : speeds) {
    auto r = run_team(teamtree, team, robots, s);
    all_done = all_done && r.value("outcome", "") == "done";
    out["runs"].push_back(std::move(r));
  }
  std::cout << out.dump(2) << "\n";
  return all_done ? 0 : 1;
}
