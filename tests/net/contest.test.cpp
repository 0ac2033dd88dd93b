// Suitability across processes (docs/semantics.md §5, issue 8), through `teamtree launch`: a job
// two idle robot processes want goes to the better-placed one; when the worse-placed robot
// claims it a moment before the better one is free (within the 50 ms claim window across
// processes), the better one still gets it, with at most one conflict and no duplicate. Each case
// is repeated and every repetition must hold. (The launcher has no --claim-window: the control
// with window 0 is in tests/team/contest.test.cpp, in one process.)

#include <catch2/catch.hpp>

#include "net_support.hpp"

using namespace teamtree::testing;
using namespace std::chrono_literals;

namespace {

constexpr int repetitions = 20;
constexpr double speed = 20;  // a world second is 50 ms of wall time

// r3 alone can kick; only r1 and r2 can grab. When kick is done both are idle; grab's object
// (the cup at [10, 0]) is 1 from r2 and 10 from r1.
const char* idle_task = R"Y(task: idle_pair
tree: "kick THEN grab"
behaviors:
  kick: {duration: 1, capabilities: [K]}
  grab: {duration: 1, object: cup, capabilities: [G]}
)Y";

// After kick, r1 does a (1 s, only r1 can) and r2 does b (1.2 s, only r2 can): each prefers its
// own job to grab (suitability 1 against 1/11 and 1/2). r1 is free first and claims grab; r2 is
// free 0.2 world s = 10 ms of wall time later, within the 50 ms window, and must still get it.
const char* contest_task = R"Y(task: contest
tree: "kick THEN (a AND b AND grab)"
behaviors:
  kick: {duration: 1, capabilities: [K]}
  a: {duration: 1, capabilities: [A]}
  b: {duration: 1.2, capabilities: [B]}
  grab: {duration: 1, object: cup, capabilities: [G]}
)Y";

const std::vector<std::string> robots{"{id: r1, position: [0, 0], capabilities: [A, G]}",
                                      "{id: r2, position: [9, 0], capabilities: [B, G]}",
                                      "{id: r3, position: [0, 5], capabilities: [K]}"};

struct outcome {
  int code = -1;
  std::string winner;  // robots whose report lists grab, concatenated
  int conflicts = -1;
  int duplicates = -1;
  bool r1_started = false;
  // r1 claimed grab first and r2 was free (b ended) within half the 50 ms claim window after
  // that claim: the case the rule is about. On a loaded machine a robot's timer may fire far
  // later (seen: b's 1.2 s taking 8.8); then r2 is simply late and r1 rightly keeps the job.
  bool in_window = false;
  double gap = -1;
  std::vector<std::string> conflict_lines;
  std::string output;
};

outcome launch_once(const std::string& task, const std::string& name) {
  net_team t(4);
  t.write("task.yaml", task);
  auto team = t.write_team("team.yaml", name, "task.yaml", robots, speed, "{}", "", "{cup: [10, 0]}");
  auto json = (t.dir() / "team-report.json").string();
  auto& l = t.start("launch", {"launch", team, "--json", json});
  auto code = l.wait(40s);
  outcome o;
  o.output = t.output("launch");
  INFO(o.output);
  REQUIRE(code.has_value());
  o.code = *code;
  auto r = read_json(json);
  REQUIRE(r.is_object());
  for (const auto& [id, rob] : r["robots"].items())
    for (const auto& b : rob.value("behaviors", nlohmann::json::array()))
      if (b == "grab") o.winner += id;
  o.conflicts = r.value("conflicts", -1);
  o.duplicates = r.value("duplicates", -1);
  o.r1_started = process::find_line(l.out(), std::regex(R"(^\[r1\] .* r1 start grab )")).has_value();
  {
    std::string unprefixed;
    std::istringstream lines(l.out());
    for (std::string line; std::getline(lines, line);) {
      auto close = line.find("] ");
      if (line.rfind("[", 0) == 0 && close != std::string::npos) unprefixed += line.substr(close + 2) + "\n";
    }
    auto ev = parse_events(unprefixed);
    double claim = -1, free2 = -1;
    std::string first;
    for (const auto& e : ev) {
      if (e.label == "grab" && e.event == "start" && first.empty()) first = e.robot;
      if (e.label == "grab" && e.event == "start" && e.robot == "r1" && claim < 0) claim = e.t;
      if (e.label == "b" && e.event == "end" && e.robot == "r2") free2 = e.t;
    }
    o.r1_started = first == "r1";
    if (o.r1_started && free2 >= 0) {
      o.gap = free2 - claim;
      o.in_window = o.gap <= 0.050 * speed / 2;
    }
  }
  std::istringstream in(l.out());
  for (std::string line; std::getline(in, line);)
    if (line.find(" abort ") != std::string::npos && line.find("conflict") != std::string::npos)
      o.conflict_lines.push_back(line);
  t.check_clean();
  return o;
}

void check_conflict_text(const outcome& o) {
  for (const auto& line : o.conflict_lines) {
    INFO("conflict line: " << line);
    CHECK_THAT(line, Catch::Contains("r2 is better placed"));
    CHECK_THAT(line, !Catch::Contains("#"));
  }
}

}  // namespace

SCENARIO("across processes a job two idle robots want goes to the better-placed one",
         "[net][processes][contest]") {
  GIVEN("kick THEN grab; after kick r1 (10 from the cup) and r2 (1 from it) are both idle") {
    WHEN("it is launched " << repetitions << " times") {
      THEN("every time r2 does grab, with at most 1 conflict and no duplicate") {
        for (int rep = 0; rep < repetitions; ++rep) {
          auto o = launch_once(idle_task, "idle_pair");
          INFO("repetition " << rep << "\n" << o.output);
          REQUIRE(o.code == 0);
          CHECK(o.winner == "r2");
          CHECK(o.conflicts <= 1);
          CHECK(o.duplicates == 0);
          check_conflict_text(o);
        }
      }
    }
  }
}

SCENARIO(
    "across processes a better-placed robot free a moment after a worse-placed one claimed the job still "
    "gets it",
    "[net][processes][contest]") {
  GIVEN("r1 (worse placed) free 10 ms of wall time before r2 (better placed), grab wanted by both") {
    WHEN("it is launched " << repetitions << " times") {
      THEN("every time r2 was free within the window, r2 completes grab; at most 1 conflict, no duplicate") {
        int contested = 0;
        for (int rep = 0; rep < repetitions; ++rep) {
          auto o = launch_once(contest_task, "contest");
          INFO("repetition " << rep << " (r2 free " << o.gap << " world s after r1's claim)\n" << o.output);
          REQUIRE(o.code == 0);
          if (!o.r1_started || o.in_window) CHECK(o.winner == "r2");
          CHECK(o.conflicts <= 1);
          CHECK(o.duplicates == 0);
          check_conflict_text(o);
          if (o.in_window) ++contested;
        }
        INFO("repetitions contested within the window: " << contested << " of " << repetitions);
        CHECK(contested >= repetitions / 2);
      }
    }
  }
}
