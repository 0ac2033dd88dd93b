// `teamtree run`: live start/end lines and the summary, --json (docs/semantics.md §9 keys), --trace
// (JSON lines in world-time order), and the exit codes: 0 done, 1 failed or stalled, 2 bad input.

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <string>
#include <vector>

#include "../cli_runner.hpp"
#include "../test_support.hpp"

using teamtree::testing::cli_result;
using teamtree::testing::data_file;
using teamtree::testing::read_text;
using teamtree::testing::run_cli;
using teamtree::testing::source_dir;
using teamtree::testing::temp_dir;

namespace {

std::vector<std::string> lines_of(const std::string& s) {
  std::vector<std::string> out;
  std::istringstream in(s);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

bool has_line(const std::string& text, const std::string& line) {
  auto ls = lines_of(text);
  return std::find(ls.begin(), ls.end(), line) != ls.end();
}

std::string tea() {
  return (source_dir() / "configs" / "tea_and_sandwich_1robot.yaml").string();
}

const char* stall_yaml = R"Y(scenario: stalls
task:
  task: stalls
  tree: "a THEN b"
  behaviors:
    b: {duration: 1, preconditions: [door_open]}
robots: [{id: r1}]
world: {predicates: {door_open: false}}
)Y";

}  // namespace

SCENARIO("teamtree run on tea-and-sandwich exits 0 and prints start/end lines and the summary",
         "[cli][run]") {
  auto r = run_cli({"run", tea()});
  INFO(r.out << "\nstderr:\n" << r.err);
  REQUIRE(r.code == 0);
  const std::regex live(R"(^\[\s*[0-9]+\.[0-9]{2}\] r1 (start|end) [a-z_]+ \([0-9.]+\)$)");
  int starts = 0, ends = 0;
  for (const auto& l : lines_of(r.out))
    if (std::regex_match(l, live)) (l.find(" start ") != std::string::npos ? starts : ends)++;
  CHECK(starts == 6);
  CHECK(ends == 6);
  CHECK(has_line(r.out, "[    0.00] r1 start cup (0.0.0)"));
  // The sandwich, once begun, is finished before the tea (the AND keeps to the child it works
  // on between steps: docs/semantics.md §2).
  CHECK(has_line(r.out, "[   15.00] r1 end sugar (0.0.1.0)"));
  CHECK(has_line(r.out, "outcome: done"));
  CHECK_THAT(r.out, Catch::Contains("makespan: 15.00 s"));
  CHECK_THAT(r.out, Catch::Contains("robot r1: busy 15.00 s, ran"));
  CHECK_THAT(r.out, Catch::Contains("conflicts: 0  duplicates: 0"));
  CHECK_THAT(r.out, Catch::Contains("messages: "));
  CHECK_THAT(r.out, Catch::Contains("decision latency: "));
  // The live lines come before the summary.
  CHECK(r.out.find("r1 start cup") < r.out.find("outcome: done"));
}

SCENARIO("teamtree run -q prints nothing and still exits with the outcome", "[cli][run]") {
  auto r = run_cli({"run", tea(), "-q"});
  CHECK(r.code == 0);
  CHECK(r.out.empty());
}

SCENARIO("teamtree run --json writes the report with the keys of docs/semantics.md §9", "[cli][run][json]") {
  temp_dir dir;
  const std::string json = (dir.path() / "report.json").string();
  auto r = run_cli({"run", tea(), "-q", "--json", json});
  INFO(r.err);
  REQUIRE(r.code == 0);
  nlohmann::json j;
  REQUIRE_NOTHROW(j = nlohmann::json::parse(read_text(json)));
  for (const char* k : {"outcome", "reason", "makespan", "lower_bound", "efficiency", "robots", "conflicts",
                        "duplicates", "wasted", "messages", "decision_latency_us", "wall_s", "peak_rss_kib"})
    CHECK(j.contains(k));
  CHECK(j.at("outcome") == "done");
  CHECK(j.at("reason").is_string());
  CHECK(j.at("makespan").get<double>() == Approx(15.0));
  CHECK(j.at("lower_bound").get<double>() == Approx(15.0));
  CHECK(j.at("efficiency").get<double>() == Approx(1.0));
  REQUIRE(j.at("robots").is_object());
  REQUIRE(j.at("robots").contains("r1"));
  CHECK(j["robots"]["r1"].at("behaviors").is_array());
  CHECK(j["robots"]["r1"]["behaviors"].size() == 6);
  CHECK(j["robots"]["r1"].at("busy").get<double>() == Approx(15.0));
  CHECK(j.at("conflicts").get<int>() == 0);
  CHECK(j.at("duplicates").get<int>() == 0);
  CHECK(j.at("wasted").is_number());
  CHECK(j.at("messages").at("local").get<long>() > 0);
  CHECK(j.at("messages").at("remote").get<long>() == 0);
  CHECK(j.at("decision_latency_us").at("median").is_number());
  CHECK(j.at("decision_latency_us").at("max").is_number());
  CHECK(j.at("decision_latency_us")["max"].get<double>() >= j["decision_latency_us"]["median"].get<double>());
  CHECK(j.at("wall_s").get<double>() > 0);
  CHECK(j.at("peak_rss_kib").is_number_integer());
  CHECK(j.at("peak_rss_kib").get<long>() > 0);
}

SCENARIO("teamtree run --trace writes JSON lines with t, robot, node, name, event in world-time order",
         "[cli][run][trace]") {
  temp_dir dir;
  const std::string trace = (dir.path() / "trace.jsonl").string();
  auto r = run_cli({"run", tea(), "-q", "--trace", trace});
  INFO(r.err);
  REQUIRE(r.code == 0);
  auto lines = lines_of(read_text(trace));
  REQUIRE(lines.size() >= 12);
  // The first line is the task (docs/semantics.md "The trace"): a trace alone can be drawn.
  auto header = nlohmann::json::parse(lines.front());
  CHECK(header["event"] == "task");
  CHECK(header["trace"] == 1);
  CHECK(header["nodes"].size() == 12);
  CHECK(header["nodes"][0]["parent"] == -1);
  CHECK(header["robots"] == nlohmann::json::array({"r1"}));
  lines.erase(lines.begin());
  double last_t = -1;
  int starts = 0, ends = 0, world = 0;
  for (const auto& l : lines) {
    INFO(l);
    nlohmann::json j;
    REQUIRE_NOTHROW(j = nlohmann::json::parse(l));
    REQUIRE(j.contains("t"));
    REQUIRE(j.contains("robot"));
    REQUIRE(j.contains("event"));
    double t = j["t"].get<double>();
    CHECK(t >= last_t);
    last_t = t;
    if (j["event"] == "world") {
      ++world;
      continue;
    }
    CHECK(j["robot"] == "r1");
    REQUIRE(j.contains("node"));
    REQUIRE(j.contains("name"));
    CHECK(std::regex_match(j["node"].get<std::string>(), std::regex(R"([0-9]+(\.[0-9]+)*)")));
    if (j["event"] == "start") ++starts;
    if (j["event"] == "end") ++ends;
  }
  CHECK(starts == 6);
  CHECK(ends == 6);
  CHECK(world >= 2);  // cup_on_table and bread_down become true
  CHECK(last_t == Approx(15.0));
}

SCENARIO("teamtree run on a stalled scenario exits 1 and says why", "[cli][run][stall]") {
  temp_dir dir;
  auto r = run_cli({"run", dir.write("stall.yaml", stall_yaml)});
  INFO(r.out << "\nstderr:\n" << r.err);
  CHECK(r.code == 1);
  CHECK_THAT(r.out, Catch::Contains("outcome: stalled") && Catch::Contains("door_open"));
}

SCENARIO("teamtree run on the real clock reports a stall within --stall-timeout and exits 1",
         "[cli][run][stall][real]") {
  temp_dir dir;
  temp_dir out;
  const std::string json = (out.path() / "r.json").string();
  auto r = run_cli({"run", dir.write("stall.yaml", stall_yaml), "--clock", "real", "--speed", "10",
                    "--stall-timeout", "0.3", "-q", "--json", json});
  CHECK(r.code == 1);
  auto j = nlohmann::json::parse(read_text(json));
  CHECK(j.at("outcome") == "stalled");
}

SCENARIO("teamtree run on a failing task exits 1 with the failed path in the outcome line", "[cli][run]") {
  temp_dir dir;
  auto r = run_cli({"run", dir.write("fails.yaml", R"Y(scenario: fails
task:
  task: fails
  tree: "a THEN f"
  behaviors:
    f: {failure_rate: 1.0, max_retries: 0}
robots: [{id: r1}]
)Y")});
  INFO(r.out);
  CHECK(r.code == 1);
  CHECK_THAT(r.out, Catch::Contains("outcome: failed") && Catch::Contains("f(0.1)"));
}

SCENARIO("teamtree run on a bad file exits 2 with FILE:LINE:COL", "[cli][run][input]") {
  GIVEN("a scenario with a malformed predicate value") {
    const std::string path = data_file("bad/bad_scenario_predicate.yaml");
    auto r = run_cli({"run", path});
    CHECK(r.code == 2);
    CHECK_THAT(r.err, Catch::StartsWith(path + ":7:34: error:"));
    CHECK(r.out.find("outcome") == std::string::npos);
  }
  GIVEN("a task file with malformed YAML") {
    const std::string path = data_file("bad/bad_malformed.yaml");
    auto r = run_cli({"run", path});
    CHECK(r.code == 2);
    CHECK_THAT(r.err, Catch::StartsWith(path + ":3:19: error: malformed YAML"));
  }
  GIVEN("a scenario naming an unknown behavior kind") {
    temp_dir dir;
    const std::string path = dir.write("kind.yaml", R"Y(scenario: unknown_kind
task:
  task: unknown_kind
  tree: "a THEN dance"
  behaviors:
    dance: {kind: tango_step}
robots: [{id: r1}]
)Y");
    auto r = run_cli({"run", path});
    INFO(r.err);
    CHECK(r.code == 2);
    CHECK(std::regex_search(r.err, std::regex("^[^:\\s]+:[0-9]+:[0-9]+: error: .*tango_step")));
    CHECK_THAT(r.err, Catch::Contains("dance"));
    // Nothing ran.
    CHECK(r.out.find("start") == std::string::npos);
  }
  GIVEN("a file that does not exist") {
    auto r = run_cli({"run", "/nonexistent/scenario.yaml"});
    CHECK(r.code == 2);
    CHECK_FALSE(r.err.empty());
  }
}

SCENARIO("teamtree run --clock real --speed completes tea-and-sandwich", "[cli][run][real]") {
  auto r = run_cli({"run", tea(), "--clock", "real", "--speed", "100"});
  INFO(r.out << r.err);
  CHECK(r.code == 0);
  CHECK(has_line(r.out, "outcome: done"));
}

SCENARIO("teamtree run never crashes at the end of a run whose last step is a WHILE", "[cli][run][bug]") {
  // Live output (no -q) observes every trace event; the last ones (c released, c ends) follow
  // the root's DONE at the same instant, while the run shuts down. Every run is done: exit 0.
  temp_dir dir;
  const std::string path = dir.write("while_last.yaml", R"Y(scenario: while_last
task:
  task: while_last
  tree: "x WHILE c"
  behaviors:
    x: {duration: 5, resources: [hand]}
    c: {kind: maintain, condition: held, duration: 1, resources: [base]}
robots: [{id: r1}]
)Y");
  for (std::string clock : {"virtual", "real"}) {
    WHEN("it runs 40 times on the " << clock << " clock") {
      std::map<int, int> codes;
      for (int i = 0; i < 40; ++i) ++codes[run_cli({"run", path, "--clock", clock, "--speed", "100"}).code];
      std::string seen;
      for (const auto& [code, n] : codes)
        seen += "exit " + std::to_string(code) + ": " + std::to_string(n) + " runs; ";
      INFO(seen);
      THEN("every run exits 0") {
        CHECK(codes.size() == 1);
        CHECK(codes[0] == 40);
      }
    }
  }
}

SCENARIO("a robot alone does not wait out the claim window after an instant success, a team does",
         "[cli][run][claim-window]") {
  // Three instant steps, real clock, a claim window of 3 s: a robot with teammates waits the
  // window out after each success (a teammate's claim might outrank it); alone, nobody can.
  temp_dir dir;
  auto task = dir.write("instant.yaml",
                        "task: instant\ntree: a THEN b THEN c\nbehaviors:\n  a: {duration: 0}\n"
                        "  b: {duration: 0}\n  c: {duration: 0}\n");
  const std::string json = (dir.path() / "report.json").string();
  for (int robots : {1, 2}) {
    WHEN(robots << " robot(s)") {
      auto r = run_cli({"run", task, "--clock", "real", "--claim-window", "3", "--robots",
                        std::to_string(robots), "-q", "--json", json});
      INFO(r.err);
      REQUIRE(r.code == 0);
      auto j = nlohmann::json::parse(read_text(json));
      double makespan = j.at("makespan").get<double>();
      if (robots == 1)
        CHECK(makespan < 3.0);  // before: 9 s, one window a step
      else
        CHECK(makespan >= 9.0);
    }
  }
}
