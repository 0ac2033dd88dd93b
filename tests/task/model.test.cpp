// The task model: node ids and names, the fingerprint, DOT export, work bounds and robot order.

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <map>
#include <regex>
#include <string>

#include "../test_support.hpp"
#include "teamtree/task/bounds.hpp"
#include "teamtree/task/dot.hpp"
#include "teamtree/task/fingerprint.hpp"
#include "teamtree/task/loader.hpp"
#include "teamtree/task/parser.hpp"
#include "teamtree/task/printer.hpp"
#include "teamtree/task/scenario_spec.hpp"
#include "teamtree/task/task_tree.hpp"
#include "teamtree/task/validate.hpp"

using namespace teamtree::task;
using teamtree::testing::data_file;
using teamtree::testing::temp_dir;
namespace fs = std::filesystem;

namespace {

std::vector<std::string> ids_of(const task_tree& t) {
  std::vector<std::string> out;
  for (const auto& n : t.nodes()) out.push_back(n.id);
  return out;
}

const tree_node& node(const task_tree& t, const std::string& id) {
  node_index i = t.find(id);
  REQUIRE(i >= 0);
  return t.at(i);
}

// A task from an expression with the given durations (others keep the default 1).
task_spec spec_of(const std::string& text, const std::map<std::string, double>& durations = {}) {
  task_spec s = task_from_expression(text);
  for (const auto& [name, d] : durations) {
    REQUIRE(s.behaviors.count(name) == 1);
    s.behaviors[name].duration = d;
  }
  return s;
}

void make_joint(task_spec& s, const std::string& name, int min_agents, int max_agents) {
  auto& b = s.behaviors.at(name);
  b.collab = collaboration::joint;
  b.min_agents = min_agents;
  b.max_agents = max_agents;
}

double bound(const task_spec& s, int robots) {
  return lower_bound(task_tree::build(s), robots);
}

// The DOT statement line of a node, e.g. `  "n0.1" [label=..., shape=box];`.
std::string dot_line(const std::string& dot, const std::string& id) {
  const std::string head = "\n  \"n" + id + "\" [";
  auto at = dot.find(head);
  REQUIRE(at != std::string::npos);
  auto end = dot.find('\n', at + 1);
  return dot.substr(at + 1, end - at - 1);
}

size_t count(const std::string& hay, const std::string& needle) {
  size_t n = 0;
  for (size_t at = hay.find(needle); at != std::string::npos; at = hay.find(needle, at + needle.size())) ++n;
  return n;
}

bool have_graphviz() {
  return fs::exists("/usr/bin/dot");
}

// Runs `dot -Tsvg` on the text; true when Graphviz accepts it and writes an SVG.
bool graphviz_accepts(const std::string& dot_text) {
  temp_dir dir;
  auto in = dir.write("g.dot", dot_text);
  auto out = (dir.path() / "g.svg").string();
  auto err = (dir.path() / "err.txt").string();
  std::string cmd = "/usr/bin/dot -Tsvg '" + in + "' -o '" + out + "' 2>'" + err + "'";
  int rc = std::system(cmd.c_str());
  INFO("dot stderr: " << (fs::exists(err) ? teamtree::testing::read_text(err) : std::string()));
  CHECK(rc == 0);
  return rc == 0 && fs::exists(out) && teamtree::testing::read_text(out).find("<svg") != std::string::npos;
}

const std::string drawing_task =
    "task: drawing\n"
    "tree: \"(fetch THEN (carry WHILE hold)) AND (a OR b)\"\n"
    "goals:\n"
    "  \"0\": {name: serve, collaboration: exclusive}\n"
    "  \"0.0\": deliver\n"
    "behaviors:\n"
    "  carry: {collaboration: joint, min_agents: 2, max_agents: 3}\n"
    "  hold: {kind: maintain, condition: held}\n";

}  // namespace

// ---------------------------------------------------------------------------------------------
// Node ids and names

TEST_CASE("model/node ids are child-index paths from the root, in pre-order", "[model]") {
  task_tree t = task_tree::build(task_from_expression("a THEN ((b OR c) AND (d THEN e THEN (f WHILE g)))"));
  CHECK(ids_of(t) == std::vector<std::string>{"0", "0.0", "0.1", "0.1.0", "0.1.0.0", "0.1.0.1", "0.1.1",
                                              "0.1.1.0", "0.1.1.1", "0.1.1.2", "0.1.1.2.0", "0.1.1.2.1"});
  CHECK(t.size() == 12);
  REQUIRE(t.roots() == std::vector<node_index>{0});
  CHECK(node(t, "0").kind == node_kind::then_node);
  CHECK(node(t, "0.1").kind == node_kind::and_node);
  CHECK(node(t, "0.1.0").kind == node_kind::or_node);
  CHECK(node(t, "0.1.1.2").kind == node_kind::while_node);
  CHECK(node(t, "0.1.1.2.1").name == "g");
  CHECK(node(t, "0.1.1.2.1").is_leaf());
  CHECK(node(t, "0.1.1.2.1").depth == 4);
  CHECK(t.find("0.2") == -1);
  CHECK(t.find("") == -1);
  CHECK(t.find("g") == -1);  // names are not ids
}

TEST_CASE("model/parents, children and depths agree with the ids", "[model]") {
  task_tree t = task_tree::build(task_from_expression("a THEN ((b OR c) AND (d THEN e THEN (f WHILE g)))"));
  for (node_index i = 0; i < static_cast<node_index>(t.size()); ++i) {
    const auto& n = t.at(i);
    INFO(n.id);
    CHECK(n.depth == static_cast<int>(std::count(n.id.begin(), n.id.end(), '.')));
    if (n.parent < 0) {
      CHECK(n.depth == 0);
    } else {
      const auto& p = t.at(n.parent);
      CHECK(n.parent < i);  // pre-order
      auto pos = std::find(p.children.begin(), p.children.end(), i);
      REQUIRE(pos != p.children.end());
      CHECK(n.id == p.id + "." + std::to_string(pos - p.children.begin()));
    }
    CHECK(n.is_leaf() == n.children.empty());
  }
}

TEST_CASE("model/several roots are numbered 0, 1, ... and their nodes below them", "[model]") {
  task_tree t = task_tree::build(load_task_file(data_file("good/several_roots.yaml")));
  CHECK(ids_of(t) == std::vector<std::string>{"0", "0.0", "0.1", "1", "1.0", "1.1"});
  REQUIRE(t.roots().size() == 2);
  CHECK(t.at(t.roots()[0]).id == "0");
  CHECK(t.at(t.roots()[1]).id == "1");
  CHECK(node(t, "1").parent == -1);
  CHECK(node(t, "1.1").name == "d");
  CHECK(t.at(node(t, "1.1").parent).id == "1");
  CHECK(t.name() == "two_roots");
}

TEST_CASE("model/the same behavior at several places is one node per place", "[model]") {
  task_tree t = task_tree::build(task_from_expression("a THEN (b AND a) THEN a"));
  CHECK(node(t, "0.0").name == "a");
  CHECK(node(t, "0.1.1").name == "a");
  CHECK(node(t, "0.2").name == "a");
  CHECK(t.find("0.0") != t.find("0.1.1"));
  CHECK(t.size() == 6);
}

TEST_CASE("model/goal names come from the goals map by id; unnamed goals are KIND@id", "[model]") {
  task_tree t = task_tree::build(load_task_file(data_file("good/tea_task.yaml")));
  CHECK(node(t, "0").name == "serve");
  CHECK(node(t, "0").label() == "serve");
  CHECK(node(t, "0.0").name == "make_tea");
  CHECK(node(t, "0.1").name.empty());
  CHECK(node(t, "0.1").label() == "THEN@0.1");
  CHECK(node(t, "0.1.1").label() == "OR@0.1.1");
  CHECK(node(t, "0.0.0").label() == "cup");
  // Leaves carry their behavior's spec; goals the default shared collaboration.
  CHECK(node(t, "0.0.0").behavior.duration == 4);
  CHECK(node(t, "0.0.0").collab == collaboration::exclusive);
  CHECK(node(t, "0.1").collab == collaboration::shared);
}

TEST_CASE("model/goal collaboration from the file reaches the tree nodes", "[model]") {
  temp_dir dir;
  task_tree t = task_tree::build(load_task_file(dir.write("d.yaml", drawing_task)));
  CHECK(node(t, "0").collab == collaboration::exclusive);
  CHECK(node(t, "0").name == "serve");
  CHECK(node(t, "0.0").name == "deliver");
  CHECK(node(t, "0.0").collab == collaboration::shared);
  CHECK(node(t, "0.0.1.0").collab == collaboration::joint);
  CHECK(node(t, "0.0.1.0").behavior.max_agents == 3);
}

// ---------------------------------------------------------------------------------------------
// Fingerprint

TEST_CASE("model/the fingerprint is 16 hex digits and stable across loads", "[model][fingerprint]") {
  const std::string path = data_file("good/tea_task.yaml");
  auto a = fingerprint(load_task_file(path));
  auto b = fingerprint(load_task_file(path));
  CHECK(a == b);
  CHECK(std::regex_match(a, std::regex("[0-9a-f]{16}")));
  CHECK(canonical_form(load_task_file(path)) == canonical_form(load_task_file(path)));
}

TEST_CASE("model/one task written infix, prefix or nested, in any key order, has one fingerprint",
          "[model][fingerprint]") {
  task_spec infix = load_task_file(data_file("good/fp_infix.yaml"));
  task_spec prefix = load_task_file(data_file("good/fp_prefix.yaml"));
  task_spec nested = load_task_file(data_file("good/fp_nested.yaml"));
  // They differ in task name and goal names, which are cosmetic.
  REQUIRE(infix.name != prefix.name);
  CHECK(canonical_form(infix) == canonical_form(prefix));
  CHECK(canonical_form(infix) == canonical_form(nested));
  CHECK(fingerprint(infix) == fingerprint(prefix));
  CHECK(fingerprint(infix) == fingerprint(nested));
}

TEST_CASE("model/an expression and a file that says the same have one fingerprint", "[model][fingerprint]") {
  temp_dir dir;
  // Describing a behavior with exactly the defaults is the same spec as not describing it.
  auto path = dir.write("t.yaml",
                        "# a comment\n"
                        "task: other_name\n"
                        "description: ignored\n"
                        "tree: (THEN a, b)\n"
                        "behaviors:\n"
                        "  a: {duration: 1, description: ignored too}\n");
  CHECK(fingerprint(load_task_file(path)) == fingerprint(task_from_expression("a THEN b")));
  CHECK(fingerprint(task_from_expression("a then b", "x")) ==
        fingerprint(task_from_expression("a THEN b", "y")));
}

TEST_CASE("model/the fingerprint changes with the tree shape, a kind or the child order",
          "[model][fingerprint]") {
  const auto base = fingerprint(task_from_expression("a THEN b THEN c"));
  CHECK(fingerprint(task_from_expression("(a THEN b) THEN c")) != base);
  CHECK(fingerprint(task_from_expression("a THEN (b THEN c)")) != base);
  CHECK(fingerprint(task_from_expression("a AND b AND c")) != base);
  CHECK(fingerprint(task_from_expression("a OR b OR c")) != base);
  CHECK(fingerprint(task_from_expression("b THEN a THEN c")) != base);
  CHECK(fingerprint(task_from_expression("a THEN b THEN d")) != base);
  CHECK(fingerprint(task_from_expression("a THEN b THEN c THEN c")) != base);
  CHECK(fingerprint(task_from_expression("(a WHILE b) AND c")) !=
        fingerprint(task_from_expression("(a AND b) AND c")));

  // A second root is another task.
  task_spec two = task_from_expression("a THEN b THEN c");
  two.roots.push_back(parse_expression("d"));
  add_default_behaviors(two);
  CHECK(fingerprint(two) != base);
}

TEST_CASE("model/the fingerprint changes when any field of a behavior spec changes", "[model][fingerprint]") {
  const task_spec base = load_task_file(data_file("good/fp_infix.yaml"));
  const auto fp = fingerprint(base);
  const std::vector<std::pair<std::string, std::function<void(behavior_spec&)>>> edits{
      {"kind", [](behavior_spec& b) { b.kind = "condition"; }},
      {"duration", [](behavior_spec& b) { b.duration = 3.0000001; }},
      {"preconditions", [](behavior_spec& b) { b.preconditions.push_back("q"); }},
      {"precondition negated", [](behavior_spec& b) { b.preconditions = {"!p"}; }},
      {"effects", [](behavior_spec& b) { b.effects = {"r"}; }},
      {"capabilities", [](behavior_spec& b) { b.capabilities = {"leg"}; }},
      {"resources",
       [](behavior_spec& b) {
         b.resources = {"body", "arm"};
       }},
      {"collaboration", [](behavior_spec& b) { b.collab = collaboration::shared; }},
      {"min_agents", [](behavior_spec& b) { b.min_agents = 2; }},
      {"max_agents", [](behavior_spec& b) { b.max_agents = 2; }},
      {"suitability", [](behavior_spec& b) { b.suitability = 0.5; }},
      {"failure_rate", [](behavior_spec& b) { b.failure_rate = 0.1; }},
      {"max_retries", [](behavior_spec& b) { b.max_retries = 3; }},
      {"object", [](behavior_spec& b) { b.object = "cup"; }},
      {"condition", [](behavior_spec& b) { b.condition = "held"; }},
  };
  for (const auto& [field, edit] : edits) {
    INFO("field " << field);
    task_spec changed = base;
    edit(changed.behaviors.at("b"));
    CHECK(fingerprint(changed) != fp);
    // Also for a behavior the file did not describe.
    task_spec undescribed = base;
    REQUIRE_FALSE(undescribed.behaviors.at("c").described);
    edit(undescribed.behaviors.at("c"));
    CHECK(fingerprint(undescribed) != fp);
  }
}

TEST_CASE("model/the fingerprint ignores names and places but not goal collaboration",
          "[model][fingerprint]") {
  const task_spec base = load_task_file(data_file("good/fp_infix.yaml"));
  const auto fp = fingerprint(base);
  task_spec renamed = base;
  renamed.name = "another";
  renamed.file = "elsewhere.yaml";
  renamed.goals["0.1"].name = "renamed_goal";
  renamed.goals["0"].name = "new_name";
  renamed.behaviors.at("b").pos = {40, 2};
  renamed.warnings.push_back({severity::warning, "x", 1, 1, "w"});
  CHECK(fingerprint(renamed) == fp);

  task_spec exclusive = base;
  exclusive.goals["0.1"].collab = collaboration::exclusive;
  CHECK(fingerprint(exclusive) != fp);
  task_spec joint = base;
  joint.goals["0"].collab = collaboration::joint;
  CHECK(fingerprint(joint) != fp);
}

TEST_CASE("model/the fingerprint of a file changes when its goal is made exclusive", "[model][fingerprint]") {
  temp_dir dir;
  auto shared = dir.write("a.yaml", "task: t\ntree: {and: [x, y], name: g}\n");
  auto exclusive = dir.write("b.yaml", "task: t\ntree: {and: [x, y], name: g, collaboration: exclusive}\n");
  auto by_map =
      dir.write("c.yaml", "task: t\ntree: x AND y\ngoals: {\"0\": {name: h, collaboration: exclusive}}\n");
  CHECK(fingerprint(load_task_file(shared)) == fingerprint(task_from_expression("x AND y")));
  CHECK(fingerprint(load_task_file(exclusive)) != fingerprint(load_task_file(shared)));
  CHECK(fingerprint(load_task_file(exclusive)) == fingerprint(load_task_file(by_map)));
}

// ---------------------------------------------------------------------------------------------
// DOT

TEST_CASE("model/DOT draws goals as boxes labelled by kind and name, behaviors as ellipses", "[model][dot]") {
  temp_dir dir;
  task_tree t = task_tree::build(load_task_file(dir.write("d.yaml", drawing_task)));
  const std::string dot = to_dot(t);
  INFO(dot);
  CHECK_THAT(dot, Catch::StartsWith("digraph \"drawing\" {\n"));
  CHECK_THAT(dot, Catch::EndsWith("}\n"));

  size_t goals = 0, leaves = 0;
  for (const auto& n : t.nodes()) {
    const std::string line = dot_line(dot, n.id);
    INFO(line);
    if (n.is_leaf()) {
      ++leaves;
      CHECK_THAT(line, Catch::Contains("shape=ellipse"));
      CHECK_THAT(line, Catch::Contains("label=\"" + n.name + "\\n" + n.id));
    } else {
      ++goals;
      CHECK_THAT(line, Catch::Contains("shape=box"));
      std::string label = "label=\"" + std::string(to_string(n.kind));
      if (!n.name.empty()) label += "\\n" + n.name;
      CHECK_THAT(line, Catch::Contains(label + "\\n" + n.id + "\""));
    }
  }
  CHECK(goals == 4);
  CHECK(leaves == 5);
  CHECK(count(dot, "shape=box") == goals);
  CHECK(count(dot, "shape=ellipse") == leaves);
  CHECK_THAT(dot_line(dot, "0"), Catch::Contains("label=\"AND\\nserve\\n0\""));
  CHECK_THAT(dot_line(dot, "0.0"), Catch::Contains("label=\"THEN\\ndeliver\\n0.0\""));
}

TEST_CASE("model/DOT marks joint behaviors with a double border and their agent counts", "[model][dot]") {
  temp_dir dir;
  const std::string dot = to_dot(task_tree::build(load_task_file(dir.write("d.yaml", drawing_task))));
  const std::string carry = dot_line(dot, "0.0.1.0");
  CHECK_THAT(carry, Catch::Contains("peripheries=2"));
  CHECK_THAT(carry, Catch::Contains("joint 2..3"));
  CHECK(count(dot, "peripheries=2") == 1);  // only the joint one
  CHECK_THAT(dot_line(dot, "0.0.0"), !Catch::Contains("peripheries"));
  // Exclusive goals are bold, shared ones not; the maintained child of WHILE is dashed.
  CHECK_THAT(dot_line(dot, "0"), Catch::Contains("bold"));
  CHECK_THAT(dot_line(dot, "0.0"), !Catch::Contains("bold"));
  CHECK_THAT(dot_line(dot, "0.0.1.1"), Catch::Contains("maintain"));
  CHECK_THAT(dot, Catch::Contains("\"n0.0.1\" -> \"n0.0.1.1\" [style=dashed"));
  CHECK_THAT(dot, Catch::Contains("\"n0.0.1\" -> \"n0.0.1.0\";"));
}

TEST_CASE("model/DOT has one edge per parent-child pair and one statement per node", "[model][dot]") {
  task_tree t = task_tree::build(load_task_file(data_file("good/several_roots.yaml")));
  const std::string dot = to_dot(t);
  CHECK(count(dot, " -> ") == t.size() - t.roots().size());
  for (const auto& n : t.nodes()) {
    CHECK(count(dot, "\n  \"n" + n.id + "\" [") == 1);
    for (node_index c : n.children) CHECK(count(dot, "\"n" + n.id + "\" -> \"n" + t.at(c).id + "\"") == 1);
  }
  // Well formed: braces balance and every statement ends with ';'.
  CHECK(count(dot, "{") == count(dot, "}"));
  std::istringstream lines(dot);
  std::string line;
  std::getline(lines, line);
  CHECK_THAT(line, Catch::StartsWith("digraph "));
  while (std::getline(lines, line))
    if (line != "}") CHECK_THAT(line, Catch::EndsWith(";"));
}

TEST_CASE("model/DOT output is accepted by Graphviz", "[model][dot]") {
  if (!have_graphviz()) {
    WARN("Graphviz is not installed: /usr/bin/dot not found, not rendering");
    return;
  }
  temp_dir dir;
  CHECK(graphviz_accepts(to_dot(task_tree::build(load_task_file(dir.write("d.yaml", drawing_task))))));
  CHECK(graphviz_accepts(to_dot(task_tree::build(load_task_file(data_file("good/tea_task.yaml"))))));
  CHECK(graphviz_accepts(to_dot(task_tree::build(load_task_file(data_file("good/several_roots.yaml"))))));
  // Quotes in the task and goal names are escaped.
  auto odd = dir.write("odd.yaml",
                       "task: 'say \"hi\"'\n"
                       "tree: a THEN b\n"
                       "goals: {\"0\": 'the \"first\" goal'}\n");
  const std::string dot = to_dot(task_tree::build(load_task_file(odd)));
  CHECK_THAT(dot, Catch::StartsWith("digraph \"say \\\"hi\\\"\" {"));
  CHECK(graphviz_accepts(dot));
}

// ---------------------------------------------------------------------------------------------
// Bounds

TEST_CASE("model/bounds: THEN sums its children", "[model][bounds]") {
  auto s = spec_of("a THEN b THEN c", {{"a", 2}, {"b", 3}, {"c", 4}});
  auto m = measure(task_tree::build(s), 0);
  CHECK(m.critical_path == 9);
  CHECK(m.total_work == 9);
  CHECK(bound(s, 1) == 9);
  CHECK(bound(s, 3) == 9);  // more robots do not shorten a sequence
}

TEST_CASE("model/bounds: AND takes the longest child and splits the work", "[model][bounds]") {
  auto s = spec_of("a AND b AND c", {{"a", 2}, {"b", 3}, {"c", 4}});
  auto m = measure(task_tree::build(s), 0);
  CHECK(m.critical_path == 4);
  CHECK(m.total_work == 9);
  CHECK(bound(s, 1) == 9);
  CHECK(bound(s, 2) == Approx(4.5));
  CHECK(bound(s, 3) == 4);
  CHECK(bound(s, 10) == 4);
}

TEST_CASE("model/bounds: OR takes the cheapest child", "[model][bounds]") {
  auto s = spec_of("a OR b OR c", {{"a", 5}, {"b", 2}, {"c", 7}});
  auto m = measure(task_tree::build(s), 0);
  CHECK(m.critical_path == 2);
  CHECK(m.total_work == 2);
  CHECK(bound(s, 1) == 2);
  CHECK(bound(s, 4) == 2);
}

TEST_CASE("model/bounds: WHILE takes the longer of its two children", "[model][bounds]") {
  auto s = spec_of("x WHILE c", {{"x", 3}, {"c", 5}});
  auto m = measure(task_tree::build(s), 0);
  CHECK(m.critical_path == 5);
  CHECK(m.total_work == 8);
  CHECK(bound(s, 1) == 8);
  CHECK(bound(s, 2) == 5);
}

TEST_CASE("model/bounds: N robots need at least max(critical path, total work / N)", "[model][bounds]") {
  // a THEN ((b OR c) AND d): OR → c (2), AND → cp 3, work 5; THEN → cp 4, work 6.
  auto s = spec_of("a THEN ((b OR c) AND d)", {{"a", 1}, {"b", 4}, {"c", 2}, {"d", 3}});
  task_tree t = task_tree::build(s);
  CHECK(measure(t, t.find("0.1")).critical_path == 3);
  CHECK(measure(t, t.find("0.1")).total_work == 5);
  CHECK(measure(t, t.find("0.1.0")).critical_path == 2);
  CHECK(bound(s, 1) == 6);
  CHECK(bound(s, 2) == 4);
  CHECK(bound(s, 3) == 4);
  // Paper example 1 with unit durations: cp a + (d, e, WHILE) = 4; work 6 (one of b, c).
  auto paper = spec_of("a THEN ((b OR c) AND (d THEN e THEN (f WHILE g)))");
  CHECK(bound(paper, 1) == 6);
  CHECK(bound(paper, 2) == 4);
  CHECK(bound(paper, 100) == 4);
}

TEST_CASE("model/bounds: each measure of OR takes its own cheapest child", "[model][bounds]") {
  // Left: short but wide (cp 2, work 6); right: long but narrow (cp 4, work 4).
  auto s = spec_of("(a AND b AND c) OR (d THEN e)", {{"a", 2}, {"b", 2}, {"c", 2}, {"d", 2}, {"e", 2}});
  auto m = measure(task_tree::build(s), 0);
  CHECK(m.critical_path == 2);
  CHECK(m.total_work == 4);
  CHECK(bound(s, 1) == 4);
}

TEST_CASE("model/bounds: several roots run in parallel", "[model][bounds]") {
  task_spec s;
  s.name = "roots";
  s.roots.push_back(parse_expression("a THEN b"));
  s.roots.push_back(parse_expression("c"));
  add_default_behaviors(s);
  s.behaviors.at("a").duration = 2;
  s.behaviors.at("b").duration = 2;
  s.behaviors.at("c").duration = 3;
  CHECK(bound(s, 1) == 7);
  CHECK(bound(s, 2) == 4);
  CHECK(lower_bound(task_tree::build(load_task_file(data_file("good/several_roots.yaml"))), 1) == 5);
}

TEST_CASE("model/bounds: a joint behavior counts once per agent it needs", "[model][bounds]") {
  auto s = spec_of("a AND carry", {{"a", 4}, {"carry", 6}});
  make_joint(s, "carry", 3, 3);
  auto m = measure(task_tree::build(s), 0);
  CHECK(m.critical_path == 6);
  CHECK(m.total_work == 22);
  CHECK(bound(s, 3) == Approx(22.0 / 3));
  CHECK(bound(s, 10) == 6);
}

TEST_CASE("model/bounds: a joint behavior with more agents than robots is infeasible", "[model][bounds]") {
  auto s = spec_of("a AND carry", {{"a", 4}, {"carry", 6}});
  make_joint(s, "carry", 3, 3);
  CHECK(std::isinf(bound(s, 1)));
  CHECK(std::isinf(bound(s, 2)));
  CHECK(bound(s, 2) == infeasible);
  CHECK_FALSE(std::isinf(bound(s, 3)));
  // An OR that can avoid the joint behavior stays feasible.
  auto avoid = spec_of("carry OR a", {{"a", 4}, {"carry", 6}});
  make_joint(avoid, "carry", 3, 3);
  CHECK(bound(avoid, 1) == 4);
  // Inside a THEN it cannot be avoided.
  auto inside = spec_of("a THEN (b AND carry)");
  make_joint(inside, "carry", 5, 5);
  CHECK(std::isinf(bound(inside, 4)));
  CHECK_FALSE(std::isinf(bound(inside, 5)));
}

TEST_CASE("model/bounds: no robots is infeasible", "[model][bounds]") {
  auto s = spec_of("a THEN b");
  CHECK(std::isinf(bound(s, 0)));
  CHECK(bound(s, 1) == 2);
}

SCENARIO("robot order compares the numbers in ids as numbers", "[task][robots][order]") {
  // docs/semantics.md §1: one order for the team, in one process, across processes and in the oracle.
  using teamtree::task::robot_id_less;
  CHECK(robot_id_less("r2", "r10"));
  CHECK_FALSE(robot_id_less("r10", "r2"));
  CHECK(robot_id_less("r09", "r10"));
  CHECK_FALSE(robot_id_less("r02", "r2"));
  CHECK_FALSE(robot_id_less("r2", "r02"));
  CHECK(robot_id_less("a", "b"));
  CHECK(robot_id_less("r", "r1"));
  CHECK(robot_id_less("arm2", "arm2b"));
  CHECK_FALSE(robot_id_less("r1", "r1"));
}
