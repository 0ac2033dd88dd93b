// An OR raced across processes (docs/semantics.md §3, the OR rule and "A withdrawal crossing a
// start"; §4, §5), through `teamtree launch` on the real clock: every robot process can do only
// the leaves of its own alternative of "(x1 THEN y1) OR (x2 THEN y2) OR …", so when the task
// starts each robot reaches for its own alternative at the same moment, a race every run. The
// verdict must not depend on the order the copies hear of the starts in: the first alternative
// (in child order) that any robot started is the one completed, no leaf of any other alternative
// ever ends, nothing is done twice, and the launch exits 0. With one robot an alternative, the
// first alternative's holder keeps it (only the later alternatives' holders abort). Alternatives
// are THENs of two steps (a goal between the OR and the leaf that starts), and in one case bare
// leaves (the OR's children are the leaves that start). Each case is
// launched several times; every launch must hold. The launches in which x1 and another
// alternative both started (a real race: the second starter had not yet heard of the first
// claim) are counted, and some must have raced, or the test tested nothing.

#include <catch2/catch.hpp>
#include <iomanip>

#include "net_support.hpp"

using namespace teamtree::testing;
using namespace std::chrono_literals;

namespace {

constexpr double speed = 20;  // a world second is 50 ms of wall time

// The OR of a case: `alternatives` of them, each "(xi THEN yi)" (steps) or the leaf "xi"; xi and
// yi need capability Ci. x takes 2 world s (100 ms of wall time: longer than the 50 ms claim
// window, so no early-success wait), y 1.
struct shape {
  int alternatives = 2;
  bool steps = true;
};

std::string or_task(const shape& sh) {
  std::string tree, behaviors;
  for (int i = 1; i <= sh.alternatives; ++i) {
    auto n = std::to_string(i);
    tree += (i > 1 ? " OR " : "") + (sh.steps ? "(x" + n + " THEN y" + n + ")" : "x" + n);
    behaviors += "  x" + n + ": {duration: 2, capabilities: [C" + n + "]}\n";
    if (sh.steps) behaviors += "  y" + n + ": {duration: 1, capabilities: [C" + n + "]}\n";
  }
  return "task: or_race_" + std::to_string(sh.alternatives) + "\ntree: \"" + tree + "\"\nbehaviors:\n" +
         behaviors;
}

// Node ids of the task: the OR is "0", alternative i (1-based) is "0.(i-1)" — the leaf xi, or
// the THEN whose x is "0.(i-1).0" and y "0.(i-1).1". The alternative of a node id (0 for the
// OR). Goals trace only their statuses, so a start, end or abort is always a leaf's.
int alternative_of(const std::string& node) {
  static const std::regex in_alt(R"(^0\.([0-9]+)(\.[01])?$)");
  std::smatch m;
  if (!std::regex_match(node, m, in_alt)) return 0;
  return std::stoi(m[1]) + 1;
}
// The leaves of alternative `alt`, each to be completed once when it wins.
std::map<std::string, int> leaves_of(const shape& sh, int alt) {
  auto a = "0." + std::to_string(alt - 1);
  if (!sh.steps) return {{a, 1}};
  return {{a + ".0", 1}, {a + ".1", 1}};
}

struct trace_event {
  double t = 0;
  std::string robot, node, name, event, detail;
};

struct outcome {
  std::optional<int> code;
  nlohmann::json report;
  bool trace_read = false;
  std::vector<trace_event> trace;          // the merged trace's events (header left out)
  std::map<int, double> first_start;       // alternative → world time of its first leaf start
  std::map<std::string, int> completions;  // node → completions over the robots' reports
  std::vector<trace_event> foreign_ends;   // ends of leaves outside the winning alternative
  std::vector<trace_event> winner_aborts;  // aborts of the winning alternative's leaves
  int first = 0;                           // the first alternative (child order) any robot started
  bool raced = false;                      // x1 and another alternative both started
  int alternatives_started = 0;
  double wall = 0;        // seconds, launch to exit
  std::string output;     // launch's stdout and stderr
  std::string excerpt;    // the leaves' and alternatives' events, for messages
  std::string diagnosis;  // what the trace shows went wrong, for messages
};

std::string leaf_text(const trace_event& e) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(3) << e.robot << " " << e.event << " " << e.name << " (" << e.node
    << ") at " << e.t << (e.detail.empty() ? "" : " (" + e.detail + ")");
  return s.str();
}

// Hints for a failure, read from the trace (they change no verdict).
std::string diagnose(const outcome& o) {
  if (!o.first) return "";
  std::ostringstream s;
  double first_t = o.first_start.at(o.first);
  for (const auto& e : o.trace) {
    if (e.t > first_t) break;
    int alt = alternative_of(e.node);
    if (e.event == "end" && alt && alt != o.first)
      s << "- alternative " << o.first << " was first started at " << first_t << ", after " << leaf_text(e)
        << ": alternative " << alt << " was under way (between its steps?), this is no start race\n";
    if (e.event == "done" && e.node == "0")
      s << "- alternative " << o.first << " was first started at " << first_t << ", after the OR was done on "
        << e.robot << " at " << e.t << "\n";
  }
  for (const auto& e : o.winner_aborts)
    s << "- the first alternative's holder aborted it: " << leaf_text(e)
      << " (a withdrawal crossing its start, not held back?)\n";
  return s.str();
}

std::string excerpt_of(const std::vector<trace_event>& trace) {
  std::ostringstream s;
  for (const auto& e : trace) {
    if (!alternative_of(e.node) && e.node != "0") continue;
    s << "  " << std::fixed << std::setprecision(3) << e.t << " " << e.robot << " " << e.event << " "
      << e.name << " (" << e.node << ")" << (e.detail.empty() ? "" : ": " + e.detail) << "\n";
  }
  return s.str();
}

// One launch of a team of `robots` (YAML flow maps) on the OR of `sh`.
outcome launch_once(const shape& sh, const std::vector<std::string>& robots, const std::string& name) {
  net_team t(1 + static_cast<int>(robots.size()));
  t.write("task.yaml", or_task(sh));
  auto team = t.write_team("team.yaml", name, "task.yaml", robots, speed);
  auto json = (t.dir() / "team-report.json").string();
  auto trace = t.dir() / "team-trace.jsonl";
  auto started = clock_type::now();
  auto& l = t.start("launch", {"launch", team, "--json", json, "--trace", trace.string(), "--timeout", "40"});
  outcome o;
  o.code = l.wait(50s);
  o.wall = seconds_d(clock_type::now() - started).count();
  if (!o.code) l.signal(SIGINT);  // then net_team's destructor kills what is left
  o.output = t.output("launch");
  o.report = read_json(json);
  {
    std::istringstream in(slurp(trace));
    for (std::string line; std::getline(in, line);) {
      if (line.empty()) continue;
      auto j = nlohmann::json::parse(line, nullptr, false);
      if (j.is_discarded() || !j.is_object()) continue;
      o.trace_read = true;
      if (j.value("event", "") == "task") continue;
      auto str = [&](const char* k) {
        return j.contains(k) && j[k].is_string() ? j[k].get<std::string>() : "";
      };
      o.trace.push_back(
          {j.value("t", -1.0), str("robot"), str("node"), str("name"), str("event"), str("detail")});
    }
  }
  // A race: alternatives started before any leaf ended (at the task's start, not later on).
  std::set<int> before_an_end;
  bool ended = false;
  for (const auto& e : o.trace) {
    int alt = alternative_of(e.node);
    if (!alt) continue;
    if (e.event == "end") ended = true;
    if (e.event == "start" && !ended) before_an_end.insert(alt);
    if (e.event == "start" && !o.first_start.count(alt)) o.first_start[alt] = e.t;
  }
  o.first = o.first_start.empty() ? 0 : o.first_start.begin()->first;
  // The first alternative against any other: with four, x1 against x2 alone was 2–5 launches of
  // 10 on a quiet machine and none of 10 once in the full suite, where x1 against x3 or x4 is
  // the same race for the rule.
  o.raced = before_an_end.count(1) && before_an_end.size() >= 2;
  o.alternatives_started = static_cast<int>(before_an_end.size());
  for (const auto& e : o.trace) {
    int alt = alternative_of(e.node);
    if (!alt) continue;
    if (e.event == "end" && alt != o.first) o.foreign_ends.push_back(e);
    if (e.event == "abort" && alt == o.first) o.winner_aborts.push_back(e);
  }
  if (o.report.is_object() && o.report.contains("robots"))
    for (const auto& [id, rob] : o.report["robots"].items())
      for (const auto& n : rob.value("nodes", nlohmann::json::array()))
        if (n.is_string()) ++o.completions[n.get<std::string>()];
  o.excerpt = excerpt_of(o.trace);
  o.diagnosis = diagnose(o);
  t.check_clean();
  return o;
}

// Every check of one launch. `one_robot_an_alternative`: nobody else can take the first
// alternative's leaves, so its holder must never abort them.
void check_launch(const shape& sh, const outcome& o, bool one_robot_an_alternative) {
  INFO("launch took " << o.wall << " s of wall time");
  INFO("launch output:\n" << o.output);
  INFO("trace of the OR's nodes (t robot event name (node)):\n" << o.excerpt);
  INFO("diagnosis:\n" << o.diagnosis);
  REQUIRE(o.code.has_value());
  CHECK(*o.code == 0);
  REQUIRE(o.report.is_object());
  CHECK(o.report.value("outcome", "") == "done");
  CHECK(o.report.value("duplicates", -1) == 0);
  REQUIRE(o.trace_read);
  REQUIRE(o.first > 0);
  INFO("first alternative started: " << o.first << " (alternatives started: " << o.alternatives_started
                                     << "; completions: " << describe(o.completions) << ")");
  // The verdict: the first alternative started is the one completed, each of its leaves once,
  // nothing else.
  CHECK(o.completions == leaves_of(sh, o.first));
  std::string ends;
  for (const auto& e : o.foreign_ends) ends += e.robot + " end " + e.name + " (" + e.node + ") ";
  INFO("ends of leaves outside alternative " << o.first << ": " << ends);
  CHECK(o.foreign_ends.empty());
  if (one_robot_an_alternative) {
    std::string aborts;
    for (const auto& e : o.winner_aborts) aborts += e.robot + " abort " + e.name + ": " + e.detail + "; ";
    INFO("aborts in the first alternative: " << aborts);
    CHECK(o.winner_aborts.empty());
  }
}

struct tally {
  int launches = 0, raced = 0, multi = 0;
  double wall = 0, longest = 0;
  void add(const outcome& o) {
    ++launches;
    raced += o.raced ? 1 : 0;
    multi += o.alternatives_started >= 2 ? 1 : 0;
    wall += o.wall;
    longest = std::max(longest, o.wall);
  }
  std::string text() const {
    std::ostringstream s;
    s << raced << " of " << launches
      << " launches raced (x1 and another both started before any leaf ended), " << multi
      << " had two alternatives or more started so; launches took " << std::fixed << std::setprecision(1)
      << wall << " s of wall time (longest " << longest << " s)";
    return s.str();
  }
};

void run_case(int repetitions, const shape& sh, const std::vector<std::string>& robots,
              const std::string& name, bool one_robot_an_alternative) {
  tally tl;
  for (int rep = 0; rep < repetitions; ++rep) {
    auto o = launch_once(sh, robots, name);
    INFO("repetition " << rep);
    check_launch(sh, o, one_robot_an_alternative);
    tl.add(o);
  }
  WARN(name << ": " << tl.text());
  INFO(tl.text());
  // The race must have happened in some launches, or this tested nothing: x1 against another at
  // least once, and two alternatives or more started at once in a quarter of the launches.
  CHECK(tl.raced >= 1);
  CHECK(tl.multi >= std::max(1, repetitions / 4));
}

}  // namespace

SCENARIO("across processes two robots racing for two leaf alternatives of an OR: the first alternative wins",
         "[net][processes][or]") {
  GIVEN("x1 OR x2; r1 alone can do x1, r2 alone x2") {
    const std::vector<std::string> robots{"{id: r1, capabilities: [C1]}", "{id: r2, capabilities: [C2]}"};
    WHEN("it is launched 10 times (2 robot processes)") {
      THEN(
          "every time the first alternative started is completed, the other never ends, no duplicate, exit "
          "0") {
        run_case(10, {2, false}, robots, "or_race_leaves", true);
      }
    }
  }
}

SCENARIO("across processes two robots racing for the two alternatives of an OR: the first alternative wins",
         "[net][processes][or]") {
  GIVEN("(x1 THEN y1) OR (x2 THEN y2); r1 alone can do alternative 1, r2 alone alternative 2") {
    const std::vector<std::string> robots{"{id: r1, capabilities: [C1]}", "{id: r2, capabilities: [C2]}"};
    WHEN("it is launched 10 times (2 robot processes)") {
      THEN("every time the first alternative started is completed, nothing else ends, no duplicate, exit 0") {
        run_case(10, {2, true}, robots, "or_race_pair", true);
      }
    }
  }
}

SCENARIO("across processes four robots racing for four alternatives of an OR: the first started wins",
         "[net][processes][or]") {
  GIVEN("(x1 THEN y1) OR … OR (x4 THEN y4); robot ri alone can do alternative i") {
    const std::vector<std::string> robots{"{id: r1, capabilities: [C1]}", "{id: r2, capabilities: [C2]}",
                                          "{id: r3, capabilities: [C3]}", "{id: r4, capabilities: [C4]}"};
    WHEN("it is launched 10 times (4 robot processes)") {
      THEN("every time the first alternative started is completed, nothing else ends, no duplicate, exit 0") {
        run_case(10, {4, true}, robots, "or_race_four", true);
      }
    }
  }
}

SCENARIO("across processes two pairs of robots racing for the two alternatives of an OR: the first wins",
         "[net][processes][or]") {
  GIVEN("(x1 THEN y1) OR (x2 THEN y2); r1 and r2 can do alternative 1, r3 and r4 alternative 2") {
    const std::vector<std::string> robots{"{id: r1, capabilities: [C1]}", "{id: r2, capabilities: [C1]}",
                                          "{id: r3, capabilities: [C2]}", "{id: r4, capabilities: [C2]}"};
    WHEN("it is launched 8 times (4 robot processes)") {
      THEN("every time the first alternative started is completed, nothing else ends, no duplicate, exit 0") {
        run_case(8, {2, true}, robots, "or_race_pairs", false);
      }
    }
  }
}
