#include "live_output.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <thread>

#include "commands.hpp"
#include "teamtree/actors/deadlines.hpp"

namespace teamtree::cli {

std::atomic<int> stop_signal{0};

namespace {
// The handler also writes a byte to this pipe: a thread can wait for a stop signal on it,
// whichever thread the signal interrupted.
int stop_pipe[2] = {-1, -1};

void on_stop(int sig) {
  stop_signal.store(sig);
  char b = 1;
  if (stop_pipe[1] >= 0) (void)!write(stop_pipe[1], &b, 1);
}

bool followed(const std::string& e) {
  return e == "start" || e == "end" || e == "fail" || e == "failed" || e == "abort" || e == "suspend" ||
         e == "resume" || e == "achieved" || e == "lost" || e == "released" || e == "joined";
}
}  // namespace

void install_stop_handlers() {
  // Close-on-exec: launch's children must not inherit it.
  if (stop_pipe[0] < 0 && pipe2(stop_pipe, O_CLOEXEC) != 0) stop_pipe[0] = stop_pipe[1] = -1;
  struct sigaction sa {};
  sa.sa_handler = on_stop;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

int wait_for_stop_signal() {
  bool pipe_ok = stop_pipe[0] >= 0;
  while (stop_signal.load() == 0) {
    char b;
    if (pipe_ok && read(stop_pipe[0], &b, 1) > 0) continue;
    if (pipe_ok && errno == EINTR) continue;  // a signal in this thread: the flag says which
    // No pipe (it could not be made) or it failed: look at the flag every watchdog period.
    pipe_ok = false;
    std::this_thread::sleep_for(actors::watchdog_period);
  }
  return stop_signal.load();
}

std::string live_line(const actors::trace_event& e, const std::string& robot, const task::task_tree& tree,
                      bool verbose) {
  bool world = e.robot < 0;
  if (world ? !verbose : !followed(e.event)) return {};
  std::ostringstream line;
  line << "[" << std::fixed << std::setprecision(2) << std::setw(8) << e.t << "] " << robot << " ";
  if (world)
    line << "world " << e.detail;
  else if (e.node < 0)
    line << e.event << " robot " << e.detail;
  else
    line << e.event << " " << tree.at(e.node).label() << " (" << tree.at(e.node).id << ")";
  if (!world && e.node >= 0 && !e.detail.empty()) line << ": " << e.detail;
  return line.str();
}

int run_exit_code(bool done, int duplicates) {
  if (duplicates > 0) {
    std::cout << std::flush;
    std::cerr << "BUG: done, but " << duplicates << " exclusive behavior completion(s) were duplicated "
              << "(exit 3): please report this run with its trace\n";
    return duplicate_work;
  }
  return done ? ok : run_failed;
}

}  // namespace teamtree::cli
