// A network partition (DESIGN.md §8, semantics.md §8): robots on separate "hosts" — each robot
// process and the world in a Linux network namespace of its own, all joined by veth pairs to a
// bridge in a hub namespace — and one robot cut off (its cable pulled: its port on the bridge
// down) for longer than the loss timeout, then healed. While split, each side goes on: the
// cut-off robot's teammates count it lost and take over the behavior it had in flight, and it
// counts them lost and keeps working. After the heal it links again and exchanges its whole
// state: no DONE is lost, the task completes, and the work done on both sides is counted as
// duplicates and reported (exit 3; 0 when none).
//
// Needs root (CAP_NET_ADMIN and CAP_SYS_ADMIN) and the `ip` command; skipped with a warning
// otherwise. The namespaces are this run's own (their names carry the test's pid and a random
// tag) and are deleted at the end, also when a check fails; those of a run that crashed are
// deleted by the next one.

#include <signal.h>
#include <unistd.h>

#include <catch2/catch.hpp>

#include "net_support.hpp"

using namespace teamtree::testing;
using namespace std::chrono_literals;

namespace {

std::string ip_binary() {
  for (const char* p : {"/usr/sbin/ip", "/sbin/ip", "/usr/bin/ip", "/bin/ip"})
    if (::access(p, X_OK) == 0) return p;
  return "";
}

// Runs a command to its end (within 20 s): its exit code, its stderr in `err`.
int run_command(const std::vector<std::string>& argv, const fs::path& dir, std::string* err = nullptr) {
  static int n = 0;
  auto tag = dir / ("cmd-" + std::to_string(++n));
  int code = -1;
  {
    process p(argv, tag.string() + ".out", tag.string() + ".err");
    auto c = p.wait(20s);
    code = c ? *c : -1;
    if (err) *err = p.err();
  }
  std::error_code ec;
  fs::remove(tag.string() + ".out", ec);
  fs::remove(tag.string() + ".err", ec);
  return code;
}

// The namespaces of one test run: a hub with a bridge, and one namespace a host, each with
// eth0 (10.77.0.<n>/24) wired to the bridge.
class netns_lab {
 public:
  netns_lab(std::vector<std::string> hosts, const fs::path& scratch)
      : hosts_(std::move(hosts)), scratch_(scratch) {
    ip_ = ip_binary();
    if (ip_.empty()) {
      why_ = "no 'ip' command (iproute2)";
      return;
    }
    if (::geteuid() != 0) {
      why_ = "not root: network namespaces need CAP_NET_ADMIN and CAP_SYS_ADMIN";
      return;
    }
    delete_stale();
    std::random_device rd;
    std::ostringstream p;
    p << "ttp" << ::getpid() << "x" << std::hex << (rd() & 0xffff);
    prefix_ = p.str();
    std::string err;
    if (ip({"netns", "add", hub()}, &err) != 0) {
      why_ = "cannot create a network namespace (ip netns add: " + err + ")";
      return;
    }
    made_.push_back(hub());
    if (!ok_ip({"-n", hub(), "link", "add", "br0", "type", "bridge"}) ||
        !ok_ip({"-n", hub(), "link", "set", "br0", "up"}))
      return;
    for (size_t i = 0; i < hosts_.size(); ++i) {
      const auto& h = hosts_[i];
      if (!ok_ip({"netns", "add", ns(h)})) return;
      made_.push_back(ns(h));
      if (!ok_ip({"-n", hub(), "link", "add", port(h), "type", "veth", "peer", "name", "eth0", "netns",
                  ns(h)}) ||
          !ok_ip({"-n", hub(), "link", "set", port(h), "master", "br0", "up"}) ||
          !ok_ip({"-n", ns(h), "addr", "add", address(i) + "/24", "dev", "eth0"}) ||
          !ok_ip({"-n", ns(h), "link", "set", "eth0", "up"}) ||
          !ok_ip({"-n", ns(h), "link", "set", "lo", "up"}))
        return;
    }
    ready_ = true;
  }
  ~netns_lab() {
    // Whatever still runs in them first (a process keeps no namespace alive once deleted, but
    // it must not outlive the test either).
    for (const auto& n : made_) {
      std::string out;
      {
        process p({ip_, "netns", "pids", n}, scratch_ / "pids.out", scratch_ / "pids.err");
        p.wait(10s);
        out = p.out();
      }
      std::istringstream in(out);
      for (pid_t pid; in >> pid;) {
        ::kill(pid, SIGKILL);
        ::kill(pid, SIGCONT);
      }
    }
    for (auto it = made_.rbegin(); it != made_.rend(); ++it) ip({"netns", "del", *it});
  }
  netns_lab(const netns_lab&) = delete;
  netns_lab& operator=(const netns_lab&) = delete;

  bool ready() const { return ready_; }
  bool permitted() const { return !prefix_.empty() && !made_.empty(); }
  const std::string& why() const { return why_; }
  const std::string& prefix() const { return prefix_; }
  std::string hub() const { return prefix_ + "-hub"; }
  std::string ns(const std::string& host) const { return prefix_ + "-" + host; }
  static std::string port(const std::string& host) { return "p-" + host; }
  static std::string address(size_t i) { return "10.77.0." + std::to_string(10 + i); }
  /// `launch --wrap`: every process in its host's namespace.
  std::string wrap() const { return ip_ + " netns exec " + prefix_ + "-{id}"; }

  /// Pulls (false) or plugs back (true) the cable of `host`: its port on the bridge.
  bool cable(const std::string& host, bool up) {
    return ok_ip({"-n", hub(), "link", "set", port(host), up ? "up" : "down"});
  }

 private:
  int ip(std::vector<std::string> args, std::string* err = nullptr) const {
    args.insert(args.begin(), ip_);
    return run_command(args, scratch_, err);
  }
  bool ok_ip(const std::vector<std::string>& args) {
    std::string err;
    if (ip(args, &err) == 0) return true;
    std::string cmd = "ip";
    for (const auto& a : args) cmd += " " + a;
    why_ = cmd + ": " + err;
    return false;
  }
  // Namespaces of earlier runs whose test process is gone ("ttp<pid>x<tag>-...").
  void delete_stale() {
    process p({ip_, "netns", "list"}, scratch_ / "list.out", scratch_ / "list.err");
    p.wait(10s);
    std::istringstream in(p.out());
    static const std::regex re(R"(^ttp([0-9]+)x[0-9a-f]+-\S+)");
    for (std::string l; std::getline(in, l);) {
      std::smatch m;
      if (!std::regex_search(l, m, re)) continue;
      pid_t pid = static_cast<pid_t>(std::stol(m[1]));
      if (pid == ::getpid() || ::kill(pid, 0) == 0) continue;
      ip({"netns", "del", l.substr(0, l.find(' '))});
    }
  }

  std::vector<std::string> hosts_;
  fs::path scratch_;
  std::string ip_, prefix_, why_;
  std::vector<std::string> made_;
  bool ready_ = false;
};

// The chaos team (configs/team_chaos_4robots.yaml: every behavior doable by every robot), its
// world and robots at the lab's addresses.
std::string partition_team(const net_team& t, const std::vector<std::string>& hosts) {
  std::string y = read_text(source_dir() / "configs" / "team_chaos_4robots.yaml");
  auto replace = [&](const std::string& from, const std::string& to) {
    auto at = y.find(from);
    REQUIRE(at != std::string::npos);
    y.replace(at, from.size(), to);
  };
  replace("team: chaos_quad", "team: chaos_cut");
  replace("  host: 127.0.0.1", "  host: " + netns_lab::address(0));
  for (size_t i = 1; i < hosts.size(); ++i)
    replace("{id: " + hosts[i] + "}", "{id: " + hosts[i] + ", host: " + netns_lab::address(i) + "}");
  return t.write("team.yaml", y);
}

// The launcher's lines of the robots, without their "[tag] " prefix, parsed.
std::vector<live_event> launch_events(const process& l) {
  static const std::regex tagged(R"(^\[(?:r[0-9]+)\] (.*)$)");
  std::ostringstream robots_only;
  std::istringstream in(l.out());
  for (std::string s; std::getline(in, s);) {
    std::smatch m;
    if (std::regex_match(s, m, tagged)) robots_only << m[1] << "\n";
  }
  return parse_events(robots_only.str());
}

bool has(const std::vector<live_event>& ev, const std::string& robot, const std::string& event,
         const std::string& label, double after = -1) {
  for (const auto& e : ev)
    if (e.robot == robot && e.event == event && (label.empty() || e.label == label) && e.t >= after)
      return true;
  return false;
}

}  // namespace

SCENARIO("a robot cut off by the network: both sides go on, the heal loses no DONE and counts the duplicates",
         "[net][processes][partition]") {
  const std::vector<std::string> hosts{"world", "r1", "r2", "r3", "r4"};
  const std::vector<std::string> peers{"r2", "r3", "r4"};
  const std::string victim = "r1";
  net_team t;
  netns_lab lab(hosts, t.dir());  // destroyed first: kills what runs in its namespaces, deletes them
  if (!lab.permitted()) {
    WARN("partition test skipped: " << lab.why());
    return;
  }
  INFO("namespaces " << lab.prefix() << "-*");
  REQUIRE(lab.ready());
  auto team = partition_team(t, hosts);
  auto json = (t.dir() / "team-report.json").string();
  auto& l = t.start("launch", {"launch", team, "--json", json, "--wrap", lab.wrap(), "--timeout", "120"});
  auto output = [&] { return t.output("launch"); };

  GIVEN("the team at work, the victim running a behavior every robot can do") {
    // Not an OR's child or the WHILE: the team needs exactly this one behavior done.
    static const std::set<std::string> skip{"fetch_near", "fetch_far", "paint_fast",
                                            "paint_slow", "pour",      "steady"};
    std::optional<live_event> running;
    wait_until(
        [&] {
          for (const auto& e : launch_events(l))
            if (e.robot == victim && e.event == "start" && !skip.count(e.label)) {
              running = e;
              return true;
            }
          return !l.running();
        },
        60s);
    INFO(output());
    REQUIRE(running);

    WHEN("its cable is pulled for longer than the loss timeout") {
      REQUIRE(lab.cable(victim, false));
      auto cut_at = clock_type::now();
      const double since = running->t;
      // Split: the peers lose it and one takes over its behavior; it loses them and goes on
      // (ends what it had, or starts more) on its own.
      bool split = wait_until(
          [&] {
            auto ev = launch_events(l);
            bool peers_lost = true, victim_lost = true, taken = false;
            for (const auto& p : peers) {
              peers_lost = peers_lost && has(ev, p, "lost", victim, since);
              victim_lost = victim_lost && has(ev, victim, "lost", p, since);
              taken = taken || has(ev, p, "start", running->label, since);
            }
            bool victim_goes_on = has(ev, victim, "end", running->label, since);
            for (const auto& e : ev)
              victim_goes_on = victim_goes_on || (e.robot == victim && e.event == "start" && e.t > since);
            // The cut lasts twice the loss timeout at least: the deliberate fault, not a wait.
            bool long_enough = seconds_d(clock_type::now() - cut_at).count() >= 2.0;
            return (peers_lost && victim_lost && taken && victim_goes_on && long_enough) || !l.running();
          },
          30s);
      double split_s = seconds_d(clock_type::now() - cut_at).count();
      INFO("split for " << split_s << " s; the victim was running " << running->label << " (" << running->node
                        << ")");
      INFO(output());
      auto ev = launch_events(l);
      {  // each side went on without the other (checked here: one run of the scenario)
        CHECK(split);
        CHECK(split_s >= 2.0);  // twice the loss timeout (1 s): both sides counted the other lost
        for (const auto& p : peers) {
          CHECK(has(ev, p, "lost", victim, since));
          CHECK(has(ev, victim, "lost", p, since));
        }
        bool taken = false;
        for (const auto& p : peers) taken = taken || has(ev, p, "start", running->label, since);
        CHECK(taken);
      }
      AND_WHEN("the cable is plugged back") {
        REQUIRE(lab.cable(victim, true));
        auto code = l.wait(100s);
        INFO(output());
        REQUIRE(code.has_value());
        auto r = read_json(json);
        REQUIRE(r.is_object());
        auto all = launch_events(l);
        THEN("it links again, the task is done, no DONE is lost, and every duplicate is counted") {
          // Linked again: a peer joined it, or it joined a peer, after the cut.
          bool relinked = false;
          for (const auto& p : peers)
            relinked =
                relinked || has(all, p, "joined", victim, since) || has(all, victim, "joined", p, since);
          CHECK(relinked);
          CHECK(r.value("outcome", "") == "done");
          CHECK(r["done_lost"].empty());
          CHECK(r["never"].empty());
          // The completions printed, exclusive behaviors only (all of this task's are).
          std::map<std::string, int> ends;
          for (const auto& e : all)
            if (e.event == "end") ++ends[e.node];
          int printed_dups = 0;
          for (const auto& [node, n] : ends) printed_dups += n > 1 ? n - 1 : 0;
          INFO("completions printed: " << describe(ends));
          int dups = r.value("duplicates", -1);
          CHECK(dups == printed_dups);
          int listed = 0;
          for (const auto& d : r["duplicated"]) {
            listed += static_cast<int>(d["by"].size()) - 1;
            CHECK(ends[d["node"].get<std::string>()] == static_cast<int>(d["by"].size()));
            CHECK(process::find_line(
                l.out(), std::regex("^  duplicated \\S+ \\(" + d["node"].get<std::string>() + "\\) by")));
          }
          CHECK(listed == dups);
          CHECK(*code == (dups > 0 ? 3 : 0));
          std::string which;
          for (const auto& d : r["duplicated"]) which += " " + d["name"].get<std::string>();
          WARN("partition: " << victim << " cut off for " << split_s << " s while it ran " << running->label
                             << "; makespan " << r.value("makespan", 0.0) << " s, duplicates " << dups
                             << (which.empty() ? "" : " (" + which.substr(1) + ")") << ", exit " << *code);
          CHECK(processes_mentioning(t.dir().string()).empty());
        }
      }
    }
  }
}
