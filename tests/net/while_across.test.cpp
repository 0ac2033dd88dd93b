// WHILE across robot processes (docs/semantics.md §3, §4, issue 8), through `teamtree launch`
// with its merged trace: one robot process maintains c while another runs x; losing c (a
// behavior's `!c` effect, or a world event) suspends x in the process that runs it, which
// resumes with its progress; x DONE anywhere releases c in the holder's process. Teams of 1, 2,
// 3 and 6 processes; joint x, joint c; a WHILE inside a THEN inside a WHILE. Real clock (the
// clock of teams of processes) at speed 10 (5 for loss and resume). A loaded machine fires
// timers late, never early: the time from the team's first start to x's end is checked to be no
// less than the critical path (and not absurdly more); instants of loss and resume relative to
// what caused them, within 1.5 world seconds, where the wrong behavior is off by 3.

#include <algorithm>
#include <catch2/catch.hpp>

#include "net_support.hpp"

using namespace teamtree::testing;
using namespace std::chrono_literals;

namespace {

constexpr double speed = 10;
constexpr double timing_speed = 5;  // the loss and resume cases
constexpr double tol = 1.5;

struct tev {
  double t = 0;
  std::string robot, node, name, event, detail;
};

struct team_run {
  int code = -1;
  nlohmann::json report;
  std::vector<tev> trace;
  std::string output;

  std::vector<tev> of(const std::string& name, const std::string& event) const {
    std::vector<tev> out;
    for (const auto& e : trace)
      if (e.name == name && e.event == event) out.push_back(e);
    return out;
  }
  std::vector<double> times(const std::string& name, const std::string& event) const {
    std::vector<double> out;
    for (const auto& e : of(name, event)) out.push_back(e.t);
    return out;
  }
  std::set<std::string> robots(const std::string& name, const std::string& event) const {
    std::set<std::string> out;
    for (const auto& e : of(name, event)) out.insert(e.robot);
    return out;
  }
  double first(const std::string& name, const std::string& event) const {
    auto ts = times(name, event);
    return ts.empty() ? -1e9 : ts.front();
  }
  // Position of the first such event in the merged trace, -1 if none.
  long index_of(const std::string& name, const std::string& event) const {
    for (size_t i = 0; i < trace.size(); ++i)
      if (trace[i].name == name && trace[i].event == event) return static_cast<long>(i);
    return -1;
  }
  // The world time of the team's first start: time 0 of the task.
  double t0() const {
    for (const auto& e : trace)
      if (e.event == "start") return e.t;
    return 0;
  }
  // World seconds robot `robot` made progress on `name` (start/resume/join to suspend/wait/end/...).
  double progress(const std::string& robot, const std::string& name) const {
    double total = 0, since = -1;
    for (const auto& e : trace) {
      if (e.robot != robot || e.name != name) continue;
      bool opens = e.event == "start" || e.event == "resume" || e.event == "join";
      bool closes = e.event == "suspend" || e.event == "wait" || e.event == "end" || e.event == "abort" ||
                    e.event == "done" || e.event == "released";
      if (opens && since < 0)
        since = e.t;
      else if (closes && since >= 0) {
        total += e.t - since;
        since = -1;
      }
    }
    return total;
  }
  std::string brief() const {
    std::ostringstream s;
    s << "exit " << code << "\n" << output << "\nmerged trace (leaf events):\n";
    for (const auto& e : trace)
      if (!e.name.empty() && e.event != "done")
        s << e.t << " " << e.robot << " " << e.name << " " << e.event
          << (e.detail.empty() ? "" : " (" + e.detail + ")") << "\n";
    return s.str();
  }
};

// Launches the team file `team` (with `extra` arguments) and reads its merged report and trace.
team_run launch(net_team& t, const std::string& team, const std::vector<std::string>& extra = {}) {
  team_run r;
  auto json = (t.dir() / "team-report.json").string();
  auto trace = (t.dir() / "team-trace.jsonl").string();
  std::vector<std::string> args{"launch", team, "--json", json, "--trace", trace};
  args.insert(args.end(), extra.begin(), extra.end());
  auto& l = t.start("launch", args);
  auto code = l.wait(60s);
  r.output = t.output("launch");
  INFO(r.output);
  REQUIRE(code.has_value());
  r.code = *code;
  r.report = read_json(json);
  std::istringstream in(slurp(trace));
  for (std::string line; std::getline(in, line);) {
    if (line.empty()) continue;
    auto j = nlohmann::json::parse(line, nullptr, false);
    if (j.is_discarded()) continue;
    r.trace.push_back({j.value("t", 0.0), j.value("robot", ""), j.value("node", ""), j.value("name", ""),
                       j.value("event", ""), j.value("detail", "")});
  }
  t.check_clean();
  return r;
}

// x completed once (a joint x: by each robot engaged), after c was achieved; every holder of c
// stopped holding (released, or the DONE of a joint c's co-holder adopted) no earlier than x's
// end; no duplicate. Across processes two idle robots may reach for c at the same moment before
// hearing of each other (robots decide at the same instants): c's only aborts are such
// conflicts (or, for a joint c, the trim of a third agent beyond max_agents), at most one per
// robot that lost, never a withdrawn activation.
void check_while_done(const team_run& r, const std::string& x, const std::string& c, bool joint_x = false) {
  REQUIRE(r.code == 0);
  REQUIRE(r.report.is_object());
  CHECK(r.report.value("outcome", "") == "done");
  CHECK(r.report.value("duplicates", -1) == 0);
  auto x_ends = r.times(x, "end");
  REQUIRE_FALSE(x_ends.empty());
  if (!joint_x) CHECK(x_ends.size() == 1);
  const double x_end = x_ends.front();
  REQUIRE(r.index_of(c, "achieved") >= 0);
  REQUIRE(r.index_of(x, "start") >= 0);
  CHECK(r.first(c, "achieved") <= r.first(x, "start"));
  auto holders = r.robots(c, "achieved");
  auto released = r.robots(c, "released");
  CHECK_FALSE(released.empty());
  for (const auto& h : released) CHECK(holders.count(h) == 1);
  for (double t : r.times(c, "released")) CHECK(t >= x_end - line_eps);
  std::map<std::string, int> aborts;
  for (const auto& a : r.of(c, "abort")) {
    INFO("abort of " << c << " on " << a.robot << ": " << a.detail);
    // a conflict (exclusive c), or a joint c's engagement trimmed to max_agents
    CHECK_THAT(a.detail, Catch::StartsWith("conflict") || Catch::Contains("withdraws"));
    CHECK(holders.count(a.robot) == 0);
    CHECK(++aborts[a.robot] == 1);
  }
  for (const auto& h : holders) {
    INFO("holder " << h << " of " << c);
    bool stopped = false;
    for (const auto& e : r.trace)
      if (e.robot == h && e.name == c && (e.event == "released" || e.event == "done") &&
          e.t >= x_end - line_eps)
        stopped = true;
    CHECK(stopped);
  }
}

std::string finisher(const team_run& r, const std::string& name) {
  auto e = r.of(name, "end");
  return e.size() == 1 ? e.front().robot : "";
}

// From the team's first start to the first end of `name`: at least `expected` world seconds
// (the critical path), at most 5 more.
void check_span(const team_run& r, const std::string& name, double expected) {
  const double span = r.first(name, "end") - r.t0();
  CHECK(span >= expected - line_eps);
  CHECK(span <= expected + 5.0);
}

// c (held by `holder`) lost once while x (run by `runner`, `x_s` long) runs: x suspended once on
// its runner at once, resumed once when c is achieved again (no sooner than restoring c
// `restore_s`), one start, `x_s` of progress in all (restarted would be 3 s more).
void check_loss_and_resume(const team_run& r, const std::string& x, const std::string& runner,
                           const std::string& c, const std::string& holder, double x_s, double restore_s) {
  check_while_done(r, x, c);
  CHECK(r.robots(c, "achieved") == std::set<std::string>{holder});
  CHECK(finisher(r, x) == runner);
  CHECK(r.of(x, "start").size() == 1);
  auto lost = r.of(c, "lost");
  REQUIRE(lost.size() == 1);
  CHECK(lost[0].robot == holder);
  auto achieved = r.times(c, "achieved");
  REQUIRE(achieved.size() == 2);
  auto susp = r.of(x, "suspend");
  REQUIRE(susp.size() == 1);
  CHECK(susp[0].robot == runner);
  CHECK(susp[0].t >= lost[0].t - line_eps);
  CHECK(susp[0].t <= lost[0].t + tol);
  auto res = r.of(x, "resume");
  REQUIRE(res.size() == 1);
  CHECK(res[0].robot == runner);
  CHECK(res[0].t >= achieved[1] - line_eps);
  CHECK(res[0].t <= achieved[1] + tol);
  CHECK(res[0].t - lost[0].t >= restore_s - line_eps);  // c restored from its loss
  const double progress = r.progress(runner, x);
  CHECK(progress >= x_s - line_eps);
  CHECK(progress <= x_s + tol);
}

const char* pour_task = R"Y(task: pour_across
tree: "fetch THEN (pour WHILE hold)"
behaviors:
  fetch: {duration: 2}
  pour: {duration: 3}
  hold: {kind: maintain, condition: cup_held, duration: 1}
)Y";

const char* pour_one_task = R"Y(task: pour_one
tree: "fetch THEN (pour WHILE hold)"
behaviors:
  fetch: {duration: 2}
  pour: {duration: 3}
  hold: {kind: maintain, condition: cup_held, duration: 1, resources: [hand]}
)Y";

const char* kitchen_task = R"Y(task: kitchen
tree: "stir WHILE hold_bowl"
behaviors:
  stir: {duration: 4, capabilities: [whisk]}
  hold_bowl: {kind: maintain, condition: bowl_held, duration: 1, capabilities: [grip]}
)Y";

const char* loss_effect_task = R"Y(task: loss_by_effect
tree: "(fetch THEN (pour WHILE hold)) AND (nap THEN bump)"
behaviors:
  fetch: {duration: 2, capabilities: [spout]}
  pour: {duration: 6, capabilities: [spout]}
  hold: {kind: maintain, condition: cup_held, duration: 2, capabilities: [grip]}
  nap: {duration: 5, capabilities: [knock]}
  bump: {duration: 2, capabilities: [knock], effects: ["!cup_held"]}
)Y";

// fetch waits for `ready`, set by the world at t=15 (3 s of wall time after the world starts at
// speed 5, when the robots have joined), and the world drops the cup at t=22, 3 s into pour.
const char* loss_event_task = R"Y(task: loss_by_event
tree: "fetch THEN (pour WHILE hold)"
behaviors:
  fetch: {duration: 2, preconditions: [ready]}
  pour: {duration: 6, capabilities: [spout]}
  hold: {kind: maintain, condition: cup_held, duration: 2, capabilities: [grip]}
)Y";

const char* joint_x_task = R"Y(task: joint_x
tree: "fetch THEN (carry WHILE hold)"
behaviors:
  fetch: {duration: 2}
  carry: {duration: 4, collaboration: joint, min_agents: 2, max_agents: 2}
  hold: {kind: maintain, condition: door_held, duration: 1}
)Y";

const char* joint_c_task = R"Y(task: joint_c
tree: "fetch THEN (pour WHILE steady)"
behaviors:
  fetch: {duration: 2}
  pour: {duration: 3}
  steady: {kind: maintain, condition: cup_steady, duration: 1, collaboration: joint, min_agents: 2, max_agents: 2}
)Y";

const char* nested_task = R"Y(task: nested
tree: "(prep THEN (pour WHILE hold_cup)) WHILE hold_tray"
behaviors:
  prep: {duration: 2}
  pour: {duration: 3}
  hold_cup: {kind: maintain, condition: cup_held, duration: 1}
  hold_tray: {kind: maintain, condition: tray_held, duration: 1}
)Y";

}  // namespace

SCENARIO("across processes one robot holds while another pours", "[net][processes][while][across]") {
  GIVEN("fetch THEN (pour WHILE hold) on the default resource, two robot processes") {
    net_team t(3);
    t.write("task.yaml", pour_task);
    auto team = t.write_team("team.yaml", "pour_pair", "task.yaml", {"r1", "r2"}, speed, "{cup_held: false}");
    auto r = launch(t, team);
    INFO(r.brief());
    THEN("r1 fetches, one holds, the other pours, hold is released; pour ends 6 s after the start") {
      check_while_done(r, "pour", "hold");
      CHECK(r.robots("fetch", "end") == std::set<std::string>{"r1"});
      auto holders = r.robots("hold", "achieved");
      REQUIRE(holders.size() == 1);
      CHECK(holders.count(finisher(r, "pour")) == 0);
      check_span(r, "pour", 6.0);
      CHECK_THAT(r.report.value("reason", ""), !Catch::Contains("resources busy"));
    }
  }
  GIVEN("the same task with six robot processes (--robots 6)") {
    net_team t(8);
    t.write("task.yaml", pour_task);
    auto team = t.write_team("team.yaml", "pour_six", "task.yaml", {"r1", "r2"}, speed, "{cup_held: false}");
    auto r = launch(t, team, {"--robots", "6"});
    INFO(r.brief());
    THEN("one holds, another pours, done once") {
      check_while_done(r, "pour", "hold");
      auto holders = r.robots("hold", "achieved");
      REQUIRE(holders.size() == 1);
      CHECK(holders.count(finisher(r, "pour")) == 0);
      CHECK(r.of("fetch", "end").size() == 1);
      check_span(r, "pour", 6.0);
    }
  }
  GIVEN("one robot process that holds with its hand and pours with its body") {
    net_team t(2);
    t.write("task.yaml", pour_one_task);
    auto team = t.write_team("team.yaml", "pour_one", "task.yaml", {"r1"}, speed, "{cup_held: false}");
    auto r = launch(t, team);
    INFO(r.brief());
    THEN("it holds and pours; done 6 s after the start") {
      check_while_done(r, "pour", "hold");
      check_span(r, "pour", 6.0);
    }
  }
}

SCENARIO("across processes the kitchen: the robot able to hold holds, one able to stir stirs",
         "[net][processes][while][capability]") {
  net_team t(4);
  t.write("task.yaml", kitchen_task);
  auto team = t.write_team("team.yaml", "kitchen", "task.yaml",
                           {"{id: r1, capabilities: [whisk]}", "{id: r2, capabilities: [grip]}",
                            "{id: r3, capabilities: [whisk]}"},
                           speed, "{bowl_held: false}");
  auto r = launch(t, team);
  INFO(r.brief());
  THEN("r2 holds the bowl, r1 or r3 stirs once; released") {
    check_while_done(r, "stir", "hold_bowl");
    CHECK(r.robots("hold_bowl", "achieved") == std::set<std::string>{"r2"});
    auto s = finisher(r, "stir");
    CHECK((s == "r1" || s == "r3"));
    check_span(r, "stir", 5.0);
  }
}

SCENARIO("across processes losing c suspends x in the process that runs it, which resumes with its progress",
         "[net][processes][while][loss]") {
  GIVEN("r2 holds, r1 pours (6 s), r3 naps 5 s then bumps the cup (!cup_held) at +7") {
    net_team t(4);
    t.write("task.yaml", loss_effect_task);
    auto team = t.write_team("team.yaml", "loss_effect", "task.yaml",
                             {"{id: r1, capabilities: [spout]}", "{id: r2, capabilities: [grip]}",
                              "{id: r3, capabilities: [knock]}"},
                             timing_speed, "{cup_held: false}");
    auto r = launch(t, team);
    INFO(r.brief());
    THEN("pour is suspended on r1 when the cup is bumped, resumed when r2 holds it again, 6 s of progress") {
      check_loss_and_resume(r, "pour", "r1", "hold", "r2", 6.0, 2.0);
    }
  }
  GIVEN("r2 holds, r1 pours, the world drops the cup 3 s into pour") {
    net_team t(3);
    t.write("task.yaml", loss_event_task);
    auto team =
        t.write_team("team.yaml", "loss_event", "task.yaml",
                     {"{id: r1, capabilities: [spout]}", "{id: r2, capabilities: [grip]}"}, timing_speed,
                     "{cup_held: false, ready: false}",
                     "events:\n  - {at: 15, set: {ready: true}}\n  - {at: 22, set: {cup_held: false}}\n");
    auto r = launch(t, team);
    INFO(r.brief());
    THEN("pour is suspended on r1 when the cup drops, resumed when r2 holds it again, 6 s of progress") {
      // The drop from the world's own change in the merged trace (world events across processes
      // fire late by the world's start-up time: see the [bug] scenario below).
      check_while_done(r, "pour", "hold");
      double dropped = -1;
      for (const auto& e : r.trace)
        if (e.event == "world" && e.detail == "cup_held=false" && dropped < 0) dropped = e.t;
      const double pour_start = r.first("pour", "start");
      INFO("cup dropped at " << dropped << ", pour started at " << pour_start);
      REQUIRE(dropped >= 0);
      REQUIRE(pour_start < dropped);  // the premise: the cup drops while pour runs
      CHECK(r.first("hold", "lost") >= dropped - line_eps);
      check_loss_and_resume(r, "pour", "r1", "hold", "r2", 6.0, 2.0);
    }
  }
}

SCENARIO("across processes the team file's rules reach every robot process: with d = 0 losing c aborts x",
         "[net][processes][while][rules]") {
  GIVEN("the bumped-cup team with rules: {d: 0}") {
    net_team t(4);
    t.write("task.yaml", loss_effect_task);
    auto team = t.write_team("team.yaml", "loss_rules", "task.yaml",
                             {"{id: r1, capabilities: [spout]}", "{id: r2, capabilities: [grip]}",
                              "{id: r3, capabilities: [knock]}"},
                             timing_speed, "{cup_held: false}", "rules: {d: 0}\n");
    auto r = launch(t, team);
    INFO(r.brief());
    THEN("pour on r1 is aborted when the cup is bumped, never suspended, and starts again on r1") {
      REQUIRE(r.code == 0);
      CHECK(r.report.value("outcome", "") == "done");
      CHECK(r.report.value("duplicates", -1) == 0);
      CHECK(r.of("pour", "suspend").empty());
      auto aborts = r.of("pour", "abort");
      REQUIRE(aborts.size() == 1);
      CHECK(aborts[0].robot == "r1");
      CHECK(r.robots("pour", "start") == std::set<std::string>{"r1"});
      CHECK(r.of("pour", "start").size() == 2);
      CHECK(finisher(r, "pour") == "r1");
    }
  }
}

SCENARIO("across processes world events fire at their world time", "[net][processes][world][bug]") {
  // docs/semantics.md §7 and the user guide: world events fire on the real clock from the world's start,
  // which is world time 0 for every robot. Seen: the world process fires each event late by a
  // constant 10–75 ms of wall time (0.2–1.5 world s at speed 20; in one process they are on time
  // to 0.1 ms): its start-up time, as if the events were scheduled from after the epoch.
  GIVEN("a world process alone at speed 100 with events at t=100, 150 and 200") {
    net_team t(2);
    t.write("task.yaml", "task: t\ntree: \"a\"\nbehaviors:\n  a: {duration: 1}\n");
    auto team =
        t.write_team("team.yaml", "world_only", "task.yaml", {"r1"}, 100, "{p1: false, p2: false, p3: false}",
                     "events:\n  - {at: 100, set: {p1: true}}\n  - {at: 150, set: {p2: true}}\n"
                     "  - {at: 200, set: {p3: true}}\n");
    auto trace = (t.dir() / "world-trace.jsonl").string();
    auto& w = t.world(team, {"--trace", trace, "-v"});
    WHEN("the last event has fired and the world is stopped") {
      auto last = w.wait_for_line(std::regex("world p3=true$"), 10s);
      INFO(t.output("world"));
      REQUIRE(last);
      w.signal(SIGINT);
      REQUIRE(w.wait(10s));
      THEN("no change is early, and the least late is within 0.5 world s (5 ms of wall time)") {
        // The bug made every event late by the same start-up time (1–7.5 world s here); a busy
        // machine can delay one timer by tens of ms, so one late event alone proves nothing.
        std::map<std::string, double> at;
        std::istringstream in(slurp(trace));
        for (std::string line; std::getline(in, line);) {
          auto e = nlohmann::json::parse(line, nullptr, false);
          if (!e.is_discarded() && e.value("event", "") == "world")
            at[e.value("detail", "")] = e.value("t", -1.0);
        }
        INFO("world trace:\n" << slurp(trace));
        REQUIRE(at.count("p1=true"));
        REQUIRE(at.count("p2=true"));
        REQUIRE(at.count("p3=true"));
        const double late1 = at["p1=true"] - 100, late2 = at["p2=true"] - 150, late3 = at["p3=true"] - 200;
        for (double late : {late1, late2, late3}) CHECK(late >= -0.05);
        CHECK(std::min({late1, late2, late3}) <= 0.5);
      }
      t.check_clean();
    }
  }
}

SCENARIO("across processes a joint x, a joint c and a nested WHILE",
         "[net][processes][while][joint][nested]") {
  GIVEN("fetch THEN (carry WHILE hold), carry joint for 2, three robot processes") {
    net_team t(4);
    t.write("task.yaml", joint_x_task);
    auto team =
        t.write_team("team.yaml", "joint_x", "task.yaml", {"r1", "r2", "r3"}, speed, "{door_held: false}");
    auto r = launch(t, team);
    INFO(r.brief());
    THEN("the two robots that are not holding carry; done 7 s after the start") {
      check_while_done(r, "carry", "hold", true);
      auto holders = r.robots("hold", "achieved");
      REQUIRE(holders.size() == 1);
      auto carriers = r.robots("carry", "end");
      for (const auto& e : r.of("carry", "done")) carriers.insert(e.robot);  // adopted while engaged
      CHECK(carriers.size() >= 1);
      for (const auto& c : r.robots("carry", "start")) CHECK(holders.count(c) == 0);
      check_span(r, "carry", 7.0);
    }
  }
  GIVEN("fetch THEN (pour WHILE steady), steady a joint maintain for 2, three robot processes") {
    net_team t(4);
    t.write("task.yaml", joint_c_task);
    auto team =
        t.write_team("team.yaml", "joint_c", "task.yaml", {"r1", "r2", "r3"}, speed, "{cup_steady: false}");
    auto r = launch(t, team);
    INFO(r.brief());
    THEN("two robots steady, the third pours, both stop when pour is done; done 6 s after the start") {
      check_while_done(r, "pour", "steady");
      auto steadiers = r.robots("steady", "achieved");
      CHECK(steadiers.size() == 2);
      CHECK(steadiers.count(finisher(r, "pour")) == 0);
      check_span(r, "pour", 6.0);
    }
  }
  GIVEN("(prep THEN (pour WHILE hold_cup)) WHILE hold_tray, three robot processes") {
    net_team t(4);
    t.write("task.yaml", nested_task);
    auto team = t.write_team("team.yaml", "nested", "task.yaml", {"r1", "r2", "r3"}, speed,
                             "{cup_held: false, tray_held: false}");
    auto r = launch(t, team);
    INFO(r.brief());
    THEN("tray, cup and pour on three different robots; both released; done 7 s after the start") {
      check_while_done(r, "pour", "hold_cup");
      check_while_done(r, "pour", "hold_tray");
      auto tray = r.robots("hold_tray", "achieved");
      auto cup = r.robots("hold_cup", "achieved");
      REQUIRE(tray.size() == 1);
      REQUIRE(cup.size() == 1);
      auto pourer = finisher(r, "pour");
      CHECK(*tray.begin() != *cup.begin());
      CHECK(*tray.begin() != pourer);
      CHECK(*cup.begin() != pourer);
      check_span(r, "pour", 7.0);
    }
  }
}
