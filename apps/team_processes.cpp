#include "team_processes.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstring>
#include <fstream>
#include <iostream>
#include <regex>
#include <sstream>

#include "commands.hpp"
#include "live_output.hpp"
#include "teamtree/actors/deadlines.hpp"
#include "teamtree/net/certs.hpp"

namespace teamtree::cli {

namespace {

std::string self_exe() {
  std::error_code ec;
  auto p = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::string("teamtree") : p.string();
}

std::vector<std::string> words(const std::string& s) {
  std::istringstream in(s);
  std::vector<std::string> out;
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

std::string with_id(std::string word, const std::string& id) {
  for (size_t at; (at = word.find("{id}")) != std::string::npos;) word.replace(at, 4, id);
  return word;
}

// Forks and execs `args` (looked up in PATH when `search`); its stdout and stderr go to a pipe.
child start_child(const std::string& name, const std::string& robot, std::vector<std::string> args,
                  bool search) {
  int fds[2];
  if (pipe2(fds, O_CLOEXEC) != 0) throw std::runtime_error("pipe failed");  // dup2 clears it for 1 and 2
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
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
    if (search)
      execvp(argv[0], argv.data());
    else
      execv(argv[0], argv.data());
    _exit(127);
  }
  close(fds[1]);
  fcntl(fds[0], F_SETFL, O_NONBLOCK);
  child c;
  c.name = name;
  c.robot = robot;
  c.pid = pid;
  c.out = fds[0];
  c.started = std::chrono::steady_clock::now();
  return c;
}

child start_process(const team_setup& s, const std::string& name, const std::string& robot,
                    std::vector<std::string> args) {
  if (s.wrap.empty()) return start_child(name, robot, std::move(args), false);
  std::vector<std::string> all;
  for (const auto& w : s.wrap) all.push_back(with_id(w, robot.empty() ? "world" : robot));
  all.insert(all.end(), args.begin(), args.end());
  return start_child(name, robot, std::move(all), true);
}

}  // namespace

void add_launch_options(CLI::App* sub, launch_options& o) {
  sub->add_option("--robots,-n", o.robots, "N identical robots r01… instead of the file's team")
      ->check(CLI::Range(1, 1000));
  sub->add_option("--speed", o.speed, "World seconds per wall second (default: the file's clock speed)")
      ->check(CLI::PositiveNumber);
  sub->add_option("--loss-timeout", o.loss_timeout,
                  "Seconds without heartbeats before a robot counts as lost")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  sub->add_option("--scheduler", o.scheduler,
                  "CAF scheduler policy of the processes: sharing (default) or stealing")
      ->check(CLI::IsMember({"sharing", "stealing"}));
  sub->add_option("--timeout", o.timeout, "Stop the team after this many wall seconds")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  sub->add_option(
         "--join-timeout", o.join_timeout,
         "Seconds each robot waits for all its teammates before it starts (default 3, or 0.4 a robot)")
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--wrap", o.wrap,
                  "Start each process under this command prefix, {id} being the robot's id or 'world' "
                  "(e.g. 'ip netns exec tt-{id}')");
  add_transport_options(sub, o);
}

bool prepare_team(const launch_options& o, const task::scenario_spec& team,
                  const std::vector<task::robot_spec>& robots, const std::filesystem::path& dir,
                  team_setup& out) {
  // TLS unless --insecure: the certificates beside the team file, made when missing; a
  // directory given with --certs is used as it is.
  std::vector<std::string> transport{"--insecure"};
  if (!o.insecure) {
    std::string certs = certs_dir(o);
    if (o.certs.empty()) {
      if (!make_certs(certs, team, robots, false, o.quiet)) return false;
    } else {
      std::vector<net::cert_identity> all{net::cert_identity::world(team.team)};
      for (const auto& r : robots) all.push_back(net::cert_identity::robot(team.team, r.id));
      for (const auto& who : all) {
        auto why = net::check_cert_files(net::ca_cert_path(certs), net::files_for(certs, who), who);
        if (why.empty()) continue;
        std::cerr << missing_certs_message("launch: " + who.describe(), certs, why, o.team_file);
        return false;
      }
    }
    transport = {"--certs", certs};
  }
  out.exe = self_exe();
  out.dir = dir;
  out.trace = !o.trace.empty();
  out.wrap = words(o.wrap);
  out.common = {"--team",      o.team_file, "--loss-timeout", std::to_string(o.loss_timeout),
                "--scheduler", o.scheduler};
  if (o.speed > 0) out.common.insert(out.common.end(), {"--speed", std::to_string(o.speed)});
  if (o.robots > 0) out.common.insert(out.common.end(), {"--robots", std::to_string(o.robots)});
  out.common.insert(out.common.end(), transport.begin(), transport.end());
  // Every robot starts at once: each waits for all the others (it starts as soon as they are
  // linked), longer for a big team, whose TLS links take seconds to make on two cores.
  out.join = o.join_timeout >= 0 ? o.join_timeout : std::max(3.0, 0.4 * static_cast<double>(robots.size()));
  return true;
}

child start_world(const team_setup& s) {
  std::vector<std::string> w{s.exe, "world"};
  w.insert(w.end(), s.common.begin(), s.common.end());
  if (s.trace) w.insert(w.end(), {"--trace", (s.dir / "world.trace.jsonl").string()});
  return start_process(s, "world", "", w);
}

child start_robot(const team_setup& s, const std::string& id, const std::string& tag) {
  std::string json = (s.dir / (tag + ".json")).string();
  std::vector<std::string> a{s.exe,    "robot", "--id",           id,
                             "--json", json,    "--join-timeout", std::to_string(s.join)};
  if (s.trace) a.insert(a.end(), {"--trace", (s.dir / (tag + ".trace.jsonl")).string()});
  a.insert(a.end(), s.common.begin(), s.common.end());
  a.insert(a.end(), s.robot_extra.begin(), s.robot_extra.end());
  child c = start_process(s, tag, id, a);
  c.report_path = json;
  return c;
}

void pump(child& c, const line_sink& sink) {
  if (c.out < 0) return;
  char buf[4096];
  for (;;) {
    ssize_t n = read(c.out, buf, sizeof buf);
    if (n > 0) {
      c.partial.append(buf, static_cast<size_t>(n));
      continue;
    }
    if (n == 0) {  // it closed its output (it exited): a closed pipe would wake every poll
      close(c.out);
      c.out = -1;
    }
    break;
  }
  // "[    4.00] r1 end cup (0.0.0)": a completion, printed before its DONE leaves the process.
  static const std::regex end_re(R"(^\[\s*[0-9.]+\] (\S+) end .* \(([0-9.]+)\)$)");
  size_t nl;
  while ((nl = c.partial.find('\n')) != std::string::npos) {
    std::string line = c.partial.substr(0, nl);
    c.partial.erase(0, nl + 1);
    std::smatch m;
    if (!c.robot.empty() && std::regex_match(line, m, end_re) && m[1] == c.robot) c.ended.push_back(m[2]);
    c.last_lines.push_back(line);
    if (c.last_lines.size() > child::kept_lines) c.last_lines.pop_front();
    if (sink) sink(c, line);
  }
}

std::string abnormal_exit(int status) {
  if (WIFSIGNALED(status))
    return "was killed by signal " + std::to_string(WTERMSIG(status)) + " (" + strsignal(WTERMSIG(status)) +
           ")";
  if (!WIFEXITED(status)) return "";
  int code = WEXITSTATUS(status);
  if (code == ok || code == run_failed || code == duplicate_work) return "";
  return "exited with status " + std::to_string(code) + (code == bad_input ? " (bad input)" : "");
}

void reap(std::deque<child>& cs) {
  for (auto& c : cs)
    if (!c.exited && waitpid(c.pid, &c.status, WNOHANG) == c.pid) c.exited = true;
}

void stop_all(std::deque<child>& cs, const line_sink& sink, std::chrono::milliseconds grace) {
  for (auto& c : cs)
    if (!c.exited) {
      kill(c.pid, SIGTERM);
      kill(c.pid, SIGCONT);  // a stopped child handles its SIGTERM only once it runs
    }
  auto deadline = std::chrono::steady_clock::now() + grace;
  for (;;) {
    reap(cs);
    for (auto& c : cs) pump(c, sink);
    bool all = true;
    for (auto& c : cs) all = all && c.exited;
    if (all || std::chrono::steady_clock::now() >= deadline) break;
    poll(nullptr, 0, 20);
  }
  for (auto& c : cs)
    if (!c.exited) {
      kill(c.pid, SIGKILL);
      waitpid(c.pid, &c.status, 0);
      c.exited = true;
    }
  for (auto& c : cs) {
    pump(c, sink);  // what it wrote before it died
    if (c.out >= 0) close(c.out);
    c.out = -1;
  }
}

team_end supervise(std::deque<child>& cs, std::chrono::steady_clock::time_point deadline,
                   const line_sink& sink, const std::function<void()>& tick,
                   const std::function<std::chrono::steady_clock::time_point()>& due) {
  for (;;) {
    std::vector<pollfd> fds;
    std::vector<child*> of;  // whose fds[i] is
    for (auto& c : cs)
      if (c.out >= 0) {
        fds.push_back(pollfd{c.out, POLLIN, 0});
        of.push_back(&c);
      }
    auto wait = std::chrono::nanoseconds(actors::supervise_period);
    if (due)
      wait = std::clamp<std::chrono::nanoseconds>(due() - std::chrono::steady_clock::now(),
                                                  std::chrono::nanoseconds(0), wait);
    timespec ts{0, static_cast<long>(wait.count())};
    // Only the children that wrote: a team of 64 wakes this loop hundreds of times a second.
    if (ppoll(fds.data(), fds.size(), &ts, nullptr) > 0)
      for (size_t i = 0; i < fds.size(); ++i)
        if (fds[i].revents != 0) pump(*of[i], sink);
    reap(cs);
    if (tick) tick();
    bool robots_done = true;
    for (size_t i = 1; i < cs.size(); ++i) robots_done = robots_done && cs[i].exited;
    if (robots_done) return team_end::robots_done;
    if (stop_signal.load() != 0) return team_end::signal;
    if (std::chrono::steady_clock::now() > deadline) return team_end::timeout;
    if (cs[0].exited) return team_end::world_ended;
  }
}

std::vector<pid_t> leftover_processes(const std::string& needle) {
  std::vector<pid_t> found;
  std::error_code ec;
  const pid_t me = getpid();
  for (const auto& e : std::filesystem::directory_iterator("/proc", ec)) {
    const std::string name = e.path().filename().string();
    if (name.empty() || name.find_first_not_of("0123456789") != std::string::npos) continue;
    pid_t pid = static_cast<pid_t>(std::stol(name));
    if (pid == me) continue;
    std::ifstream cf(e.path() / "cmdline", std::ios::binary);
    std::string cmd((std::istreambuf_iterator<char>(cf)), std::istreambuf_iterator<char>());
    for (auto& ch : cmd)
      if (ch == '\0') ch = ' ';
    bool mine = false;
    std::ifstream sf(e.path() / "status");
    for (std::string l; std::getline(sf, l);)
      if (l.rfind("PPid:", 0) == 0) mine = std::stol(l.substr(5)) == me;
    if ((!needle.empty() && cmd.find(needle) != std::string::npos) || mine) found.push_back(pid);
  }
  return found;
}

}  // namespace teamtree::cli
