// A shared goal between its steps (docs/semantics.md §2, "Between steps";
// task/between_steps.hpp): a child DONE through this robot's work holds the goal ACTIVE here
// until a start next to it supersedes that or the robot lets go; and which node the robot
// tells to let go once it has decided.
//
//   report of child i                        | its held flag            | its siblings' flags
//   becomes DONE, says held                  | held                     | kept
//   becomes DONE, does not say held          | not held                 | kept
//   DONE already, says held again            | kept only if still held  | kept
//   becomes active here                      | (not DONE: none)         | released

#include <catch2/catch.hpp>

#include "../test_support.hpp"
#include "rules_views.hpp"
#include "teamtree/task/between_steps.hpp"
#include "teamtree/task/loader.hpp"
#include "teamtree/task/task_spec.hpp"
#include "teamtree/task/task_tree.hpp"

using namespace teamtree::task;
using namespace teamtree::rules_test;

namespace {

child_view done_held() {
  child_view v = done();
  v.held_here = true;
  return v;
}

node_index at(const task_tree& t, const std::string& id) {
  node_index i = t.find(id);
  REQUIRE(i >= 0);
  return i;
}

}  // namespace

TEST_CASE("between steps: a child DONE through this robot's work keeps its THEN active here",
          "[rules][between]") {
  std::vector<child_view> c{active_here(), inactive()};
  note_child_report(c, 0, done_held());
  CHECK(c[0].held_here);
  CHECK(goal_status(node_kind::then_node, c) == node_status::active);
  SECTION("a DONE adopted from a teammate holds nothing") {
    std::vector<child_view> d{inactive(), inactive()};
    note_child_report(d, 0, done());
    CHECK_FALSE(d[0].held_here);
    CHECK(goal_status(node_kind::then_node, d) == node_status::inactive);
  }
  SECTION("the next step's start supersedes it: the goal stays active through that step") {
    note_child_report(c, 1, active_here());
    CHECK_FALSE(c[0].held_here);
    CHECK(goal_status(node_kind::then_node, c) == node_status::active);
    AND_THEN("when that step is refused, the goal is not held by the first") {
      note_child_report(c, 1, inactive());
      CHECK(goal_status(node_kind::then_node, c) == node_status::inactive);
    }
  }
  SECTION("a later report of the DONE child never holds it again once let go") {
    auto on = let_go(c);
    CHECK(on.empty());
    CHECK(goal_status(node_kind::then_node, c) == node_status::inactive);
    note_child_report(c, 0, done_held());
    CHECK_FALSE(c[0].held_here);
    CHECK(goal_status(node_kind::then_node, c) == node_status::inactive);
  }
  SECTION("a DONE child that lets go in a later report is released") {
    note_child_report(c, 0, done());
    CHECK_FALSE(c[0].held_here);
  }
}

TEST_CASE("between steps: an AND's boost and an OR's choice keep to the child being worked on",
          "[rules][between]") {
  // (x THEN y) AND z: x done here; its THEN is held ACTIVE, so the AND still boosts it.
  std::vector<child_view> then_children{active_here(), inactive()};
  note_child_report(then_children, 0, done_held());
  child_view then_view = inactive(1);
  then_view.status = goal_status(node_kind::then_node, then_children);
  then_view.active_here = then_view.status == node_status::active;
  REQUIRE(then_view.active_here);
  auto out = child_activations(node_kind::and_node, activation{1, true}, node_status::active,
                               {then_view, inactive(1)});
  CHECK(out[0].level > out[1].level);
  // The same THEN as an OR's alternative keeps the activation to itself.
  auto alt = child_activations(node_kind::or_node, activation{1, true}, node_status::active,
                               {then_view, inactive(1)});
  CHECK(alt[0].level == Approx(1));
  CHECK(alt[1].level == 0);
}

TEST_CASE("between steps: letting go releases the held children and names the goals to pass it to",
          "[rules][between]") {
  std::vector<child_view> c{done_held(), active_here(), done_held(), inactive()};
  auto on = let_go(c);
  CHECK_FALSE(c[0].held_here);
  CHECK_FALSE(c[2].held_here);
  REQUIRE(on.size() == 1);
  CHECK(on[0] == 1);
}

TEST_CASE("between steps: whom the robot tells to let go after it decided", "[rules][between]") {
  // 0 = THEN( 0.0 = THEN(a b), 0.1 = AND( 0.1.0 = THEN(c d), e ) )
  auto t = task_tree::build(task_from_expression("(a THEN b) THEN ((c THEN d) AND e)"));
  node_index a = at(t, "0.0.0"), b = at(t, "0.0.1"), c = at(t, "0.1.0.0"), d = at(t, "0.1.0.1"),
             e = at(t, "0.1.1");
  SECTION("the next step under the same parent: nobody (the start supersedes the hold)") {
    CHECK_FALSE(let_go_target(t, a, {b}).has_value());
    CHECK_FALSE(let_go_target(t, c, {d}).has_value());
  }
  SECTION("the next step in the next subtree: the finished subtree, below the shared goal") {
    auto g = let_go_target(t, b, {c});
    REQUIRE(g.has_value());
    CHECK(t.at(*g).id == "0.0");
  }
  SECTION("elsewhere under an AND: the THEN it leaves, below the AND") {
    auto g = let_go_target(t, c, {e});
    REQUIRE(g.has_value());
    CHECK(t.at(*g).id == "0.1.0");
  }
  SECTION("nothing started: the root") {
    auto g = let_go_target(t, c, {});
    REQUIRE(g.has_value());
    CHECK(*g == t.roots()[0]);
  }
  SECTION("the deepest shared goal of several working leaves decides") {
    auto g = let_go_target(t, c, {a, e});
    REQUIRE(g.has_value());
    CHECK(t.at(*g).id == "0.1.0");
    CHECK_FALSE(let_go_target(t, c, {a, d}).has_value());
  }
  SECTION("a leaf under another root shares nothing; a leaf that is a root holds nothing") {
    auto two = task_tree::build(load_task_file(teamtree::testing::data_file("good/several_roots.yaml")));
    REQUIRE(two.roots().size() == 2);
    auto g = let_go_target(two, at(two, "0.0"), {at(two, "1.0")});
    REQUIRE(g.has_value());
    CHECK(*g == two.roots()[0]);
    auto one = task_tree::build(task_from_expression("a"));
    CHECK_FALSE(let_go_target(one, 0, {}).has_value());
  }
}

TEST_CASE("between steps: a child let go of while the robot goes on next to it keeps its parent active",
          "[rules][between]") {
  // serve = make_tea AND make_sandwich: the robot leaves make_tea unfinished for a sandwich
  // step. make_tea's INACTIVE (the let-go, handed over) and make_sandwich's ACTIVE (the start)
  // reach serve by two paths, in either order; serve stays ACTIVE both ways.
  child_view handed_over = inactive();
  handed_over.held_here = true;
  SECTION("the let-go's INACTIVE first: held until the start's ACTIVE supersedes it") {
    std::vector<child_view> c{active_here(), inactive()};
    note_child_report(c, 0, handed_over);
    CHECK(c[0].held_here);
    CHECK(goal_status(node_kind::and_node, c) == node_status::active);
    note_child_report(c, 1, active_here());
    CHECK_FALSE(c[0].held_here);
    CHECK(goal_status(node_kind::and_node, c) == node_status::active);
    AND_THEN("when that start is refused, nothing holds the AND") {
      note_child_report(c, 1, inactive());
      CHECK(goal_status(node_kind::and_node, c) == node_status::inactive);
    }
  }
  SECTION("the start's ACTIVE first: the INACTIVE is not held (the sibling already is active)") {
    std::vector<child_view> c{active_here(), inactive()};
    note_child_report(c, 1, active_here());
    note_child_report(c, 0, handed_over);
    CHECK_FALSE(c[0].held_here);
    CHECK(goal_status(node_kind::and_node, c) == node_status::active);
    note_child_report(c, 1, inactive());
    CHECK(goal_status(node_kind::and_node, c) == node_status::inactive);
  }
  SECTION("a child that was not active here is not held by such a report") {
    std::vector<child_view> c{inactive(), inactive()};
    note_child_report(c, 0, handed_over);
    CHECK_FALSE(c[0].held_here);
    CHECK(goal_status(node_kind::and_node, c) == node_status::inactive);
  }
  SECTION("the robot letting go of the parent releases it") {
    std::vector<child_view> c{active_here(), inactive()};
    note_child_report(c, 0, handed_over);
    let_go(c);
    CHECK(goal_status(node_kind::and_node, c) == node_status::inactive);
  }
}
