// Across processes on loopback: how long a node's state change at one robot takes to reach its
// peer node at another robot, against CAF's own remote round trip between two plain actors
// measured in the same run (its one-way share: half the round trip). Prints JSON, for plain TCP
// (--insecure) and for TLS (caf_openssl with the team's certificates, the default of teamtree),
// both sides alike: the raw CAF round trip over TLS too.
//
//   bench/claim_latency [--scheduler sharing|stealing] [--steps N] [--transport plain|tls|both]
//                       [--raw-gap-ms N]   (pause between raw pings, default 2; 20 is the team's pace)
//
// The team: `teamtree world` and two `teamtree robot` processes on a THEN chain of N short
// behaviors that only r1 can do. Every `end` at r1 is told to r2's peer node, which adopts it
// (`done` in r2's trace). Both traces use the world's epoch (one machine, one system clock), so
// t(done at r2) - t(end at r1) is the one-way latency of a peer message, node to node. A claim
// (ACTIVE) takes the same path with the same message type.

#include <netinet/in.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <caf/all.hpp>
#include <caf/io/all.hpp>
#include <caf/openssl/all.hpp>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <random>
#include <thread>

#include "raw_caf.hpp"
#include "teamtree/net/certs.hpp"

namespace {

using ping_atom = caf::atom_constant<caf::atom("bn_ping")>;

int free_port_base(int count) {
  std::mt19937 rng(static_cast<unsigned>(getpid()));
  for (int attempt = 0; attempt < 50; ++attempt) {
    int base = std::uniform_int_distribution<int>(20000, 60000)(rng);
    bool ok = true;
    for (int p = base; p < base + count && ok; ++p) {
      int fd = socket(AF_INET, SOCK_STREAM, 0);
      sockaddr_in a{};
      a.sin_family = AF_INET;
      a.sin_port = htons(static_cast<uint16_t>(p));
      a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
      ok = bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0;
      close(fd);
    }
    if (ok) return base;
  }
  return 0;
}

// TLS: the files of robot `id` of team claim_bench in `certs` ("": plain TCP).
void configure(caf::actor_system_config& cfg, const std::string& scheduler, const std::string& certs = "",
               const std::string& id = "") {
  cfg.load<caf::io::middleman>();
  if (!certs.empty()) {
    auto files = teamtree::net::files_for(certs, teamtree::net::cert_identity::robot("claim_bench", id));
    cfg.openssl_cafile = teamtree::net::ca_cert_path(certs).string();
    cfg.openssl_certificate = files.cert.string();
    cfg.openssl_key = files.key.string();
    cfg.load<caf::openssl::manager>();
  }
  teamtree::bench::register_bench_messages(cfg);
  cfg.set("scheduler.max-threads", std::size_t{2});
  cfg.set("scheduler.policy", scheduler == "stealing" ? caf::atom("stealing") : caf::atom("sharing"));
  cfg.set("logger.verbosity", caf::atom("quiet"));
}

// Raw CAF: a pong actor in a child process, pings from here; median round trip in µs. Over TLS
// when `certs` is given (caf_openssl as it is: no teamtree guard).
double raw_remote_rtt_us(const std::string& scheduler, int rounds, const std::string& certs, int gap_ms) {
  int port = free_port_base(1);
  int ready[2];
  if (pipe(ready) != 0) return 0;
  pid_t child = fork();
  if (child == 0) {
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    caf::actor_system_config cfg;
    configure(cfg, scheduler, certs, "r1");
    caf::actor_system sys{cfg};
    auto pong = sys.spawn([](caf::event_based_actor*) -> caf::behavior {
      return {[](const teamtree::bench::hop_msg& m) { return m; }};
    });
    if (certs.empty())
      (void)sys.middleman().publish(pong, static_cast<uint16_t>(port), "127.0.0.1", true);
    else
      (void)caf::openssl::publish(pong, static_cast<uint16_t>(port), "127.0.0.1", true);
    char c = 1;
    if (write(ready[1], &c, 1) != 1) _exit(1);
    pause();
    _exit(0);
  }
  char c;
  if (read(ready[0], &c, 1) != 1) return 0;
  std::vector<double> rtt;
  {
    caf::actor_system_config cfg;
    configure(cfg, scheduler, certs, "r2");
    caf::actor_system sys{cfg};
    caf::scoped_actor self{sys};
    caf::actor pong;
    auto mm = certs.empty() ? sys.middleman().actor_handle() : sys.openssl_manager().actor_handle();
    self->request(mm, std::chrono::seconds(5), caf::connect_atom::value, std::string("127.0.0.1"),
                  static_cast<uint16_t>(port))
        .receive([&](const caf::node_id&, caf::strong_actor_ptr& p,
                     const std::set<std::string>&) { pong = caf::actor_cast<caf::actor>(p); },
                 [](caf::error&) {});
    for (int i = 0; pong && i < rounds; ++i) {
      auto t0 = std::chrono::steady_clock::now();
      self->request(pong, std::chrono::seconds(5), teamtree::bench::hop_msg{1.0, true})
          .receive([](const teamtree::bench::hop_msg&) {}, [](caf::error&) {});
      std::chrono::duration<double, std::micro> d = std::chrono::steady_clock::now() - t0;
      if (i >= 20) rtt.push_back(d.count());  // after warm-up (the first are unreliable)
      // Spaced out like robot messages: a message, then quiet (workers fall asleep).
      std::this_thread::sleep_for(std::chrono::milliseconds(gap_ms));
    }
  }
  kill(child, SIGKILL);
  waitpid(child, nullptr, 0);
  std::sort(rtt.begin(), rtt.end());
  return rtt.empty() ? 0 : rtt[rtt.size() / 2];
}

pid_t spawn(const std::vector<std::string>& args, const std::string& log) {
  pid_t pid = fork();
  if (pid == 0) {
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    FILE* f = freopen(log.c_str(), "w", stdout);
    (void)f;
    dup2(STDOUT_FILENO, STDERR_FILENO);
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(argv[0], argv.data());
    _exit(127);
  }
  return pid;
}

std::map<std::string, double> events(const std::string& trace, const std::string& event) {
  std::map<std::string, double> out;
  std::ifstream f(trace);
  std::string line;
  while (std::getline(f, line)) {
    auto j = nlohmann::json::parse(line, nullptr, false);
    if (j.is_discarded() || !j.contains("node") || j.value("event", "") != event) continue;
    out[j["node"].get<std::string>()] = j["t"].get<double>();
  }
  return out;
}

}  // namespace

// One transport: CAF's round trip, then a two-robot team's peer messages, node to node.
nlohmann::json measure(const std::string& scheduler, int steps, bool tls, int gap_ms) {
  nlohmann::json out;
  auto dir = std::filesystem::temp_directory_path() /
             ("teamtree-claim-" + std::to_string(getpid()) + (tls ? "-tls" : "-plain"));
  std::filesystem::create_directories(dir);
  std::string certs = tls ? (dir / "certs").string() : "";
  if (tls) teamtree::net::make_team_certs(certs, "claim_bench", {"r1", "r2"});
  double rtt = raw_remote_rtt_us(scheduler, 220, certs, gap_ms);
  out["raw_caf_remote_rtt_us"] = rtt;
  out["raw_caf_one_way_us"] = rtt / 2;

  int base = free_port_base(3);
  std::string tree;
  for (int i = 0; i < steps; ++i) tree += (i ? " THEN b" : "b") + std::to_string(i);
  std::ofstream team(dir / "team.yaml");
  team << "team: claim_bench\ntask:\n  task: chain\n  tree: \"" << tree
       << "\"\n  defaults: {duration: 0.02, capabilities: [arm]}\n"
       << "robots:\n  - {id: r1, capabilities: [arm]}\n  - {id: r2}\n"
       << "world: {port: " << base << "}\nclock: {kind: real, speed: 1}\n";
  team.close();
  std::string exe = TEAMTREE_BINARY, file = (dir / "team.yaml").string();
  std::vector<std::string> transport =
      tls ? std::vector<std::string>{"--certs", certs} : std::vector<std::string>{"--insecure"};
  auto args = [&](std::vector<std::string> a) {
    a.insert(a.end(), transport.begin(), transport.end());
    return a;
  };
  pid_t world =
      spawn(args({exe, "world", "--team", file, "--scheduler", scheduler}), (dir / "world.log").string());
  pid_t r1 = spawn(args({exe, "robot", "--team", file, "--id", "r1", "-q", "--trace",
                         (dir / "r1.jsonl").string(), "--scheduler", scheduler}),
                   (dir / "r1.log").string());
  pid_t r2 = spawn(args({exe, "robot", "--team", file, "--id", "r2", "-q", "--trace",
                         (dir / "r2.jsonl").string(), "--scheduler", scheduler}),
                   (dir / "r2.log").string());
  int st1 = 0, st2 = 0;
  waitpid(r1, &st1, 0);
  waitpid(r2, &st2, 0);
  kill(world, SIGTERM);
  waitpid(world, nullptr, 0);
  auto ends = events((dir / "r1.jsonl").string(), "end");
  auto adopted = events((dir / "r2.jsonl").string(), "done");
  std::vector<double> lat;
  for (const auto& [node, t] : ends) {
    auto it = adopted.find(node);
    if (it != adopted.end()) lat.push_back((it->second - t) * 1e6);
  }
  std::sort(lat.begin(), lat.end());
  out["team_exit"] = {WEXITSTATUS(st1), WEXITSTATUS(st2)};
  out["samples"] = lat.size();
  double median = lat.empty() ? 0 : lat[lat.size() / 2];
  out["peer_message_one_way_median_us"] = median;
  out["peer_message_one_way_p90_us"] = lat.empty() ? 0 : lat[lat.size() * 9 / 10];
  out["ratio_to_raw_one_way"] = rtt > 0 ? median / (rtt / 2) : 0;
  std::filesystem::remove_all(dir);
  return out;
}

int main(int argc, char** argv) {
  std::string scheduler = "sharing", transport = "both";
  int steps = 40;
  int gap_ms = 2;  // between raw pings; the team's peer messages come every 20 ms
  for (int i = 1; i + 1 < argc; ++i) {
    if (!std::strcmp(argv[i], "--scheduler"))
      scheduler = argv[++i];
    else if (!std::strcmp(argv[i], "--steps"))
      steps = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--transport"))
      transport = argv[++i];
    else if (!std::strcmp(argv[i], "--raw-gap-ms"))
      gap_ms = std::atoi(argv[++i]);
  }
  nlohmann::json out;
  out["scheduler"] = scheduler;
  out["raw_gap_ms"] = gap_ms;
  if (transport != "tls") out["plain"] = measure(scheduler, steps, false, gap_ms);
  if (transport != "plain") out["tls"] = measure(scheduler, steps, true, gap_ms);
  if (out.contains("plain") && out.contains("tls")) {
    auto p = out["plain"]["peer_message_one_way_median_us"].get<double>();
    auto t = out["tls"]["peer_message_one_way_median_us"].get<double>();
    auto rp = out["plain"]["raw_caf_one_way_us"].get<double>();
    auto rt = out["tls"]["raw_caf_one_way_us"].get<double>();
    out["tls_cost"] = {{"peer_message_median_us", t - p},
                       {"raw_caf_one_way_us", rt - rp},
                       {"peer_message_ratio", p > 0 ? t / p : 0}};
  }
  std::cout << out.dump(2) << "\n";
}
