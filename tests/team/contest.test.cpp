// The real clock honours suitability in one process (docs/semantics.md §5, issue 8): a job two
// idle robots want goes to the better-placed one (suitability by distance to the behavior's
// object); and when the worse-placed robot claims it a moment before the better one is free
// (within the claim window, 10 ms in one process), the better one still gets it, with at most
// one conflict and no duplicate. Each case is repeated and every repetition must hold. The
// control (claim window 0: first come, first served, in C++ and through `teamtree run
// --claim-window 0`) shows that the contested case can fail.

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>
#include <tuple>

#include "../cli_runner.hpp"
#include "../run/bounded_run.hpp"
#include "team_support.hpp"

using namespace teamtree::testing::team;
using teamtree::testing::temp_dir;

namespace {

constexpr int repetitions = 20;
constexpr double speed = 50;  // a world second is 20 ms of wall time
constexpr double deadline_s = 20;

// grab's object is the cup at [10, 0]: r2 (at [9, 0], suitability 1/2) is better placed than
// r1 (at [0, 0], 1/11).
const char* idle_pair_yaml = R"Y(scenario: idle_pair
task:
  task: idle_pair
  tree: "grab"
  behaviors:
    grab: {duration: 1, object: cup}
robots:
  - {id: r1, position: [0, 0]}
  - {id: r2, position: [9, 0]}
world: {objects: {cup: [10, 0]}}
clock: {kind: real, speed: 50}
)Y";

// Three idle robots, the last in robot order the best placed.
const char* idle_trio_yaml = R"Y(scenario: idle_trio
task:
  task: idle_trio
  tree: "grab"
  behaviors:
    grab: {duration: 1, object: cup}
robots:
  - {id: r1, position: [0, 0]}
  - {id: r2, position: [5, 0]}
  - {id: r3, position: [9, 0]}
world: {objects: {cup: [10, 0]}}
clock: {kind: real, speed: 50}
)Y";

// The contest: r1 (only one able to do a, 1.0 s) and r2 (only one able to do b, 1.15 s) both
// prefer their own job to grab at t=0 (suitability 1 against 1/11 and 1/2). r1 is free first
// and claims grab at t=1.0; r2 is free 0.15 world s = 3 ms of wall time later (past the 2 ms a
// decision may wait for its wave to settle), well within
// the 10 ms claim window, and must still get grab.
const char* contest_yaml = R"Y(scenario: contest
task:
  task: contest
  tree: "a AND b AND grab"
  behaviors:
    a: {duration: 1, capabilities: [A]}
    b: {duration: 1.15, capabilities: [B]}
    grab: {duration: 1, object: cup}
robots:
  - {id: r1, position: [0, 0], capabilities: [A]}
  - {id: r2, position: [9, 0], capabilities: [B]}
world: {objects: {cup: [10, 0]}}
clock: {kind: real, speed: 50}
)Y";

ts::run_options real_opts(std::optional<double> claim_window = std::nullopt) {
  auto o = options(real_clock, 0, 2, 1, speed);
  o.stall_timeout_s = 1.0;
  o.claim_window_s = claim_window;
  return o;
}

// The claim window in one process, in world seconds at `speed`.
constexpr double window_world = 0.010 * speed;

// What one contested run shows.
struct contest_outcome {
  std::string winner;             // who completed grab ("" unless exactly one end)
  bool r1_claimed_first = false;  // r1 started grab before r2 did (or r2 never did)
  // r1 claimed first and r2 was free (b ended) within half the claim window after that claim:
  // the case the rule is about. On a loaded machine r2's timer may fire far later (seen: b's
  // 1.15 s taking 8.8); then r2 is simply late and r1 rightly keeps the job.
  bool in_window = false;
  double gap = -1;  // r2 free − r1's claim, world seconds
  int conflicts = 0;
  int duplicates = 0;
  size_t ends = 0;
};

contest_outcome contest_from(
    const std::vector<std::tuple<double, std::string, std::string, std::string>>& events) {
  contest_outcome c;
  double claim = -1, free2 = -1, first_start = -1;
  std::string first_starter;
  for (const auto& [t, robot, name, event] : events) {
    if (name == "grab" && event == "start" && first_start < 0) {
      first_start = t;
      first_starter = robot;
    }
    if (name == "grab" && event == "start" && robot == "r1" && claim < 0) claim = t;
    if (name == "b" && event == "end" && robot == "r2") free2 = t;
  }
  c.r1_claimed_first = first_starter == "r1";
  if (c.r1_claimed_first && free2 >= 0) {
    c.gap = free2 - claim;
    c.in_window = c.gap <= window_world / 2;
  }
  return c;
}

contest_outcome read_contest(const run_result& r) {
  std::vector<std::tuple<double, std::string, std::string, std::string>> evs;
  for (const auto& e : r.report.trace)
    if (e.node >= 0 && e.robot >= 0)
      evs.emplace_back(e.t, robot_id(r, e.robot), r.tree.at(e.node).label(), e.event);
  auto c = contest_from(evs);
  auto ends = r.events("grab", "end");
  c.ends = ends.size();
  if (ends.size() == 1) c.winner = robot_id(r, ends.front().robot);
  c.conflicts = r.report.conflicts;
  c.duplicates = r.report.duplicates;
  return c;
}

}  // namespace

SCENARIO("with the real clock a job two idle robots want goes to the better-placed one",
         "[team][contest][real]") {
  temp_dir dir;
  struct variant {
    const char* what;
    const char* yaml;
    const char* best;
  };
  for (const auto& v : {variant{"r1 at 10 from the cup, r2 at 1", idle_pair_yaml, "r2"},
                        variant{"r1, r2 and r3 at 10, 5 and 1 from the cup", idle_trio_yaml, "r3"}}) {
    GIVEN(v.what) {
      auto spec = scenario_from(dir, v.yaml);
      WHEN("it runs " << repetitions << " times with the real clock") {
        THEN("every time the best-placed robot does grab, nobody else starts it, no conflict") {
          for (int rep = 0; rep < repetitions; ++rep) {
            auto r = run_bounded(spec, real_opts(), deadline_s);
            INFO("repetition " << rep << "\n" << dump_brief(r));
            REQUIRE(r.report.result == ts::outcome::done);
            CHECK(finishers(r, "grab") == std::set<std::string>{v.best});
            CHECK(starters(r, "grab") == std::set<std::string>{v.best});
            CHECK(r.report.conflicts == 0);
            CHECK(r.report.duplicates == 0);
          }
        }
      }
    }
  }
}

SCENARIO(
    "with the real clock a better-placed robot free a moment after a worse-placed one claimed the job "
    "still gets it",
    "[team][contest][real]") {
  temp_dir dir;
  auto spec = scenario_from(dir, contest_yaml);
  GIVEN("r1 (worse placed) free at t=1.0, r2 (better placed) free at t=1.15, grab wanted by both") {
    WHEN("it runs " << repetitions << " times with the default claim window") {
      THEN("every time r2 was free within the window, r2 completes grab; at most 1 conflict, no duplicate") {
        int contested = 0;
        for (int rep = 0; rep < repetitions; ++rep) {
          auto r = run_bounded(spec, real_opts(), deadline_s);
          auto c = read_contest(r);
          INFO("repetition " << rep << " (r2 free " << c.gap << " world s after r1's claim)\n"
                             << dump_brief(r));
          REQUIRE(r.report.result == ts::outcome::done);
          CHECK(c.ends == 1);
          CHECK(c.conflicts <= 1);
          CHECK(c.duplicates == 0);
          if (!c.r1_claimed_first || c.in_window) CHECK(c.winner == "r2");
          if (c.in_window) {
            ++contested;
            // the loser's abort names the winner by id and why
            auto aborts = r.events("grab", "abort");
            REQUIRE(aborts.size() == 1);
            CHECK(aborts.front().robot == 0);
            CHECK_THAT(aborts.front().detail, Catch::Contains("r2") && !Catch::Contains("#"));
          }
        }
        // The scenario is built so that r1 claims first and r2 is free 3 ms later; if that
        // rarely happens, this test tests nothing.
        INFO("repetitions contested within the window: " << contested << " of " << repetitions);
        CHECK(contested >= repetitions / 2);
      }
    }
    WHEN("it runs " << repetitions << " times with claim window 0 (the control: first come, first served)") {
      THEN("the worse-placed r1 keeps the job it claimed first: the assertion above can fail") {
        int r1_won = 0;
        for (int rep = 0; rep < repetitions; ++rep) {
          auto r = run_bounded(spec, real_opts(0.0), deadline_s);
          auto c = read_contest(r);
          INFO("repetition " << rep << "\n" << dump_brief(r));
          REQUIRE(r.report.result == ts::outcome::done);
          CHECK(c.ends == 1);
          CHECK(c.duplicates == 0);
          if (c.winner == "r1") ++r1_won;
        }
        INFO("repetitions won by r1 with claim window 0: " << r1_won << " of " << repetitions);
        CHECK(r1_won >= repetitions / 2);
      }
    }
  }
}

SCENARIO("teamtree run --claim-window: the default honours suitability, 0 is first come, first served",
         "[team][contest][real][cli]") {
  temp_dir dir;
  const auto file = dir.write("contest.yaml", contest_yaml);
  // One `teamtree run`; the outcome read from its --json and --trace.
  auto outcome_of = [&](const std::vector<std::string>& extra, int rep) {
    const auto json = (dir.path() / ("report-" + std::to_string(rep) + ".json")).string();
    const auto trace = (dir.path() / ("trace-" + std::to_string(rep) + ".jsonl")).string();
    std::vector<std::string> args{"run", file, "-q", "--json", json, "--trace", trace};
    args.insert(args.end(), extra.begin(), extra.end());
    auto res = teamtree::testing::run_cli(args);
    INFO("teamtree run exit " << res.code << "\n" << res.out << res.err);
    REQUIRE(res.code == 0);
    std::vector<std::tuple<double, std::string, std::string, std::string>> evs;
    std::istringstream in(teamtree::testing::read_text(trace));
    for (std::string line; std::getline(in, line);) {
      auto e = nlohmann::json::parse(line, nullptr, false);
      if (!e.is_discarded())
        evs.emplace_back(e.value("t", 0.0), e.value("robot", ""), e.value("name", ""), e.value("event", ""));
    }
    auto c = contest_from(evs);
    auto j = nlohmann::json::parse(teamtree::testing::read_text(json));
    c.duplicates = j.at("duplicates").get<int>();
    for (const auto& [id, rob] : j.at("robots").items())
      for (const auto& b : rob.at("behaviors"))
        if (b == "grab") c.winner += id;
    return c;
  };
  constexpr int cli_reps = 8;
  WHEN("the contest runs " << cli_reps << " times with the default window") {
    THEN("r2 gets grab every time it was free within the window after r1's claim") {
      for (int rep = 0; rep < cli_reps; ++rep) {
        auto c = outcome_of({}, rep);
        INFO("repetition " << rep << ": r2 free " << c.gap << " world s after r1's claim");
        CHECK(c.duplicates == 0);
        if (!c.r1_claimed_first || c.in_window) CHECK(c.winner == "r2");
      }
    }
  }
  WHEN("it runs " << cli_reps << " times with --claim-window 0") {
    THEN("r1, first to claim, gets it at least half the time (the control)") {
      int r1 = 0;
      for (int rep = 0; rep < cli_reps; ++rep) {
        auto c = outcome_of({"--claim-window", "0"}, rep);
        CHECK((c.winner == "r1" || c.winner == "r2"));
        if (c.winner == "r1") ++r1;
      }
      INFO("won by r1: " << r1 << " of " << cli_reps);
      CHECK(r1 >= cli_reps / 2);
    }
  }
}

SCENARIO("with the real clock a job that completes at once is completed by one robot only",
         "[team][contest][real][duplicate][bug]") {
  // §5 and docs/semantics.md §5: duplicate completions of an exclusive behavior are a bug. Seen (about one
  // run in eight at speed 100): after a, r1 starts x on its arm and the condition behaviors on
  // its body one after the other; r2 and r3, idle, do not count r1 (it runs x) when they spread,
  // so r2 starts the same w_i as r1 before either hears the other's claim; a condition behavior
  // whose condition holds succeeds at once, so both complete it ("duplicates: 1", exit 3 from
  // `teamtree run`). First seen in the random scenarios of tests/run/report_sanity.test.cpp.
  temp_dir dir;
  std::string ws, specs;
  for (int i = 0; i < 8; ++i) {
    ws += " AND w" + std::to_string(i);
    specs += "    w" + std::to_string(i) +
             ": {kind: condition, condition: ok, duration: " + std::to_string(10 - i) + "}\n";
  }
  auto spec = scenario_from(
      dir, "scenario: instant_jobs\ntask:\n  task: instant_jobs\n  tree: \"a THEN (x" + ws +
               ")\"\n  behaviors:\n    a: {duration: 1}\n    x: {duration: 1, resources: [arm]}\n" + specs +
               "robots: [{id: r1}, {id: r2}, {id: r3}]\nworld: {predicates: {ok: true}}\n");
  GIVEN("a THEN (x on the arm AND eight condition behaviors that hold at once), three robots") {
    WHEN("it runs 40 times with the real clock at speed 100") {
      THEN("every time each w_i is completed exactly once, by one robot") {
        for (int rep = 0; rep < 40; ++rep) {
          auto r = run_bounded(spec, options(real_clock, 0, 2, 1, 100), deadline_s);
          INFO("repetition " << rep << "\n" << dump_brief(r));
          REQUIRE(r.report.result == ts::outcome::done);
          CHECK(r.report.duplicates == 0);
          for (int i = 0; i < 8; ++i) CHECK(r.count("w" + std::to_string(i), "end") == 1);
          if (r.report.duplicates != 0) break;  // one repetition shown is enough
        }
      }
    }
  }
}
