#pragma once
// What tests/run/command*.test.cpp's cases share: finding a test's programs among this
// process's children, scenario text, a probe behavior that logs what it sees, `teamtree` as a
// child process.

#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <map>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "../net/net_support.hpp"
#include "../net/process_helper.hpp"
#include "bounded_run.hpp"
#include "teamtree/task/diagnostic.hpp"

namespace teamtree::testing::command {

using namespace teamtree::testing::run;
using teamtree::testing::process;
using teamtree::testing::processes_mentioning;
using teamtree::testing::seconds_d;
using teamtree::testing::temp_dir;
using teamtree::testing::wait_until;
namespace fs = std::filesystem;
using steady = std::chrono::steady_clock;

// ---------------------------------------------------------------------------------------------
// Helpers

inline std::string replace_all(std::string s, const std::string& from, const std::string& to) {
  for (size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
    s.replace(at, from.size(), to);
  return s;
}

/// Pids of this process's children, with their state letter (Z: a zombie).
inline std::map<pid_t, char> my_children() {
  std::map<pid_t, char> out;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator("/proc", ec)) {
    const std::string name = e.path().filename().string();
    if (name.empty() || name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::string stat = teamtree::testing::slurp(e.path() / "stat");
    auto close = stat.rfind(')');
    if (close == std::string::npos || close + 4 > stat.size()) continue;
    std::istringstream rest(stat.substr(close + 2));
    char state = '?';
    long ppid = -1;
    rest >> state >> ppid;
    if (ppid == ::getpid()) out[static_cast<pid_t>(std::stol(name))] = state;
  }
  return out;
}

inline std::string describe_pids(const std::vector<pid_t>& pids) {
  std::string s;
  for (auto p : pids) {
    std::string cmd = teamtree::testing::slurp("/proc/" + std::to_string(p) + "/cmdline");
    for (auto& c : cmd)
      if (c == '\0') c = ' ';
    s += std::to_string(p) + " [" + cmd + "]\n";
  }
  return s;
}

/// One test's world: a temporary directory, the sleep symlink whose name marks long-running
/// children, scripts and scenarios written there (@DIR@ and @SLEEP@ replaced), and the
/// children of this process when it was made (to tell ones the run leaked).
class cmd_env {
 public:
  cmd_env() : d_(dir_.path().string()), sleeper_(d_ + "/mark-sleep"), children_before_(my_children()) {
    REQUIRE(::symlink("/bin/sleep", sleeper_.c_str()) == 0);
  }

  const std::string& d() const { return d_; }
  const std::string& sleeper() const { return sleeper_; }
  const temp_dir& dir() const { return dir_; }
  std::string path(const std::string& name) const { return d_ + "/" + name; }

  std::string subst(const std::string& text) const {
    return replace_all(replace_all(text, "@DIR@", d_), "@SLEEP@", sleeper_);
  }
  /// Writes an sh script; returns its path.
  std::string script(const std::string& name, const std::string& body) const {
    auto p = dir_.write(name, "#!/bin/sh\n" + subst(body));
    ::chmod(p.c_str(), 0755);
    return p;
  }
  std::string write(const std::string& name, const std::string& text) const {
    return dir_.write(name, subst(text));
  }
  tt::scenario_spec scenario(const std::string& yaml, const std::string& name = "scenario.yaml") const {
    return tt::load_scenario_file(write(name, yaml));
  }
  bool exists(const std::string& name) const { return fs::exists(path(name)); }
  std::string read(const std::string& name) const { return teamtree::testing::slurp(path(name)); }

  /// Processes whose command line mentions the directory (scripts, marked sleeps, and a
  /// `teamtree` run of a scenario there).
  std::vector<pid_t> left() const { return processes_mentioning(d_); }
  /// Children of this process (alive or zombies) that were not there when the env was made.
  std::vector<pid_t> new_children() const {
    std::vector<pid_t> out;
    for (const auto& [pid, state] : my_children())
      if (!children_before_.count(pid)) out.push_back(pid);
    return out;
  }

  /// Within `timeout`: no process mentions the directory and this process has no new child
  /// (no supervisor left, no zombie of ours).
  void check_clean(double timeout = 10) const {
    std::vector<pid_t> l, c;
    bool ok = wait_until(
        [&] {
          l = left();
          c = new_children();
          return l.empty() && c.empty();
        },
        seconds_d(timeout));
    INFO("processes that mention " << d_ << ":\n" << describe_pids(l));
    std::string kids;
    auto now = my_children();
    for (auto p : c)
      kids += std::to_string(p) + " state " + (now.count(p) ? std::string(1, now[p]) : "?") + "\n";
    INFO("new children of the test process:\n" << kids);
    CHECK(ok);
  }

 private:
  temp_dir dir_;
  std::string d_;
  std::string sleeper_;
  std::map<pid_t, char> children_before_;
};

inline std::string clock_yaml(const std::string& clock, double stall_timeout = 5) {
  return clock == "real"
             ? "clock: {kind: real, speed: 10}\nstall_timeout: " + std::to_string(stall_timeout) + "\n"
             : "clock: {kind: virtual}\n";
}

inline std::string robots_yaml(int n) {
  std::string s = "robots: [";
  for (int i = 1; i <= n; ++i) s += (i > 1 ? ", " : "") + std::string("{id: r") + std::to_string(i) + "}";
  return s + "]\n";
}

/// A scenario: its name, the task's tree and behaviors (a YAML block, indented 4), the robots,
/// the world's predicates, the clock, more top-level YAML.
inline std::string scenario_text(const std::string& name, const std::string& tree,
                                 const std::string& behaviors, int robots, const std::string& clock,
                                 const std::string& predicates = "{}", const std::string& extra = "",
                                 double stall_timeout = 5) {
  return "scenario: " + name + "\ntask:\n  task: " + name + "\n  tree: " + tree + "\n  behaviors:\n" +
         behaviors + robots_yaml(robots) + "world: {predicates: " + predicates + "}\n" +
         clock_yaml(clock, stall_timeout) + extra;
}

/// What probe behaviors saw: by the probe's node label, the world value named by its param `of`.
struct probe_log {
  std::mutex m;
  std::map<std::string, std::optional<tt::value>> seen;
};

/// kind: probe — records ctx.world_value(param "of") and succeeds.
class probe : public tb::behavior {
 public:
  explicit probe(std::shared_ptr<probe_log> log) : log_(std::move(log)) {}
  void start(tb::behavior_context& ctx) override {
    auto of = ctx.param<std::string>("of");
    auto v = ctx.world_value(of);
    {
      std::lock_guard<std::mutex> lock(log_->m);
      log_->seen[of] = v;
    }
    ctx.succeed();
  }

 private:
  std::shared_ptr<probe_log> log_;
};

inline tb::registry registry_with_probe(const std::shared_ptr<probe_log>& log) {
  auto reg = tb::registry::with_builtins();
  reg.add("probe", [log](const tt::behavior_spec&) { return std::make_unique<probe>(log); });
  return reg;
}

constexpr double run_deadline = 30;

inline double since(steady::time_point t0) {
  return std::chrono::duration<double>(steady::now() - t0).count();
}

/// The detail of the trace's fail events of behavior `name`, joined.
inline std::string fail_details(const run_result& r, const std::string& name) {
  std::string s;
  for (const auto& e : r.report.trace)
    if (e.node >= 0 && r.tree.at(e.node).label() == name &&
        (e.event == "fail" || e.event == "failed" || e.event == "FAILED"))
      s += e.event + ": " + e.detail + "\n";
  return s;
}

/// `teamtree ARGS` as a child process with a deadline; stdout/stderr in the env's directory.
struct cli_run {
  std::optional<int> code;
  std::string out, err;
};
inline cli_run teamtree_cli(const cmd_env& env, const std::vector<std::string>& args, double deadline,
                            const std::string& tag = "cli") {
  std::vector<std::string> argv{TEAMTREE_BINARY};
  argv.insert(argv.end(), args.begin(), args.end());
  process p(argv, env.path(tag + ".out"), env.path(tag + ".err"));
  cli_run r;
  r.code = p.wait(seconds_d(deadline));
  r.out = p.out();
  r.err = p.err();
  return r;
}

}  // namespace teamtree::testing::command
