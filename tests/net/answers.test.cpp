// "Nobody redoes what is done" across processes, for the rules of docs/semantics.md §5, "What a
// success waits for": a run of an exclusive behavior completes only once every teammate linked
// when it started has answered its claim (peer_ack_msg), or is lost; a contested claim must be
// gone first. All through `teamtree launch` (real processes on loopback, TLS), judged from the
// merged JSON report (`duplicates`, `duplicated`, `completions`, per robot `nodes`) and the
// merged trace (`end` events per leaf, who started what).
//
// 1. A teammate frozen (SIGSTOP, §8) before another robot starts an exclusive behavior cannot
//    answer that robot's claim: the run's success must wait — until the teammate is continued
//    (SIGCONT before the loss timeout), or until it is lost — and the frozen robot, back later,
//    must not complete that behavior as well. The freeze begins while a third robot does the first
//    step, so the teammate is linked when the run starts and has surely not answered.
// 2. Many short exclusive behaviors (an AND of 1-s leaves at speed 15–20: 50–67 ms of wall time,
//    shorter than a claim's way between processes on a loaded two-core machine) raced by 4–8
//    identical robot processes, which all end their runs together and then reach for the same
//    next leaf before they hear of each other: many conflicts, never a duplicate. Some launches
//    run beside busy threads, and in some one robot process at a time is paused (SIGSTOP) for
//    40–150 ms, far below the loss timeout and the freeze threshold: the late claims and answers
//    of a loaded machine, made on purpose. Run against the binary of commit 02f9049 (before the
//    two rules), the paused launches of 8 robots count 1–6 duplicates each and every scenario
//    here fails; with the rules they pass.

#include <signal.h>

#include <atomic>
#include <catch2/catch.hpp>
#include <iomanip>
#include <random>
#include <thread>

#include "net_support.hpp"

using namespace teamtree::testing;
using namespace std::chrono_literals;

namespace {

struct trace_event {
  double t = 0;
  std::string robot, node, name, event, detail;
};

std::vector<trace_event> read_trace(const fs::path& p, bool& header) {
  std::vector<trace_event> out;
  header = false;
  std::istringstream in(slurp(p));
  for (std::string line; std::getline(in, line);) {
    if (line.empty()) continue;
    auto j = nlohmann::json::parse(line, nullptr, false);
    if (j.is_discarded() || !j.is_object()) continue;
    if (j.value("event", "") == "task") {
      header = true;
      continue;
    }
    auto str = [&](const char* k) {
      return j.contains(k) && j[k].is_string() ? j[k].get<std::string>() : "";
    };
    out.push_back({j.value("t", -1.0), str("robot"), str("node"), str("name"), str("event"), str("detail")});
  }
  return out;
}

std::string text_of(const trace_event& e) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(3) << e.t << " " << e.robot << " " << e.event
    << (e.name.empty() ? "" : " " + e.name) << (e.node.empty() ? "" : " (" + e.node + ")")
    << (e.detail.empty() ? "" : ": " + e.detail);
  return s.str();
}

// The trace's events about leaves and robots (goals' statuses left out), one a line.
std::string excerpt_of(const std::vector<trace_event>& trace, size_t limit = 400) {
  std::string s;
  size_t n = 0;
  for (const auto& e : trace) {
    if (e.event == "active" || e.event == "inactive" ||
        (e.event == "done" && e.name.find('@') != std::string::npos))
      continue;
    if (++n > limit) {
      s += "  …\n";
      break;
    }
    s += "  " + text_of(e) + "\n";
  }
  return s;
}

// Launch's stdout lines ("[r1] [    4.45] r1 start x (0.1)") with their "[id] " prefix removed.
std::vector<live_event> launch_events(const std::string& out) {
  static const std::regex prefix(R"(^\[[A-Za-z0-9_]+\] )");
  std::string unprefixed;
  std::istringstream in(out);
  for (std::string l; std::getline(in, l);)
    unprefixed += std::regex_replace(l, prefix, "", std::regex_constants::format_first_only) + "\n";
  return parse_events(unprefixed);
}

bool printed(const process& l, const std::string& robot, const std::string& event, const std::string& label) {
  for (const auto& e : launch_events(l.out()))
    if (e.robot == robot && e.event == event && e.label == label) return true;
  return false;
}

// The state letter of /proc/PID/stat ('T' stopped, 'Z' zombie), or 0 when there is no such process.
char proc_state(pid_t pid) {
  std::string stat = slurp("/proc/" + std::to_string(pid) + "/stat");
  auto close = stat.rfind(')');
  if (close == std::string::npos || close + 2 >= stat.size()) return 0;
  return stat[close + 2];
}

bool exited(pid_t pid) {
  char s = proc_state(pid);
  return s == 0 || s == 'Z' || s == 'X';
}

// The pid of the `teamtree robot --id ID` child of the launcher `launcher`, within `timeout` (-1).
pid_t robot_pid(pid_t launcher, const std::string& id, seconds_d timeout) {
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

// A stopped child must not outlive a failed check stopped: SIGCONT on the way out.
struct continue_at_exit {
  pid_t pid = -1;
  ~continue_at_exit() {
    if (pid > 0) ::kill(pid, SIGCONT);
  }
};

// What one launch left: its exit code, the merged report and trace, its output.
struct launched {
  std::optional<int> code;
  nlohmann::json report;
  std::vector<trace_event> trace;
  bool trace_header = false;
  std::string output;
  double wall = 0;
};

void collect(net_team& t, process& l, launched& o, seconds_d timeout, clock_type::time_point started) {
  o.code = l.wait(timeout);
  o.wall = seconds_d(clock_type::now() - started).count();
  if (!o.code) l.signal(SIGINT);  // net_team's destructor kills what is left
  o.output = t.output("launch");
  o.report = read_json(t.dir() / "team-report.json");
  o.trace = read_trace(t.dir() / "team-trace.jsonl", o.trace_header);
}

std::vector<std::string> launch_args(const std::string& team, const net_team& t, const std::string& loss) {
  return {"launch",         team,
          "--json",         (t.dir() / "team-report.json").string(),
          "--trace",        (t.dir() / "team-trace.jsonl").string(),
          "--loss-timeout", loss,
          "--timeout",      "60"};
}

// node → robots, from the report's `completions`.
std::map<std::string, std::vector<std::string>> completions_of(const nlohmann::json& r) {
  std::map<std::string, std::vector<std::string>> out;
  if (r.is_object() && r.contains("completions") && r["completions"].is_object())
    for (const auto& [node, who] : r["completions"].items())
      for (const auto& w : who)
        if (w.is_string()) out[node].push_back(w.get<std::string>());
  return out;
}

// node → how many robots' `nodes` list it, over the report's robots.
std::map<std::string, int> robot_nodes_of(const nlohmann::json& r) {
  std::vector<std::vector<std::string>> lists;
  if (r.is_object() && r.contains("robots") && r["robots"].is_object())
    for (const auto& [id, rob] : r["robots"].items()) {
      std::vector<std::string> l;
      for (const auto& n : rob.value("nodes", nlohmann::json::array()))
        if (n.is_string()) l.push_back(n.get<std::string>());
      lists.push_back(l);
    }
  return count_nodes(lists);
}

std::map<std::string, std::vector<std::string>> enders_of(const std::vector<trace_event>& trace) {
  std::map<std::string, std::vector<std::string>> out;
  for (const auto& e : trace)
    if (e.event == "end") out[e.node].push_back(e.robot);
  return out;
}

std::string who_text(const std::map<std::string, std::vector<std::string>>& m) {
  std::string s;
  for (const auto& [n, who] : m) {
    s += n + ":";
    for (const auto& w : who) s += " " + w;
    s += "; ";
  }
  return s;
}

// A robot's trace must show no start of a leaf after that robot knew it DONE (its own end, or
// "done" adopted from a teammate): a start of a DONE leaf is refused (§5, "Starting").
std::vector<std::string> starts_after_done(const std::vector<trace_event>& trace) {
  std::set<std::pair<std::string, std::string>> done;  // (robot, node)
  std::vector<std::string> bad;
  for (const auto& e : trace) {
    if (e.node.empty()) continue;
    if (e.event == "end" || e.event == "done") done.insert({e.robot, e.node});
    if (e.event == "start" && done.count({e.robot, e.node})) bad.push_back(text_of(e));
  }
  return bad;
}

// Every check that "nothing was done twice" in one launch whose leaves are `leaves` (node id →
// the robot that must complete it, or "" for any): exit 0, done, 0 duplicates, `duplicated`
// empty, each leaf in `completions` with exactly one robot, in exactly one robot's `nodes`, and
// ended exactly once in the merged trace, by that robot.
void check_once(const launched& o, const std::map<std::string, std::string>& leaves, size_t robots) {
  INFO("launch took " << o.wall << " s of wall time");
  INFO("launch output:\n" << o.output);
  INFO("trace (leaves and robots):\n" << excerpt_of(o.trace));
  REQUIRE(o.code.has_value());
  REQUIRE(o.report.is_object());
  auto completions = completions_of(o.report);
  auto robot_nodes = robot_nodes_of(o.report);
  auto enders = enders_of(o.trace);
  INFO("report completions: " << who_text(completions));
  INFO("report robots' nodes: " << teamtree::testing::describe(robot_nodes));
  INFO("trace ends: " << who_text(enders));
  INFO("report duplicated: " << o.report.value("duplicated", nlohmann::json()).dump());
  CHECK(*o.code == 0);  // a duplicate is exit 3
  CHECK(o.report.value("outcome", "") == "done");
  CHECK(o.report.value("duplicates", -1) == 0);
  CHECK(o.report.value("duplicated", nlohmann::json()) == nlohmann::json::array());
  CHECK(o.report.value("never", nlohmann::json()) == nlohmann::json::array());
  CHECK(o.report.value("done_lost", nlohmann::json()) == nlohmann::json::array());
  CHECK(o.report.value("reports", -1) == static_cast<int>(robots));
  REQUIRE(o.trace_header);
  for (const auto& [node, who] : leaves) {
    INFO("leaf " << node);
    REQUIRE(completions.count(node) == 1);
    CHECK(completions.at(node).size() == 1);
    CHECK(robot_nodes[node] == 1);
    REQUIRE(enders.count(node) == 1);
    CHECK(enders.at(node).size() == 1);
    CHECK(enders.at(node) == completions.at(node));
    if (!who.empty()) CHECK(completions.at(node) == std::vector<std::string>{who});
  }
  CHECK(completions.size() == leaves.size());
  CHECK(enders.size() == leaves.size());
  auto bad = starts_after_done(o.trace);
  std::string bad_text;
  for (const auto& b : bad) bad_text += "  " + b + "\n";
  INFO("starts of a leaf its robot knew DONE:\n" << bad_text);
  CHECK(bad.empty());
}

std::vector<trace_event> events_of(const std::vector<trace_event>& trace, const std::string& robot,
                                   const std::string& event, const std::string& node_or_detail = "") {
  std::vector<trace_event> out;
  for (const auto& e : trace)
    if (e.robot == robot && e.event == event &&
        (node_or_detail.empty() || e.node == node_or_detail || e.detail == node_or_detail))
      out.push_back(e);
  return out;
}

// The frozen robot completed nothing: no `end` of its own in the trace, nothing in its report's
// `nodes`, and each run it started (after SIGCONT, before it noticed its freeze, on its stale
// view; §8 then lets a teammate that took the work keep it) ended in an abort or in the DONE
// adopted from a teammate, never in a completion. Such starts are told as a warning.
void check_completed_nothing(const launched& o, const std::string& robot) {
  INFO("trace (leaves and robots):\n" << excerpt_of(o.trace));
  CHECK(events_of(o.trace, robot, "end").empty());
  if (o.report.is_object() && o.report.contains("robots") && o.report["robots"].contains(robot))
    CHECK(o.report["robots"][robot].value("nodes", nlohmann::json::array()) == nlohmann::json::array());
  std::string starts;
  for (size_t i = 0; i < o.trace.size(); ++i) {
    const auto& s = o.trace[i];
    if (s.robot != robot || s.event != "start") continue;
    starts += "  " + text_of(s) + "\n";
    std::string how;
    for (size_t j = i + 1; j < o.trace.size() && how.empty(); ++j) {
      const auto& e = o.trace[j];
      if (e.robot == robot && e.node == s.node &&
          (e.event == "end" || e.event == "abort" || e.event == "done" || e.event == "fail"))
        how = e.event, starts += "    then " + text_of(e) + "\n";
    }
    INFO(robot << " started " << s.name << " at " << s.t << "; its run ended by: " << how);
    CHECK((how == "abort" || how == "done"));
  }
  if (!starts.empty()) WARN("the frozen robot " << robot << " started work after SIGCONT:\n" << starts);
}

// ---- 1. A teammate frozen while another robot's run would end -------------------------------

// r3 alone does prep and fin; r1 and r2 can both do x, r1 (lower index) takes it. At speed 2:
// prep 2 s of wall time (the freeze begins at its start), x 0.5 s, fin 1 s. prep is joint (one
// agent): a joint behavior's success waits for no answer, so prep ends on time whether or not
// r2 had answered its claim before the freeze, and r1 starts x with r2 frozen but linked.
constexpr double freeze_speed = 2;
constexpr double x_duration = 1;  // world s
const char* freeze_task = R"Y(task: answer_freeze
tree: "prep THEN x THEN fin"
behaviors:
  prep: {duration: 4, capabilities: [P], collaboration: joint, min_agents: 1, max_agents: 1}
  x: {duration: 1, capabilities: [X]}
  fin: {duration: 2, capabilities: [P]}
)Y";
const std::vector<std::string> freeze_robots{"{id: r1, capabilities: [X]}", "{id: r2, capabilities: [X]}",
                                             "{id: r3, capabilities: [P]}"};
const std::map<std::string, std::string> freeze_leaves{{"0.0", "r3"}, {"0.1", "r1"}, {"0.2", "r3"}};

// The launch of the freeze team, its robots linked and r2 stopped once prep has started.
struct frozen_team {
  net_team t{4};
  process* launch = nullptr;
  pid_t r2 = -1, r1 = -1, r3 = -1;
  continue_at_exit guard;
  clock_type::time_point started;
  clock_type::time_point stopped_at;

  explicit frozen_team(const std::string& name, const std::string& loss) {
    t.write("task.yaml", freeze_task);
    auto team = t.write_team("team.yaml", name, "task.yaml", freeze_robots, freeze_speed);
    started = clock_type::now();
    launch = &t.start("launch", launch_args(team, t, loss));
    r1 = robot_pid(launch->pid(), "r1", 20s);
    r2 = robot_pid(launch->pid(), "r2", 20s);
    r3 = robot_pid(launch->pid(), "r3", 20s);
    {
      INFO(t.output("launch"));
      REQUIRE(r1 > 0);
      REQUIRE(r2 > 0);
      REQUIRE(r3 > 0);
    }
    bool prep = wait_until([&] { return printed(*launch, "r3", "start", "prep"); }, 20s);
    {
      INFO(t.output("launch"));
      REQUIRE(prep);
      // The team starts together (§8): r2 is linked with both before prep starts.
      REQUIRE(printed(*launch, "r2", "joined", "r1"));
      REQUIRE(printed(*launch, "r2", "joined", "r3"));
      REQUIRE_FALSE(printed(*launch, "r1", "start", "x"));
    }
    guard.pid = r2;
    ::kill(r2, SIGSTOP);
    stopped_at = clock_type::now();
    bool stopped = wait_until([&] { return proc_state(r2) == 'T'; }, 5s);
    REQUIRE(stopped);
  }
};

}  // namespace

SCENARIO("across processes a success waits for a frozen teammate's answer, continued before the loss timeout",
         "[net][processes][answers][sigstop]") {
  GIVEN("prep THEN x THEN fin; r2 (able to do x) stopped while r3 does prep; loss timeout 8 s") {
    frozen_team ft("answer_freeze_cont", "8");
    auto& l = *ft.launch;
    WHEN("r1 starts x, x's run time passes with r2 still stopped, then r2 gets SIGCONT") {
      bool x_started = wait_until([&] { return printed(l, "r1", "start", "x"); }, 20s);
      auto seen_start = clock_type::now();
      {
        INFO(ft.t.output("launch"));
        REQUIRE(x_started);
      }
      // The stimulus, not a synchronization: leave r2 stopped for x's run time (0.5 s of wall
      // time) and a second more, so that r1's run would have ended well before r2 can answer.
      auto x_wall = seconds_d(x_duration / freeze_speed);
      wait_until([&] { return clock_type::now() - seen_start >= x_wall + 1s || !l.running(); }, x_wall + 2s);
      bool ended_while_frozen = printed(l, "r1", "end", "x");
      bool lost_while_frozen = printed(l, "r1", "lost", "r2");
      std::string output_at_cont = ft.t.output("launch");
      auto cont_at = clock_type::now();
      ::kill(ft.r2, SIGCONT);
      launched o;
      collect(ft.t, l, o, 40s, ft.started);

      THEN("r1's success waited for r2; the team ends done, every leaf once, r2 completed nothing") {
        INFO("output when r2 was continued:\n" << output_at_cont);
        INFO("r2 stopped for " << seconds_d(cont_at - ft.stopped_at).count() << " s of wall time");
        // The premise: a freeze shorter than the loss timeout, so r2 stays a linked teammate.
        REQUIRE_FALSE(lost_while_frozen);
        // r2 was stopped before r1's claim existed: it cannot have answered it.
        CHECK_FALSE(ended_while_frozen);
        check_once(o, freeze_leaves, 3);
        INFO("trace (leaves and robots):\n" << excerpt_of(o.trace));
        auto starts = events_of(o.trace, "r1", "start", "0.1");
        auto ends = events_of(o.trace, "r1", "end", "0.1");
        REQUIRE(starts.size() == 1);
        REQUIRE(ends.size() == 1);
        // World time when r2 was continued, at least: r1's start (exact, from the trace) plus the
        // wall time since the test saw its line (seen after it happened) times the speed.
        double cont_world = starts[0].t + seconds_d(cont_at - seen_start).count() * freeze_speed;
        INFO("r1 started x at " << starts[0].t << ", its run time ended at " << starts[0].t + x_duration
                                << ", r2 continued at world time >= " << cont_world << ", r1 ended x at "
                                << ends[0].t);
        CHECK(ends[0].t >= cont_world - 0.02);
        check_completed_nothing(o, "r2");
        CHECK(events_of(o.trace, "r1", "lost", "r2").empty());
        CHECK(events_of(o.trace, "r3", "lost", "r2").empty());
      }
      ft.t.check_clean();
    }
  }
}

SCENARIO(
    "across processes a success waits for a frozen teammate until it is lost, and the teammate back does "
    "not redo it",
    "[net][processes][answers][sigstop]") {
  GIVEN("prep THEN x THEN fin; r2 (able to do x) stopped while r3 does prep; loss timeout 4 s") {
    frozen_team ft("answer_freeze_lost", "4");
    auto& l = *ft.launch;
    WHEN("r2 stays stopped until r1 has ended x, then gets SIGCONT while r3 still does fin") {
      bool x_ended = wait_until([&] { return printed(l, "r1", "end", "x"); }, 30s);
      bool fin_started = printed(l, "r3", "start", "fin");
      bool fin_ended = printed(l, "r3", "end", "fin");
      ::kill(ft.r2, SIGCONT);
      {
        INFO(ft.t.output("launch"));
        REQUIRE(x_ended);
      }
      launched o;
      collect(ft.t, l, o, 40s, ft.started);

      THEN("r1 ended x only once it had lost r2; done, every leaf once, r2 completed nothing") {
        INFO("fin started / ended when r2 was continued: " << fin_started << " / " << fin_ended);
        check_once(o, freeze_leaves, 3);
        INFO("trace (leaves and robots):\n" << excerpt_of(o.trace));
        auto starts = events_of(o.trace, "r1", "start", "0.1");
        auto ends = events_of(o.trace, "r1", "end", "0.1");
        auto lost = events_of(o.trace, "r1", "lost", "r2");
        REQUIRE(starts.size() == 1);
        REQUIRE(ends.size() == 1);
        REQUIRE(!lost.empty());
        // r2 was linked when x started (it was stopped, not yet lost), so x's success waited for
        // its answer, which never came: it counted once r2 was lost, past x's own run time.
        CHECK(lost.front().t >= starts[0].t);
        CHECK(ends[0].t >= lost.front().t - 0.001);
        CHECK(ends[0].t > starts[0].t + x_duration + 0.1);
        check_completed_nothing(o, "r2");
        CHECK(!events_of(o.trace, "r2", "frozen").empty());
        CHECK(lost_in(o.report).count("r2") == 1);
      }
      ft.t.check_clean();
    }
  }
}

SCENARIO("a teammate frozen through a run's end and the team's end finds it done when it comes back",
         "[net][processes][answers][sigstop]") {
  GIVEN("prep THEN x THEN fin; r2 (able to do x) stopped while r3 does prep; loss timeout 4 s") {
    frozen_team ft("answer_freeze_after", "4");
    auto& l = *ft.launch;
    WHEN("r2 stays stopped until r1 and r3 have finished and exited, then gets SIGCONT") {
      bool others_gone = wait_until([&] { return exited(ft.r1) && exited(ft.r3); }, 40s);
      bool r2_still_stopped = proc_state(ft.r2) == 'T';
      ::kill(ft.r2, SIGCONT);
      {
        INFO(ft.t.output("launch"));
        REQUIRE(others_gone);
        REQUIRE(r2_still_stopped);
      }
      launched o;
      collect(ft.t, l, o, 40s, ft.started);

      THEN("r2 exits having completed nothing: done, every leaf once, no duplicate") {
        check_once(o, freeze_leaves, 3);
        INFO("trace (leaves and robots):\n" << excerpt_of(o.trace));
        check_completed_nothing(o, "r2");
        auto starts = events_of(o.trace, "r1", "start", "0.1");
        auto ends = events_of(o.trace, "r1", "end", "0.1");
        REQUIRE(starts.size() == 1);
        REQUIRE(ends.size() == 1);
        CHECK(ends[0].t > starts[0].t + x_duration + 0.1);  // it waited for r2's loss
        CHECK(!events_of(o.trace, "r2", "frozen").empty());
      }
      ft.t.check_clean();
    }
  }
}

// ---- 2. Many short exclusive behaviors raced by several processes ---------------------------

namespace {

// Busy threads in this process while a launch runs: a loaded machine, where claims between
// processes take longer than a short run.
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

 private:
  std::atomic<bool> stop_{false};
  std::vector<std::thread> threads_;
};

std::string many_task(int leaves) {
  std::string tree, behaviors;
  for (int i = 1; i <= leaves; ++i) {
    tree += (i > 1 ? " AND " : "") + ("j" + std::to_string(i));
    behaviors += "  j" + std::to_string(i) + ": {duration: 1}\n";
  }
  return "task: many_short\ntree: \"" + tree + "\"\nbehaviors:\n" + behaviors;
}

// The delays of a loaded machine, made on purpose: one robot process of the launch at a time is
// stopped (SIGSTOP) for 40–150 ms and continued, at random, while the team works — longer than a
// run (50–67 ms), far shorter than half the loss timeout (0.5 s), so nobody counts it frozen or
// lost: its claims, answers and DONE are just late. (These pauses are the stimulus; nothing
// waits on them.) Only children of the launcher that are robot processes are signalled.
class stutter {
 public:
  stutter(pid_t launcher, int robots, unsigned seed) : launcher_(launcher) {
    thread_ = std::thread([this, robots, seed] { run(robots, seed); });
  }
  ~stutter() {
    stop_ = true;
    thread_.join();
  }
  int pauses() const { return pauses_; }

 private:
  bool ours(pid_t p) const {
    std::istringstream st(slurp("/proc/" + std::to_string(p) + "/status"));
    for (std::string l; std::getline(st, l);)
      if (l.rfind("PPid:", 0) == 0) return std::stol(l.substr(5)) == launcher_ && !exited(p);
    return false;
  }
  void run(int robots, unsigned seed) {
    std::vector<pid_t> pids;
    for (int i = 1; i <= robots && !stop_; ++i) {
      pid_t p = robot_pid(launcher_, "r" + std::to_string(i), 10s);
      if (p > 0) pids.push_back(p);
    }
    if (pids.empty()) return;
    std::mt19937 gen(seed);
    std::uniform_int_distribution<size_t> who(0, pids.size() - 1);
    std::uniform_int_distribution<int> pause_ms(40, 150), gap_ms(10, 60);
    while (!stop_) {
      pid_t p = pids[who(gen)];
      if (!ours(p)) {
        if (std::none_of(pids.begin(), pids.end(), [&](pid_t q) { return ours(q); })) return;
        continue;
      }
      ::kill(p, SIGSTOP);
      ++pauses_;
      std::this_thread::sleep_for(std::chrono::milliseconds(pause_ms(gen)));
      ::kill(p, SIGCONT);
      std::this_thread::sleep_for(std::chrono::milliseconds(gap_ms(gen)));
    }
  }

  pid_t launcher_;
  std::atomic<bool> stop_{false};
  std::atomic<int> pauses_{0};
  std::thread thread_;
};

struct race_case {
  int robots;
  int leaves;
  double speed;
  int load_threads;
  bool stutter;
};

struct race_tally {
  int launches = 0, conflicts = 0, contested_leaves = 0, pauses = 0;
  double wall = 0;
};

void launch_race(const race_case& c, int rep, race_tally& tally) {
  net_team t(1 + c.robots);
  t.write("task.yaml", many_task(c.leaves));
  std::vector<std::string> robots;
  for (int i = 1; i <= c.robots; ++i) robots.push_back("r" + std::to_string(i));
  auto team = t.write_team("team.yaml", "many_short", "task.yaml", robots, c.speed);
  launched o;
  int pauses = 0;
  {
    cpu_load load(c.load_threads);
    auto started = clock_type::now();
    auto& l = t.start("launch", launch_args(team, t, "1"));
    std::optional<stutter> st;
    if (c.stutter) st.emplace(l.pid(), c.robots, 1234u + static_cast<unsigned>(rep));
    collect(t, l, o, 60s, started);
    if (st) pauses = st->pauses();
  }
  INFO("launch " << rep << ": " << c.robots << " robot processes, " << c.leaves << " leaves of 1 s, speed "
                 << c.speed << ", " << c.load_threads << " busy threads beside, "
                 << (c.stutter ? std::to_string(pauses) + " pauses of a robot process" : "no pauses"));
  std::map<std::string, std::string> leaves;
  for (int i = 0; i < c.leaves; ++i) leaves["0." + std::to_string(i)] = "";
  check_once(o, leaves, static_cast<size_t>(c.robots));
  // A leaf started by two robots or more: a race for it really happened.
  std::map<std::string, std::set<std::string>> starters;
  for (const auto& e : o.trace)
    if (e.event == "start") starters[e.node].insert(e.robot);
  int contested = 0;
  for (const auto& [n, who] : starters) contested += who.size() > 1 ? 1 : 0;
  ++tally.launches;
  tally.conflicts += std::max(0, o.report.value("conflicts", 0));
  tally.contested_leaves += contested;
  tally.wall += o.wall;
  tally.pauses += pauses;
  t.check_clean();
}

}  // namespace

SCENARIO("across processes many short exclusive behaviors raced by several robots are each done once",
         "[net][processes][answers][race]") {
  GIVEN("an AND of 1-s leaves, identical robot processes that end their runs together") {
    const std::vector<race_case> cases{
        {8, 40, 20, 0, false}, {6, 30, 15, 0, false}, {4, 24, 20, 1, false},
        {8, 60, 20, 0, true},  {6, 40, 15, 0, true},  {8, 60, 20, 1, true},
    };
    WHEN("it is launched "
         << cases.size()
         << " times, 4 to 8 processes, speed 15 to 20, some under CPU load, some with processes paused") {
      THEN("every launch: exit 0, done, 0 duplicates, every leaf completed once; and races did happen") {
        race_tally tally;
        for (size_t i = 0; i < cases.size(); ++i) launch_race(cases[i], static_cast<int>(i), tally);
        std::ostringstream s;
        s << tally.launches << " launches: " << tally.conflicts << " conflicts, " << tally.contested_leaves
          << " leaves started by two robots or more, " << tally.pauses << " pauses of a robot process, "
          << std::fixed << std::setprecision(1) << tally.wall << " s of wall time";
        WARN(s.str());
        INFO(s.str());
        // Without races this would test nothing: robots that all end together reach for the
        // same next leaf before they hear of each other.
        CHECK(tally.conflicts >= tally.launches);
        CHECK(tally.contested_leaves >= tally.launches);
      }
    }
  }
}
