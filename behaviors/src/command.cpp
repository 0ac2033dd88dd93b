// kind: command (docs/controller-protocol.md "Commands"): each attempt runs a program under a
// supervisor, on a thread of its own (never a scheduler thread); its stdout's JSON lines reach
// the run through the context's inbox, its exit status ends it.

#include <poll.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <deque>
#include <memory>
#include <mutex>
#include <thread>

#include "outside_hold.hpp"
#include "supervised_process.hpp"
#include "teamtree/behaviors/builtin.hpp"
#include "teamtree/behaviors/reports.hpp"
#include "teamtree/task/parser.hpp"

namespace teamtree::behaviors {

namespace {

using clock = std::chrono::steady_clock;

// Between the behavior (in its node) and the thread that runs the program.
struct command_control {
  std::mutex m;
  detail::supervised_process* proc = nullptr;  // while it runs
  bool stop = false;
  void request_stop() {
    std::lock_guard<std::mutex> lock(m);
    stop = true;
    if (proc) detail::stop_supervised(*proc);
  }
};

// `{name}` in an argument is the param `name` (a string as it is, other values as JSON);
// `{{` and `}}` are braces; braces around anything but a name stay as they are.
std::string substitute(const std::string& arg, const task::behavior_spec& spec) {
  std::string out;
  for (size_t i = 0; i < arg.size(); ++i) {
    const char c = arg[i];
    if ((c == '{' || c == '}') && i + 1 < arg.size() && arg[i + 1] == c) {
      out += c;
      ++i;
      continue;
    }
    if (c != '{') {
      out += c;
      continue;
    }
    size_t end = arg.find('}', i);
    const std::string key = end == std::string::npos ? std::string() : arg.substr(i + 1, end - i - 1);
    if (!task::is_identifier(key)) {  // not a param's name (JSON, say): as it is
      out += c;
      continue;
    }
    auto it = spec.params.find(key);
    if (it == spec.params.end() || it->is_null())
      throw param_error("behavior '" + spec.name + "': its command names param '" + key +
                        "', which it does not have");
    out += it->is_string() ? it->get<std::string>() : it->dump();
    i = end;
  }
  return out;
}

// The last lines of stderr, for the failure's reason.
class tail {
 public:
  void add(const char* data, size_t n) {
    text_.append(data, n);
    if (text_.size() > 8192) text_.erase(0, text_.size() - 4096);
  }
  std::string last_lines() const {
    std::string t = text_;
    while (!t.empty() && (t.back() == '\n' || t.back() == '\r' || t.back() == ' ')) t.pop_back();
    size_t cut = t.size(), lines = 0;
    while (cut > 0 && lines < 3) {
      cut = t.rfind('\n', cut - 1);
      if (cut == std::string::npos) {
        cut = 0;
        break;
      }
      ++lines;
    }
    t = t.substr(cut == 0 ? 0 : cut + 1);
    if (t.size() > 500) t = "…" + t.substr(t.size() - 500);
    for (auto& ch : t)
      if (ch == '\n') ch = '|';
    return t;
  }

 private:
  std::string text_;
};

// Runs on its own thread: the program from start to end. Its stdout lines go to `line`.
std::optional<std::string> run_program(std::vector<std::string> argv, std::string input, double timeout_s,
                                       std::shared_ptr<command_control> ctl,
                                       std::function<void(std::string)> line) {
  // A program that does not read its stdin closes the pipe: a write must fail, not kill us.
  static std::once_flag no_sigpipe;
  std::call_once(no_sigpipe, [] { std::signal(SIGPIPE, SIG_IGN); });
  std::string error;
  auto started = detail::start_supervised(argv, command_grace, error);
  if (!started) return error;
  detail::supervised_process p = *started;
  {
    std::lock_guard<std::mutex> lock(ctl->m);
    ctl->proc = &p;
    if (ctl->stop) detail::stop_supervised(p);
  }
  const auto t0 = clock::now();
  bool timed_out = false;
  std::string out_buf;
  tail err_tail;
  size_t written = 0;
  std::optional<std::string> ended;
  char buf[4096];
  auto take_lines = [&] {
    size_t nl;
    while ((nl = out_buf.find('\n')) != std::string::npos) {
      std::string l = out_buf.substr(0, nl);
      out_buf.erase(0, nl + 1);
      if (!l.empty() && l.back() == '\r') l.pop_back();
      if (!l.empty()) line(std::move(l));
    }
    if (out_buf.size() > max_report_bytes) {  // a line without end: dropped, not buffered on
      spdlog::warn("command {}: a stdout line longer than {} bytes was dropped", argv[0], max_report_bytes);
      out_buf.clear();
    }
  };
  while (p.out >= 0 || p.err >= 0) {
    pollfd fds[3];
    nfds_t n = 0;
    int out_i = -1, err_i = -1, in_i = -1;
    if (p.out >= 0) out_i = static_cast<int>(n), fds[n++] = {p.out, POLLIN, 0};
    if (p.err >= 0) err_i = static_cast<int>(n), fds[n++] = {p.err, POLLIN, 0};
    if (p.in >= 0) in_i = static_cast<int>(n), fds[n++] = {p.in, POLLOUT, 0};
    int r = poll(fds, n, 50);
    if (r < 0 && errno != EINTR) break;
    if (in_i >= 0 && (fds[in_i].revents & (POLLOUT | POLLERR | POLLHUP))) {
      ssize_t w = write(p.in, input.data() + written, input.size() - written);
      if (w > 0) written += static_cast<size_t>(w);
      if (w < 0 && errno != EAGAIN) written = input.size();  // it closed its stdin: fine
      if (written >= input.size()) close(std::exchange(p.in, -1));
    }
    for (auto [i, fd, sink] : {std::tuple{out_i, &p.out, 0}, std::tuple{err_i, &p.err, 1}}) {
      if (i < 0 || !(fds[i].revents & (POLLIN | POLLHUP | POLLERR))) continue;
      ssize_t got = read(*fd, buf, sizeof buf);
      if (got > 0) {
        if (sink == 0) {
          out_buf.append(buf, static_cast<size_t>(got));
          take_lines();
        } else {
          err_tail.add(buf, static_cast<size_t>(got));
        }
      } else if (got == 0 || errno != EAGAIN) {
        close(std::exchange(*fd, -1));
      }
    }
    if (timeout_s > 0 && !timed_out && std::chrono::duration<double>(clock::now() - t0).count() > timeout_s) {
      timed_out = true;
      ctl->request_stop();
    }
    // The supervisor is gone but something (a daemon it started elsewhere) holds a pipe: done.
    if (!ended) ended = detail::reap_supervised(p, false);
    if (ended && r == 0) break;
  }
  {
    std::lock_guard<std::mutex> lock(ctl->m);
    ctl->proc = nullptr;
  }
  if (!ended) ended = detail::reap_supervised(p, true);
  for (int* fd : {&p.in, &p.out, &p.err})
    if (*fd >= 0) close(std::exchange(*fd, -1));
  if (!out_buf.empty()) line(std::move(out_buf));
  std::string why = timed_out ? "timed out after " + std::to_string(timeout_s) + " s" : ended.value_or("");
  if (why.empty()) return std::nullopt;
  std::string last = err_tail.last_lines();
  return last.empty() ? why : why + ": " + last;
}

class command : public behavior {
 public:
  ~command() override { stop(); }

  void start(behavior_context& ctx) override {
    // Its side effects begin with the program: it starts once this robot's claim can no
    // longer be contested (the real clock's claim window), so that a robot that loses the
    // verdict never runs it.
    if (ctx.claim_window() > 0) {
      waiting_ = ctx.after(ctx.claim_window(), [this, &ctx] {
        waiting_ = 0;
        launch(ctx);
      });
      return;
    }
    launch(ctx);
  }
  void cancel(behavior_context& ctx) override {
    if (waiting_) ctx.cancel_timer(std::exchange(waiting_, 0));
    unhold(ctx, {});
    stop();
  }
  // Suspended: the program is stopped (its result is void); resumed, it runs again.
  void pause(behavior_context& ctx) override { cancel(ctx); }
  void resume(behavior_context& ctx) override { start(ctx); }
  void release(behavior_context& ctx) override {
    cancel(ctx);
    ctx.succeed();
  }

 private:
  void launch(behavior_context& ctx) {
    const auto& spec = ctx.spec();
    std::vector<std::string> argv;
    for (const auto& a : spec.command) argv.push_back(substitute(a, spec));
    ctl_ = std::make_shared<command_control>();
    const std::uint64_t gen = ++generation_;
    auto inbox = ctx.inbox();
    std::string prog = argv.empty() ? std::string() : argv[0];
    // Each stdout line is read here, in the node, where it acts on the run.
    auto line = [this, inbox, &ctx, prog, gen](std::string text) {
      inbox([this, &ctx, prog, gen, text = std::move(text)] {
        if (gen != generation_) return;  // a program stopped meanwhile
        std::string error;
        auto r = parse_report(text, error, false);
        if (!r) {
          spdlog::debug("command {} ({}): {}", prog, ctx.spec().name, text);
          return;
        }
        if (r->kind == report_kind::succeeded || r->kind == report_kind::failed ||
            r->kind == report_kind::hello || r->kind == report_kind::claim || r->kind == report_kind::ping) {
          spdlog::warn("command {} ({}): '{}' on stdout is ignored (its exit status ends it)", prog,
                       ctx.spec().name, to_string(r->kind));
          return;
        }
        // A maintenance program that has achieved its condition lets world time go on.
        if (r->kind == report_kind::achieved && ctx.place().maintains)
          return unhold(ctx, [&ctx, rep = *r] { apply_report(ctx, rep); });
        apply_report(ctx, *r);
      });
    };
    auto ended = [this, inbox, &ctx, gen](std::optional<std::string> failure) {
      inbox([this, &ctx, gen, failure] {
        if (gen != generation_) return;
        ctl_.reset();
        unhold(ctx, [&ctx, failure] {
          if (failure) return ctx.fail(*failure);
          apply_effects(ctx.spec(), ctx);
          ctx.succeed();
        });
      });
    };
    hold_.hold(ctx);
    // Its own thread, never a scheduler thread: it forks, reads the pipes and reaps.
    std::thread([argv, input = spec.params.dump() + "\n", timeout = spec.timeout, ctl = ctl_, line, ended] {
      ended(run_program(argv, input, timeout, ctl, line));
    }).detach();
  }
  void unhold(behavior_context& ctx, std::function<void()> then) { hold_.release(ctx, std::move(then)); }
  void stop() {
    ++generation_;
    if (ctl_) ctl_->request_stop();
    ctl_.reset();
  }
  std::shared_ptr<command_control> ctl_;
  std::uint64_t generation_ = 0;  // of the program now; a stopped one's reports are void
  timer_id waiting_ = 0;          // the claim window, before the program starts
  detail::outside_hold hold_;
};

}  // namespace

std::unique_ptr<behavior> make_command(const task::behavior_spec&) {
  return std::make_unique<command>();
}

}  // namespace teamtree::behaviors
