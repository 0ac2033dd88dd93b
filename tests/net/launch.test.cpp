// `teamtree launch TEAM.yaml` (docs/semantics.md §8, §9): the world and every robot as child processes,
// their lines prefixed, one merged team report; and no child left behind — when the task is
// done, when it stalls, on SIGINT, and when the launcher itself is killed.

#include <catch2/catch.hpp>

#include "net_support.hpp"

using namespace teamtree::testing;
using namespace std::chrono_literals;

namespace {

std::vector<std::string> launch_args(const std::string& team, const std::string& json,
                                     const std::vector<std::string>& extra = {}) {
  std::vector<std::string> a{"launch", team, "--json", json};
  a.insert(a.end(), extra.begin(), extra.end());
  return a;
}

// No process mentions the team's directory right now (the launcher has already reaped them).
void check_no_child_now(const net_team& t) {
  auto left = processes_mentioning(t.dir().string());
  std::string pids;
  for (auto p : left) pids += std::to_string(p) + " ";
  INFO("left behind: " << pids);
  CHECK(left.empty());
}

// Whether a robot of the tea team prints a start within 15 s: the team is working.
bool robot_started(process& l) {
  return l.wait_for_line(std::regex(R"(^\[r[123]\] \[\s*[0-9.]+\] r[123] start )"), seconds_d(15))
      .has_value();
}

}  // namespace

SCENARIO("launch runs the team to the end and merges the reports", "[net][processes][launch]") {
  GIVEN("the tea team file at speed 4") {
    net_team t;
    auto team = t.write_tea_team("team.yaml", "tea_launch", 4);
    auto json = (t.dir() / "team-report.json").string();
    WHEN("it is launched") {
      auto& l = t.start("launch", launch_args(team, json));
      auto code = l.wait(40s);
      INFO(t.output("launch"));
      REQUIRE(code.has_value());
      THEN("it exits 0 with no child left, each child's lines prefixed") {
        CHECK(*code == 0);
        check_no_child_now(t);
        const std::string out = l.out();
        CHECK(process::find_line(
            out, std::regex("^\\[world\\] world of team 'tea_launch' listening on 127\\.0\\.0\\.1:" +
                            std::to_string(t.world_port()) + "$")));
        for (const char* id : {"r1", "r2", "r3"})
          CHECK(process::find_line(out, std::regex(std::string("^\\[") + id + "\\] robot '" + id +
                                                   "' of team 'tea_launch' listening on")));
        CHECK(process::find_line(out, std::regex(R"(^\[r[123]\] \[\s*[0-9.]+\] r[123] start )")));
        AND_THEN("the merged report: done, duplicates 0, every robot present, every behavior once") {
          auto r = read_json(json);
          REQUIRE(r.is_object());
          CHECK(r.value("outcome", "") == "done");
          CHECK(r.value("duplicates", -1) == 0);
          CHECK(r.value("makespan", 0.0) > 0);
          CHECK(r.contains("conflicts"));
          CHECK(r.contains("messages"));
          CHECK(r.contains("lost"));
          CHECK(r.value("reports", 0) == 3);
          std::vector<std::vector<std::string>> nodes;
          for (const char* id : {"r1", "r2", "r3"}) {
            INFO("robot " << id << ": " << r["robots"].dump());
            REQUIRE(r["robots"].contains(id));
            CHECK(!r["robots"][id].contains("report"));  // "report": "none" marks a robot without one
            CHECK(r["robots"][id].contains("behaviors"));
            CHECK(r["robots"][id].contains("busy"));
            std::vector<std::string> n;
            for (const auto& x : r["robots"][id].value("nodes", nlohmann::json::array()))
              n.push_back(x.get<std::string>());
            nodes.push_back(n);
          }
          check_tea_once(count_nodes(nodes));
        }
      }
      t.check_clean();
    }
  }
}

SCENARIO("launch of a team whose task stalls ends non-zero, names the block, leaves no child",
         "[net][processes][launch][stall]") {
  GIVEN("a team file with stall_timeout 0.5 whose second step waits for a predicate never true") {
    net_team t;
    t.write("stuck.yaml",
            "task: stuck\n"
            "tree: \"a THEN b\"\n"
            "behaviors:\n"
            "  a: {duration: 1}\n"
            "  b: {duration: 1, preconditions: [never_true]}\n");
    auto team = t.write_team("team.yaml", "stuck_launch", "stuck.yaml", {"r1", "r2", "r3"}, 4,
                             "{never_true: false}", "stall_timeout: 0.5\n");
    auto json = (t.dir() / "team-report.json").string();
    WHEN("it is launched") {
      auto started = clock_type::now();
      auto& l = t.start("launch", launch_args(team, json));
      auto code = l.wait(40s);
      double took = seconds_d(clock_type::now() - started).count();
      INFO(t.output("launch"));
      REQUIRE(code.has_value());
      THEN("it exits non-zero within a bounded time, with no child left") {
        CHECK(*code != 0);
        CHECK(*code != 130);
        CHECK(took < 15);
        check_no_child_now(t);
        AND_THEN("the merged report says stalled, and each robot's own summary says what b waits for") {
          auto r = read_json(json);
          REQUIRE(r.is_object());
          CHECK(r.value("outcome", "") == "stalled");
          CHECK(r.value("duplicates", -1) == 0);
          for (const char* id : {"r1", "r2", "r3"})
            CHECK(process::find_line(l.out(), std::regex(std::string("^\\[") + id + "\\] robot '" + id +
                                                         "': outcome: stalled .*never_true")));
        }
      }
      t.check_clean();
    }
  }
}

SCENARIO("SIGINT to launch mid-run stops every child and exits 130", "[net][processes][launch][signal]") {
  GIVEN("the tea team launched at speed 0.5 (a run of ~14 s)") {
    net_team t;
    auto team = t.write_tea_team("team.yaml", "tea_sigint", 0.5);
    auto json = (t.dir() / "team-report.json").string();
    auto& l = t.start("launch", launch_args(team, json));
    {
      INFO(t.output("launch"));
      REQUIRE(robot_started(l));
    }
    REQUIRE(processes_mentioning(t.dir().string()).size() >= 5);  // launch, world, r1, r2, r3

    WHEN("it gets SIGINT") {
      auto sent = clock_type::now();
      l.signal(SIGINT);
      auto code = l.wait(10s);
      double took = seconds_d(clock_type::now() - sent).count();
      INFO(t.output("launch"));
      REQUIRE(code.has_value());
      THEN("it exits 130 quickly and no world or robot process of the team remains") {
        CHECK(*code == 130);
        CHECK(took < 5);
        check_no_child_now(t);
        t.check_clean();
      }
    }
    WHEN("it gets SIGTERM") {
      l.signal(SIGTERM);
      auto code = l.wait(10s);
      INFO(t.output("launch"));
      REQUIRE(code.has_value());
      THEN("it exits 130 and no world or robot process of the team remains") {
        CHECK(*code == 130);
        check_no_child_now(t);
        t.check_clean();
      }
    }
    WHEN("it gets SIGKILL") {
      l.signal(SIGKILL);
      REQUIRE(l.wait(5s));
      THEN("its children die with it (PR_SET_PDEATHSIG)") {
        t.check_clean();
      }
      // A killed launcher cannot remove its scratch directory of reports: the test does.
      std::error_code ec;
      fs::remove_all(fs::temp_directory_path() / ("teamtree-launch-" + std::to_string(l.pid())), ec);
    }
  }
}

SCENARIO("a robot process that dies by a signal is named on the launcher's error output",
         "[net][processes][launch][signal]") {
  GIVEN("the tea team launched at speed 1 (a run of ~7 s), working") {
    net_team t;
    auto team = t.write_tea_team("team.yaml", "tea_crash", 1);
    auto json = (t.dir() / "team-report.json").string();
    auto& l = t.start("launch", launch_args(team, json));
    {
      INFO(t.output("launch"));
      REQUIRE(robot_started(l));
    }
    // r2's process of this team (another test's team may have an r2 too): the launcher's child.
    pid_t r2 = robot_pid(l.pid(), "r2", seconds_d(5));
    REQUIRE(r2 > 0);
    WHEN("r2's process is killed with SIGSEGV") {
      ::kill(r2, SIGSEGV);
      auto code = l.wait(60s);
      INFO(t.output("launch"));
      REQUIRE(code.has_value());
      THEN("the launcher says which robot and which signal; its teammates finish the task") {
        CHECK(process::find_line(l.err(),
                                 std::regex("^launch: the process of robot 'r2' was killed by signal 11 ")));
        auto r = read_json(json);
        REQUIRE(r.is_object());
        CHECK(r.value("outcome", "") == "done");
        CHECK(r["robots"]["r2"].value("report", "") == "none");
        check_no_child_now(t);
        t.check_clean();
      }
    }
  }
}

SCENARIO("the merged report of a stalled launch says why it stalled",
         "[net][processes][launch][stall][bug]") {
  // docs/semantics.md §8, §9: outcome stalled "with why", naming what each blocked node waits for. Seen:
  // every robot's own report has reason "b (0.1) waits for precondition 'never_true'", the merged team report
  // (launch --json, and its summary line) has reason "".
  GIVEN("a team file with stall_timeout 0.5 whose second step waits for a predicate never true") {
    net_team t;
    t.write("stuck.yaml",
            "task: stuck\n"
            "tree: \"a THEN b\"\n"
            "behaviors:\n"
            "  a: {duration: 1}\n"
            "  b: {duration: 1, preconditions: [never_true]}\n");
    auto team = t.write_team("team.yaml", "stuck_why", "stuck.yaml", {"r1", "r2", "r3"}, 4,
                             "{never_true: false}", "stall_timeout: 0.5\n");
    auto json = (t.dir() / "team-report.json").string();
    auto& l = t.start("launch", launch_args(team, json));
    auto code = l.wait(40s);
    INFO(t.output("launch"));
    REQUIRE(code.has_value());
    THEN("the merged reason names the precondition b waits for") {
      auto r = read_json(json);
      REQUIRE(r.is_object());
      CHECK(r.value("outcome", "") == "stalled");
      CHECK(r.value("reason", "").find("never_true") != std::string::npos);
    }
    t.check_clean();
  }
}

SCENARIO("the merged report of a launch with no fault lists no lost robot", "[net][processes][launch][bug]") {
  // docs/design-notes.md: a robot that exits normally has *left*, it is not lost. Seen: the
  // merged "lost" (and the summary's "lost rN at T s" lines) list robots that simply finished.
  GIVEN("the tea team file at speed 4") {
    net_team t;
    auto team = t.write_tea_team("team.yaml", "tea_nolost", 4);
    auto json = (t.dir() / "team-report.json").string();
    auto& l = t.start("launch", launch_args(team, json));
    auto code = l.wait(40s);
    INFO(t.output("launch"));
    REQUIRE(code.has_value());
    CHECK(*code == 0);
    THEN("lost is empty") {
      auto r = read_json(json);
      REQUIRE(r.is_object());
      CHECK(r.value("outcome", "") == "done");
      CHECK(r["lost"].empty());
      CHECK_FALSE(process::find_line(l.out(), std::regex("^  lost r[123] at ")));
    }
    t.check_clean();
  }
}

SCENARIO("linking a team of processes costs messages for what is news, not for every node",
         "[net][processes][launch][scale]") {
  // Issue 13: on a first link every node of every robot used to tell each teammate's copy its
  // state, INACTIVE included (R·(R−1)·N messages: 64 processes on a 118-node task sent 476,000
  // before any work), and the hello carried every node's handle (a CAF proxy each). Now a link
  // carries one courier, and a copy with nothing to tell says nothing.
  GIVEN("four robot processes on `a OR (b1 THEN … THEN b60)`: 62 nodes, one short job to do") {
    net_team t;
    std::string tree = "a OR (";
    for (int i = 1; i <= 60; ++i) tree += (i > 1 ? " THEN b" : "b") + std::to_string(i);
    tree += ")";
    t.write("task.yaml", "task: wide\ntree: \"" + tree + "\"\ndefaults: {duration: 1}\n");
    auto team = t.write_team("team.yaml", "wide", "task.yaml", {"r1", "r2", "r3", "r4"}, 4);
    auto json = (t.dir() / "team-report.json").string();
    WHEN("it is launched") {
      auto& l = t.start("launch", launch_args(team, json));
      auto code = l.wait(60s);
      INFO(t.output("launch"));
      REQUIRE(code.has_value());
      THEN("the task is done once, with fewer messages between robots than one a node and link") {
        CHECK(*code == 0);
        auto r = read_json(json);
        REQUIRE(r.is_object());
        CHECK(r.value("outcome", "") == "done");
        CHECK(r.value("duplicates", -1) == 0);
        REQUIRE(r.contains("messages"));
        // 62 nodes × 12 directed links = 744 (the code before sent 786); the work itself needs
        // a claim, a DONE and the robots' idle/busy news: a few dozen.
        CHECK(r["messages"].value("remote", 100000ull) < 100);
      }
    }
  }
}
