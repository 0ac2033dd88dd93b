#pragma once
// The processes of a team on this machine, as `launch` and `chaos` start them: the options
// they share, the certificates and the arguments every process gets, child processes whose
// output is read line by line (each dies with the launcher: PR_SET_PDEATHSIG), and stopping
// them all (SIGTERM, then SIGKILL after a grace period).

#include <sys/types.h>

#include <chrono>
#include <deque>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "net_setup.hpp"

namespace CLI {
class App;
}

namespace teamtree::cli {

/// What `launch` and `chaos` take alike.
struct launch_options : team_options {
  std::string json;
  std::string trace;
  double join_timeout = -1;  // < 0: 3 s, or 0.4 s a robot for a big team (TLS links take a while)
  double timeout = 600;
  std::string wrap;  // a command prefix for every process ({id}: the robot's id or "world")
  bool quiet = false;
  std::string serve;  // launch: the team's live view there
  double linger = 0;
};

/// --robots, --speed, --loss-timeout, --scheduler, --timeout, --join-timeout, --wrap, --certs,
/// --insecure.
void add_launch_options(CLI::App* sub, launch_options& o);

/// One child process: its stdout and stderr go to one pipe, read without blocking.
struct child {
  std::string name;   // its tag: "world", a robot id, or "r3#2" for a robot's second process
  std::string robot;  // the robot id ("" for the world)
  pid_t pid = -1;
  int out = -1;  // read end of its stdout+stderr
  std::string partial;
  bool exited = false;
  int status = 0;  // as waitpid gives it
  std::chrono::steady_clock::time_point started{};
  std::vector<std::string> ended;      // node ids of its "end" lines: its completions, as printed
  std::string report_path;             // its --json ("" for the world)
  std::deque<std::string> last_lines;  // what it printed last (told if it dies, also with -q)
  static constexpr size_t kept_lines = 5;
};

/// How a child's waitpid status says it ended, when that is not a run's own outcome (0 done,
/// 1 failed or stalled, 3 duplicates): "was killed by signal 11 (Segmentation fault)", "exited
/// with status 2 (bad input)"; "" otherwise.
std::string abnormal_exit(int status);

/// Called with each complete line a child printed.
using line_sink = std::function<void(const child&, const std::string&)>;

/// Where and how the team's processes are started.
struct team_setup {
  std::string exe;                  // this teamtree binary
  std::vector<std::string> common;  // --team, --loss-timeout, --scheduler, transport, ...
  std::vector<std::string> wrap;    // the command prefix, {id} not yet replaced
  double join = 3;                  // each robot's --join-timeout
  std::filesystem::path dir;        // reports and traces of this run
  bool trace = false;
  std::vector<std::string> robot_extra;  // robots only (launch --serve: --view-lines)
};

/// The certificates (made beside the team file when missing; checked when given with --certs)
/// and the arguments of every process. False when they cannot be had (said on stderr: exit 2).
bool prepare_team(const launch_options& o, const task::scenario_spec& team,
                  const std::vector<task::robot_spec>& robots, const std::filesystem::path& dir,
                  team_setup& out);

/// The world's process; its trace (with --trace) goes to dir/world.trace.jsonl.
child start_world(const team_setup& s);
/// A robot's process, tagged `tag` (its report goes to dir/<tag>.json, its trace beside it).
child start_robot(const team_setup& s, const std::string& id, const std::string& tag);

/// Reads what the child wrote so far; each complete line goes to `sink` (and its "end" lines
/// are kept in `ended`).
void pump(child& c, const line_sink& sink);
/// Reaps the children that have exited.
void reap(std::deque<child>& cs);
/// SIGTERM (and SIGCONT, for a stopped one) to every child still there, then SIGKILL to whoever
/// is left after `grace`; every child reaped and its output read.
void stop_all(std::deque<child>& cs, const line_sink& sink,
              std::chrono::milliseconds grace = std::chrono::seconds(3));

/// Why a supervised team ended.
enum class team_end { robots_done, signal, timeout, world_ended };

/// Pumps and reaps the children (the first is the world) until every robot has exited, a stop
/// signal comes, `deadline` passes or the world ends; `tick` runs every round (50 ms at most
/// apart, and at the time `due` names: a fault lands when it is due, not at the next line).
team_end supervise(std::deque<child>& cs, std::chrono::steady_clock::time_point deadline,
                   const line_sink& sink, const std::function<void()>& tick = {},
                   const std::function<std::chrono::steady_clock::time_point()>& due = {});

/// Live processes (not this one) whose command line contains `needle`, or whose parent is this
/// process and that are not reaped: what a run leaves behind.
std::vector<pid_t> leftover_processes(const std::string& needle);

}  // namespace teamtree::cli
