// `teamtree launch TEAM.yaml`: the world and every robot as child processes on this machine,
// each robot's lines prefixed by its id, one team report at the end. Children die with the
// launcher (PR_SET_PDEATHSIG) and are stopped on Ctrl-C or when the task ends: no orphans.

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <tuple>

#include "commands.hpp"
#include "live_output.hpp"
#include "net_setup.hpp"
#include "task_input.hpp"
#include "teamtree/net/certs.hpp"
#include "teamtree/sim/run_report.hpp"
#include "teamtree/sim/team_run.hpp"
#include "teamtree/task/bounds.hpp"

namespace teamtree::cli {

namespace {

struct launch_options : team_options {
  std::string json;
  std::string trace;
  double join_timeout = -1;  // < 0: 3 s, or 0.4 s a robot for a big team (TLS links take a while)
  double timeout = 600;
  bool quiet = false;
};

struct child {
  std::string name;
  pid_t pid = -1;
  int out = -1;  // read end of its stdout+stderr
  std::string partial;
  bool exited = false;
  int status = 0;
};

std::string self_exe() {
  std::error_code ec;
  auto p = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::string("teamtree") : p.string();
}

child start(const std::string& name, std::vector<std::string> args) {
  int fds[2];
  if (pipe(fds) != 0) throw std::runtime_error("pipe failed");
  pid_t parent = getpid();
  pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) {
    prctl(PR_SET_PDEATHSIG, SIGKILL);  // the launcher dies: so do we
    if (getppid() != parent) _exit(127);
    dup2(fds[1], STDOUT_FILENO);
    dup2(fds[1], STDERR_FILENO);
    close(fds[0]);
    close(fds[1]);
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    execv(argv[0], argv.data());
    _exit(127);
  }
  close(fds[1]);
  fcntl(fds[0], F_SETFL, O_NONBLOCK);
  return child{name, pid, fds[0], {}, false, 0};
}

void pump(child& c, bool quiet) {
  char buf[4096];
  for (;;) {
    ssize_t n = read(c.out, buf, sizeof buf);
    if (n <= 0) break;
    c.partial.append(buf, static_cast<size_t>(n));
  }
  size_t nl;
  while ((nl = c.partial.find('\n')) != std::string::npos) {
    if (!quiet) std::cout << "[" << c.name << "] " << c.partial.substr(0, nl) << "\n";
    c.partial.erase(0, nl + 1);
  }
  std::cout.flush();
}

void reap(std::vector<child>& cs) {
  for (auto& c : cs)
    if (!c.exited && waitpid(c.pid, &c.status, WNOHANG) == c.pid) c.exited = true;
}

// SIGTERM, then SIGKILL for whoever is still there after the grace period.
void stop_all(std::vector<child>& cs, bool quiet) {
  for (auto& c : cs)
    if (!c.exited) kill(c.pid, SIGTERM);
  auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(3);
  while (std::chrono::steady_clock::now() < deadline) {
    reap(cs);
    for (auto& c : cs) pump(c, quiet);
    bool all = true;
    for (auto& c : cs) all = all && c.exited;
    if (all) return;
    poll(nullptr, 0, 20);
  }
  for (auto& c : cs)
    if (!c.exited) {
      kill(c.pid, SIGKILL);
      waitpid(c.pid, &c.status, 0);
      c.exited = true;
    }
}

// One team report from the robots' own reports (§8).
nlohmann::json merge(const std::vector<nlohmann::json>& reports, const std::vector<task::robot_spec>& robots,
                     const task::task_tree& tree, double wall_s) {
  nlohmann::json t;
  bool any_done = false, any_failed = false, failed_reason = false;
  std::string reason;
  double last_seen = 0;                  // a failed or stalled team: the latest world time seen
  std::vector<task::leaf_block> blocks;  // a stall: what blocked what, on every robot
  double makespan = 0;
  std::uint64_t local = 0, remote = 0;
  int conflicts = 0;
  double wasted = 0, lat_max = 0;
  std::vector<double> medians;
  std::map<std::string, int> completions;
  t["robots"] = nlohmann::json::object();
  t["lost"] = nlohmann::json::array();
  std::set<std::pair<std::string, double>> lost;
  for (const auto& r : reports) {
    std::string id = r.value("robot", "");
    std::string outcome = r.value("outcome", "");
    any_done = any_done || outcome == "done";
    if (outcome == "failed") any_failed = true;
    // The first failure's reason wins over a stall's (a stall names what each node waits for).
    if (outcome == "failed" && (reason.empty() || !failed_reason)) {
      reason = r.value("reason", "");
      failed_reason = true;
    } else if (outcome == "stalled" && reason.empty()) {
      reason = r.value("reason", "");
    }
    if (outcome == "done") makespan = std::max(makespan, r.value("makespan", 0.0));
    else last_seen = std::max(last_seen, r.value("makespan", 0.0));
    auto bs = sim::blocks_from_json(r.value("stall_blocks", nlohmann::json::array()), tree, robots);
    blocks.insert(blocks.end(), bs.begin(), bs.end());
    local += r["messages"].value("local", 0ull);
    remote += r["messages"].value("remote", 0ull);
    conflicts += r.value("conflicts", 0);
    wasted += r.value("wasted", 0.0);
    medians.push_back(r["decision_latency_us"].value("median", 0.0));
    lat_max = std::max(lat_max, r["decision_latency_us"].value("max", 0.0));
    if (r["robots"].contains(id)) {
      t["robots"][id] = r["robots"][id];
      t["robots"][id]["peak_rss_kib"] = r.value("peak_rss_kib", 0);
      t["robots"][id]["messages"] = r["messages"];
      for (const auto& n : r["robots"][id]["nodes"]) ++completions[n.get<std::string>()];
    }
    for (const auto& l : r["lost"]) lost.insert({l.value("robot", ""), l.value("t", 0.0)});
  }
  for (const auto& r : robots)
    if (!t["robots"].contains(r.id)) t["robots"][r.id] = {{"behaviors", nlohmann::json::array()}, {"busy", 0}, {"report", "none"}};
  int duplicates = 0;
  for (const auto& [id, count] : completions) {
    auto i = tree.find(id);
    if (i >= 0 && tree.at(i).collab == task::collaboration::exclusive && count > 1) duplicates += count - 1;
  }
  // First notice of each lost robot.
  std::map<std::string, double> first_lost;
  for (const auto& [who, at] : lost)
    if (!first_lost.count(who) || at < first_lost[who]) first_lost[who] = at;
  for (const auto& [who, at] : first_lost) t["lost"].push_back({{"robot", who}, {"t", at}});
  t["outcome"] = any_done ? "done" : any_failed ? "failed" : "stalled";
  // A stall's reason is the team's: merged from every robot's blocks, as in one process.
  if (!any_done && !any_failed && !blocks.empty()) reason = sim::stall_reason(blocks, tree, robots);
  t["reason"] = any_done ? "" : reason;
  t["makespan"] = any_done ? makespan : last_seen;
  double fastest = 0;
  for (const auto& r : robots) fastest = std::max(fastest, r.speed);
  double bound = task::lower_bound(tree, static_cast<int>(robots.size()), fastest > 0 ? fastest : 1);
  t["lower_bound"] = std::isinf(bound) ? nlohmann::json(nullptr) : nlohmann::json(bound);
  t["efficiency"] = any_done && makespan > 0 && !std::isinf(bound) ? bound / makespan : 0.0;
  t["conflicts"] = conflicts;
  t["duplicates"] = duplicates;
  t["wasted"] = wasted;
  t["messages"] = {{"local", local}, {"remote", remote}};
  std::sort(medians.begin(), medians.end());
  t["decision_latency_us"] = {{"median", medians.empty() ? 0.0 : medians[medians.size() / 2]}, {"max", lat_max}};
  t["wall_s"] = wall_s;
  t["reports"] = static_cast<int>(reports.size());
  return t;
}

// The team's trace from every process's own: world-time order, and within an instant the
// canonical order of an in-process run (round, robot rank with the world first, node index).
bool write_merged_trace(const std::string& path, const std::filesystem::path& dir,
                        const std::vector<task::robot_spec>& robots, const task::task_tree& tree) {
  struct line {
    double t;
    int robot;
    int node;
    size_t seq;
    std::string text;
  };
  std::map<std::string, int> rank{{"world", -1}};
  for (size_t i = 0; i < robots.size(); ++i) rank[robots[i].id] = static_cast<int>(i);
  std::vector<line> lines;
  std::vector<std::string> files{"world"};
  for (const auto& r : robots) files.push_back(r.id);
  for (const auto& who : files) {
    std::ifstream f(dir / (who + ".trace.jsonl"));
    std::string text;
    while (std::getline(f, text)) {
      nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
      if (j.is_discarded() || !j.is_object()) continue;
      auto r = rank.find(j.value("robot", "world"));
      int node = j.contains("node") ? tree.find(j.value("node", "")) : -1;
      lines.push_back({j.value("t", 0.0), r == rank.end() ? -1 : r->second, node, lines.size(), text});
    }
  }
  std::stable_sort(lines.begin(), lines.end(), [](const line& a, const line& b) {
    return std::tie(a.t, a.robot, a.node) < std::tie(b.t, b.robot, b.node);
  });
  std::ofstream out(path);
  for (const auto& l : lines) out << l.text << "\n";
  return static_cast<bool>(out);
}

int run_launch(const launch_options& o) {
  task::scenario_spec team;
  try {
    team = load_team(o);
  } catch (const std::exception& e) {
    print_errors(e);
    return bad_input;
  }
  auto robots = sim::team_of(team, o.robots);
  auto tree = task::task_tree::build(team.task);
  // TLS unless --insecure: the certificates beside the team file, made when missing; a
  // directory given with --certs is used as it is.
  std::vector<std::string> transport{"--insecure"};
  if (!o.insecure) {
    std::string certs = certs_dir(o);
    if (o.certs.empty()) {
      if (!make_certs(certs, team, robots, false, o.quiet)) return bad_input;
    } else {
      std::vector<net::cert_identity> all{net::cert_identity::world(team.team)};
      for (const auto& r : robots) all.push_back(net::cert_identity::robot(team.team, r.id));
      for (const auto& who : all) {
        auto why = net::check_cert_files(net::ca_cert_path(certs), net::files_for(certs, who), who);
        if (why.empty()) continue;
        std::cerr << missing_certs_message("launch: " + who.describe(), certs, why, o.team_file);
        return bad_input;
      }
    }
    transport = {"--certs", certs};
  }
  auto dir = std::filesystem::temp_directory_path() / ("teamtree-launch-" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  std::string exe = self_exe();
  std::vector<std::string> common{"--team", o.team_file, "--loss-timeout", std::to_string(o.loss_timeout),
                                  "--scheduler", o.scheduler};
  if (o.speed > 0) common.insert(common.end(), {"--speed", std::to_string(o.speed)});
  if (o.robots > 0) common.insert(common.end(), {"--robots", std::to_string(o.robots)});
  common.insert(common.end(), transport.begin(), transport.end());
  // Every robot starts now: each waits for all the others (it starts as soon as they are
  // linked), longer for a big team, whose TLS links take seconds to make on two cores.
  double join = o.join_timeout >= 0 ? o.join_timeout : std::max(3.0, 0.4 * static_cast<double>(robots.size()));
  install_stop_handlers();
  auto start_wall = std::chrono::steady_clock::now();
  std::vector<child> cs;
  try {
    std::vector<std::string> w{exe, "world"};
    w.insert(w.end(), common.begin(), common.end());
    if (!o.trace.empty()) w.insert(w.end(), {"--trace", (dir / "world.trace.jsonl").string()});
    cs.push_back(start("world", w));
    for (const auto& r : robots) {
      std::vector<std::string> a{exe, "robot", "--id", r.id, "--json", (dir / (r.id + ".json")).string(),
                                 "--join-timeout", std::to_string(join)};
      if (!o.trace.empty()) a.insert(a.end(), {"--trace", (dir / (r.id + ".trace.jsonl")).string()});
      a.insert(a.end(), common.begin(), common.end());
      cs.push_back(start(r.id, a));
    }
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    stop_all(cs, o.quiet);
    return run_failed;
  }
  int rc = ok;
  auto deadline = start_wall + std::chrono::duration<double>(o.timeout);
  for (;;) {
    std::vector<pollfd> fds;
    for (auto& c : cs) fds.push_back(pollfd{c.out, POLLIN, 0});
    poll(fds.data(), fds.size(), 50);
    for (auto& c : cs) pump(c, o.quiet);
    reap(cs);
    bool robots_done = true;
    for (size_t i = 1; i < cs.size(); ++i) robots_done = robots_done && cs[i].exited;
    if (robots_done) break;
    if (stop_signal.load() != 0) {
      std::cerr << "launch: stopping the team (signal " << stop_signal.load() << ")\n";
      rc = 130;
      break;
    }
    if (std::chrono::steady_clock::now() > deadline) {
      std::cerr << "launch: the team did not finish within " << o.timeout << " s: stopping it\n";
      rc = run_failed;
      break;
    }
    if (cs[0].exited) {
      std::cerr << "launch: the world process ended (status " << cs[0].status << "): stopping the team\n";
      rc = run_failed;
      break;
    }
  }
  stop_all(cs, o.quiet);
  for (auto& c : cs) close(c.out);
  std::vector<nlohmann::json> reports;
  for (const auto& r : robots) {
    std::ifstream f(dir / (r.id + ".json"));
    if (!f) continue;
    try {
      reports.push_back(nlohmann::json::parse(f));
    } catch (const std::exception&) {
    }
  }
  if (!o.trace.empty() && !write_merged_trace(o.trace, dir, robots, tree)) {
    std::cerr << "error: cannot write " << o.trace << "\n";
    rc = rc == ok ? run_failed : rc;
  }
  std::filesystem::remove_all(dir);
  double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_wall).count();
  auto t = merge(reports, robots, tree, wall);
  if (!o.quiet) {
    std::cout << "team '" << team.team << "': outcome " << t["outcome"].get<std::string>();
    if (!t["reason"].get<std::string>().empty()) std::cout << " (" << t["reason"].get<std::string>() << ")";
    std::cout << ", makespan " << t["makespan"].get<double>() << " s, duplicates " << t["duplicates"].get<int>()
              << ", conflicts " << t["conflicts"].get<int>() << ", messages " << t["messages"]["local"].get<std::uint64_t>()
              << " local / " << t["messages"]["remote"].get<std::uint64_t>() << " between robots\n";
    for (auto& [id, r] : t["robots"].items()) {
      std::cout << "  " << id << ":";
      for (const auto& b : r["behaviors"]) std::cout << " " << b.get<std::string>();
      std::cout << "\n";
    }
    for (const auto& l : t["lost"]) std::cout << "  lost " << l["robot"].get<std::string>() << " at " << l["t"].get<double>() << " s\n";
  }
  if (!o.json.empty()) std::ofstream(o.json) << t.dump(2) << "\n";
  if (rc != ok) return rc;
  return run_exit_code(t["outcome"] == "done", t["duplicates"].get<int>());
}

}  // namespace

command add_launch_command(CLI::App& app) {
  auto o = std::make_shared<launch_options>();
  CLI::App* sub = app.add_subcommand("launch", "Start the world and every robot of a team as processes on this machine");
  sub->add_option("team", o->team_file, "Team file: a scenario with robots' ports and the world's port")->required();
  sub->add_option("--robots,-n", o->robots, "N identical robots r01… instead of the file's team")->check(CLI::Range(1, 1000));
  sub->add_option("--speed", o->speed, "World seconds per wall second (default: the file's clock speed)")
      ->check(CLI::PositiveNumber);
  sub->add_option("--loss-timeout", o->loss_timeout, "Seconds without heartbeats before a robot counts as lost")
      ->check(CLI::PositiveNumber);
  sub->add_option("--json", o->json, "Write the team report as JSON to this file");
  sub->add_option("--trace", o->trace, "Write the team's merged trace (every process's events) as JSON lines");
  sub->add_option("--scheduler", o->scheduler, "CAF scheduler policy of the processes: sharing (default) or stealing")
      ->check(CLI::IsMember({"sharing", "stealing"}));
  sub->add_option("--timeout", o->timeout, "Stop the team after this many wall seconds (default 600)")
      ->check(CLI::PositiveNumber);
  sub->add_option("--join-timeout", o->join_timeout,
                  "Seconds each robot waits for all its teammates before it starts (default 3, or 0.4 a robot)")
      ->check(CLI::NonNegativeNumber);
  add_transport_options(sub, *o);
  sub->add_flag("--quiet,-q", o->quiet, "Print only the launcher's own errors");
  return [o] { return run_launch(*o); };
}

}  // namespace teamtree::cli
