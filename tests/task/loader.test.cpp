// Task and scenario files (YAML): what good files give, and that every bad file fails with
// file:line:col and the message its first line expects.

#include "teamtree/task/loader.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <string>
#include <vector>

#include "../test_support.hpp"
#include "teamtree/task/fingerprint.hpp"
#include "teamtree/task/printer.hpp"
#include "teamtree/task/task_tree.hpp"

using namespace teamtree::task;
using teamtree::testing::data_file;
using teamtree::testing::temp_dir;
namespace fs = std::filesystem;

namespace {

// Loads a task or a scenario file and returns the error it raises; fails when it loads.
task_error load_error(const std::string& path) {
  try {
    if (is_scenario_file(path))
      (void)load_scenario_file(path);
    else
      (void)load_task_file(path);
  } catch (const task_error& e) {
    return e;
  }
  FAIL("expected a task_error loading " << path);
  throw;  // unreachable
}

const behavior_spec& behavior(const task_spec& t, const std::string& name) {
  auto it = t.behaviors.find(name);
  REQUIRE(it != t.behaviors.end());
  return it->second;
}

std::vector<std::string> v(std::initializer_list<const char*> xs) {
  return {xs.begin(), xs.end()};
}

}  // namespace

TEST_CASE("loader/every file in tests/data/bad fails with the message its first line expects", "[loader]") {
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(teamtree::testing::data_dir() / "bad"))
    if (entry.is_regular_file() && entry.path().extension() == ".yaml") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  REQUIRE(files.size() >= 40);

  for (const auto& file : files) {
    const std::string text = teamtree::testing::read_text(file);
    const std::string tag = "# expect: ";
    INFO("file " << file.string());
    REQUIRE(text.rfind(tag, 0) == 0);
    const std::string expected = text.substr(tag.size(), text.find('\n') - tag.size());
    REQUIRE(expected.find(": error: ") != std::string::npos);
    try {
      if (is_scenario_file(file.string()))
        (void)load_scenario_file(file.string());
      else
        (void)load_task_file(file.string());
      FAIL_CHECK("loaded without error; expected " << expected);
    } catch (const task_error& e) {
      CHECK_THAT(std::string(e.what()), Catch::Contains(expected));
      REQUIRE_FALSE(e.diagnostics().empty());
      for (const auto& d : e.diagnostics()) {
        CHECK(d.level == severity::error);
        CHECK_FALSE(d.file.empty());
        CHECK(d.line >= 1);
        CHECK(d.col >= 1);
      }
    } catch (const std::exception& e) {
      FAIL_CHECK("threw something other than task_error: " << e.what());
    }
  }
}

TEST_CASE("loader/the design's task file loads with tree, goal names and behavior specs", "[loader]") {
  const std::string path = data_file("good/tea_task.yaml");
  task_spec t = load_task_file(path);
  CHECK(t.name == "tea_and_sandwich");
  CHECK(t.file == path);
  REQUIRE(t.roots.size() == 1);
  CHECK(to_prefix(t.roots[0]) ==
        "(AND (THEN cup (AND sugar tea)) (THEN left_bread (OR meat lettuce) right_bread))");
  REQUIRE(t.goals.size() == 2);
  CHECK(t.goals.at("0").name == "serve");
  CHECK(t.goals.at("0.0").name == "make_tea");
  CHECK(t.goals.at("0").collab == collaboration::shared);

  const auto& cup = behavior(t, "cup");
  CHECK(cup.described);
  CHECK(cup.duration == 4);
  CHECK(cup.effects == v({"cup_on_table"}));
  CHECK(cup.capabilities == v({"arm"}));
  CHECK(cup.object == "cup");
  CHECK(cup.resources == v({"body"}));
  CHECK(cup.collab == collaboration::exclusive);
  CHECK(cup.pos.line == 8);
  CHECK(cup.pos.col == 3);

  const auto& sugar = behavior(t, "sugar");
  CHECK(sugar.preconditions == v({"cup_on_table", "!sugar_spilt"}));

  const auto& carry = behavior(t, "carry");
  CHECK(carry.collab == collaboration::joint);
  CHECK(carry.min_agents == 2);
  CHECK(carry.max_agents == 3);
  CHECK(carry.duration == 6);

  const auto& hold = behavior(t, "hold");
  CHECK(hold.kind == "maintain");
  CHECK(hold.condition == "cup_held");

  const auto& meat = behavior(t, "meat");
  CHECK(meat.duration == 3);
  CHECK(meat.suitability == 0.5);
  CHECK(meat.failure_rate == 0.25);
  CHECK(meat.resources == v({"gripper"}));
}

TEST_CASE("loader/described behaviors inherit the file's defaults for fields they omit", "[loader]") {
  task_spec t = load_task_file(data_file("good/tea_task.yaml"));
  // defaults: {duration: 2, max_retries: 5}
  CHECK(t.defaults.duration == 2);
  CHECK(t.defaults.max_retries == 5);
  CHECK(behavior(t, "cup").max_retries == 5);
  CHECK(behavior(t, "cup").duration == 4);  // its own
  CHECK(behavior(t, "hold").duration == 2);
  // `lettuce:` alone is described, with every default.
  const auto& lettuce = behavior(t, "lettuce");
  CHECK(lettuce.described);
  CHECK(lettuce.duration == 2);
  CHECK(lettuce.max_retries == 5);
  CHECK(lettuce.kind == "timed");
}

TEST_CASE("loader/undescribed behaviors get the defaults and the position of their first use", "[loader]") {
  task_spec t = load_task_file(data_file("good/tea_task.yaml"));
  for (const char* name : {"tea", "left_bread", "right_bread"}) {
    INFO(name);
    const auto& b = behavior(t, name);
    CHECK_FALSE(b.described);
    CHECK(b.name == name);
    CHECK(b.duration == 2);
    CHECK(b.max_retries == 5);
    CHECK(b.kind == "timed");
    CHECK(b.collab == collaboration::exclusive);
    CHECK(b.resources == v({"body"}));
    CHECK(b.pos.line == 4);  // the tree's line
  }
  // `tree: "(cup THEN (sugar AND tea)) ..."`: tea sits at column 29 of line 4.
  CHECK(behavior(t, "tea").pos.col == 29);
  CHECK(t.behaviors.size() == 9);  // 6 described + 3 undescribed
}

TEST_CASE("loader/built-in defaults apply when the file gives none", "[loader]") {
  temp_dir dir;
  auto path = dir.write("t.yaml", "task: t\ntree: a THEN b\n");
  task_spec t = load_task_file(path);
  const auto& a = behavior(t, "a");
  CHECK_FALSE(a.described);
  CHECK(a.kind == "timed");
  CHECK(a.duration == 1.0);
  CHECK(a.max_retries == 2);
  CHECK(a.suitability == 1.0);
  CHECK(a.failure_rate == 0.0);
  CHECK(a.min_agents == 1);
  CHECK(a.max_agents == 1);
  CHECK(a.collab == collaboration::exclusive);
  CHECK(a.resources == v({"body"}));
  CHECK(t.warnings.empty());
}

TEST_CASE("loader/a joint behavior needs two agents unless told, and admits as many as it needs",
          "[loader]") {
  temp_dir dir;
  auto path = dir.write("t.yaml",
                        "task: t\n"
                        "tree: a AND b AND c AND d\n"
                        "behaviors:\n"
                        "  a: {collaboration: joint}\n"
                        "  b: {collaboration: joint, min_agents: 3}\n"
                        "  c: {collaboration: joint, max_agents: 4}\n"
                        "  d: {collaboration: shared}\n");
  task_spec t = load_task_file(path);
  CHECK(behavior(t, "a").min_agents == 2);
  CHECK(behavior(t, "a").max_agents == 2);
  CHECK(behavior(t, "b").min_agents == 3);
  CHECK(behavior(t, "b").max_agents == 3);
  CHECK(behavior(t, "c").min_agents == 2);
  CHECK(behavior(t, "c").max_agents == 4);
  CHECK(behavior(t, "d").collab == collaboration::shared);
}

TEST_CASE("loader/an unused behavior is a warning, not an error", "[loader]") {
  const std::string path = data_file("good/unused_behavior.yaml");
  task_spec t;
  REQUIRE_NOTHROW(t = load_task_file(path));
  REQUIRE(t.warnings.size() == 1);
  const auto& w = t.warnings[0];
  CHECK(w.level == severity::warning);
  CHECK(w.message == "behavior 'spare' is described but never used in the tree");
  CHECK(w.line == 5);
  CHECK(w.col == 3);
  CHECK(format(w) == path + ":5:3: warning: behavior 'spare' is described but never used in the tree");
  CHECK(t.behaviors.count("spare") == 1);
}

TEST_CASE("loader/a tree given as a list has several roots", "[loader]") {
  task_spec t = load_task_file(data_file("good/several_roots.yaml"));
  REQUIRE(t.roots.size() == 2);
  CHECK(to_prefix(t.roots[0]) == "(THEN a b)");
  CHECK(to_prefix(t.roots[1]) == "(OR c d)");
  CHECK(t.goals.at("0").name == "first");
  CHECK(t.goals.at("1").name == "pick");  // named in the nested form of root 1
  task_tree tree = task_tree::build(t);
  REQUIRE(tree.roots().size() == 2);
  CHECK(tree.at(tree.roots()[1]).id == "1");
  CHECK(tree.at(tree.find("1")).name == "pick");
}

TEST_CASE("loader/the nested tree form gives the tree, goal names and goal collaboration", "[loader]") {
  task_spec t = load_task_file(data_file("good/nested_tree.yaml"));
  REQUIRE(t.roots.size() == 1);
  // A child given as a string is an expression.
  CHECK(to_prefix(t.roots[0]) == "(THEN a (AND (OR b c) (WHILE d e)) f)");
  REQUIRE(t.goals.count("0.1") == 1);
  CHECK(t.goals.at("0.1").name == "both");
  CHECK(t.goals.at("0.1").collab == collaboration::exclusive);
  CHECK(t.goals.count("0") == 0);
  CHECK(behavior(t, "e").kind == "maintain");
  // The goal node sits where its map starts (line 5: `- name: both`, map at col 7).
  CHECK(t.roots[0].children[1].pos.line == 5);
  CHECK(t.roots[0].children[1].pos.col == 7);
}

TEST_CASE("loader/a mixed-operator error in a YAML tree names the file, line and operand column",
          "[loader]") {
  temp_dir dir;
  auto plain = dir.write("plain.yaml", "task: t\ntree: a THEN b OR c\n");
  auto e = load_error(plain);
  REQUIRE(e.diagnostics().size() == 1);
  const auto& d = e.diagnostics()[0];
  CHECK(d.file == plain);
  CHECK(d.line == 2);
  CHECK(d.col == 14);
  CHECK(d.message == "mixed THEN and OR at 2:14: add parentheses");

  // Quoted: the text starts one column after the quote.
  auto quoted = dir.write("quoted.yaml", "task: t\ntree:   'a THEN b OR c'\n");
  CHECK(load_error(quoted).diagnostics().at(0).col == 17);
  auto dquoted = dir.write("dquoted.yaml", "task: t\ntree: {and: [x, \"a THEN b OR c\"]}\n");
  CHECK(load_error(dquoted).diagnostics().at(0).col == 25);
}

TEST_CASE("loader/every problem of a file is reported, not only the first", "[loader]") {
  temp_dir dir;
  auto path = dir.write("t.yaml",
                        "task: t\n"
                        "tree: a THEN b\n"
                        "behaviors:\n"
                        "  a: {duration: x, collaboration: joint, min_agents: 0}\n"
                        "  b: {failure_rate: 3, kind: maintain}\n");
  auto e = load_error(path);
  std::vector<std::string> messages;
  for (const auto& d : e.diagnostics()) messages.push_back(d.message);
  INFO(e.what());
  CHECK(e.diagnostics().size() >= 4);
  auto has = [&](const std::string& s) {
    return std::any_of(messages.begin(), messages.end(),
                       [&](const std::string& m) { return m.find(s) != std::string::npos; });
  };
  CHECK(has("expected a number for 'duration' of behavior 'a'"));
  CHECK(has("'min_agents' of behavior 'a' is 0: expected at least 1"));
  CHECK(has("'failure_rate' of behavior 'b' is 3"));
  CHECK(has("maintain behavior 'b' needs a 'condition'"));
}

TEST_CASE("loader/a missing file is an error naming the file", "[loader]") {
  const std::string path = "/nonexistent/teamtree/none.yaml";
  try {
    (void)load_task_file(path);
    FAIL("loaded a missing file");
  } catch (const task_error& e) {
    REQUIRE(e.diagnostics().size() == 1);
    CHECK(e.diagnostics()[0].file == path);
    CHECK_THAT(std::string(e.what()), Catch::Contains("cannot open"));
  }
  CHECK_THROWS_AS(load_scenario_file(path), task_error);
  CHECK_THROWS_AS(is_scenario_file(path), task_error);
}

TEST_CASE("loader/is_scenario_file tells scenarios from tasks by the top-level 'scenario' key", "[loader]") {
  CHECK(is_scenario_file(data_file("good/scenarios/two_robots.yaml")));
  CHECK(is_scenario_file(data_file("good/inline_scenario.yaml")));
  CHECK_FALSE(is_scenario_file(data_file("good/tea_task.yaml")));
  CHECK_FALSE(is_scenario_file(data_file("good/several_roots.yaml")));
}

TEST_CASE("loader/a scenario names its task by a path relative to the scenario file", "[loader]") {
  // The working directory is not the scenario's: the path must be resolved against the file.
  const std::string path = data_file("good/scenarios/two_robots.yaml");
  scenario_spec s = load_scenario_file(path);
  CHECK(s.name == "two_robots_tea");
  CHECK(s.file == path);
  CHECK(s.task.name == "tea_and_sandwich");
  CHECK(fs::equivalent(s.task.file, data_file("good/tea_task.yaml")));
  CHECK(s.task.goals.at("0").name == "serve");

  REQUIRE(s.robots.size() == 2);
  CHECK(s.robots[0].id == "r1");
  CHECK(s.robots[0].capabilities == v({"arm"}));
  REQUIRE(s.robots[0].position.has_value());
  CHECK((*s.robots[0].position)[0] == 0);
  CHECK(s.robots[0].speed == 1.0);
  CHECK(s.robots[1].id == "r2");
  CHECK(s.robots[1].capabilities == v({"arm", "gripper"}));
  REQUIRE(s.robots[1].position.has_value());
  CHECK((*s.robots[1].position)[0] == 3);
  CHECK(s.robots[1].speed == 0.5);
  CHECK(s.robots[1].suitability.at("meat") == 2);

  CHECK(s.predicates.size() == 2);
  CHECK(s.predicates.at("cup_on_table") == false);
  REQUIRE(s.objects.count("cup") == 1);
  CHECK(s.objects.at("cup")[0] == 1);
  CHECK(s.objects.at("cup")[1] == 0);
  REQUIRE(s.events.size() == 2);
  CHECK(s.events[0].at == 5);
  CHECK(s.events[0].set.at("cup_on_table") == false);
  CHECK(s.events[1].at == 7.5);
  CHECK(s.events[1].set.size() == 2);
  CHECK(s.events[1].set.at("sugar_spilt") == true);
  CHECK(s.clock.kind == clock_kind::real_clock);
  CHECK(s.clock.speed == 100);
  CHECK(s.seed == 42);
  CHECK_FALSE(s.strict);
  CHECK(s.stall_timeout_s == 2.5);
  // The task file's own warnings come with it, once each.
  CHECK(s.task.warnings.size() == 2);
}

TEST_CASE("loader/a relative task path works from any scenario directory", "[loader]") {
  temp_dir dir;
  dir.write("tasks/t.yaml", "task: moved\ntree: a OR b\n");
  auto scen = dir.write("deep/er/s.yaml", "scenario: s\ntask: ../../tasks/t.yaml\nrobots:\n  - {id: r1}\n");
  scenario_spec s = load_scenario_file(scen);
  CHECK(s.task.name == "moved");
  CHECK(to_prefix(s.task.roots.at(0)) == "(OR a b)");
  // An absolute path is taken as it is.
  auto abs = dir.write("abs.yaml", "scenario: s\ntask: " + (dir.path() / "tasks/t.yaml").string() +
                                       "\nrobots:\n  - {id: r1}\n");
  CHECK(load_scenario_file(abs).task.name == "moved");
}

TEST_CASE("loader/a scenario may give its task inline", "[loader]") {
  const std::string path = data_file("good/inline_scenario.yaml");
  scenario_spec s = load_scenario_file(path);
  CHECK(s.name == "inline_pair");
  CHECK(s.task.name == "inline_task");
  CHECK(s.task.file == path);  // errors in it name the scenario file
  CHECK(to_prefix(s.task.roots.at(0)) == "(THEN fetch (WHILE carry hold))");
  CHECK(s.strict);
  CHECK(behavior(s.task, "carry").collab == collaboration::joint);
  CHECK(behavior(s.task, "carry").min_agents == 2);
  CHECK(behavior(s.task, "hold").condition == "held");
  REQUIRE(s.robots.size() == 2);
  CHECK(s.robots[1].capabilities.empty());
  CHECK_FALSE(s.robots[1].position.has_value());
  // Defaults of what it does not say.
  CHECK(s.clock.kind == clock_kind::virtual_clock);
  CHECK(s.clock.speed == 1.0);
  CHECK(s.seed == 1);
  CHECK(s.stall_timeout_s == 5.0);
  CHECK(s.events.empty());
  CHECK(s.task.warnings.empty());
  CHECK(s.task.rules == rule_params{});
}

TEST_CASE("loader/a scenario's rules reach the task, its tree and its fingerprint", "[loader][rules]") {
  temp_dir dir;
  const std::string head = "scenario: s\ntask: {task: t, tree: a THEN b THEN c}\nrobots:\n  - {id: r1}\n";
  scenario_spec plain = load_scenario_file(dir.write("plain.yaml", head));
  scenario_spec ruled =
      load_scenario_file(dir.write("ruled.yaml", head + "rules: {d: 0.25, beta: 2, lookahead: 0}\n"));
  CHECK(ruled.task.rules.decay == 0.25);
  CHECK(ruled.task.rules.boost == 2);
  CHECK(ruled.task.rules.lookahead == 0);
  CHECK(task_tree::build(ruled.task).rules() == ruled.task.rules);
  // Other rules make another team: a robot running them is refused at the handshake.
  CHECK(fingerprint(ruled.task) != fingerprint(plain.task));
  // The defaults said out loud are the defaults: the fingerprint of a task without rules stays.
  scenario_spec same =
      load_scenario_file(dir.write("same.yaml", head + "rules: {d: 0.5, beta: 0.5, lookahead: 1}\n"));
  CHECK(fingerprint(same.task) == fingerprint(plain.task));
  // A key left out keeps its default.
  scenario_spec some = load_scenario_file(dir.write("some.yaml", head + "rules: {lookahead: 3}\n"));
  CHECK(some.task.rules.decay == 0.5);
  CHECK(some.task.rules.boost == 0.5);
  CHECK(some.task.rules.lookahead == 3);
}

TEST_CASE("loader/a non-strict scenario lets undescribed behaviors run on defaults", "[loader]") {
  temp_dir dir;
  auto path = dir.write("s.yaml",
                        "scenario: lax\n"
                        "task: {task: t, tree: lift THEN drop, behaviors: {lift: {duration: 2}}}\n"
                        "robots: [{id: r1}]\n");
  scenario_spec s = load_scenario_file(path);
  CHECK_FALSE(s.strict);
  CHECK_FALSE(behavior(s.task, "drop").described);
  CHECK(behavior(s.task, "drop").duration == 1.0);

  // The same scenario, strict: an error at the behavior's place in the tree.
  auto strict = dir.write("strict.yaml",
                          "scenario: tight\n"
                          "strict: true\n"
                          "task: {task: t, tree: lift THEN drop, behaviors: {lift: {duration: 2}}}\n"
                          "robots: [{id: r1}]\n");
  auto e = load_error(strict);
  REQUIRE(e.diagnostics().size() == 1);
  CHECK(e.diagnostics()[0].file == strict);
  CHECK(e.diagnostics()[0].line == 3);
  CHECK(e.diagnostics()[0].col == 33);
  CHECK_THAT(e.diagnostics()[0].message, Catch::Contains("'drop' is used in the tree but not described"));
}

TEST_CASE("loader/a capability no robot has is an error at the behavior, naming the scenario", "[loader]") {
  temp_dir dir;
  dir.write("t.yaml", "task: t\ntree: weld THEN paint\nbehaviors:\n  weld: {capabilities: [torch]}\n");
  auto scen =
      dir.write("s.yaml", "scenario: painters\ntask: t.yaml\nrobots:\n  - {id: p1, capabilities: [brush]}\n");
  auto e = load_error(scen);
  REQUIRE(e.diagnostics().size() == 1);
  const auto& d = e.diagnostics()[0];
  CHECK(fs::equivalent(d.file, dir.path() / "t.yaml"));  // the place is in the task file
  CHECK(d.line == 4);
  CHECK(d.col == 3);
  CHECK(d.message == "behavior 'weld' needs capability 'torch' that no robot of scenario 'painters' has");
  // Give a robot the torch and it loads.
  auto ok = dir.write(
      "ok.yaml", "scenario: welders\ntask: t.yaml\nrobots:\n  - {id: p1, capabilities: [brush, torch]}\n");
  CHECK_NOTHROW(load_scenario_file(ok));
}

// ---------------------------------------------------------------------------------------------
// Known bugs (see the report): each names the input, what docs/semantics.md asks, and what happens.

TEST_CASE("loader/an error in a multi-line block scalar tree names its line and column in the file",
          "[loader][bug]") {
  // docs/semantics.md §1: every error in a file names file, line and column. The operand 'b' before
  // the mixed OR is on line 4, column 3 of the file.
  temp_dir dir;
  auto path = dir.write("block.yaml",
                        "task: t\n"
                        "tree: |\n"
                        "  a THEN\n"
                        "  b OR c\n");
  auto d = load_error(path).diagnostics().at(0);
  CHECK(d.message == "mixed THEN and OR at 4:3: add parentheses");
  CHECK(d.line == 4);
  CHECK(d.col == 3);
}

TEST_CASE("loader/an error in a multi-line plain scalar tree names its line and column in the file",
          "[loader][bug]") {
  // 'b' is on line 3, column 3 of the file; the loader reports 2:14, past the end of line 2.
  temp_dir dir;
  auto path = dir.write("plain.yaml",
                        "task: t\n"
                        "tree: a THEN\n"
                        "  b OR c\n");
  auto d = load_error(path).diagnostics().at(0);
  CHECK(d.line == 3);
  CHECK(d.col == 3);
}

TEST_CASE("loader/an empty task file is an error with a line and column", "[loader][bug]") {
  // docs/semantics.md §1: every error in a file names file, line and column.
  temp_dir dir;
  auto path = dir.write("empty.yaml", "# nothing here\n");
  auto d = load_error(path).diagnostics().at(0);
  CHECK(d.file == path);
  CHECK(d.line >= 1);
  CHECK(d.col >= 1);
}

TEST_CASE("loader/a NaN where a number is expected is an error", "[loader][bug]") {
  // yaml-cpp reads `.nan` as a double; NaN fails no range comparison, so it passes the
  // "expected a number in [min, max]" check of yaml_fields::get_double. A NaN duration then
  // makes the lower bound 0 s, a NaN failure_rate is no probability.
  temp_dir dir;
  const std::vector<std::pair<std::string, std::string>> cases{
      {"duration", "task: t\ntree: a THEN b\nbehaviors:\n  a: {duration: .nan}\n"},
      {"failure_rate", "task: t\ntree: a THEN b\nbehaviors:\n  a: {failure_rate: .nan}\n"},
      {"suitability", "task: t\ntree: a THEN b\nbehaviors:\n  a: {suitability: .NaN}\n"},
  };
  for (const auto& [field, text] : cases) {
    INFO(field);
    auto path = dir.write(field + ".yaml", text);
    CHECK_THROWS_AS(load_task_file(path), task_error);
  }
  auto scen =
      dir.write("s.yaml", "scenario: s\ntask: {task: t, tree: a THEN b}\nrobots: [{id: r1, speed: .nan}]\n");
  CHECK_THROWS_AS(load_scenario_file(scen), task_error);
}

TEST_CASE("loader/load_task_or_scenario_file tells a scenario from a task and loads either", "[loader]") {
  auto scenario = load_task_or_scenario_file(data_file("good/scenarios/two_robots.yaml"));
  REQUIRE(scenario.scenario.has_value());
  CHECK(scenario.task.name == scenario.scenario->task.name);
  CHECK(scenario.scenario->robots.size() == 2);
  auto task = load_task_or_scenario_file(data_file("good/tea_task.yaml"));
  CHECK_FALSE(task.scenario.has_value());
  CHECK(task.task.name == "tea_and_sandwich");
  CHECK_THROWS_AS(load_task_or_scenario_file("/nonexistent/teamtree/none.yaml"), task_error);
}
