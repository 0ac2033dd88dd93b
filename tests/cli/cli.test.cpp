// The `teamtree` binary: `check` and `dot`, their outputs, exit codes and error messages.

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>
#include <regex>
#include <string>
#include <vector>

#include "../cli_runner.hpp"
#include "../test_support.hpp"
#include "teamtree/task/bounds.hpp"
#include "teamtree/task/fingerprint.hpp"
#include "teamtree/task/loader.hpp"
#include "teamtree/task/task_tree.hpp"

using teamtree::testing::cli_result;
using teamtree::testing::data_file;
using teamtree::testing::read_text;
using teamtree::testing::run_cli;
using teamtree::testing::temp_dir;
namespace fs = std::filesystem;
namespace tt = teamtree::task;

namespace {

std::string first_line(const std::string& s) {
  return s.substr(0, s.find('\n'));
}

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

bool have_graphviz() {
  return fs::exists("/usr/bin/dot");
}

const std::regex error_start(R"(^[^:\s]+:[0-9]+:[0-9]+: error: .+)");

}  // namespace

TEST_CASE("cli/check on a valid task file exits 0 and prints the tree, fingerprint and node count", "[cli]") {
  const std::string path = data_file("good/tea_task.yaml");
  auto r = run_cli({"check", path});
  INFO(r.err);
  REQUIRE(r.code == 0);
  const auto spec = tt::load_task_file(path);
  const auto tree = tt::task_tree::build(spec);
  CHECK(first_line(r.out) == "task tea_and_sandwich");
  CHECK(has_line(r.out, "fingerprint " + tt::fingerprint(spec)));
  CHECK(has_line(r.out, "nodes 12 (5 goals, 7 behaviors)"));
  // meat uses the gripper, beside the body: the body carries 12 s of work (not 14).
  CHECK(has_line(r.out, "lower bound 12 s for 1 robot"));
  for (const auto& n : tree.nodes()) CHECK_THAT(r.out, Catch::Contains(n.id + "  "));
  CHECK_THAT(r.out, Catch::Contains("serve"));
  // The file's warnings go to stderr, and do not fail the check.
  CHECK_THAT(r.err, Catch::Contains("warning: behavior 'carry' is described but never used in the tree"));
}

TEST_CASE("cli/check on a file without problems writes nothing to stderr", "[cli]") {
  auto r = run_cli({"check", data_file("good/several_roots.yaml")});
  CHECK(r.code == 0);
  CHECK(r.err.empty());
  CHECK(has_line(r.out, "nodes 6 (2 goals, 4 behaviors)"));
}

TEST_CASE("cli/check on a scenario shows it and bounds for its team", "[cli]") {
  auto r = run_cli({"check", data_file("good/scenarios/two_robots.yaml")});
  INFO(r.err);
  REQUIRE(r.code == 0);
  CHECK(first_line(r.out) == "task tea_and_sandwich (scenario two_robots_tea, 2 robots)");
  CHECK(has_line(r.out, "lower bound 6 s for 2 robots"));
  // The fingerprint is the task's, however it was reached.
  auto direct = run_cli({"check", data_file("good/tea_task.yaml")});
  auto fp_line = [](const std::string& out) {
    for (const auto& l : lines_of(out))
      if (l.rfind("fingerprint ", 0) == 0) return l;
    return std::string();
  };
  CHECK_FALSE(fp_line(r.out).empty());
  CHECK(fp_line(r.out) == fp_line(direct.out));
}

TEST_CASE("cli/check on every bad file exits 2 and stderr starts with FILE:LINE:COL: error:", "[cli]") {
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(teamtree::testing::data_dir() / "bad"))
    if (e.is_regular_file() && e.path().extension() == ".yaml") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  REQUIRE(files.size() >= 40);
  for (const auto& f : files) {
    const std::string expected = first_line(read_text(f)).substr(std::string("# expect: ").size());
    auto r = run_cli({"check", f.string()});
    INFO(f.string() << "\nstderr:\n" << r.err);
    CHECK(r.code == 2);
    CHECK(r.out.empty());
    CHECK(std::regex_match(first_line(r.err), error_start));
    CHECK_THAT(r.err, Catch::Contains(expected));
  }
}

TEST_CASE("cli/check names the exact file:line:col of a mixed-operator error in a file", "[cli]") {
  const std::string path = data_file("bad/bad_mixed_ops.yaml");
  auto r = run_cli({"check", path});
  CHECK(r.code == 2);
  CHECK(r.err == path + ":3:14: error: mixed THEN and OR at 3:14: add parentheses\n");
}

TEST_CASE("cli/check --expr with mixed operators exits 2 with the exact message", "[cli]") {
  auto r = run_cli({"check", "--expr", "a THEN b OR c"});
  CHECK(r.code == 2);
  CHECK(r.out.empty());
  CHECK(r.err == "<expr>:1:8: error: mixed THEN and OR at 1:8: add parentheses\n");
  auto w = run_cli({"check", "-e", "a WHILE b WHILE c"});
  CHECK(w.code == 2);
  CHECK(first_line(w.err) ==
        "<expr>:1:3: error: WHILE at 1:3 takes exactly two operands (x WHILE c), got 3: add parentheses");
}

TEST_CASE("cli/check --expr on a valid expression exits 0", "[cli]") {
  auto r = run_cli({"check", "--expr", "a THEN ((b OR c) AND (d THEN e THEN (f WHILE g)))"});
  INFO(r.err);
  CHECK(r.code == 0);
  CHECK(has_line(r.out, "nodes 12 (5 goals, 7 behaviors)"));
  CHECK(has_line(r.out, "fingerprint " + tt::fingerprint(tt::task_from_expression(
                                             "a THEN ((b OR c) AND (d THEN e THEN (f WHILE g)))"))));
  CHECK(r.err.empty());
}

TEST_CASE("cli/check --format prefix and infix print each root on a line", "[cli]") {
  auto p =
      run_cli({"check", "--expr", "a THEN ((b OR c) AND (d THEN e THEN (f WHILE g)))", "--format", "prefix"});
  CHECK(p.code == 0);
  CHECK(p.out == "(THEN a (AND (OR b c) (THEN d e (WHILE f g))))\n");
  auto i = run_cli({"check", "--expr", "(THEN a (AND (THEN b c) (OR d e (WHILE f g))))", "-f", "infix"});
  CHECK(i.code == 0);
  CHECK(i.out == "a THEN ((b THEN c) AND (d OR e OR (f WHILE g)))\n");
  auto roots = run_cli({"check", data_file("good/several_roots.yaml"), "--format", "prefix"});
  CHECK(roots.code == 0);
  CHECK(roots.out == "(THEN a b)\n(OR c d)\n");
  auto roots_infix = run_cli({"check", data_file("good/several_roots.yaml"), "--format", "infix"});
  CHECK(roots_infix.out == "a THEN b\nc OR d\n");
}

TEST_CASE("cli/check --format json describes the task as JSON", "[cli]") {
  const std::string path = data_file("good/tea_task.yaml");
  auto r = run_cli({"check", path, "--format", "json"});
  INFO(r.err);
  REQUIRE(r.code == 0);
  nlohmann::json j;
  REQUIRE_NOTHROW(j = nlohmann::json::parse(r.out));
  const auto spec = tt::load_task_file(path);
  const auto tree = tt::task_tree::build(spec);
  CHECK(j.at("task") == "tea_and_sandwich");
  CHECK(j.at("fingerprint") == tt::fingerprint(spec));
  REQUIRE(j.at("nodes").is_array());
  REQUIRE(j.at("nodes").size() == tree.size());
  for (size_t i = 0; i < tree.size(); ++i) {
    const auto& n = tree.nodes()[i];
    const auto& jn = j["nodes"][i];
    INFO(n.id);
    CHECK(jn.at("id") == n.id);
    CHECK(jn.at("kind") == std::string(tt::to_string(n.kind)));
    CHECK(jn.at("collaboration") == std::string(tt::to_string(n.collab)));
    if (n.parent >= 0)
      CHECK(jn.at("parent") == tree.at(n.parent).id);
    else
      CHECK_FALSE(jn.contains("parent"));
    if (n.is_leaf()) CHECK(jn.at("duration") == n.behavior.duration);
    if (!n.name.empty()) CHECK(jn.at("name") == n.name);
  }
  CHECK(j["nodes"][0].at("name") == "serve");
  CHECK(j.at("prefix") ==
        nlohmann::json::array(
            {"(AND (THEN cup (AND sugar tea)) (THEN left_bread (OR meat lettuce) right_bread))"}));
  CHECK(j.at("infix").size() == 1);
  CHECK(j.at("robots") == 1);
  CHECK(j.at("lower_bound") == 12.0);
}

TEST_CASE("cli/check --robots sets the team size of the lower bound", "[cli]") {
  const std::string expr = "a AND b AND c AND d";  // unit durations: cp 1, work 4
  CHECK(has_line(run_cli({"check", "--expr", expr}).out, "lower bound 4 s for 1 robot"));
  CHECK(has_line(run_cli({"check", "--expr", expr, "--robots", "2"}).out, "lower bound 2 s for 2 robots"));
  CHECK(has_line(run_cli({"check", "--expr", expr, "-n", "8"}).out, "lower bound 1 s for 8 robots"));
  auto j = nlohmann::json::parse(run_cli({"check", "--expr", expr, "-n", "4", "-f", "json"}).out);
  CHECK(j.at("robots") == 4);
  CHECK(j.at("lower_bound") == 1.0);
  // --robots overrides the scenario's team.
  auto s = run_cli({"check", data_file("good/scenarios/two_robots.yaml"), "--robots", "7"});
  CHECK(has_line(s.out, "lower bound 6 s for 7 robots"));
}

TEST_CASE("cli/check reports a joint behavior short of robots as an infeasible bound", "[cli]") {
  temp_dir dir;
  auto path = dir.write("j.yaml",
                        "task: j\ntree: a AND carry\nbehaviors:\n"
                        "  carry: {duration: 6, collaboration: joint, min_agents: 3}\n"
                        "  a: {duration: 4}\n");
  auto one = run_cli({"check", path});
  CHECK(one.code == 0);
  CHECK(has_line(one.out, "lower bound infeasible for 1 robot"));
  auto j = nlohmann::json::parse(run_cli({"check", path, "-n", "2", "-f", "json"}).out);
  CHECK(j.at("lower_bound").is_null());
  auto three = nlohmann::json::parse(run_cli({"check", path, "-n", "3", "-f", "json"}).out);
  CHECK(three.at("lower_bound").get<double>() == Approx(22.0 / 3));
  // The joint leaf shows its agent counts in the JSON.
  bool seen = false;
  for (const auto& n : three.at("nodes"))
    if (n.value("name", "") == "carry") {
      seen = true;
      CHECK(n.at("min_agents") == 3);
      CHECK(n.at("max_agents") == 3);
      CHECK(n.at("collaboration") == "joint");
    }
  CHECK(seen);
}

TEST_CASE("cli/bad option values exit non-zero", "[cli]") {
  CHECK(run_cli({"check", "--expr", "a", "--robots", "0"}).code != 0);
  CHECK(run_cli({"check", "--expr", "a", "--robots", "-1"}).code != 0);
  CHECK(run_cli({"check", "--expr", "a", "--robots", "many"}).code != 0);
  CHECK(run_cli({"check", "--expr", "a", "--format", "xml"}).code != 0);
  // A file and an expression at once.
  CHECK(run_cli({"check", data_file("good/tea_task.yaml"), "--expr", "a"}).code != 0);
}

TEST_CASE("cli/missing arguments exit non-zero", "[cli]") {
  auto none = run_cli({});
  CHECK(none.code != 0);
  CHECK_FALSE(none.err.empty());
  auto check = run_cli({"check"});
  CHECK(check.code != 0);
  CHECK_FALSE(check.err.empty());
  CHECK(run_cli({"dot"}).code != 0);
  CHECK(run_cli({"check", "--expr"}).code != 0);
  CHECK(run_cli({"frobnicate"}).code != 0);
}

TEST_CASE("cli/check on a missing file exits 2 naming the file", "[cli]") {
  auto r = run_cli({"check", "/nonexistent/none.yaml"});
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Catch::StartsWith("/nonexistent/none.yaml"));
  CHECK_THAT(r.err, Catch::Contains("error: cannot open"));
}

TEST_CASE("cli/--help and --version exit 0", "[cli]") {
  auto help = run_cli({"--help"});
  CHECK(help.code == 0);
  CHECK_THAT(help.out, Catch::Contains("check"));
  CHECK_THAT(help.out, Catch::Contains("dot"));
  auto version = run_cli({"--version"});
  CHECK(version.code == 0);
  CHECK(std::regex_search(version.out, std::regex(R"(\d+\.\d+\.\d+)")));
  auto check_help = run_cli({"check", "--help"});
  CHECK(check_help.code == 0);
  CHECK_THAT(check_help.out, Catch::Contains("--expr"));
  CHECK_THAT(check_help.out, Catch::Contains("--format"));
  CHECK_THAT(check_help.out, Catch::Contains("--robots"));
  auto dot_help = run_cli({"dot", "--help"});
  CHECK(dot_help.code == 0);
  CHECK_THAT(dot_help.out, Catch::Contains("-o"));
}

TEST_CASE("cli/dot writes the DOT graph to stdout", "[cli][dot]") {
  auto r = run_cli({"dot", data_file("good/several_roots.yaml")});
  INFO(r.err);
  REQUIRE(r.code == 0);
  CHECK_THAT(r.out, Catch::StartsWith("digraph \"two_roots\" {"));
  CHECK_THAT(r.out, Catch::EndsWith("}\n"));
  CHECK_THAT(r.out, Catch::Contains("\"n0\" -> \"n0.0\""));
  CHECK_THAT(r.out, Catch::Contains("\"n1\" -> \"n1.1\""));
  CHECK_THAT(r.out, Catch::Contains("shape=box"));
  CHECK_THAT(r.out, Catch::Contains("shape=ellipse"));
  auto e = run_cli({"dot", "--expr", "a THEN b"});
  CHECK(e.code == 0);
  CHECK_THAT(e.out, Catch::StartsWith("digraph"));
  // '-' is stdout too.
  CHECK(run_cli({"dot", "--expr", "a THEN b", "-o", "-"}).out == e.out);
}

TEST_CASE("cli/dot -o x.dot writes the graph to the file", "[cli][dot]") {
  temp_dir dir;
  const std::string out = (dir.path() / "x.dot").string();
  auto r = run_cli({"dot", data_file("good/tea_task.yaml"), "-o", out});
  INFO(r.err);
  REQUIRE(r.code == 0);
  CHECK(r.out.empty());
  REQUIRE(fs::exists(out));
  CHECK(read_text(out) == run_cli({"dot", data_file("good/tea_task.yaml")}).out);
  // A place it cannot write is an error, not a crash.
  auto bad =
      run_cli({"dot", data_file("good/tea_task.yaml"), "-o", (dir.path() / "no/such/dir/x.dot").string()});
  CHECK(bad.code != 0);
  CHECK_FALSE(bad.err.empty());
}

TEST_CASE("cli/dot -o x.svg renders with Graphviz", "[cli][dot]") {
  temp_dir dir;
  const std::string out = (dir.path() / "x.svg").string();
  auto r = run_cli({"dot", data_file("good/tea_task.yaml"), "-o", out});
  if (!have_graphviz()) {
    // Without Graphviz it says so and fails.
    CHECK(r.code == 1);
    CHECK_THAT(r.err, Catch::Contains("Graphviz"));
    return;
  }
  INFO(r.err);
  REQUIRE(r.code == 0);
  REQUIRE(fs::exists(out));
  const std::string svg = read_text(out);
  CHECK_THAT(svg, Catch::Contains("<svg"));
  CHECK_THAT(svg, Catch::Contains("serve"));
  // No temporary file is left behind.
  size_t files = 0;
  for (const auto& e : fs::directory_iterator(dir.path())) {
    (void)e;
    ++files;
  }
  CHECK(files == 1);
}

TEST_CASE("cli/dot on a bad file exits 2 with FILE:LINE:COL: error:", "[cli][dot]") {
  const std::string path = data_file("bad/bad_dup_goal.yaml");
  auto r = run_cli({"dot", path});
  CHECK(r.code == 2);
  CHECK(r.out.empty());
  CHECK_THAT(r.err, Catch::StartsWith(path + ":6:3: error: duplicate goal name 'prep'"));
}

TEST_CASE("cli/check --expr with an empty expression says the expression is empty", "[cli][bug]") {
  // The parser's message is "empty expression: ..."; the CLI instead treats "" as no --expr
  // and tries to open a file named "", printing "error: cannot open file".
  auto r = run_cli({"check", "--expr", ""});
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Catch::Contains("empty expression"));
}

TEST_CASE("cli/every configs/*.yaml passes teamtree check", "[cli][configs]") {
  const fs::path configs = teamtree::testing::source_dir() / "configs";
  REQUIRE(fs::is_directory(configs));
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(configs))
    if (e.is_regular_file() && e.path().extension() == ".yaml") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  REQUIRE_FALSE(files.empty());
  for (const auto& f : files) {
    auto r = run_cli({"check", f.string()});
    INFO(f.string() << "\nstderr:\n" << r.err);
    CHECK(r.code == 0);
  }
}
