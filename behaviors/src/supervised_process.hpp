#pragma once
// A program run under a supervisor that dies with us (kind: command). The robot forks a small
// supervisor (no exec: it only makes async-signal-safe calls), which forks the program into a
// process group of its own. The supervisor gets SIGTERM when the thread that forked it ends —
// the robot process killed, even with SIGKILL (PR_SET_PDEATHSIG) — or when we stop it; then it
// sends SIGTERM to the program's group, SIGKILL after the grace period, reaps the program,
// kills what is left of its group and exits with the program's status. No zombie, no orphan.

#include <sys/types.h>

#include <chrono>
#include <optional>
#include <string>
#include <vector>

namespace teamtree::behaviors::detail {

struct supervised_process {
  pid_t supervisor = -1;
  int in = -1;   // the program's stdin (ours to write, then close)
  int out = -1;  // its stdout
  int err = -1;  // its stderr
};

/// Starts `argv` (argv[0] looked up in PATH unless it holds a '/'); nothing, with `error`
/// set, when it cannot. The caller reads the pipes, then reaps with wait_supervised.
std::optional<supervised_process> start_supervised(const std::vector<std::string>& argv,
                                                   std::chrono::milliseconds grace, std::string& error);

/// Asks the supervisor to stop the program (SIGTERM now, SIGKILL after the grace period).
void stop_supervised(const supervised_process& p);

/// Reaps the supervisor and tells how the program ended: "" for exit 0, else "exit N" or
/// "killed by signal N". Blocking, or (`block` false) nothing while it still runs.
std::optional<std::string> reap_supervised(supervised_process& p, bool block);

}  // namespace teamtree::behaviors::detail
