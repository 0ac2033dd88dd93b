#include "progress_line.hpp"

#include <sys/ioctl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <tuple>

namespace teamtree::cli {

namespace {

constexpr const char* erase_line = "\r\x1b[K";  // to column 0, erase to the end of the line

// Both descriptors the same terminal (a terminal's device and inode).
bool same_terminal(int a, int b) {
  if (!isatty(a) || !isatty(b)) return false;
  struct stat sa {
  }, sb{};
  return fstat(a, &sa) == 0 && fstat(b, &sb) == 0 && sa.st_rdev == sb.st_rdev && sa.st_ino == sb.st_ino;
}

std::size_t columns(int fd) {
  struct winsize ws {};
  if (ioctl(fd, TIOCGWINSZ, &ws) == 0 && ws.ws_col > 0) return ws.ws_col;
  return 80;
}

}  // namespace

std::string render_progress(const progress_figures& f, std::size_t width) {
  char buf[256];
  std::snprintf(buf, sizeof buf, "world %.2f s | behaviors %d/%d done | robots %d/%d busy | conflicts %llu",
                f.t, f.done, f.leaves, f.busy, f.robots, static_cast<unsigned long long>(f.conflicts));
  std::string s = buf;
  if (width == 0) return {};
  if (s.size() > width - 1) s.resize(width - 1);
  return s;
}

bool progress_wanted(bool quiet) {
  if (quiet || !isatty(STDERR_FILENO)) return false;
  const char* term = std::getenv("TERM");
  return !(term && std::strcmp(term, "dumb") == 0);
}

progress_line::progress_line(const task::task_tree& tree, int robots, live_figures live, std::mutex& out,
                             int fd)
    : tree_(tree),
      live_(std::move(live)),
      out_(out),
      fd_(fd),
      shares_terminal_(same_terminal(fd, STDOUT_FILENO)),
      done_(tree.size(), false),
      holding_(static_cast<size_t>(std::max(0, robots)), 0) {
  for (const auto& n : tree.nodes()) leaves_ += n.is_leaf() ? 1 : 0;
}

progress_line::~progress_line() {
  stop();
}

void progress_line::on_event(const actors::trace_event& e) {
  if (e.robot < 0 || e.node < 0 || static_cast<size_t>(e.node) >= tree_.size() || !tree_.at(e.node).is_leaf())
    return;
  const auto& ev = e.event;
  std::lock_guard<std::mutex> lock(m_);
  if ((ev == "end" || ev == "done") && !done_[static_cast<size_t>(e.node)]) {
    done_[static_cast<size_t>(e.node)] = true;
    ++done_count_;
  }
  if (static_cast<size_t>(e.robot) >= holding_.size()) return;
  auto& holds = holding_[static_cast<size_t>(e.robot)];
  const auto key = std::make_pair(e.robot, e.node);
  if (ev == "start" || ev == "resume") {
    if (running_.insert(key).second && holds++ == 0) ++busy_;
  } else if (ev == "end" || ev == "fail" || ev == "abort" || ev == "suspend" || ev == "done" ||
             ev == "failed") {
    if (running_.erase(key) > 0 && --holds == 0) --busy_;
  }
}

progress_figures progress_line::figures() const {
  progress_figures f;
  {
    std::lock_guard<std::mutex> lock(m_);
    f.done = done_count_;
    f.leaves = leaves_;
    f.busy = busy_;
    f.robots = static_cast<int>(holding_.size());
  }
  if (live_) std::tie(f.t, f.conflicts) = live_();
  return f;
}

void progress_line::start() {
  if (thread_.joinable()) return;
  thread_ = std::thread([this] { loop(); });
}

void progress_line::stop() {
  {
    std::lock_guard<std::mutex> lock(stop_m_);
    stopping_ = true;
  }
  stop_cv_.notify_all();
  if (thread_.joinable()) thread_.join();
  std::lock_guard<std::mutex> lock(out_);
  if (!drawn_.empty()) write_all(erase_line);
  drawn_.clear();
}

void progress_line::loop() {
  std::unique_lock<std::mutex> lock(stop_m_);
  // The first draw after one period: a run that ends sooner shows nothing.
  while (!stop_cv_.wait_for(lock, period, [this] { return stopping_; })) {
    lock.unlock();
    draw();
    lock.lock();
  }
}

void progress_line::draw() {
  const std::string text = render_progress(figures(), columns(fd_));
  // Sharing a terminal with the live lines, a draw must not land inside one; otherwise the
  // live lines go elsewhere and need not wait for a slow terminal here.
  // (drawn_ is read by print_above only when sharing, under out_, and by stop after the join.)
  std::unique_lock<std::mutex> lock(out_, std::defer_lock);
  if (shares_terminal_) lock.lock();
  write_all("\r" + text + "\x1b[K");
  drawn_ = text;
}

void progress_line::print_above(std::ostream& os, const std::string& line) {
  if (!shares_terminal_ || drawn_.empty()) {
    os << line << "\n";
    return;
  }
  write_all(erase_line);
  os << line << "\n" << std::flush;
  write_all("\r" + drawn_ + "\x1b[K");  // as it was: it is redrawn with new figures at its period
}

void progress_line::write_all(const std::string& bytes) const {
  size_t off = 0;
  while (off < bytes.size()) {
    ssize_t n = ::write(fd_, bytes.data() + off, bytes.size() - off);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return;  // a terminal gone: nothing more to show
    off += static_cast<size_t>(n);
  }
}

}  // namespace teamtree::cli
