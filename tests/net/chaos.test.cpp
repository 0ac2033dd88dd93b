// `teamtree chaos` (issue 9): a trial of each fault — SIGKILL, SIGSTOP then SIGCONT, SIGKILL and
// a restart with the same id — on the chaos team (configs/team_chaos_4robots.yaml, on free
// ports), over TLS. Each trial must end done, every needed behavior completed exactly once, no
// DONE lost and no process left behind; the command's line, summary and JSON say so.

#include <catch2/catch.hpp>

#include "net_support.hpp"

using namespace teamtree::testing;
using namespace std::chrono_literals;

namespace {

// The chaos team with its world on `t`'s first port (robot rN on the world's port + N).
std::string chaos_team(const net_team& t) {
  std::string y = read_text(source_dir() / "configs" / "team_chaos_4robots.yaml");
  auto at = y.find("port: 27500");
  REQUIRE(at != std::string::npos);
  y.replace(at, 11, "port: " + std::to_string(t.world_port()));
  return t.write("team.yaml", y);
}

}  // namespace

TEST_CASE("chaos: one trial of each fault ends done, nothing twice, no DONE lost, no orphan",
          "[net][processes][chaos]") {
  net_team t;
  auto team = chaos_team(t);
  t.certs(team);
  for (const std::string kind : {"kill", "stop", "restart"}) {
    INFO("kind " << kind);
    auto json = (t.dir() / (kind + ".json")).string();
    auto& c =
        t.start("chaos-" + kind, {"chaos", team, "--trials", "1", "--kind", kind, "--seed", "7", "--stop-max",
                                  "2", "--json", json, "--out", (t.dir() / ("trials-" + kind)).string()});
    auto code = c.wait(60s);
    INFO(t.output("chaos-" + kind));
    REQUIRE(code.has_value());
    CHECK(*code == 0);
    const std::string out = c.out();
    CHECK(process::find_line(out, std::regex("^trial +1/1: " + kind +
                                             " +r[1-4] at world [0-9.]+ s .*-> done .*, twice 0, "
                                             "never 0, DONE lost 0, orphans 0, .* ok$")));
    CHECK(process::find_line(out, std::regex("^  " + kind +
                                             " +trials 1, done 1, duplicates 0 .*DONE lost 0, never 0, "
                                             "orphans 0, faults missed 0")));
    auto j = read_json(json);
    REQUIRE(j.is_object());
    REQUIRE(j["trials"].size() == 1);
    const auto& tr = j["trials"][0];
    CHECK(tr["fault"]["kind"] == kind);
    CHECK(tr["fault"].value("applied", false));
    CHECK(tr["outcome"] == "done");
    CHECK(tr.value("once", 0) == 16);  // 18 behaviors, one child of each of the two ORs needed
    CHECK(tr["twice"].empty());
    CHECK(tr["never"].empty());
    CHECK(tr["done_lost"].empty());
    CHECK(tr["orphans"].empty());
    if (kind == "restart") CHECK(tr["exit_codes"].size() == 5);  // the victim's second process too
    REQUIRE(j["summary"].size() == 1);
    CHECK(j["summary"][0]["ok"] == 1);
    CHECK(processes_mentioning(t.dir().string()).empty());
  }
}

TEST_CASE("chaos: robots stopped right after the team's start complete nothing twice",
          "[net][processes][chaos]") {
  // docs/semantics.md §8: freeze detection is armed before the first behavior starts. A robot
  // stopped within the first 50 ms of its run used to complete its overdue timer on SIGCONT
  // before it noticed the freeze (2–3 of 8 such trials had a duplicate).
  net_team t;
  auto team = chaos_team(t);
  t.certs(team);
  auto json = (t.dir() / "early.json").string();
  auto& c = t.start("chaos-early", {"chaos", team, "--trials", "6", "--kind", "stop", "--seed", "7",
                                    "--fault-until", "0.05", "--stop-min", "1.5", "--stop-max", "2.5",
                                    "--json", json, "--out", (t.dir() / "trials-early").string()});
  auto code = c.wait(150s);
  INFO(t.output("chaos-early"));
  REQUIRE(code.has_value());
  CHECK(*code == 0);
  auto j = read_json(json);
  REQUIRE(j.is_object());
  REQUIRE(j["trials"].size() == 6);
  for (const auto& tr : j["trials"]) {
    INFO(tr.dump());
    CHECK(tr["fault"].value("applied", false));
    CHECK(tr["outcome"] == "done");
    CHECK(tr["twice"].empty());
    CHECK(tr["never"].empty());
    CHECK(tr["done_lost"].empty());
    CHECK(tr["orphans"].empty());
  }
  CHECK(processes_mentioning(t.dir().string()).empty());
}
