// Latency through a controller: from a controller's `succeeded` to the next `start` that any
// controller receives, for a THEN chain of external behaviors on a team of two robots, each
// with its controller on the endpoint (JSON lines over loopback TCP). Against the in-process
// figure measured in the same run: the same chain of simulated behaviors (end → next start),
// where the run itself knows when a behavior ends.
// Prints JSON.
//
//   bench/controller_latency [--steps N]

#include <arpa/inet.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <spdlog/spdlog.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <iostream>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <thread>

#include "teamtree/actors/deadlines.hpp"
#include "teamtree/behaviors/registry.hpp"
#include "teamtree/net/endpoint.hpp"
#include "teamtree/sim/team_run.hpp"
#include "teamtree/task/task_tree.hpp"
#include "trace_gaps.hpp"
#include "tree_gen.hpp"

using namespace teamtree;
using clk = std::chrono::steady_clock;

namespace {

// s0 THEN s1 THEN … on robots r1 and r2, every behavior of `kind`.
task::scenario_spec chain(int steps, const std::string& kind) {
  auto s = bench::scenario_for(bench::then_chain(steps), 0.0, 2, task::clock_kind::real_clock);
  for (auto& [name, b] : s.task.behaviors) b.kind = kind;
  return s;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}
double p90(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, v.size() * 9 / 10)];
}

// The in-process figure: end → next start from the trace (real clock, speed 1).
std::vector<double> inside(int steps) {
  auto registry = behaviors::registry::with_builtins();
  auto scenario = chain(steps, "timed");
  auto tree = task::task_tree::build(scenario.task);
  return bench::end_to_start_gaps_us(sim::run_scenario(scenario, {}, registry), tree);
}

struct timeline {
  std::mutex m;
  std::vector<std::pair<clk::time_point, bool>>
      events;  // (when, true: start received; false: succeeded sent)
};

// A controller: works 20 ms on each start (longer than the claim window, within which an early
// success first waits for a better-placed teammate's claim), then says succeeded.
void controller(std::uint16_t port, const std::string& robot, timeline& tl) {
  int fd = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(port);
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) {
    close(fd);
    return;
  }
  int one = 1;
  setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
  auto send_line = [fd](const nlohmann::json& m) {
    std::string s = m.dump() + "\n";
    return ::send(fd, s.data(), s.size(), MSG_NOSIGNAL) == static_cast<ssize_t>(s.size());
  };
  send_line({{"type", "hello"}, {"protocol", 1}, {"robot", robot}, {"kinds", {"*"}}, {"name", "bench"}});
  std::string buf;
  char chunk[4096];
  for (;;) {
    ssize_t n = recv(fd, chunk, sizeof chunk, 0);
    if (n <= 0) break;
    buf.append(chunk, static_cast<size_t>(n));
    size_t nl;
    while ((nl = buf.find('\n')) != std::string::npos) {
      auto m = nlohmann::json::parse(buf.substr(0, nl), nullptr, false);
      buf.erase(0, nl + 1);
      if (m.is_discarded() || m.value("type", "") != "start") continue;
      auto got = clk::now();
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      send_line({{"type", "succeeded"}, {"run", m["run"]}});
      auto sent = clk::now();
      std::lock_guard<std::mutex> lock(tl.m);
      tl.events.emplace_back(got, true);
      tl.events.emplace_back(sent, false);
    }
  }
  close(fd);
}

std::pair<std::vector<double>, std::string> outside(int steps, double claim_window_s) {
  auto registry = behaviors::registry::with_builtins();
  auto scenario = chain(steps, "external");
  behaviors::controller_hub hub;
  timeline tl;
  std::string outcome;
  {
    net::endpoint_info info;  // by field: endpoint_info grows (the view, metrics) and -Wextra minds
    info.task = "chain";
    info.team = info.robots = {"r1", "r2"};
    net::endpoint ep(hub, "127.0.0.1", 0, info);
    std::thread c1(controller, ep.port(), "r1", std::ref(tl));
    std::thread c2(controller, ep.port(), "r2", std::ref(tl));
    sim::run_options opt;
    opt.hub = &hub;
    opt.wait_controllers = 2;
    opt.claim_window_s = claim_window_s;
    auto report = sim::run_scenario(scenario, opt, registry);
    outcome = std::string(sim::to_string(report.result));
    // Closing the endpoint ends the controllers.
    c1.detach();
    c2.detach();
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(100));  // let detached readers see the close
  std::lock_guard<std::mutex> lock(tl.m);
  auto ev = tl.events;
  std::sort(ev.begin(), ev.end());
  std::vector<double> gaps;
  std::optional<clk::time_point> sent;
  for (const auto& [t, is_start] : ev) {
    if (!is_start) {
      sent = t;
    } else if (sent) {
      gaps.push_back(std::chrono::duration<double, std::micro>(t - *sent).count());
      sent.reset();
    }
  }
  return {gaps, outcome};
}

}  // namespace

int main(int argc, char** argv) {
  spdlog::set_level(spdlog::level::warn);
  int steps = 100;
  for (int i = 1; i + 1 < argc; ++i)
    if (std::strcmp(argv[i], "--steps") == 0) steps = std::max(2, std::atoi(argv[i + 1]));
  auto in = inside(steps);
  // A controller is asked once the claim window has passed (no robot that loses the verdict
  // starts work with side effects): with the default window, and without one.
  auto [out, outcome] = outside(steps, actors::default_claim_window_s);
  auto [raw, raw_outcome] = outside(steps, 0);
  const double in_med = median(in), out_med = median(out);
  nlohmann::json j{{"steps", steps},
                   {"robots", 2},
                   {"outcome", outcome},
                   {"samples", out.size()},
                   {"controller_median_us", out_med},
                   {"controller_p90_us", p90(out)},
                   {"claim_window_ms", actors::default_claim_window_s * 1000},
                   {"controller_no_window_median_us", median(raw)},
                   {"controller_no_window_p90_us", p90(raw)},
                   {"no_window_ratio", in_med > 0 ? median(raw) / in_med : 0},
                   {"in_process_median_us", in_med},
                   {"in_process_p90_us", p90(in)},
                   {"ratio", in_med > 0 ? out_med / in_med : 0}};
  std::cout << j.dump(2) << std::endl;
  return outcome == "done" && raw_outcome == "done" ? 0 : 1;
}
