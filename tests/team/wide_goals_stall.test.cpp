// Wide tasks that cannot go on, and a wide THEN across processes (the other half of the
// wide-goal tests, wide_goals.test.cpp: see its header). A stall's explanation asks the leaves
// for their whole state (a leaf no longer tells its level while not enabled): the reason must
// still name the leaves that wait, in both clocks.

#include <catch2/catch.hpp>

#include "wide_goals_support.hpp"

using namespace teamtree::testing::wide_goals;

// ---------------------------------------------------------------------------------------------
// Stalls in wide tasks.

namespace {

constexpr double stall_deadline_s = 6;
const char* real_stall_clock = "clock: {kind: real, speed: 50}\nstall_timeout: 0.3\n";

struct stall_case {
  std::string what;
  wide w;
  std::vector<std::string> must;       // the reason contains each
  std::vector<std::string> done;       // completed once before the stall
  std::vector<std::string> not_begun;  // never started
};

std::vector<std::string> names(const std::string& prefix, int from, int to) {
  std::vector<std::string> out;
  for (int i = from; i < to; ++i) out.push_back(prefix + std::to_string(i));
  return out;
}

std::vector<stall_case> stall_cases(int team) {
  std::vector<stall_case> all;
  {
    stall_case c;
    c.what = "a THEN of 20 steps whose step s13 waits for a precondition nobody sets";
    c.w.name = "stall_precondition";
    c.w.tree = join("s", 20, " THEN ");
    c.w.behaviors = specs("s", 20, [](int i) { return i == 13 ? ", preconditions: [gate]" : ""; });
    c.w.world = "{gate: false}";
    c.must = {"s13 (0.13) waits for precondition 'gate'"};
    c.done = names("s", 0, 13);
    c.not_begun = names("s", 13, 20);
    all.push_back(c);
  }
  {
    stall_case c;
    c.what = "8 steps, then a THEN of 12 under a WHILE whose hold can never start, then 2 more";
    c.w.name = "stall_while_then";
    c.w.tree =
        join("p", 8, " THEN ") + " THEN ((" + join("s", 12, " THEN ") + ") WHILE hold) THEN q0 THEN q1";
    c.w.behaviors =
        specs("p", 8) + specs("s", 12) + specs("q", 2) +
        "    hold: {kind: maintain, condition: cup_held, duration: 1, preconditions: [cup_there]}\n";
    c.w.world = "{cup_held: false, cup_there: false}";
    c.must = {
        "s0 (0.8.0.0) is not enabled anywhere: its WHILE (0.8) waits for hold (0.8.1), achieved by nobody",
        "hold (0.8.1) waits for precondition 'cup_there'"};
    c.done = names("p", 0, 8);
    c.not_begun = names("s", 0, 12);
    c.not_begun.push_back("q0");
    all.push_back(c);
  }
  {
    stall_case c;
    c.what = "6 steps, then an AND of 8 under a WHILE whose hold can never start";
    c.w.name = "stall_while_and";
    c.w.tree = join("p", 6, " THEN ") + " THEN ((" + join("s", 8, " AND ") + ") WHILE hold)";
    c.w.behaviors =
        specs("p", 6) + specs("s", 8) +
        "    hold: {kind: maintain, condition: cup_held, duration: 1, preconditions: [cup_there]}\n";
    c.w.world = "{cup_held: false, cup_there: false}";
    for (int i = 0; i < 8; ++i)
      c.must.push_back("s" + std::to_string(i) + " (0.6.0." + std::to_string(i) +
                       ") is not enabled anywhere");
    c.must.push_back("waits for hold (0.6.1), achieved by nobody");
    c.must.push_back("hold (0.6.1) waits for precondition 'cup_there'");
    c.done = names("p", 0, 6);
    c.not_begun = names("s", 0, 8);
    all.push_back(c);
  }
  for (auto& c : all) c.w.robots = robots(team);
  return all;
}

void check_stall(const stall_case& c, const tt::scenario_spec& s, bool real) {
  auto r = run_bounded(s, {}, stall_deadline_s);
  INFO("reason: " << r.report.reason << "\nwall " << r.report.wall_s << " s\n" << dump_brief(r));
  REQUIRE(r.report.result == ts::outcome::stalled);
  CHECK(r.report.duplicates == 0);
  for (const auto& m : c.must) CHECK_THAT(r.report.reason, Catch::Contains(m));
  for (const auto& b : c.done) {
    INFO(b);
    CHECK(r.count(b, "end") == 1);
  }
  for (const auto& b : c.not_begun) {
    INFO(b);
    CHECK(r.count(b, "start") == 0);
  }
  check_then_order_team(r);
  if (real) CHECK(r.report.wall_s < 3);  // 0.3 s of stall_timeout after < 0.2 s of work
}

}  // namespace

SCENARIO("a wide task that cannot go on stalls, naming the leaves that wait", "[team][wide][stall]") {
  for (int team : {1, 3}) {
    for (const auto& c : stall_cases(team)) {
      GIVEN(c.what << ", " << team << " robot(s)") {
        for (const char* lookahead : {"", "rules: {lookahead: 0}\n", "rules: {lookahead: 4}\n"}) {
          for (bool real : {false, true}) {
            if (real && std::string(lookahead).find(": 0") != std::string::npos) continue;  // time
            WHEN("it runs with the " << (real ? "real clock (speed 50, stall_timeout 0.3)" : "virtual clock")
                                     << (*lookahead ? std::string(" and ") + lookahead : std::string())) {
              auto w = c.w;
              w.extra = std::string(lookahead) + (real ? real_stall_clock : "");
              check_stall(c, load(w), real);
            }
          }
        }
      }
    }
  }
}

SCENARIO("a robot without teammates does not wait out the claim window at each step",
         "[team][wide][then][real]") {
  // §5 "Early success": an exclusive behavior that succeeds within the claim window of its start
  // waits the window out, but "a robot without teammates does not wait (nobody can outrank it)".
  // A team's robot does: its 0.5 s steps of 25 ms wall would each take the 50 ms window.
  GIVEN("a THEN of 20 steps (14.75 s of work) and one robot, real clock at speed 20, claim window 50 ms") {
    auto s = load(chain(20, 1, false));
    auto o = with(real_clock, 2, 20);
    o.claim_window_s = 0.05;
    auto r = run_it(s, o);
    THEN("done, and the makespan is the work plus decision latencies, not a window a step") {
      check_done(r, false);
      CHECK(r.report.makespan < 1.5 * sum_of_durations(20));
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Across processes.

SCENARIO("a wide THEN handed among three robot processes (teamtree launch)", "[team][wide][net][processes]") {
  using namespace teamtree::testing;
  using namespace std::chrono_literals;
  GIVEN("a THEN of 24 steps where step i needs capability c(i mod 3), robots r1, r2, r3 in 3 processes") {
    constexpr int n = 24;
    net_team t(5);
    std::string task = "task: wide_launch\ntree: \"" + join("s", n, " THEN ") + "\"\nbehaviors:\n" +
                       specs("s", n, handoff(3));
    // The task file's behaviors are at top level: two spaces of indent instead of four.
    std::string unindented;
    std::istringstream lines(task);
    for (std::string l; std::getline(lines, l);)
      unindented += (l.rfind("    ", 0) == 0 ? l.substr(2) : l) + "\n";
    t.write("task.yaml", unindented);
    auto team = t.write_team(
        "team.yaml", "wide_launch", "task.yaml",
        {"{id: r1, capabilities: [c0]}", "{id: r2, capabilities: [c1]}", "{id: r3, capabilities: [c2]}"}, 20);
    auto json = (t.dir() / "report.json").string();
    auto trace = (t.dir() / "trace.jsonl").string();
    WHEN("it is launched over plain TCP with --trace") {
      auto& l = t.start("launch",
                        {"launch", team, "--insecure", "--json", json, "--trace", trace, "--timeout", "60"});
      auto code = l.wait(40s);
      INFO(t.output("launch"));
      INFO("merged trace:\n" << slurp(trace));
      REQUIRE(code.has_value());
      THEN("exit 0, done, no duplicate; every step ended once, by its robot, after all earlier steps ended") {
        CHECK(*code == 0);
        auto r = read_json(json);
        REQUIRE(r.is_object());
        CHECK(r.value("outcome", "") == "done");
        CHECK(r.value("duplicates", -1) == 0);
        std::map<std::string, std::vector<double>> ends;  // step name → times of its end events
        std::map<std::string, std::string> ended_by;
        std::vector<std::pair<std::string, double>> starts;
        std::istringstream in(slurp(trace));
        for (std::string line; std::getline(in, line);) {
          auto e = nlohmann::json::parse(line, nullptr, false);
          if (e.is_discarded() || !e.contains("name")) continue;
          const std::string ev = e.value("event", ""), name = e.value("name", "");
          if (ev == "end") {
            ends[name].push_back(e.value("t", -1.0));
            ended_by[name] = e.value("robot", "");
          }
          if (ev == "start") starts.emplace_back(name, e.value("t", -1.0));
        }
        for (int i = 0; i < n; ++i) {
          const std::string s = "s" + std::to_string(i);
          INFO(s);
          REQUIRE(ends[s].size() == 1);
          CHECK(ended_by[s] == "r" + std::to_string(i % 3 + 1));
        }
        REQUIRE(starts.size() >= static_cast<size_t>(n));
        for (const auto& [name, at] : starts) {
          const int i = std::stoi(name.substr(1));
          for (int j = 0; j < i; ++j) {
            INFO(name << " starts at t=" << at << " before s" << j
                      << " ended (t=" << ends["s" + std::to_string(j)][0] << ")");
            CHECK(ends["s" + std::to_string(j)][0] <= at);
          }
        }
      }
      t.check_clean();
    }
  }
}
