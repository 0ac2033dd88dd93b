// What the live view costs a run that serves it (docs/live-view.md), against the same run
// without it, in the same process and alternately (so both see the same machine):
//   - decision latency on a 200-step THEN chain (real clock): end → next start, median;
//   - wall time of a 100-robot team on a 100-node task (virtual clock).
// "served": `--serve` as `teamtree run` does it — a level board every node writes, the endpoint
// listening — and no browser; "watched": one browser (a WebSocket client reading every frame).
// Prints JSON.
//
//   bench/view_cost [--repeats N] [--robots R]

#include <algorithm>
#include <boost/asio.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/websocket.hpp>
#include <chrono>
#include <cstring>
#include <functional>
#include <iostream>
#include <nlohmann/json.hpp>
#include <thread>

#include "teamtree/behaviors/registry.hpp"
#include "teamtree/net/endpoint.hpp"
#include "teamtree/net/run_view.hpp"
#include "teamtree/sim/team_run.hpp"
#include "trace_gaps.hpp"
#include "tree_gen.hpp"

using namespace teamtree;

namespace {

enum class mode { plain, served, watched };

// A browser that reads every frame until told to stop, on a thread of its own.
class browser {
 public:
  explicit browser(std::uint16_t port) {
    thread_ = std::thread([this, port] {
      namespace beast = boost::beast;
      boost::asio::io_context io;
      beast::websocket::stream<boost::asio::ip::tcp::socket> ws(io);
      beast::error_code ec;
      ws.next_layer().connect({boost::asio::ip::make_address("127.0.0.1"), port}, ec);
      if (!ec) ws.handshake("127.0.0.1", "/ws/view", ec);
      ready_ = true;
      if (ec) return;
      // Asynchronous reads, the loop woken every 100 ms to see stop(): a blocking read waits
      // for good once the run has ended and no frame comes (it hung CI's smoke run).
      beast::flat_buffer buf;
      bool closed = false;
      std::function<void()> read_next = [&] {
        ws.async_read(buf, [&](beast::error_code e, std::size_t) {
          if (e) {
            closed = true;
            return;
          }
          ++frames_;
          buf.consume(buf.size());
          read_next();
        });
      };
      read_next();
      while (!closed && !stop_) io.run_for(std::chrono::milliseconds(100));
    });
    while (!ready_) std::this_thread::yield();
  }
  ~browser() {
    stop_ = true;
    thread_.join();
  }
  long frames() const { return frames_; }

 private:
  std::thread thread_;
  std::atomic<bool> ready_{false}, stop_{false};
  std::atomic<long> frames_{0};
};

struct result {
  double latency_median_us = 0;
  double wall_s = 0;
  long frames = 0;
};

result run_once(const task::scenario_spec& scenario, mode m, bool latency) {
  auto registry = behaviors::registry::with_builtins();
  sim::run_options opt;
  opt.threads = 2;
  auto tree = task::task_tree::build(scenario.task);
  std::vector<std::string> ids;
  for (const auto& r : sim::team_of(scenario)) ids.push_back(r.id);
  std::unique_ptr<net::run_view> view;
  behaviors::controller_hub hub;
  std::unique_ptr<net::endpoint> ep;
  std::unique_ptr<browser> b;
  if (m != mode::plain) {
    view = std::make_unique<net::run_view>(tree, ids);
    opt.on_env = [v = view.get()](actors::run_env* env) { v->watch(env); };
    net::endpoint_info info;
    info.task = scenario.task.name;
    info.team = ids;
    info.view = view->feed();
    ep = std::make_unique<net::endpoint>(hub, "127.0.0.1", 0, info);
    if (m == mode::watched) b = std::make_unique<browser>(ep->port());
  }
  auto report = sim::run_scenario(scenario, opt, registry);
  result r;
  r.wall_s = report.run_wall_s;
  if (latency) {
    auto gaps = bench::end_to_start_gaps_us(report, tree);
    std::sort(gaps.begin(), gaps.end());
    r.latency_median_us = gaps.empty() ? 0 : gaps[gaps.size() / 2];
  }
  if (b) r.frames = b->frames();
  return r;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  int repeats = 5, robots = 100;
  for (int i = 1; i + 1 < argc; ++i) {
    if (!std::strcmp(argv[i], "--repeats")) repeats = std::max(1, std::atoi(argv[i + 1]));
    if (!std::strcmp(argv[i], "--robots")) robots = std::max(1, std::atoi(argv[i + 1]));
  }
  auto chain = bench::scenario_for(bench::then_chain(200), 0.0, 1, task::clock_kind::real_clock);
  auto team = bench::scenario_for(bench::random_tree(100, 1), 1.0, robots, task::clock_kind::virtual_clock);
  nlohmann::json out{{"repeats", repeats}, {"robots", robots}, {"chain_steps", 200}};
  const char* names[] = {"plain", "served", "watched"};
  std::vector<double> lat[3], wall[3];
  long frames = 0;
  for (int k = 0; k < repeats; ++k)
    for (int m = 0; m < 3; ++m) {
      auto l = run_once(chain, static_cast<mode>(m), true);
      auto w = run_once(team, static_cast<mode>(m), false);
      lat[m].push_back(l.latency_median_us);
      wall[m].push_back(w.wall_s);
      frames += w.frames + l.frames;
    }
  for (int m = 0; m < 3; ++m) {
    out[std::string(names[m]) + "_latency_median_us"] = median(lat[m]);
    out[std::string(names[m]) + "_team_wall_s"] = median(wall[m]);
  }
  out["team_nodes"] = task::task_tree::build(team.task).size();
  out["watched_frames"] = frames;
  out["served_latency_ratio"] = median(lat[0]) > 0 ? median(lat[1]) / median(lat[0]) : 0;
  out["served_wall_ratio"] = median(wall[0]) > 0 ? median(wall[1]) / median(wall[0]) : 0;
  out["watched_latency_ratio"] = median(lat[0]) > 0 ? median(lat[2]) / median(lat[0]) : 0;
  out["watched_wall_ratio"] = median(wall[0]) > 0 ? median(wall[2]) / median(wall[0]) : 0;
  std::cout << out.dump(2) << "\n";
}
