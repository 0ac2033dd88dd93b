// ORs under load (docs/semantics.md §3 "A start the parent has not seen", §5 "What a success
// waits for": "Every teammate's answer" and "Two alternatives at once"; docs/design-notes.md, "A
// team in one process past what the machine follows" and "Two robots on two alternatives of one
// OR, each unaware"). Written from the docs by someone who did not write the runtime,
// adversarially: OR-heavy trees (ORs nested under THEN, AND, WHILE and ORs, alternatives that
// are goals, of different durations and suitabilities), teams of 1 to 300 robots that prefer
// different alternatives of the same OR and reach for them at the same instant, short jobs at
// high speed (so that claims and choices cross), alternatives that FAIL mid-run, odd inputs
// (one behavior as every alternative, instant jobs), a loaded machine (two busy loops beside
// the team in this process), and the `teamtree` binary pinned to one core beside a busy loop. What must hold
// every time (alternatives_checks.hpp): an OR completes one alternative and keeps to the one it has begun, no
// exclusive behavior is completed twice, no THEN step starts early, no stall, no duplicate reported; and the
// virtual clock gives the same trace for 1 and 2 threads. Every real-clock run has a deadline.

#include <fcntl.h>
#include <sched.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "../run/bounded_run.hpp"
#include "alternatives_checks.hpp"
#include "relay_checks.hpp"
#include "team_support.hpp"

extern char** environ;

using namespace teamtree::testing::team;
namespace alt = teamtree::testing::team::alternatives;
using teamtree::testing::temp_dir;

namespace {

constexpr double deadline_s = 60;

// ---------------------------------------------------------------------------------------------
// Scenarios.

/// `copies` roots, copy q of shape q % 4 (behavior names suffixed _q):
///   0: (a OR b OR c) THEN ((d THEN e) OR (f AND g) OR h) THEN (i OR (j WHILE keep))
///   1: ((a OR (b THEN c)) AND (d OR e)) THEN (((f OR g) WHILE keep) OR h)
///   2: (a THEN (b OR c OR d)) AND ((e OR f) THEN (g OR (h AND i) OR (j THEN k)))
///   3: ((a OR b) AND (c OR d) AND (e OR f)) THEN (g OR h OR (i OR j))
/// Short durations (0.05 to 0.8 world s, drawn from `seed`), some behaviors more suitable than
/// others; `keep_q` maintains `held_q` (false at first) on a resource of its own. Robots r1…rR
/// with speeds 1, 1.25, 0.8 in turn; robot i prefers (suitability 3) the second alternative's
/// first behavior of each copy when i % 3 == 1, the third's when i % 3 == 2: teammates reach for
/// different alternatives of one OR at the same moment. With `go`, every behavior waits for the
/// world predicate `go`, set at t = 0.5 for everyone at once (a burst).
std::string or_heavy_yaml(int copies, int robots, std::uint32_t seed, bool go = false) {
  static const char* shapes[] = {
      "(a OR b OR c) THEN ((d THEN e) OR (f AND g) OR h) THEN (i OR (j WHILE keep))",
      "((a OR (b THEN c)) AND (d OR e)) THEN (((f OR g) WHILE keep) OR h)",
      "(a THEN (b OR c OR d)) AND ((e OR f) THEN (g OR (h AND i) OR (j THEN k)))",
      "((a OR b) AND (c OR d) AND (e OR f)) THEN (g OR h OR (i OR j))",
  };
  // Per shape: the names robots of class 1 and 2 prefer.
  static const char* prefer1[] = {"b", "b", "c", "b"};
  static const char* prefer2[] = {"c", "h", "d", "d"};
  static const double durations[] = {0.05, 0.1, 0.2, 0.4, 0.8};
  static const double suits[] = {1, 1, 1, 0.5, 2};
  std::mt19937 rng(seed);
  auto pick = [&](int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng); };
  std::ostringstream tree, behaviors, world;
  for (int q = 0; q < copies; ++q) {
    std::string shape = shapes[q % 4], out;
    std::set<std::string> names;
    for (size_t k = 0; k < shape.size();) {
      if (std::isalpha(static_cast<unsigned char>(shape[k]))) {
        size_t e = k;
        while (e < shape.size() && std::isalpha(static_cast<unsigned char>(shape[e]))) ++e;
        std::string w = shape.substr(k, e - k);
        if (w == "OR" || w == "AND" || w == "THEN" || w == "WHILE") {
          out += w;
        } else {
          out += w + "_" + std::to_string(q);
          names.insert(w);
        }
        k = e;
      } else {
        out += shape[k++];
      }
    }
    tree << (q ? ", " : "") << "\"" << out << "\"";
    for (const auto& w : names) {
      std::string name = w + "_" + std::to_string(q);
      if (w == "keep") {
        behaviors << "    " << name << ": {kind: maintain, condition: held_" << q
                  << ", duration: 0.1, resources: [hand]" << (go ? ", preconditions: [go]" : "") << "}\n";
        world << ", held_" << q << ": false";
        continue;
      }
      behaviors << "    " << name << ": {duration: " << durations[pick(5)]
                << ", suitability: " << suits[pick(5)] << (go ? ", preconditions: [go]" : "") << "}\n";
    }
  }
  std::ostringstream y;
  y << "scenario: or_heavy\ntask:\n  task: or_heavy\n  tree: [" << tree.str() << "]\n  behaviors:\n"
    << behaviors.str() << "robots:\n";
  for (int i = 0; i < robots; ++i) {
    static const double speeds[] = {1, 1.25, 0.8};
    y << "  - {id: r" << i + 1 << ", speed: " << speeds[i % 3];
    if (i % 3) {
      y << ", suitability: {";
      for (int q = 0; q < copies; ++q)
        y << (q ? ", " : "") << (i % 3 == 1 ? prefer1 : prefer2)[q % 4] << "_" << q << ": 3";
      y << "}";
    }
    y << "}\n";
  }
  y << "world: {predicates: {go: false" << world.str() << "}}\n";
  if (go) y << "events: [{at: 0.5, set: {go: true}}]\n";
  return y.str();
}

std::set<std::string> keeps(int copies) {
  std::set<std::string> out;
  for (int q = 0; q < copies; ++q)
    if (q % 4 == 0 || q % 4 == 1) out.insert("keep_" + std::to_string(q));
  return out;
}

/// A burst of ORs: at t = 0.5 (`go`, heard by every robot at once) twelve ORs of three equal
/// alternatives become possible together, then six ORs whose alternatives are a leaf, a THEN and
/// an AND. Robot i prefers alternative i % 3 of every OR of the first wave (suitability 2), so
/// that robots that decide in the same instant take different alternatives of one OR.
/// `identical`: no preferences (the team comes from -n).
std::string burst_yaml(int robots, bool identical = false) {
  std::ostringstream tree, beh, rob;
  tree << "(";
  for (int k = 0; k < 12; ++k) tree << (k ? " AND " : "") << "(a" << k << " OR b" << k << " OR c" << k << ")";
  tree << ") THEN (";
  for (int k = 0; k < 6; ++k)
    tree << (k ? " AND " : "") << "(x" << k << " OR (y" << k << " THEN z" << k << ") OR (u" << k << " AND v"
         << k << "))";
  tree << ")";
  for (int i = 0; i < robots && !identical; ++i) {
    rob << "  - {id: r" << i + 1;
    if (i % 3) {
      rob << ", suitability: {";
      for (int k = 0; k < 12; ++k) rob << (k ? ", " : "") << (i % 3 == 1 ? "b" : "c") << k << ": 2";
      rob << "}";
    }
    rob << "}\n";
  }
  std::ostringstream y;
  y << "scenario: or_burst\ntask:\n  task: or_burst\n  tree: \"" << tree.str() << "\"\n"
    << "  defaults: {duration: 0.2}\n  behaviors:\n";
  for (int k = 0; k < 12; ++k)
    for (const char* p : {"a", "b", "c"}) y << "    " << p << k << ": {duration: 0.2, preconditions: [go]}\n";
  y << "robots:\n" << (identical ? std::string("  - {id: r1}\n") : rob.str());
  y << "world: {predicates: {go: false}}\nevents: [{at: 0.5, set: {go: true}}]\n";
  return y.str();
}

/// Each alternative for robots of its own (capabilities C1…C4, `per` robots each), all possible
/// at t = 0.5: every alternative is started at the same moment by someone. Alternatives: a THEN,
/// an AND, a leaf, and a WHILE whose x is an OR.
std::string capability_race_yaml(int per) {
  std::ostringstream y;
  y << "scenario: cap_race\ntask:\n  task: cap_race\n"
       "  tree: \"((x1 THEN y1) OR (x2 AND y2) OR x3 OR ((x4 OR y4) WHILE keep4)) THEN fin\"\n"
       "  behaviors:\n"
       "    x1: {duration: 0.1, capabilities: [C1], preconditions: [go]}\n"
       "    y1: {duration: 0.1, capabilities: [C1]}\n"
       "    x2: {duration: 0.1, capabilities: [C2], preconditions: [go]}\n"
       "    y2: {duration: 0.1, capabilities: [C2], preconditions: [go]}\n"
       "    x3: {duration: 0.05, capabilities: [C3], preconditions: [go]}\n"
       "    x4: {duration: 0.05, capabilities: [C4]}\n"
       "    y4: {duration: 0.05, capabilities: [C4]}\n"
       "    keep4: {kind: maintain, condition: held, duration: 0.05, capabilities: [C4], resources: [hand], "
       "preconditions: [go]}\n"
       "    fin: {duration: 0.1}\n"
       "robots:\n";
  for (int k = 1; k <= 4; ++k)
    for (int i = 0; i < per; ++i) y << "  - {id: r" << k << "_" << i << ", capabilities: [C" << k << "]}\n";
  y << "world: {predicates: {go: false, held: false}}\nevents: [{at: 0.5, set: {go: true}}]\n";
  return y.str();
}

/// i OR (j WHILE keep): i for one robot, j and keep for the other; both possible at t = 0.5. The
/// WHILE is the cheaper alternative, i the first: if keep achieves its condition before its
/// robot hears of i, the OR (which keeps i, the lower id) releases keep — it ends DONE (§6) —
/// and then a DONE part of the second alternative must not make the OR complete it as well.
const char* keep_race_yaml = R"Y(scenario: keep_race
task:
  task: keep_race
  tree: "(i OR (j WHILE keep)) THEN fin"
  behaviors:
    i: {duration: 0.6, capabilities: [I], preconditions: [go]}
    j: {duration: 0.2, capabilities: [J]}
    keep: {kind: maintain, condition: held, duration: 0.01, capabilities: [J], resources: [hand], preconditions: [go]}
    fin: {duration: 0.1}
robots:
  - {id: r1, capabilities: [I]}
  - {id: r2, capabilities: [J]}
world: {predicates: {go: false, held: false}}
events: [{at: 0.5, set: {go: true}}]
)Y";

/// Alternatives that FAIL mid-run: bad always fails (FAILED after its retries), so its
/// alternative fails before x can start; the second alternative completes p, then bad2 FAILS:
/// an alternative with a DONE part that FAILED, after which the OR must turn to another. good
/// and slow are left; the second root's OR has only failing alternatives under an AND.
const char* failing_yaml = R"Y(scenario: or_failing
task:
  task: or_failing
  tree: ["((bad THEN x) OR (p THEN bad2) OR good OR slow) THEN (fin1 OR fin2)", "(q1 OR ((w1 OR w2) AND flaky)) THEN tail"]
  behaviors:
    bad: {duration: 0.1, failure_rate: 1.0, max_retries: 1}
    x: {duration: 0.1}
    p: {duration: 0.05}
    bad2: {duration: 0.1, failure_rate: 1.0, max_retries: 1}
    good: {duration: 0.6}
    slow: {duration: 3}
    fin1: {duration: 0.2}
    fin2: {duration: 0.2}
    q1: {duration: 0.5, failure_rate: 1.0, max_retries: 2}
    w1: {duration: 0.1}
    w2: {duration: 0.1}
    flaky: {duration: 0.1, failure_rate: 0.5, max_retries: 30}
    tail: {duration: 0.1}
robots: [{id: r1}]
seed: 4
)Y";

/// Every alternative FAILS: the task fails (not a stall), and what comes after never starts.
const char* all_fail_yaml = R"Y(scenario: or_all_fail
task:
  task: or_all_fail
  tree: "((bad1 THEN n1) OR bad2 OR (ok THEN bad3)) THEN never"
  behaviors:
    bad1: {duration: 0.1, failure_rate: 1.0, max_retries: 1}
    n1: {duration: 0.1}
    bad2: {duration: 0.2, failure_rate: 1.0, max_retries: 1}
    ok: {duration: 0.05}
    bad3: {duration: 0.1, failure_rate: 1.0, max_retries: 1}
    never: {duration: 0.1}
robots: [{id: r1}]
)Y";

/// Odd inputs: one behavior as every alternative of an OR (each place its own node), a nested
/// OR in parentheses inside an OR, an instant job (duration 0) against an instant condition,
/// condition alternatives that wait for the world.
const char* odd_yaml = R"Y(scenario: or_odd
task:
  task: or_odd
  tree: ["(a OR a OR a) THEN ((z0 OR now) AND (a OR (a OR a)))", "(wait OR (a THEN a)) THEN (now OR z0 OR a)"]
  behaviors:
    a: {duration: 0.1}
    z0: {duration: 0}
    now: {kind: condition, condition: yes}
    wait: {kind: condition, condition: later}
robots: [{id: r1}]
world: {predicates: {yes: true, later: false}}
events: [{at: 0.3, set: {later: true}}]
)Y";

// ---------------------------------------------------------------------------------------------
// Checks.

struct judged {
  alt::ltrace trace;
  size_t ors = 0;
};

/// Everything alternatives_checks.hpp checks, plus the report's own figures: the outcome,
/// duplicates, every change heard once (messages between robots a multiple of R − 1: every
/// claim, choice and answer is one delivery, §4/§5).
judged check_run(const run_result& r, const std::set<std::string>& maintenance, bool virtual_run,
                 ts::outcome expected = ts::outcome::done) {
  judged j;
  j.trace = alt::parse_trace(r.jsonl());
  INFO("outcome " << ts::to_string(r.report.result) << " (" << r.report.reason << "), makespan "
                  << r.report.makespan << ", conflicts " << r.report.conflicts << ", duplicates "
                  << r.report.duplicates << ", " << r.report.robots.size() << " robots");
  CHECK(r.report.result == expected);
  CHECK(r.report.duplicates == 0);
  alt::check_options o;
  o.done = r.report.result == ts::outcome::done;
  o.maintenance = maintenance;
  o.one_start_per_or = virtual_run;
  j.ors = alt::check_alternatives(j.trace, o);
  CHECK(j.ors > 0);
  relay::check_heard_once(r, virtual_run && r.report.result == ts::outcome::done);
  if (virtual_run) CHECK(r.report.conflicts == 0);
  return j;
}

/// §7: the virtual clock gives the same trace and report (wall figures and message counts aside)
/// for 1 and 2 threads.
void check_deterministic(const tt::scenario_spec& spec, const run_result& one, int robots = 0) {
  for (int rep = 0; rep < 2; ++rep) {
    auto two = run_bounded(spec, options(virtual_clock, robots, 2, spec.seed), deadline_s);
    INFO("2 threads, repeat " << rep
                              << "; first difference: " << relay::first_difference(one.jsonl(), two.jsonl()));
    CHECK(one.jsonl() == two.jsonl());
    CHECK(comparable_json(one.report, false).dump() == comparable_json(two.report, false).dump());
  }
}

// ---------------------------------------------------------------------------------------------
// Child processes (the CLI under load).

struct child {
  pid_t pid = -1;
  child() = default;
  child(const child&) = delete;
  child& operator=(const child&) = delete;
  ~child() { stop(); }
  void stop() {
    if (pid > 0) {
      kill(pid, SIGKILL);
      int st = 0;
      waitpid(pid, &st, 0);
      pid = -1;
    }
  }
};

pid_t spawn(const std::vector<std::string>& args, const std::string& out, const std::string& err) {
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&fa, STDOUT_FILENO, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&fa, STDERR_FILENO, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  std::vector<std::string> a = args;
  std::vector<char*> argv;
  for (auto& s : a) argv.push_back(s.data());
  argv.push_back(nullptr);
  pid_t pid = -1;
  int rc = posix_spawn(&pid, argv[0], &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  REQUIRE(rc == 0);
  return pid;
}

}  // namespace

// =============================================================================================

SCENARIO("OR-heavy trees on the real clock at high speed: one alternative each, nothing twice, no step early",
         "[team][or][alternatives][real]") {
  temp_dir dir;
  struct variant {
    int copies, robots, threads;
    double speed;
  };
  // Teams of 1, 2, 10, 100, 300; 1 and 2 threads; speed 50 (claim window 0.5 world s) and 200
  // (2 world s: every job here is shorter than it and waits it out).
  for (auto v : {variant{4, 1, 2, 200}, variant{4, 2, 1, 200}, variant{4, 2, 2, 50}, variant{4, 10, 1, 50},
                 variant{4, 10, 2, 200}, variant{8, 100, 1, 200}, variant{8, 100, 2, 50},
                 variant{4, 300, 2, 200}, variant{4, 300, 1, 50}}) {
    WHEN(v.copies << " copies, " << v.robots << " robots, " << v.threads << " thread(s), speed " << v.speed) {
      auto spec = scenario_from(dir, or_heavy_yaml(v.copies, v.robots, 7));
      auto r = run_bounded(spec, options(real_clock, 0, v.threads, 1, v.speed), deadline_s);
      THEN("every OR completes one alternative, keeps to the one begun; nothing twice; THEN order kept") {
        check_run(r, keeps(v.copies), false);
      }
    }
  }
}

SCENARIO("a burst of ORs for everyone at once, teammates preferring different alternatives (real clock)",
         "[team][or][alternatives][real][burst]") {
  temp_dir dir;
  struct variant {
    int robots, threads;
    double speed;
    int repeats;
    bool identical;
  };
  for (auto v : {variant{10, 1, 200, 2, false}, variant{10, 2, 50, 2, false}, variant{100, 2, 200, 2, false},
                 variant{100, 1, 50, 1, false}, variant{300, 2, 200, 2, false},
                 variant{300, 1, 200, 1, false}, variant{300, 2, 50, 1, true}}) {
    WHEN(v.robots << (v.identical ? " identical" : "") << " robots, " << v.threads << " thread(s), speed "
                  << v.speed) {
      auto spec = scenario_from(dir, burst_yaml(v.robots, v.identical));
      THEN("every OR completes one alternative; nothing twice; conflicts are counted aborts") {
        for (int rep = 0; rep < v.repeats; ++rep) {
          INFO("repeat " << rep);
          auto r = run_bounded(spec, options(real_clock, v.identical ? v.robots : 0, v.threads, 1, v.speed),
                               deadline_s);
          check_run(r, {}, false);
          CHECK(static_cast<size_t>(r.report.conflicts) == aborts_with(r, "conflict"));
        }
      }
    }
  }
}

SCENARIO("every alternative started at once by robots able to run only it (real clock, high speed)",
         "[team][or][alternatives][real][race]") {
  temp_dir dir;
  for (int per : {1, 5}) {
    auto spec = scenario_from(dir, capability_race_yaml(per));
    for (int threads : {1, 2}) {
      WHEN(per << " robot(s) per alternative, " << threads << " thread(s), speed 200, 8 runs") {
        THEN("one alternative completes each time, and the other alternatives complete no step") {
          for (int rep = 0; rep < 8; ++rep) {
            INFO("run " << rep);
            auto r = run_bounded(spec, options(real_clock, 0, threads, 1, 200), deadline_s);
            check_run(r, {"keep4"}, false);
            CHECK(r.count("fin", "end") == 1);
          }
        }
      }
    }
  }
  GIVEN("i OR (j WHILE keep) with i and the WHILE on different robots") {
    auto spec = scenario_from(dir, keep_race_yaml);
    for (double speed : {50.0, 200.0})
      for (int threads : {1, 2}) WHEN("speed " << speed << ", " << threads << " thread(s), 6 runs") {
          THEN("i or j completes, never both; keep released at most once") {
            for (int rep = 0; rep < 6; ++rep) {
              INFO("run " << rep);
              auto r = run_bounded(spec, options(real_clock, 0, threads, 1, speed), deadline_s);
              auto j = check_run(r, {"keep"}, false);
              INFO(alt::leaf_log(j.trace));
              CHECK(r.count("i", "end") + r.count("j", "end") == 1);
              CHECK(r.count("keep", "released") <= 1);
            }
          }
        }
  }
}

SCENARIO("virtual clock: the same OR-heavy runs are race-free and give one trace for 1 and 2 threads",
         "[team][or][alternatives][virtual][determinism]") {
  temp_dir dir;
  struct named {
    std::string what;
    std::string yaml;
    std::set<std::string> maintenance;
    int robots = 0;
  };
  std::vector<named> cases{
      {"4 copies, 2 robots", or_heavy_yaml(4, 2, 7), keeps(4)},
      {"4 copies, 10 robots", or_heavy_yaml(4, 10, 7), keeps(4)},
      {"8 copies, 100 robots, a burst at t=0.5", or_heavy_yaml(8, 100, 11, true), keeps(8)},
      {"the OR burst, 100 robots", burst_yaml(100), {}},
      {"the OR burst, 300 identical robots", burst_yaml(300, true), {}, 300},
      {"every alternative at once, 5 robots each", capability_race_yaml(5), {"keep4"}},
      {"i OR (j WHILE keep)", keep_race_yaml, {"keep"}},
  };
  for (const auto& c : cases) {
    GIVEN(c.what) {
      auto spec = scenario_from(dir, c.yaml);
      auto one = run_bounded(spec, options(virtual_clock, c.robots, 1, spec.seed), deadline_s);
      THEN("one alternative of each OR is ever started and completed; 2 threads twice give the same trace") {
        check_run(one, c.maintenance, true);
        check_deterministic(spec, one, c.robots);
      }
    }
  }
}

SCENARIO("alternatives that FAIL mid-run: the OR turns to another, and completes one",
         "[team][or][alternatives][failed]") {
  temp_dir dir;
  auto spec = scenario_from(dir, failing_yaml);
  for (int robots : {1, 10, 100}) {
    GIVEN(robots << " robots, virtual clock") {
      auto one = run_bounded(spec, options(virtual_clock, robots, 1, spec.seed), deadline_s);
      THEN("bad and bad2 FAILED, x never starts, good or slow completes; 2 threads give the same trace") {
        check_run(one, {}, true);
        CHECK(one.count("x", "start") == 0);
        CHECK(one.count("good", "end") + one.count("slow", "end") == 1);
        CHECK(one.count("q1", "end") == 0);
        check_deterministic(spec, one, robots);
      }
    }
    for (int threads : {1, 2})
      GIVEN(robots << " robots, real clock at speed 100, " << threads << " thread(s)") {
        auto r = run_bounded(spec, options(real_clock, robots, threads, spec.seed, 100), deadline_s);
        THEN("the same verdict") {
          check_run(r, {}, false);
          CHECK(r.count("x", "start") == 0);
          CHECK(r.count("good", "end") + r.count("slow", "end") == 1);
          CHECK(r.count("q1", "end") == 0);
        }
      }
  }
  auto none = scenario_from(dir, all_fail_yaml, "all_fail.yaml");
  for (int robots : {1, 10, 100})
    for (auto clock : {virtual_clock, real_clock})
      GIVEN("every alternative fails; " << robots << " robots, " << clock_name(clock) << " clock") {
        auto r = run_bounded(none, options(clock, robots, 2, 1, 100), deadline_s);
        THEN("the task fails (not stalled), and the step after the OR never starts") {
          check_run(r, {}, clock == virtual_clock, ts::outcome::failed);
          CHECK(r.count("never", "start") == 0);
          CHECK(r.count("n1", "start") == 0);
        }
      }
}

SCENARIO("odd inputs: one behavior as every alternative, nested ORs, instant jobs and conditions",
         "[team][or][alternatives][odd]") {
  temp_dir dir;
  auto spec = scenario_from(dir, odd_yaml);
  for (int robots : {1, 2, 10, 100}) {
    GIVEN(robots << " robots, virtual clock") {
      auto one = run_bounded(spec, options(virtual_clock, robots, 1), deadline_s);
      THEN("one alternative each; 2 threads give the same trace") {
        check_run(one, {}, true);
        check_deterministic(spec, one, robots);
      }
    }
    GIVEN(robots << " robots, real clock at speed 200, 2 threads, 3 runs") {
      for (int rep = 0; rep < 3; ++rep) {
        INFO("run " << rep);
        auto r = run_bounded(spec, options(real_clock, robots, 2, 1, 200), deadline_s);
        check_run(r, {}, false);
      }
    }
  }
}

SCENARIO("a loaded machine: OR-heavy trees and the burst in this process beside two busy loops",
         "[team][or][alternatives][real][overload]") {
  // The docs' guards are for a machine that runs the team late (design-notes, "A team in one
  // process past what the machine follows"): here two busy loops, one per core of this 2-core
  // machine, compete with the team's scheduler threads. 12 runs, about 8 s.
  temp_dir dir;
  auto heavy = scenario_from(dir, or_heavy_yaml(4, 300, 7), "heavy.yaml");
  auto burst = scenario_from(dir, burst_yaml(300), "burst.yaml");
  child busy1, busy2;
  busy1.pid = spawn({"/bin/sh", "-c", "while :; do :; done"}, "/dev/null", "/dev/null");
  busy2.pid = spawn({"/bin/sh", "-c", "while :; do :; done"}, "/dev/null", "/dev/null");
  struct variant {
    bool heavy;
    int threads;
    double speed;
  };
  int k = 0;
  for (int round = 0; round < 3; ++round)
    for (auto v :
         {variant{true, 1, 50}, variant{true, 2, 200}, variant{true, 2, 50}, variant{false, 2, 200}}) {
      ++k;
      INFO("run " << k << ": " << (v.heavy ? "4 OR-heavy copies" : "the OR burst") << ", 300 robots, "
                  << v.threads << " thread(s), speed " << v.speed << ", beside two busy loops");
      auto r =
          run_bounded(v.heavy ? heavy : burst, options(real_clock, 0, v.threads, 1, v.speed), deadline_s);
      check_run(r, v.heavy ? keeps(4) : std::set<std::string>{}, false);
    }
  busy1.stop();
  busy2.stop();
}

namespace {
// The first CPU this process may run on: a container may not allow CPU 0.
std::string first_allowed_cpu() {
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof set, &set) == 0)
    for (int c = 0; c < CPU_SETSIZE; ++c)
      if (CPU_ISSET(c, &set)) return std::to_string(c);
  return "0";
}
}  // namespace

SCENARIO("the teamtree binary pinned to one core beside a busy loop: ORs and jobs still done once",
         "[team][or][alternatives][real][overload][cli]") {
  // docs/design-notes.md: under this load (300 robots, 2 threads on one core beside a busy loop)
  // one robot completed all three alternatives of an OR one after another, and a job was
  // completed twice; the two guards and the OR choices were made for it. Bounded (at most 40 s):
  // at most 12 runs (about 1.5 s each), none begun after 25 s, each killed at 15 s (a hang).
  temp_dir dir;
  const std::string hetero = dir.write("burst_hetero.yaml", burst_yaml(300));
  const std::string uniform = dir.write("burst_uniform.yaml", burst_yaml(1, true));
  const std::string heavy = dir.write("heavy.yaml", or_heavy_yaml(4, 300, 7, true));
  struct variant {
    std::string file;
    int robots;  // 0: the file's team
    double speed;
    std::set<std::string> maintenance;
  };
  std::vector<variant> variants;
  for (int round = 0; round < 2; ++round)
    for (const auto& v : std::vector<variant>{{heavy, 0, 200, keeps(4)},
                                              {hetero, 0, 200, {}},
                                              {uniform, 300, 200, {}},
                                              {heavy, 0, 100, keeps(4)},
                                              {hetero, 0, 50, {}},
                                              {uniform, 300, 50, {}}})
      variants.push_back(v);
  const std::string cpu = first_allowed_cpu();
  child busy;
  busy.pid = spawn({"/usr/bin/taskset", "-c", cpu, "/bin/sh", "-c", "while :; do :; done"},
                   (dir.path() / "busy.out").string(), (dir.path() / "busy.err").string());
  const auto began = std::chrono::steady_clock::now();
  int k = 0;
  for (const auto& v : variants) {
    if (std::chrono::steady_clock::now() - began > std::chrono::seconds(25)) {
      WARN("overload runs stopped after " << k << " of " << variants.size() << " (40-s budget)");
      break;
    }
    const std::string trace = (dir.path() / ("trace" + std::to_string(k) + ".jsonl")).string();
    const std::string json = (dir.path() / ("report" + std::to_string(k) + ".json")).string();
    std::vector<std::string> args{"/usr/bin/timeout",
                                  "-s",
                                  "KILL",
                                  "15",
                                  "/usr/bin/taskset",
                                  "-c",
                                  cpu,
                                  TEAMTREE_BINARY,
                                  "run",
                                  v.file,
                                  "--clock",
                                  "real",
                                  "--speed",
                                  std::to_string(v.speed),
                                  "-t",
                                  "2",
                                  "--trace",
                                  trace,
                                  "--json",
                                  json,
                                  "-q"};
    if (v.robots > 0) {
      args.push_back("-n");
      args.push_back(std::to_string(v.robots));
    }
    const std::string err = (dir.path() / ("stderr" + std::to_string(k))).string();
    child run;
    run.pid = spawn(args, (dir.path() / ("stdout" + std::to_string(k))).string(), err);
    int status = 0;
    REQUIRE(waitpid(run.pid, &status, 0) == run.pid);
    run.pid = -1;
    const int code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    ++k;
    INFO("run " << k << ": " << v.file << (v.robots ? " -n " + std::to_string(v.robots) : std::string())
                << " --speed " << v.speed << " on one core beside a busy loop: exit " << code << "\n"
                << teamtree::testing::read_text(err));
    REQUIRE(code != 137);  // killed by timeout: a hang
    CHECK(code == 0);      // 3: the runtime itself counted a duplicate completion
    REQUIRE(std::filesystem::exists(trace));
    auto report = nlohmann::json::parse(teamtree::testing::read_text(json));
    CHECK(report.at("outcome").get<std::string>() == "done");
    CHECK(report.at("duplicates").get<int>() == 0);
    auto tr = alt::parse_trace(teamtree::testing::read_text(trace));
    CHECK(tr.robots.size() == 300);
    alt::check_options o;
    o.done = report.at("outcome").get<std::string>() == "done";
    o.maintenance = v.maintenance;
    CHECK(alt::check_alternatives(tr, o) > 0);
  }
  busy.stop();
}
