// `teamtree launch --trace FILE` writes the team's merged trace: every robot's events as JSON
// lines in world-time order (docs/semantics.md §9, issue 8). Output is
// line-buffered when stdout is not a terminal: a redirected `run`, `robot` or `launch` that is
// killed (SIGKILL) after some lines keeps every line it printed — the lines are there while it
// still runs, not only at its exit.

#include <catch2/catch.hpp>

#include "net_support.hpp"

using namespace teamtree::testing;
using namespace std::chrono_literals;

namespace {

std::vector<nlohmann::json> read_jsonl(const fs::path& p, std::vector<std::string>& bad) {
  std::vector<nlohmann::json> out;
  std::istringstream in(slurp(p));
  for (std::string l; std::getline(in, l);) {
    if (l.empty()) continue;
    try {
      out.push_back(nlohmann::json::parse(l));
    } catch (const std::exception&) {
      bad.push_back(l);
    }
  }
  return out;
}

// The live lines of launch's stdout ("[r1] [    0.55] r1 start cup (0.0.0)"), prefixes removed.
std::vector<live_event> launch_events(const std::string& out) {
  std::string unprefixed;
  static const std::regex prefix(R"(^\[[A-Za-z0-9_]+\] )");
  std::istringstream in(out);
  for (std::string l; std::getline(in, l);)
    unprefixed += std::regex_replace(l, prefix, "", std::regex_constants::format_first_only) + "\n";
  return parse_events(unprefixed);
}

bool ends_with_newline(const std::string& s) {
  return !s.empty() && s.back() == '\n';
}

}  // namespace

SCENARIO("launch --trace writes every robot's events, merged in world-time order",
         "[net][processes][launch][trace]") {
  GIVEN("the tea team of three robot processes at speed 10") {
    net_team t;
    auto team = t.write_tea_team("team.yaml", "tea_trace", 10);
    auto json = (t.dir() / "team-report.json").string();
    auto trace = t.dir() / "team-trace.jsonl";
    WHEN("it is launched with --trace") {
      auto& l = t.start("launch", {"launch", team, "--json", json, "--trace", trace.string()});
      auto code = l.wait(40s);
      INFO(t.output("launch"));
      REQUIRE(code.has_value());
      REQUIRE(*code == 0);
      std::vector<std::string> bad;
      auto events = read_jsonl(trace, bad);
      INFO("trace:\n" << slurp(trace));
      THEN("every line is a JSON event, in non-decreasing world time") {
        CHECK(bad.empty());
        REQUIRE(events.size() > 10);
        double last = -1;
        for (const auto& e : events) {
          REQUIRE(e.contains("t"));
          REQUIRE(e.contains("robot"));
          REQUIRE(e.contains("event"));
          CHECK(e["t"].get<double>() >= last);
          last = e["t"].get<double>();
        }
        AND_THEN(
            "all three robots' events are there, and every completion of the merged report is one end event "
            "of its robot") {
          std::set<std::string> robots;
          std::map<std::string, std::vector<std::string>> ends;  // node → robots that ended it
          for (const auto& e : events) {
            robots.insert(e.value("robot", ""));
            if (e.value("event", "") == "end") ends[e.value("node", "")].push_back(e.value("robot", ""));
          }
          for (const char* id : {"r1", "r2", "r3"}) CHECK(robots.count(id) == 1);
          auto r = read_json(json);
          REQUIRE(r.is_object());
          size_t completions = 0;
          for (const char* id : {"r1", "r2", "r3"})
            for (const auto& n : r["robots"][id].value("nodes", nlohmann::json::array())) {
              ++completions;
              INFO("node " << n << " completed by " << id);
              CHECK(ends[n.get<std::string>()] == std::vector<std::string>{id});
            }
          CHECK(completions == 6);
          size_t end_events = 0;
          for (const auto& [n, who] : ends) end_events += who.size();
          CHECK(end_events == completions);
          AND_THEN("every start, end and abort line a robot printed is an event of the trace") {
            auto printed = launch_events(l.out());
            size_t checked = 0;
            for (const auto& p : printed) {
              if (p.event != "start" && p.event != "end" && p.event != "abort") continue;
              ++checked;
              bool found = false;
              for (const auto& e : events)
                if (e.value("robot", "") == p.robot && e.value("event", "") == p.event &&
                    e.value("node", "") == p.node && std::abs(e.value("t", -1.0) - p.t) <= line_eps)
                  found = true;
              INFO("printed: " << p.robot << " " << p.event << " " << p.label << " (" << p.node << ") at "
                               << p.t);
              CHECK(found);
            }
            CHECK(checked >= 12);  // 6 starts and 6 ends at least
          }
        }
      }
      t.check_clean();
    }
  }
}

SCENARIO("a redirected teamtree run prints each line as it happens and keeps it when killed",
         "[net][processes][buffering]") {
  GIVEN("a real-clock run of a (0.2 s) THEN b (1000 s) with stdout to a file") {
    temp_dir dir;
    auto file = dir.write("long.yaml", R"Y(scenario: long_run
task:
  task: long_run
  tree: "a THEN b"
  behaviors:
    a: {duration: 0.2}
    b: {duration: 1000}
robots: [{id: r1}]
clock: {kind: real, speed: 1}
)Y");
    process p({TEAMTREE_BINARY, "run", file}, dir.path() / "run.out", dir.path() / "run.err");
    WHEN("the line 'start b' is awaited while it runs") {
      auto line = p.wait_for_line(std::regex(R"(r1 start b \(0\.1\)$)"), 10s);
      INFO("stdout so far:\n" << p.out() << "\nstderr:\n" << p.err());
      THEN("it appears while the run goes on (not only at exit)") {
        REQUIRE(line);
        CHECK(p.running());
        AND_THEN("after SIGKILL the file still has every line printed, each complete") {
          const std::string before = p.out();
          p.signal(SIGKILL);
          REQUIRE(p.wait(5s));
          const std::string after = p.out();
          CHECK(after == before);
          CHECK(ends_with_newline(after));
          CHECK_THAT(after, Catch::Contains("r1 start a (0.0)") && Catch::Contains("r1 end a (0.0)"));
        }
      }
    }
  }
}

SCENARIO("a redirected robot process and launch print each line as it happens and keep it when killed",
         "[net][processes][buffering][launch]") {
  const char* long_task =
      "task: long\ntree: \"a THEN b\"\nbehaviors:\n  a: {duration: 0.2}\n  b: {duration: 1000}\n";
  GIVEN("a one-robot team of processes whose second step takes 1000 s (speed 1)") {
    net_team t(3);
    t.write("long.yaml", long_task);
    auto team = t.write_team("team.yaml", "long_robot", "long.yaml", {"r1"}, 1);
    WHEN("the world and the robot are started by hand, the robot's stdout to a file") {
      t.world(team);
      auto& r = t.robot(team, "r1");
      auto line = r.wait_for_line(std::regex(R"(r1 start b \(0\.1\)$)"), 15s);
      INFO(t.output("r1"));
      THEN("'start b' appears while the robot runs, and survives its SIGKILL") {
        REQUIRE(line);
        CHECK(r.running());
        const std::string before = r.out();
        r.signal(SIGKILL);
        REQUIRE(r.wait(5s));
        CHECK(r.out() == before);
        CHECK(ends_with_newline(r.out()));
        CHECK_THAT(r.out(), Catch::Contains("r1 end a (0.0)"));
      }
      t.finish();
    }
  }
  GIVEN("the same team launched, the launcher's stdout to a file") {
    net_team t(3);
    t.write("long.yaml", long_task);
    auto team = t.write_team("team.yaml", "long_launch", "long.yaml", {"r1"}, 1);
    WHEN("the robot's 'start b' line is awaited in the launcher's output") {
      auto& l = t.start("launch", {"launch", team});
      auto line = l.wait_for_line(std::regex(R"(^\[r1\] .*r1 start b \(0\.1\)$)"), 15s);
      INFO(t.output("launch"));
      THEN("it appears while the team runs (the robot's pipe and the launcher are line-buffered)") {
        REQUIRE(line);
        CHECK(l.running());
        AND_THEN(
            "after SIGKILL of the launcher every line printed is still in the file, and no child is left") {
          const std::string before = l.out();
          l.signal(SIGKILL);
          REQUIRE(l.wait(5s));
          CHECK(l.out() == before);
          CHECK(ends_with_newline(l.out()));
          CHECK_THAT(l.out(), Catch::Contains("[r1]") && Catch::Contains("r1 end a (0.0)"));
          t.check_clean();
          std::error_code ec;
          fs::remove_all(fs::temp_directory_path() / ("teamtree-launch-" + std::to_string(l.pid())), ec);
        }
      }
    }
  }
}
