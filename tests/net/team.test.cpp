// A team across processes (docs/semantics.md §4, §8, §9): a world process and one process a robot on
// 127.0.0.1 do tea-and-sandwich with the guarantees of one process; the handshake refuses a
// robot with another task fingerprint and a second process with a robot id already in use; a
// robot that starts late catches up from its teammates' DONE.

#include <catch2/catch.hpp>

#include "net_support.hpp"
#include "teamtree/task/fingerprint.hpp"
#include "teamtree/task/loader.hpp"

using namespace teamtree::testing;
using namespace std::chrono_literals;

namespace {

const std::vector<std::string> trio{"r1", "r2", "r3"};

// Waits for every robot in `tags` to exit; each must exit 0.
void expect_all_exit_ok(net_team& t, const std::vector<process*>& ps, const std::vector<std::string>& tags,
                        seconds_d timeout = 30s) {
  for (size_t i = 0; i < ps.size(); ++i) {
    auto code = ps[i]->wait(timeout);
    INFO(t.outputs(tags));
    INFO("robot " << tags[i]);
    REQUIRE(code.has_value());
    CHECK(*code == 0);
  }
}

// The reports of `tags`: each done, each its own robot's, duplicates 0.
std::vector<nlohmann::json> done_reports(const net_team& t, const std::vector<std::string>& tags,
                                         const std::vector<std::string>& ids) {
  std::vector<nlohmann::json> rs;
  for (size_t i = 0; i < tags.size(); ++i) {
    auto r = t.report(tags[i]);
    INFO("report of " << tags[i] << ": " << (r.is_null() ? std::string("missing") : r.dump()));
    REQUIRE(r.is_object());
    CHECK(r.value("outcome", "") == "done");
    CHECK(r.value("robot", "") == ids[i]);
    CHECK(r.value("duplicates", -1) == 0);
    rs.push_back(r);
  }
  return rs;
}

std::map<std::string, int> completions(const std::vector<nlohmann::json>& rs) {
  std::vector<std::vector<std::string>> lists;
  for (const auto& r : rs) lists.push_back(own_nodes(r));
  return count_nodes(lists);
}

bool printed_joined(const process& p, const std::string& me, const std::string& other) {
  return process::find_line(p.out(), std::regex("\\] " + me + " joined robot " + other + "$")).has_value();
}

// Every robot of `rs` (tags `trio`) printed "joined robot" for both others, within `timeout`.
bool all_linked(const std::vector<process*>& rs, seconds_d timeout) {
  return wait_until(
      [&] {
        for (size_t i = 0; i < trio.size(); ++i)
          for (const auto& o : trio)
            if (o != trio[i] && !printed_joined(*rs[i], trio[i], o)) return false;
        return true;
      },
      timeout);
}

// The team file of `team` (r1..r3 on tea-and-sandwich, speed 2) and one of the same team and
// ports with a fourth robot r4 whose task has cup's duration changed from 4 to 5; fingerprints.
// r4's certificate is of the team's CA (in team.certs, where r4 is to get it with --certs): the
// handshake, not TLS, is what refuses it.
struct stranger_files {
  std::string team, team4, fp, fp4, certs;
};
stranger_files write_stranger_files(net_team& t, const std::string& team_name) {
  stranger_files f;
  f.team = t.write_tea_team("team.yaml", team_name, 2);
  std::string changed = read_text(tea_task_path());
  const std::string cup = "cup:        {duration: 4";
  auto at = changed.find(cup);
  REQUIRE(at != std::string::npos);
  changed.replace(at, cup.size(), "cup:        {duration: 5");
  f.team4 = t.write_tea_team("team4.yaml", team_name, 2, 4, t.write("tea_changed.yaml", changed));
  f.fp = teamtree::task::fingerprint(teamtree::task::load_scenario_file(f.team).task);
  f.fp4 = teamtree::task::fingerprint(teamtree::task::load_scenario_file(f.team4).task);
  REQUIRE(f.fp != f.fp4);
  f.certs = net_team::certs_dir(f.team);
  t.certs(f.team);
  t.certs(f.team4, {"-o", f.certs});
  return f;
}

}  // namespace

SCENARIO("three robot processes complete tea-and-sandwich once, in order", "[net][processes][team]") {
  GIVEN("a world process and three robot processes on 127.0.0.1, speed 4") {
    net_team t;
    auto team = t.write_tea_team("team.yaml", "tea_procs", 4);
    t.world(team);
    std::vector<process*> rs;
    for (const auto& id : trio) rs.push_back(&t.robot(team, id));

    WHEN("they run to the end") {
      expect_all_exit_ok(t, rs, trio);

      THEN("each listened on its port, linked with both teammates, and reports done") {
        for (size_t i = 0; i < trio.size(); ++i) {
          INFO(t.output(trio[i]));
          CHECK(process::find_line(
              rs[i]->out(),
              std::regex("^robot '" + trio[i] + "' of team 'tea_procs' listening on 127\\.0\\.0\\.1:" +
                         std::to_string(t.port(static_cast<int>(i))) + "$")));
          for (const auto& other : trio)
            if (other != trio[i]) CHECK(printed_joined(*rs[i], trio[i], other));
        }
        auto reports = done_reports(t, trio, trio);

        AND_THEN("across the reports every behavior was completed exactly once, one filling only") {
          check_tea_once(completions(reports));
          AND_THEN("each report's nodes are the nodes its robot printed an end for") {
            auto ev = t.events(trio);
            for (size_t i = 0; i < trio.size(); ++i) {
              INFO(trio[i]);
              CHECK(sorted(own_nodes(reports[i])) == sorted(ended_nodes(ev, trio[i])));
            }
            AND_THEN("no later step of a THEN started, on any robot, before the step before it ended") {
              check_tea_order(t.events(trio));
            }
          }
        }
      }
      t.finish();
    }
  }
}

SCENARIO("teammates that finish their task have left, they are not lost", "[net][processes][team][bug]") {
  // docs/design-notes.md "Lost, left, back": one that exits normally has *left*. Seen: the last
  // robot to end lists the others in its report's "lost" and prints "lost robot rN".
  GIVEN("three robot processes that complete tea-and-sandwich with no fault") {
    net_team t;
    auto team = t.write_tea_team("team.yaml", "tea_left", 4);
    t.world(team);
    std::vector<process*> rs;
    for (const auto& id : trio) rs.push_back(&t.robot(team, id));
    expect_all_exit_ok(t, rs, trio);
    THEN("no report lists a lost robot and no robot printed 'lost robot'") {
      for (const auto& id : trio) {
        auto r = t.report(id);
        INFO(id << " report lost: " << (r.is_object() ? r["lost"].dump() : "?") << "\n" << t.output(id));
        CHECK(lost_in(r).empty());
        CHECK(events_of(t.events({id}), "lost").empty());
      }
    }
    t.finish();
  }
}

SCENARIO("a robot with another task fingerprint is refused, and says why", "[net][processes][handshake]") {
  GIVEN("three robots working on tea-and-sandwich, and a fourth whose task has another cup duration") {
    net_team t(6);
    auto [team, team4, fp, fp4, certs] = write_stranger_files(t, "tea_fp");
    t.world(team);
    std::vector<process*> rs;
    for (const auto& id : trio) rs.push_back(&t.robot(team, id));
    bool linked = all_linked(rs, 10s);
    {
      INFO(t.outputs(trio));
      REQUIRE(linked);
    }

    WHEN("the fourth robot process starts with its own team file (same team, same ports)") {
      auto& r4 = t.robot(team4, "r4", {"--certs", certs});
      auto code = r4.wait(15s);
      INFO(t.outputs({"r4"}));
      REQUIRE(code.has_value());

      THEN("it exits non-zero; stderr names a robot and both fingerprints") {
        CHECK(*code != 0);
        CHECK(*code == 2);
        const std::string err = r4.err();
        CHECK(err.find("fingerprint") != std::string::npos);
        CHECK(err.find(fp) != std::string::npos);
        CHECK(err.find(fp4) != std::string::npos);
        CHECK(std::regex_search(err, std::regex("robot 'r[1-4]'")));
        CHECK(events_of(t.events({"r4"}), "start").empty());
        AND_THEN("the established robots log the refusal with the fingerprint") {
          bool logged = wait_until(
              [&] {
                for (auto* p : rs)
                  if (p->all().find("fingerprint") != std::string::npos) return true;
                return false;
              },
              5s);
          INFO(t.outputs(trio));
          CHECK(logged);
          // The robot that r4 names as refusing it logged it itself.
          std::smatch m;
          std::string err = r4.err();
          if (std::regex_search(err, m, std::regex("refused by robot '(r[1-3])'"))) {
            auto i = static_cast<size_t>(m[1].str()[1] - '1');
            CHECK(wait_until([&] { return rs[i]->all().find("fingerprint") != std::string::npos; }, 5s));
          }
          AND_THEN("the refusal changed nothing: the three complete the task once, exit 0") {
            expect_all_exit_ok(t, rs, trio);
            auto reports = done_reports(t, trio, trio);
            check_tea_once(completions(reports));
            for (const auto& r : reports) CHECK(lost_in(r).count("r4") == 0);
          }
        }
      }
      t.finish();
    }
  }
}

SCENARIO("a second process with a robot id in use is refused", "[net][processes][handshake]") {
  GIVEN("three robots working on tea-and-sandwich, speed 2") {
    net_team t(6);
    auto team = t.write_tea_team("team.yaml", "tea_dup", 2);
    t.world(team);
    std::vector<process*> rs;
    for (const auto& id : trio) rs.push_back(&t.robot(team, id));
    {
      INFO(t.outputs(trio));
      REQUIRE(rs[0]->wait_for_line(std::regex("^robot 'r1' of team 'tea_dup' listening on"), 10s));
    }

    WHEN("another `robot --id r1` starts with the same team file") {
      auto& dup = t.robot(team, "r1", {}, "r1-dup");
      auto code = dup.wait(15s);
      INFO(t.output("r1-dup"));
      REQUIRE(code.has_value());
      THEN("it exits non-zero with a message that names r1") {
        CHECK(*code != 0);
        CHECK(*code == 2);
        CHECK(std::regex_search(dup.err(),
                                std::regex("is another robot 'r1' running\\?|duplicate robot id 'r1'")));
        CHECK(events_of(t.events({"r1-dup"}), "start").empty());
        AND_THEN("the team is not disturbed: it completes the task once, r1 is the first process") {
          expect_all_exit_ok(t, rs, trio);
          auto reports = done_reports(t, trio, trio);
          check_tea_once(completions(reports));
        }
      }
      t.finish();
    }
    WHEN("another r1 starts from a team file that gives r1 a free port of its own") {
      std::string y = read_text(team);
      const std::string r1 = "{id: r1, position: [0, 0]}";
      auto at = y.find(r1);
      REQUIRE(at != std::string::npos);
      y.replace(at, r1.size(), "{id: r1, position: [0, 0], port: " + std::to_string(t.port(4)) + "}");
      auto team_other_port = t.write("team_r1_elsewhere.yaml", y);
      REQUIRE(rs[1]->wait_for_line(std::regex("joined robot r1$"), 10s));
      REQUIRE(rs[2]->wait_for_line(std::regex("joined robot r1$"), 10s));
      auto& dup = t.robot(team_other_port, "r1", {"--certs", net_team::certs_dir(team)}, "r1-dup");
      auto code = dup.wait(15s);
      INFO(t.output("r1-dup"));
      REQUIRE(code.has_value());
      THEN("its teammates refuse it as a duplicate robot id: it exits non-zero naming r1") {
        CHECK(*code != 0);
        CHECK(std::regex_search(dup.err(), std::regex("duplicate robot id 'r1'")));
        CHECK(events_of(t.events({"r1-dup"}), "start").empty());
        AND_THEN("the team completes the task once, and nobody lost the real r1") {
          expect_all_exit_ok(t, rs, trio);
          auto reports = done_reports(t, trio, trio);
          check_tea_once(completions(reports));
          auto ev = t.events(trio);
          for (const auto& e : events_of(ev, "lost")) {
            INFO(e.robot << " lost " << e.label << " at " << e.t);
            // A loss of r1 before r1 ended its work would mean the refusal hit the real r1.
            double last_r1 = 0;
            for (const auto& x : ev)
              if (x.robot == "r1" && (x.event == "end" || x.event == "start"))
                last_r1 = std::max(last_r1, x.t);
            if (e.label == "r1") CHECK(e.t >= last_r1);
          }
        }
      }
      t.finish();
    }
  }
}

SCENARIO("a robot that starts late adopts what is done and never starts it again", "[net][processes][late]") {
  GIVEN("a world and two robots (join timeout 0.5 s) working on tea-and-sandwich, speed 2") {
    net_team t;
    auto team = t.write_tea_team("team.yaml", "tea_late", 2);
    t.world(team);
    std::vector<process*> rs;
    rs.push_back(&t.robot(team, "r1", {"--join-timeout", "0.5"}));
    rs.push_back(&t.robot(team, "r2", {"--join-timeout", "0.5"}));

    WHEN("the third robot starts once some behavior has ended") {
      bool ended = wait_until([&] { return !events_of(t.events({"r1", "r2"}), "end").empty(); }, 15s);
      {
        INFO(t.outputs({"r1", "r2"}));
        REQUIRE(ended);
      }
      auto done_before = events_of(t.events({"r1", "r2"}), "end");
      rs.push_back(&t.robot(team, "r3"));
      expect_all_exit_ok(t, rs, trio);

      THEN("it linked with both, and both linked with it") {
        INFO(t.outputs(trio));
        CHECK(printed_joined(*rs[2], "r3", "r1"));
        CHECK(printed_joined(*rs[2], "r3", "r2"));
        CHECK(printed_joined(*rs[0], "r1", "r3"));
        CHECK(printed_joined(*rs[1], "r2", "r3"));
        AND_THEN("it never started a node that had ended before it started") {
          auto ev = t.events(trio);
          std::set<std::string> before;
          for (const auto& e : done_before) before.insert(e.node);
          for (const auto& s : events_of(ev, "start")) {
            if (s.robot != "r3") continue;
            INFO("r3 start " << s.label << " at " << s.t << "\n" << t.outputs(trio));
            CHECK(before.count(s.node) == 0);
            for (const auto& e : events_of(ev, "end"))
              if (e.node == s.node && e.robot != "r3") CHECK(e.t > s.t - line_eps);
          }
          AND_THEN("the task is done once across the three reports, in order") {
            INFO(t.outputs(trio));
            auto reports = done_reports(t, trio, trio);
            check_tea_once(completions(reports));
            check_tea_order(t.events(trio));
          }
        }
      }
      t.finish();
    }
  }
}

SCENARIO("a robot still meeting its team holds no place in spreading", "[net][processes][join][bug]") {
  // docs/semantics.md §5, §8: a robot process meets its team before it works (its join wait);
  // until then it takes nothing, so its teammates must not leave it a job. Seen with six robot
  // processes under load: one robot still waiting for a slow link held `pour` for the whole
  // join timeout while its idle teammates deferred to it (they knew it linked, and idle).
  GIVEN("a team of four on \"a AND b\"; r4 never starts, r2 waits 30 s for it, r1 and r3 0.5 s") {
    net_team t(6);
    t.write("task.yaml",
            "task: pair\ntree: \"a AND b\"\nbehaviors:\n  a: {duration: 1}\n  b: {duration: 1}\n");
    auto team = t.write_team("team.yaml", "join_wait", "task.yaml", {"r1", "r2", "r3", "r4"}, 1);
    t.world(team);
    auto& r2 = t.robot(team, "r2", {"--join-timeout", "30"});
    auto& r1 = t.robot(team, "r1", {"--join-timeout", "0.5"});
    auto& r3 = t.robot(team, "r3", {"--join-timeout", "0.5"});
    WHEN("r1 and r3 start while r2 still waits") {
      bool both = wait_until([&] { return events_of(t.events({"r1", "r3"}), "end").size() >= 2; }, 15s);
      THEN("they do both jobs between them, and r2 runs nothing") {
        INFO(t.outputs({"r1", "r2", "r3"}));
        CHECK(printed_joined(r1, "r1", "r2"));
        CHECK(printed_joined(r3, "r3", "r2"));
        CHECK(both);
        // One job each, side by side (before, r3 left b to r2 and r1 did both in turn).
        CHECK(events_of(t.events({"r1"}), "end").size() == 1);
        CHECK(events_of(t.events({"r3"}), "end").size() == 1);
        CHECK(events_of(t.events({"r2"}), "start").empty());
        CHECK(r2.running());
      }
      t.finish();
    }
  }
}

SCENARIO("a robot that refuses a stranger logs it in one whole line", "[net][processes][handshake][bug]") {
  // The refusing robot's log line ends "... refuse to team up (robot '" and nothing more is ever
  // written to its stderr: apps/robot_command.cpp's lost_msg handler prints
  // robots[m.robot].id with m.robot = the stranger's rank in *its* team file (3 for r4 in a team
  // of 3): an out-of-bounds read (undefined behaviour) that here leaves std::cerr failed.
  GIVEN("three robots linked on tea-and-sandwich, and a fourth robot r4 with another task") {
    net_team t(6);
    auto [team, team4, fp, fp4, certs] = write_stranger_files(t, "tea_stranger");
    t.world(team);
    std::vector<process*> rs;
    for (const auto& id : trio) rs.push_back(&t.robot(team, id));
    REQUIRE(all_linked(rs, 10s));
    WHEN("r4 is refused") {
      auto& r4 = t.robot(team4, "r4", {"--certs", certs});
      REQUIRE(r4.wait(15s));
      bool logged = wait_until(
          [&] {
            for (auto* p : rs)
              if (p->err().find("fingerprint") != std::string::npos) return true;
            return false;
          },
          5s);
      REQUIRE(logged);
      THEN(
          "every refusing robot's stderr has the refusal as a complete line naming r4 and both "
          "fingerprints") {
        const std::regex whole("[^\\n]*'r4'[^\\n]*fingerprint[^\\n]*\\n");
        for (size_t i = 0; i < trio.size(); ++i) {
          const std::string err = rs[i]->err();
          if (err.find("fingerprint") == std::string::npos) continue;
          INFO(trio[i] << " stderr: " << err);
          std::smatch m;
          REQUIRE(std::regex_search(err, m, whole));
          CHECK(m.str().find(fp) != std::string::npos);
          CHECK(m.str().find(fp4) != std::string::npos);
          CHECK(m.str().find("(robot '\n") == std::string::npos);
        }
      }
    }
    t.finish();
  }
}
