// Behavior params and world values (docs/semantics.md §1 "Params", §6 "World values"): the call notation of
// the tree (goto(table)), `params:` in task files, binding, errors with file:line:col, fingerprints.

#include "teamtree/task/params.hpp"

#include <catch2/catch.hpp>
#include <string>

#include "teamtree/task/fingerprint.hpp"
#include "teamtree/task/loader.hpp"
#include "teamtree/task/parser.hpp"
#include "teamtree/task/printer.hpp"
#include "teamtree/task/task_tree.hpp"

using namespace teamtree::task;

namespace {

std::string load_error(const std::string& text) {
  try {
    if (text.find("scenario:") != std::string::npos)
      (void)load_scenario_text(text, "p.yaml");
    else
      (void)load_task_text(text, "p.yaml");
  } catch (const task_error& e) {
    return e.what();
  }
  FAIL("expected an error for:\n" << text);
  return {};
}

const char* goto_task = R"Y(task: fetch
tree: "goto(table) THEN pick(cup) THEN goto(to=sink, speed=0.5)"
behaviors:
  goto: {duration: 2, params: {to: null, speed: 1.0}}
  pick: {params: {what: null, grip: {force: 3, mode: soft}}}
)Y";

}  // namespace

TEST_CASE("params/a call reads positional and named values of every type") {
  call_error err;
  auto c = parse_call(R"(say("hello, world", 3, to=r2, loud=true, at=[1.5, -2], opts={"a": null}))", err);
  REQUIRE(c);
  CHECK(c->base == "say");
  REQUIRE(c->args.size() == 6);
  CHECK(c->args[0].key.empty());
  CHECK(c->args[0].val == "hello, world");
  CHECK(c->args[1].val == 3);
  CHECK(c->args[2].key == "to");
  CHECK(c->args[2].val == "r2");
  CHECK(c->args[3].val == true);
  CHECK(c->args[4].val == value::array({1.5, -2}));
  CHECK(c->args[5].val.is_object());
  CHECK(call_text(*c) == R"(say("hello, world", 3, to=r2, loud=true, at=[1.5,-2], opts={"a":null}))");
  // The canonical text reads back to the same call.
  auto again = parse_call(call_text(*c), err);
  REQUIRE(again);
  CHECK(call_text(*again) == call_text(*c));
  CHECK_FALSE(parse_call("plain_name", err));
  CHECK(parse_call("go()", err)->args.empty());
  CHECK(parse_call("go( kitchen/shelf-2 )", err)->args[0].val == "kitchen/shelf-2");
}

TEST_CASE("params/a bad call is an error at its place") {
  auto bad = [](const std::string& text, size_t offset, const std::string& what) {
    call_error err;
    CHECK_FALSE(parse_call(text, err));
    CHECK(err.offset == offset);
    CHECK_THAT(err.message, Catch::Contains(what));
  };
  bad("go(to=a, b)", 9, "positional argument after a named one");
  bad("go(to=a, to=b)", 9, "given twice");
  bad("go(\"open", 3, "unterminated string");
  bad("go([1, 2)", 3, "unterminated");
  bad("go(a b)", 5, "expected ',' or ')'");
  bad("go(,)", 3, "expected a value");
  bad("go(1x)", 3, "expected a number");
  bad("go(a))", 5, "unexpected text");
  // In an expression, file:line:col of the problem.
  try {
    (void)parse_expression("a THEN go(to=x, y)", text_origin{"t.yaml", 4, 10});
    FAIL("no error");
  } catch (const task_error& e) {
    CHECK_THAT(std::string(e.what()), Catch::Contains("t.yaml:4:26"));
    CHECK_THAT(std::string(e.what()), Catch::Contains("positional argument after a named one"));
  }
  try {
    (void)parse_expression("go(" + std::string(2000, 'a') + ")");
    FAIL("no error");
  } catch (const task_error& e) {
    CHECK_THAT(std::string(e.what()), Catch::Contains("(the limit)"));
  }
}

TEST_CASE("params/the same behavior with other params at two places of the tree") {
  task_spec t = load_task_text(goto_task, "p.yaml");
  const auto& table = t.behaviors.at("goto(table)");
  CHECK(table.base == "goto");
  CHECK(table.params["to"] == "table");
  CHECK(table.params["speed"] == 1.0);
  CHECK(table.duration == 2);  // the base's fields
  const auto& sink = t.behaviors.at("goto(to=sink, speed=0.5)");
  CHECK(sink.params["to"] == "sink");
  CHECK(sink.params["speed"] == 0.5);
  const auto& pick = t.behaviors.at("pick(cup)");
  CHECK(pick.params["grip"]["mode"] == "soft");
  // Ids and names of the tree: each leaf its own instance.
  task_tree tree = task_tree::build(t);
  CHECK(tree.at(tree.find("0.0")).behavior.params["to"] == "table");
  CHECK(tree.at(tree.find("0.2")).behavior.params["to"] == "sink");
  // No warning that goto is described but never used: its instances use it.
  for (const auto& w : t.warnings) CHECK_THAT(w.message, !Catch::Contains("never used"));
  // The printed tree reads back the same.
  CHECK(same_tree(parse_expression(to_infix(t.roots[0])), t.roots[0]));
  CHECK(same_tree(parse_expression(to_prefix(t.roots[0])), t.roots[0]));
}

TEST_CASE("params/YAML values keep their types; quoted scalars are strings") {
  task_spec t = load_task_text(R"Y(task: types
tree: a
behaviors:
  a:
    params: {n: 3, x: -1.5, yes: true, s: table, q: "42", l: [1, two], m: {k: null}}
)Y",
                               "p.yaml");
  const auto& p = t.behaviors.at("a").params;
  CHECK(p["n"].is_number_integer());
  CHECK(p["x"] == -1.5);
  CHECK(p["yes"] == true);
  CHECK(p["s"] == "table");
  CHECK(p["q"] == "42");
  CHECK(p["l"] == value::array({1, "two"}));
  CHECK(p["m"]["k"].is_null());
  CHECK(t.behaviors.at("a").param_order == std::vector<std::string>{"n", "x", "yes", "s", "q", "l", "m"});
}

TEST_CASE("params/errors: a missing required param, an unknown one, too many positional") {
  CHECK_THAT(load_error("task: t\ntree: \"goto THEN b\"\nbehaviors:\n  goto: {params: {to: null}}\n"),
             Catch::Contains("p.yaml:2:8: error: 'goto' does not give param 'to'"));
  CHECK_THAT(
      load_error(
          "task: t\ntree: \"b THEN goto(speeed=2)\"\nbehaviors:\n  goto: {params: {to: x, speed: 1}}\n"),
      Catch::Contains("p.yaml:2:15: error: goto(speeed=2): behavior 'goto' has no param 'speeed': did you "
                      "mean 'speed'?"));
  CHECK_THAT(load_error("task: t\ntree: \"goto(a, b)\"\nbehaviors:\n  goto: {params: {to: x}}\n"),
             Catch::Contains("declares 1 params, so the others must be named"));
  CHECK_THAT(load_error("task: t\ntree: \"goto(a)\"\n"), Catch::Contains("declares no params"));
  CHECK_THAT(load_error("task: t\ntree: a\nbehaviors:\n  a: {params: [1, 2]}\n"),
             Catch::Contains("p.yaml:4:15: error: expected a map for 'params' of behavior 'a'"));
  CHECK_THAT(load_error("task: t\ntree: a\nbehaviors:\n  a: {params: {\"bad key\": 1}}\n"),
             Catch::Contains("is not a parameter name"));
  CHECK_THAT(load_error("task: t\ntree: a\nbehaviors:\n  a: {kind: command}\n"),
             Catch::Contains("command behavior 'a' needs a 'command'"));
  CHECK_THAT(load_error("task: t\ntree: a\nbehaviors:\n  a: {command: prog}\n"),
             Catch::Contains("expected a list [program, argument, …]"));
  // Named arguments of a behavior that declares no params are free.
  task_spec free = load_task_text("task: t\ntree: \"say(text=hi)\"\n", "p.yaml");
  CHECK(free.behaviors.at("say(text=hi)").params["text"] == "hi");
}

TEST_CASE("params/params and commands are part of the fingerprint") {
  const std::string base = "task: t\ntree: \"go(a)\"\nbehaviors:\n  go: {params: {to: x}}\n";
  const std::string other = "task: t\ntree: \"go(b)\"\nbehaviors:\n  go: {params: {to: x}}\n";
  const std::string cmd = "task: t\ntree: \"go(a)\"\nbehaviors:\n  go: {params: {to: x}, command: [true]}\n";
  auto fp = [](const std::string& text) { return fingerprint(load_task_text(text, "p.yaml")); };
  CHECK(fp(base) == fp(base));
  CHECK(fp(base) != fp(other));
  CHECK(fp(base) != fp(cmd));
  // A task without params keeps the fingerprint it had (no new fields in its canonical form).
  CHECK(canonical_form(load_task_text("task: t\ntree: a\n", "p.yaml")).find("params") == std::string::npos);
}

TEST_CASE("params/world values and events that set them") {
  scenario_spec s = load_scenario_text(R"Y(scenario: values
task: {task: t, tree: a}
robots: [{id: r1}]
world:
  predicates: {door_open: true}
  values: {table: [2.0, 3.5], cups: 4, label: "kitchen table"}
events:
  - {at: 2, values: {cups: 3}}
  - {at: 3, set: {door_open: false}, values: {label: gone}}
)Y",
                                       "p.yaml");
  CHECK(s.values.at("table") == value::array({2.0, 3.5}));
  CHECK(s.values.at("cups") == 4);
  CHECK(s.values.at("label") == "kitchen table");
  REQUIRE(s.events.size() == 2);
  CHECK(s.events[0].values.at("cups") == 3);
  CHECK(s.events[0].set.empty());
  CHECK(s.events[1].values.at("label") == "gone");
  CHECK_THAT(load_error("scenario: v\ntask: {task: t, tree: a}\nrobots: [{id: r1}]\nevents: [{at: 1}]\n"),
             Catch::Contains("missing 'set' (predicates to change) or 'values' of event 1"));
  CHECK_THAT(load_error("scenario: v\ntask: {task: t, tree: a}\nrobots: [{id: r1}]\nworld: {values: [1]}\n"),
             Catch::Contains("expected a map for 'world.values'"));
}
