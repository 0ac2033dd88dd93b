// A goal's status and remaining work from its children's team views (docs/semantics.md §1–§2).
//
//   kind       | FAILED when            | DONE when        | else
//   THEN, AND  | a child FAILED         | all children DONE| ACTIVE if a child is active here,
//   OR         | all children FAILED    | a child DONE     | else INACTIVE
//   WHILE(x,c) | a child FAILED         | x DONE           |
//   (first match wins, in the order of §2: THEN/AND/WHILE check FAILED first, OR checks DONE)
//
//   remaining work: THEN, AND, WHILE sum their children's; OR its cheapest child not FAILED.

#include <catch2/catch.hpp>
#include <map>
#include <string>

#include "rules_views.hpp"
#include "teamtree/task/task_spec.hpp"
#include "teamtree/task/task_tree.hpp"

using namespace teamtree::task;
using namespace teamtree::rules_test;

namespace {

task_tree tree_of(const std::string& text, const std::map<std::string, double>& durations = {}) {
  task_spec s = task_from_expression(text);
  for (const auto& [name, d] : durations) {
    REQUIRE(s.behaviors.count(name) == 1);
    s.behaviors[name].duration = d;
  }
  return task_tree::build(s);
}

double initial_of(const task_tree& t, const std::string& id) {
  node_index i = t.find(id);
  REQUIRE(i >= 0);
  auto r = initial_remaining(t);
  REQUIRE(r.size() == t.size());
  return r[static_cast<size_t>(i)];
}

}  // namespace

// --- goal_status: THEN and AND -------------------------------------------------------------

TEST_CASE("status/THEN and AND are DONE when every child is DONE", "[rules][status]") {
  CHECK(goal_status(node_kind::then_node, {done(), done(), done()}) == node_status::done);
  CHECK(goal_status(node_kind::and_node, {done(), done()}) == node_status::done);
}

TEST_CASE("status/THEN and AND fail with any FAILED child, even beside DONE ones", "[rules][status]") {
  CHECK(goal_status(node_kind::then_node, {done(), failed()}) == node_status::failed);
  CHECK(goal_status(node_kind::and_node, {failed(), done(), done()}) == node_status::failed);
  CHECK(goal_status(node_kind::and_node, {active_here(), failed()}) == node_status::failed);
}

TEST_CASE("status/THEN and AND are ACTIVE while a child is active here", "[rules][status]") {
  CHECK(goal_status(node_kind::then_node, {done(), active_here(), inactive()}) == node_status::active);
  CHECK(goal_status(node_kind::and_node, {inactive(), active_here()}) == node_status::active);
}

TEST_CASE("status/a child active only elsewhere leaves the goal INACTIVE here", "[rules][status]") {
  // Statuses are per copy: ACTIVE means worked on *here*.
  CHECK(goal_status(node_kind::then_node, {active_elsewhere(), inactive()}) == node_status::inactive);
  CHECK(goal_status(node_kind::and_node, {done(), active_elsewhere()}) == node_status::inactive);
  CHECK(goal_status(node_kind::or_node, {active_elsewhere(), inactive()}) == node_status::inactive);
  CHECK(goal_status(node_kind::while_node, {inactive(), held_elsewhere()}) == node_status::inactive);
}

TEST_CASE("status/a goal with some but not all children DONE and none active is INACTIVE",
          "[rules][status]") {
  CHECK(goal_status(node_kind::then_node, {done(), inactive()}) == node_status::inactive);
  CHECK(goal_status(node_kind::and_node, {inactive(), done()}) == node_status::inactive);
}

// --- goal_status: OR -----------------------------------------------------------------------

TEST_CASE("status/OR is DONE when one alternative is DONE", "[rules][status]") {
  CHECK(goal_status(node_kind::or_node, {inactive(), done(), inactive()}) == node_status::done);
}

TEST_CASE("status/OR's DONE wins over a FAILED alternative", "[rules][status]") {
  // First match wins: for OR, DONE is checked before FAILED.
  CHECK(goal_status(node_kind::or_node, {failed(), done()}) == node_status::done);
}

TEST_CASE("status/OR fails only when every alternative has FAILED", "[rules][status]") {
  CHECK(goal_status(node_kind::or_node, {failed(), failed()}) == node_status::failed);
  CHECK(goal_status(node_kind::or_node, {failed(), inactive()}) == node_status::inactive);
  CHECK(goal_status(node_kind::or_node, {failed(), active_here()}) == node_status::active);
}

// --- goal_status: WHILE --------------------------------------------------------------------

TEST_CASE("status/WHILE is DONE when x is DONE, whatever c is doing", "[rules][status]") {
  CHECK(goal_status(node_kind::while_node, {done(), held_here()}) == node_status::done);
  CHECK(goal_status(node_kind::while_node, {done(), inactive()}) == node_status::done);
}

TEST_CASE("status/WHILE is not DONE when only c is DONE", "[rules][status]") {
  CHECK(goal_status(node_kind::while_node, {inactive(), done()}) == node_status::inactive);
  CHECK(goal_status(node_kind::while_node, {active_here(), done()}) == node_status::active);
}

TEST_CASE("status/WHILE fails when either child fails, before x's DONE counts", "[rules][status]") {
  CHECK(goal_status(node_kind::while_node, {failed(), held_here()}) == node_status::failed);
  CHECK(goal_status(node_kind::while_node, {active_here(), failed()}) == node_status::failed);
  CHECK(goal_status(node_kind::while_node, {done(), failed()}) == node_status::failed);
}

TEST_CASE("status/WHILE is ACTIVE while its maintainer runs here", "[rules][status]") {
  CHECK(goal_status(node_kind::while_node, {inactive(), held_here()}) == node_status::active);
}

TEST_CASE("status/no child started means INACTIVE for every kind", "[rules][status]") {
  for (auto k : {node_kind::then_node, node_kind::or_node, node_kind::and_node, node_kind::while_node})
    CHECK(goal_status(k, {inactive(), inactive()}) == node_status::inactive);
}

// --- remaining_work ------------------------------------------------------------------------

TEST_CASE("status/THEN, AND and WHILE sum their children's remaining work", "[rules][status]") {
  CHECK(remaining_work(node_kind::then_node, {inactive(2), inactive(3), inactive(4)}) == 9);
  CHECK(remaining_work(node_kind::and_node, {inactive(2), active_here(5)}) == 7);
  CHECK(remaining_work(node_kind::while_node, {inactive(1.5), held_here(2)}) == 3.5);
}

TEST_CASE("status/DONE children add nothing to the remaining work", "[rules][status]") {
  CHECK(remaining_work(node_kind::then_node, {done(), inactive(3)}) == 3);
  CHECK(remaining_work(node_kind::and_node, {done(), done()}) == 0);
}

TEST_CASE("status/OR's remaining work is its cheapest alternative's", "[rules][status]") {
  CHECK(remaining_work(node_kind::or_node, {inactive(5), inactive(2), inactive(7)}) == 2);
}

TEST_CASE("status/OR's remaining work skips FAILED alternatives", "[rules][status]") {
  CHECK(remaining_work(node_kind::or_node, {failed(1), inactive(4), inactive(6)}) == 4);
}

// --- initial_remaining ---------------------------------------------------------------------

TEST_CASE("status/before anything is done a leaf's remaining work is its duration", "[rules][status]") {
  auto t = tree_of("a THEN b", {{"a", 2.5}, {"b", 4}});
  CHECK(initial_of(t, "0.0") == 2.5);
  CHECK(initial_of(t, "0.1") == 4);
}

TEST_CASE("status/initial remaining work: THEN, AND, WHILE sum, OR takes the cheapest", "[rules][status]") {
  auto t = tree_of("a THEN (b OR c) THEN (d AND e) THEN (f WHILE g)",
                   {{"a", 1}, {"b", 5}, {"c", 2}, {"d", 3}, {"e", 4}, {"f", 6}, {"g", 0.5}});
  CHECK(initial_of(t, "0.1") == 2);    // OR: min(5, 2)
  CHECK(initial_of(t, "0.2") == 7);    // AND: 3 + 4
  CHECK(initial_of(t, "0.3") == 6.5);  // WHILE: 6 + 0.5
  CHECK(initial_of(t, "0") == 16.5);   // THEN: 1 + 2 + 7 + 6.5
}

TEST_CASE("status/initial remaining work of nested goals follows the cheapest choices", "[rules][status]") {
  auto t = tree_of("(a THEN b) OR (c AND d)", {{"a", 1}, {"b", 1}, {"c", 3}, {"d", 3}});
  CHECK(initial_of(t, "0.0") == 2);
  CHECK(initial_of(t, "0.1") == 6);
  CHECK(initial_of(t, "0") == 2);
}

TEST_CASE("status/a joint leaf's initial remaining work is its duration, not per agent", "[rules][status]") {
  // §2: a leaf's remaining is "0 when DONE, else its duration": the same measure it will report.
  task_spec s = task_from_expression("j AND b");
  s.behaviors.at("j").duration = 3;
  s.behaviors.at("j").collab = collaboration::joint;
  s.behaviors.at("j").min_agents = 2;
  s.behaviors.at("j").max_agents = 2;
  auto t = task_tree::build(s);
  CHECK(initial_of(t, "0.0") == 3);
  CHECK(initial_of(t, "0") == 4);
}

TEST_CASE("status/initial remaining work with several roots is kept per root", "[rules][status]") {
  task_spec s = task_from_expression("a THEN b");
  s.roots.push_back(task_from_expression("c OR d").roots.front());
  add_default_behaviors(s);
  s.behaviors.at("c").duration = 4;
  s.behaviors.at("d").duration = 3;
  auto t = task_tree::build(s);
  CHECK(initial_of(t, "0") == 2);
  CHECK(initial_of(t, "1") == 3);
}

TEST_CASE("status/a maintenance or condition leaf's initial remaining work is its duration",
          "[rules][status]") {
  // §2's table: a leaf's remaining is its duration until DONE; only the lower bound (§1) counts
  // condition and maintenance behaviors 0.
  task_spec s = task_from_expression("x WHILE hold");
  s.behaviors.at("x").duration = 2;
  s.behaviors.at("hold").kind = "maintain";
  s.behaviors.at("hold").condition = "held";
  s.behaviors.at("hold").duration = 3;
  auto t = task_tree::build(s);
  CHECK(initial_of(t, "0.1") == 3);
  CHECK(initial_of(t, "0") == 5);
}
