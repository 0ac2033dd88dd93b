#include "supervised_process.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>

namespace teamtree::behaviors::detail {

namespace {

std::string find_program(const std::string& name) {
  if (name.find('/') != std::string::npos) return access(name.c_str(), X_OK) == 0 ? name : "";
  const char* path = std::getenv("PATH");
  std::string dirs = path ? path : "/usr/local/bin:/usr/bin:/bin";
  size_t start = 0;
  while (start <= dirs.size()) {
    size_t end = dirs.find(':', start);
    if (end == std::string::npos) end = dirs.size();
    std::string dir = dirs.substr(start, end - start);
    std::string full = (dir.empty() ? "." : dir) + "/" + name;
    if (access(full.c_str(), X_OK) == 0) return full;
    start = end + 1;
  }
  return "";
}

double mono_now() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<double>(ts.tv_sec) + static_cast<double>(ts.tv_nsec) * 1e-9;
}

void close_from(int first) {
  if (syscall(SYS_close_range, first, ~0U, 0) == 0) return;
  for (int fd = first; fd < 4096; ++fd) close(fd);
}

// The supervisor's life, after fork: async-signal-safe calls only (the robot has threads).
[[noreturn]] void supervise(pid_t robot, const char* path, char* const* argv, int in, int out, int err,
                            double grace_s) {
  // (Nothing here may allocate or take a lock: another thread of the robot may hold it.)
  prctl(PR_SET_PDEATHSIG, SIGTERM);
  if (getppid() != robot) _exit(128 + SIGTERM);  // the robot died before the line above
  signal(SIGINT, SIG_IGN);                       // a ^C reaches the robot, which then stops us
  // Its own stdio become the program's pipes; every other descriptor of the robot goes (it
  // does not exec, so close-on-exec would not close them: our ends of the pipes among them).
  dup2(in, 0);
  dup2(out, 1);
  dup2(err, 2);
  for (int fd = 0; fd < 3; ++fd) fcntl(fd, F_SETFD, 0);
  close_from(3);
  pid_t prog = fork();
  if (prog < 0) _exit(126);
  if (prog == 0) {
    setpgid(0, 0);
    prctl(PR_SET_PDEATHSIG, SIGKILL);  // the supervisor killed outright: the program too
    sigset_t none;
    sigemptyset(&none);
    sigprocmask(SIG_SETMASK, &none, nullptr);
    signal(SIGPIPE, SIG_DFL);
    signal(SIGINT, SIG_DFL);
    execv(path, argv);
    const char msg[] = "cannot run the program\n";
    (void)!write(2, msg, sizeof msg - 1);
    _exit(127);
  }
  setpgid(prog, prog);  // either side may come first
  close(0);
  close(1);
  close(2);
  sigset_t wanted;
  sigemptyset(&wanted);
  sigaddset(&wanted, SIGTERM);
  sigaddset(&wanted, SIGCHLD);
  bool stopping = false, killed = false;
  double kill_at = 0;
  for (;;) {
    int status = 0;
    if (waitpid(prog, &status, WNOHANG) == prog) {
      kill(-prog, SIGKILL);  // what the program left behind in its group
      if (WIFEXITED(status)) _exit(WEXITSTATUS(status));
      _exit(128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0));
    }
    if (stopping && !killed && mono_now() >= kill_at) {
      kill(-prog, SIGKILL);
      killed = true;
    }
    timespec tick{0, 50 * 1000 * 1000};
    siginfo_t info;
    int sig = sigtimedwait(&wanted, &info, &tick);
    if ((sig == SIGTERM || getppid() != robot) && !stopping) {
      stopping = true;
      kill(-prog, SIGTERM);
      kill_at = mono_now() + grace_s;
    }
  }
}

}  // namespace

std::optional<supervised_process> start_supervised(const std::vector<std::string>& argv,
                                                   std::chrono::milliseconds grace, std::string& error) {
  if (argv.empty() || argv[0].empty()) {
    error = "no program to run";
    return std::nullopt;
  }
  const std::string path = find_program(argv[0]);
  if (path.empty()) {
    error = "program '" + argv[0] + "' not found" +
            (argv[0].find('/') == std::string::npos ? " in PATH" : "") + " or not executable";
    return std::nullopt;
  }
  // Everything the children need is made before fork: they may not allocate.
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  int in[2], out[2], err[2];
  if (pipe2(in, O_CLOEXEC) != 0) {
    error = std::string("pipe: ") + std::strerror(errno);
    return std::nullopt;
  }
  if (pipe2(out, O_CLOEXEC) != 0 || pipe2(err, O_CLOEXEC) != 0) {
    error = std::string("pipe: ") + std::strerror(errno);
    close(in[0]), close(in[1]);
    return std::nullopt;
  }
  // The supervisor waits for SIGTERM and SIGCHLD with sigtimedwait: blocked from its birth.
  sigset_t block, old;
  sigemptyset(&block);
  sigaddset(&block, SIGTERM);
  sigaddset(&block, SIGCHLD);
  pthread_sigmask(SIG_BLOCK, &block, &old);
  const pid_t robot = getpid();
  const double grace_s = static_cast<double>(grace.count()) / 1000.0;
  pid_t sup = fork();
  if (sup == 0) supervise(robot, path.c_str(), args.data(), in[0], out[1], err[1], grace_s);
  const int fork_errno = errno;
  pthread_sigmask(SIG_SETMASK, &old, nullptr);
  close(in[0]);
  close(out[1]);
  close(err[1]);
  if (sup < 0) {
    error = std::string("fork: ") + std::strerror(fork_errno);
    close(in[1]), close(out[0]), close(err[0]);
    return std::nullopt;
  }
  fcntl(in[1], F_SETFL, fcntl(in[1], F_GETFL) | O_NONBLOCK);
  return supervised_process{sup, in[1], out[0], err[0]};
}

void stop_supervised(const supervised_process& p) {
  if (p.supervisor > 0) kill(p.supervisor, SIGTERM);
}

std::optional<std::string> reap_supervised(supervised_process& p, bool block) {
  if (p.supervisor <= 0) return std::nullopt;
  int status = 0;
  pid_t got;
  while ((got = waitpid(p.supervisor, &status, block ? 0 : WNOHANG)) < 0 && errno == EINTR) {
  }
  if (got != p.supervisor) return std::nullopt;
  p.supervisor = -1;
  if (WIFEXITED(status)) {
    int code = WEXITSTATUS(status);
    if (code == 0) return std::string();
    if (code > 128 && code < 160) return "killed by signal " + std::to_string(code - 128);
    return "exit " + std::to_string(code);
  }
  return "killed by signal " + std::to_string(WIFSIGNALED(status) ? WTERMSIG(status) : 0);
}

}  // namespace teamtree::behaviors::detail
