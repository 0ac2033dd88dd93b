#pragma once
// Real processes for the tests of a team across processes: a child process that is killed
// (SIGKILL) and reaped when it goes out of scope, whose stdout and stderr go to files that the
// test reads while it runs; waits for a condition with a deadline (the output is polled every
// few milliseconds — never a sleep standing in for synchronization); free loopback ports; the
// processes alive whose command line mentions a path.

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <optional>
#include <random>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace teamtree::testing {

using clock_type = std::chrono::steady_clock;
using seconds_d = std::chrono::duration<double>;

/// How often a wait looks again at what it waits for.
inline constexpr std::chrono::milliseconds poll_interval{10};

/// Polls `done` until it holds (true) or `timeout` has passed (false; one last look).
inline bool wait_until(const std::function<bool()>& done, seconds_d timeout) {
  auto deadline = clock_type::now() + std::chrono::duration_cast<clock_type::duration>(timeout);
  for (;;) {
    if (done()) return true;
    if (clock_type::now() >= deadline) return done();
    std::this_thread::sleep_for(poll_interval);
  }
}

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// One child process. stdin is /dev/null, stdout and stderr go to two files. The child gets
/// SIGKILL when the test process dies (PR_SET_PDEATHSIG), and in the destructor.
class process {
 public:
  process(std::vector<std::string> argv, std::filesystem::path out, std::filesystem::path err)
      : argv_(std::move(argv)), out_(std::move(out)), err_(std::move(err)) {
    int in_fd = ::open("/dev/null", O_RDONLY | O_CLOEXEC);
    int out_fd = ::open(out_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    int err_fd = ::open(err_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (in_fd < 0 || out_fd < 0 || err_fd < 0) throw std::runtime_error("process: cannot open its files");
    std::vector<char*> args;
    for (auto& a : argv_) args.push_back(a.data());
    args.push_back(nullptr);
    pid_t parent = ::getpid();
    static const char exec_failed[] = "process_helper: execv failed (is the binary being rebuilt?) errno ";
    pid_ = ::fork();
    if (pid_ < 0) throw std::runtime_error("process: fork failed");
    if (pid_ == 0) {  // only async-signal-safe calls from here to exec
      ::prctl(PR_SET_PDEATHSIG, SIGKILL);
      if (::getppid() != parent) ::_exit(126);
      // A process group of its own, whose parent (the test) is in another group of the same
      // session: never an orphaned group, which the kernel sends SIGHUP when one of its members
      // exits while another is stopped — a SIGSTOPped robot must survive its teammates' exits.
      ::setpgid(0, 0);
      ::dup2(in_fd, STDIN_FILENO);
      ::dup2(out_fd, STDOUT_FILENO);
      ::dup2(err_fd, STDERR_FILENO);
      ::execv(args[0], args.data());
      int e = errno;
      char num[4] = {static_cast<char>('0' + e / 100 % 10), static_cast<char>('0' + e / 10 % 10),
                     static_cast<char>('0' + e % 10), '\n'};
      ssize_t w = ::write(STDERR_FILENO, exec_failed, sizeof exec_failed - 1);
      w = ::write(STDERR_FILENO, num, sizeof num);
      (void)w;
      ::_exit(127);
    }
    ::close(in_fd);
    ::close(out_fd);
    ::close(err_fd);
  }
  ~process() {
    if (!reaped_) {
      ::kill(pid_, SIGKILL);
      ::kill(pid_, SIGCONT);  // a stopped child must still die and be reaped
      int st = 0;
      ::waitpid(pid_, &st, 0);
    }
  }
  process(const process&) = delete;
  process& operator=(const process&) = delete;

  pid_t pid() const { return pid_; }
  const std::vector<std::string>& argv() const { return argv_; }
  std::string command_line() const {
    std::string s;
    for (const auto& a : argv_) s += (s.empty() ? "" : " ") + a;
    return s;
  }

  /// Sends `sig` unless the process was already reaped.
  void signal(int sig) {
    if (!reaped_) ::kill(pid_, sig);
  }

  /// True while the process has not exited (reaps it when it has).
  bool running() {
    if (reaped_) return false;
    int st = 0;
    pid_t r = ::waitpid(pid_, &st, WNOHANG);
    if (r == pid_) {
      reaped_ = true;
      code_ = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
    }
    return !reaped_;
  }

  /// Its exit code (128 + signal when a signal ended it) once it has exited within `timeout`.
  std::optional<int> wait(seconds_d timeout) {
    wait_until([&] { return !running(); }, timeout);
    if (reaped_) return code_;
    return std::nullopt;
  }
  std::optional<int> exit_code() {
    running();
    return reaped_ ? std::optional<int>(code_) : std::nullopt;
  }

  std::string out() const { return slurp(out_); }
  std::string err() const { return slurp(err_); }
  std::string all() const { return out() + err(); }

  /// The first complete stdout line matching `re` within `timeout` (gives up early when the
  /// process has exited and the line is not there).
  std::optional<std::string> wait_for_line(const std::regex& re, seconds_d timeout, bool stderr_too = false) {
    std::optional<std::string> found;
    wait_until(
        [&] {
          bool gone = !running();
          found = find_line(stderr_too ? all() : out(), re);
          return found.has_value() || gone;
        },
        timeout);
    return found;
  }

  static std::optional<std::string> find_line(const std::string& text, const std::regex& re) {
    std::istringstream in(text);
    for (std::string l; std::getline(in, l);)
      if (std::regex_search(l, re)) return l;
    return std::nullopt;
  }

 private:
  std::vector<std::string> argv_;
  std::filesystem::path out_, err_;
  pid_t pid_ = -1;
  bool reaped_ = false;
  int code_ = -1;
};

/// Whether 127.0.0.1:port can be bound now. With `reuse` (SO_REUSEADDR) only a listener or a
/// bound socket blocks it, not a lingering TIME_WAIT connection.
inline bool port_bindable(int port, bool reuse) {
  int fd = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd < 0) return false;
  int one = 1;
  if (reuse) ::setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<uint16_t>(port));
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  bool ok = ::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0 && ::listen(fd, 1) == 0;
  ::close(fd);
  return ok;
}

/// `count` consecutive free ports from a random base in 20000–60000, avoiding the kernel's
/// ephemeral range where it can (outgoing connections take their ports from there).
inline int free_port_base(int count) {
  int lo_eph = 32768, hi_eph = 60999;
  std::ifstream r("/proc/sys/net/ipv4/ip_local_port_range");
  if (r) r >> lo_eph >> hi_eph;
  std::random_device rd;
  std::mt19937 gen(rd());
  std::uniform_int_distribution<int> pick(20000, 60000 - count);
  for (int attempt = 0; attempt < 500; ++attempt) {
    int base = pick(gen);
    bool in_eph = base + count - 1 >= lo_eph && base <= hi_eph;
    if (in_eph && attempt < 400) continue;
    bool ok = true;
    for (int p = base; ok && p < base + count; ++p) ok = port_bindable(p, false);
    if (ok) return base;
  }
  throw std::runtime_error("no free block of ports");
}

/// The pids of live processes (not this one) whose command line contains `needle`.
inline std::vector<pid_t> processes_mentioning(const std::string& needle) {
  std::vector<pid_t> found;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator("/proc", ec)) {
    const std::string name = e.path().filename().string();
    if (name.empty() || name.find_first_not_of("0123456789") != std::string::npos) continue;
    pid_t pid = static_cast<pid_t>(std::stol(name));
    if (pid == ::getpid()) continue;
    std::string cmd = slurp(e.path() / "cmdline");
    for (auto& c : cmd)
      if (c == '\0') c = ' ';
    if (cmd.find(needle) != std::string::npos) found.push_back(pid);
  }
  return found;
}

/// The state letter of /proc/PID/stat ('T' stopped, 'Z' zombie), or 0 when there is no such process.
inline char proc_state(pid_t pid) {
  std::string stat = slurp("/proc/" + std::to_string(pid) + "/stat");
  auto close = stat.rfind(')');
  if (close == std::string::npos || close + 2 >= stat.size()) return 0;
  return stat[close + 2];
}

inline bool exited(pid_t pid) {
  char s = proc_state(pid);
  return s == 0 || s == 'Z' || s == 'X';
}

/// The pid of the `teamtree robot --id ID` child of the launcher `launcher`, within `timeout` (-1).
inline pid_t robot_pid(pid_t launcher, const std::string& id, seconds_d timeout) {
  pid_t found = -1;
  wait_until(
      [&] {
        for (pid_t p : processes_mentioning("--id " + id + " ")) {
          std::istringstream st(slurp("/proc/" + std::to_string(p) + "/status"));
          for (std::string l; std::getline(st, l);)
            if (l.rfind("PPid:", 0) == 0 && std::stol(l.substr(5)) == launcher) found = p;
        }
        return found > 0;
      },
      timeout);
  return found;
}

/// Busy threads in this process for as long as it lives: a loaded machine.
class cpu_load {
 public:
  explicit cpu_load(int threads) {
    for (int i = 0; i < threads; ++i)
      threads_.emplace_back([this] {
        while (!stop_.load(std::memory_order_relaxed)) {
        }
      });
  }
  ~cpu_load() {
    stop_ = true;
    for (auto& t : threads_) t.join();
  }
  cpu_load(const cpu_load&) = delete;
  cpu_load& operator=(const cpu_load&) = delete;

 private:
  std::atomic<bool> stop_{false};
  std::vector<std::thread> threads_;
};

}  // namespace teamtree::testing
