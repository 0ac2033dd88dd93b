// Measures known from the task alone (docs/semantics.md §1).
//
//   lower bound (N robots, fastest speed s) = max(critical path, work on each resource / N) / s
//     critical path: leaf duration; THEN sums, AND and WHILE the longest child, OR the shortest
//     work: along the cheapest choices; a joint behavior once per agent it needs; condition and
//           maintenance behaviors 0; infinite when a joint behavior every path needs wants more
//           robots than the team has
//   urgency of a leaf = its duration + for every THEN ancestor the critical paths of that THEN's
//     children after the one that holds the leaf
//
// Every lower bound below is compared with a makespan computed by hand for the same case.

#include <catch2/catch.hpp>
#include <cmath>
#include <map>
#include <string>

#include "rules_views.hpp"
#include "teamtree/task/bounds.hpp"
#include "teamtree/task/task_spec.hpp"
#include "teamtree/task/task_tree.hpp"

using namespace teamtree::task;

namespace {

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

void make_kind(task_spec& s, const std::string& name, const std::string& kind, const std::string& condition) {
  auto& b = s.behaviors.at(name);
  b.kind = kind;
  b.condition = condition;
}

double bound(const task_spec& s, int robots, double speed = 1) {
  return lower_bound(task_tree::build(s), robots, speed);
}

double urgency_of(const task_tree& t, const std::string& id) {
  node_index i = t.find(id);
  REQUIRE(i >= 0);
  return urgency(t, i);
}

}  // namespace

// --- lower_bound ---------------------------------------------------------------------------

TEST_CASE("bounds/one leaf: its duration, however many robots", "[rules][bounds]") {
  auto s = spec_of("a", {{"a", 3}});
  CHECK(bound(s, 1) == 3);
  CHECK(bound(s, 4) == 3);  // optimal: 3
}

TEST_CASE("bounds/an AND shared by fewer robots than children: work / N", "[rules][bounds]") {
  // Optimal makespan with 2 robots for three unit leaves: 2.
  auto s = spec_of("a AND b AND c");
  CHECK(bound(s, 2) == 1.5);
  CHECK(bound(s, 2) <= 2);
  CHECK(bound(s, 3) == 1);  // optimal: 1
}

TEST_CASE("bounds/a THEN is its critical path", "[rules][bounds]") {
  auto s = spec_of("a THEN b", {{"a", 2}, {"b", 3}});
  CHECK(bound(s, 1) == 5);
  CHECK(bound(s, 2) == 5);  // optimal: 5
}

TEST_CASE("bounds/a THEN of an AND: the larger of path and work / N", "[rules][bounds]") {
  // a=1, then b=2 and c=2 side by side: optimal with 2 robots 3, with 1 robot 5.
  auto s = spec_of("a THEN (b AND c)", {{"a", 1}, {"b", 2}, {"c", 2}});
  CHECK(bound(s, 2) == 3);
  CHECK(bound(s, 1) == 5);
}

TEST_CASE("bounds/two THEN chains side by side", "[rules][bounds]") {
  // Optimal: 1 robot 4, 2 robots 2.
  auto s = spec_of("(a THEN b) AND (c THEN d)");
  CHECK(bound(s, 1) == 4);
  CHECK(bound(s, 2) == 2);
}

TEST_CASE("bounds/the fastest robot's speed divides the bound", "[rules][bounds]") {
  // Two robots of speed 2 do two leaves of 2 side by side in 1.
  auto s = spec_of("a AND b", {{"a", 2}, {"b", 2}});
  CHECK(bound(s, 2, 2.0) == 1);
  CHECK(bound(s, 1, 2.0) == 2);  // optimal: 4 / 2
}

TEST_CASE("bounds/a maintenance behavior counts 0: it may find its condition holding", "[rules][bounds]") {
  // x WHILE hold with hold already true: optimal 2 (x alone).
  auto s = spec_of("x WHILE hold", {{"x", 2}, {"hold", 5}});
  make_kind(s, "hold", "maintain", "held");
  CHECK(bound(s, 1) == 2);
  CHECK(bound(s, 2) == 2);
}

TEST_CASE("bounds/a condition behavior counts 0: it may hold at once", "[rules][bounds]") {
  // ready THEN a with ready true at start: optimal 1.
  auto s = spec_of("ready THEN a", {{"ready", 4}, {"a", 1}});
  make_kind(s, "ready", "condition", "is_ready");
  CHECK(bound(s, 1) == 1);
}

TEST_CASE("bounds/a joint behavior's work counts once per agent it needs", "[rules][bounds]") {
  // j needs 2 agents for 2, b takes 2. 2 robots: j together, then b: optimal 4; work 6 / 2 = 3.
  // 3 robots: j on two, b on the third: optimal 2; work 6 / 3 = 2.
  auto s = spec_of("j AND b", {{"j", 2}, {"b", 2}});
  make_joint(s, "j", 2, 2);
  CHECK(bound(s, 2) == 3);
  CHECK(bound(s, 2) <= 4);
  CHECK(bound(s, 3) == 2);
}

TEST_CASE("bounds/a joint behavior's critical path is its duration", "[rules][bounds]") {
  auto s = spec_of("j", {{"j", 3}});
  make_joint(s, "j", 2, 3);
  CHECK(bound(s, 2) == 3);  // optimal: 3 (both robots at once); work 6 / 2 = 3
  CHECK(bound(s, 4) == 3);  // work 6 / 4 < path 3
}

TEST_CASE("bounds/a joint behavior that needs more robots than the team is infeasible", "[rules][bounds]") {
  auto s = spec_of("a THEN j");
  make_joint(s, "j", 3, 3);
  CHECK(bound(s, 2) == infeasible);
  CHECK(std::isinf(bound(s, 2)));
  CHECK(bound(s, 3) == 2);
}

TEST_CASE("bounds/an infeasible alternative of an OR does not make the task infeasible", "[rules][bounds]") {
  // Only b can be done by 2 robots: optimal 5. Not every path needs j.
  auto s = spec_of("j OR b", {{"j", 1}, {"b", 5}});
  make_joint(s, "j", 3, 3);
  double lb = bound(s, 2);
  CHECK_FALSE(std::isinf(lb));
  CHECK(lb <= 5);
}

TEST_CASE("bounds/an infeasible cheapest alternative still leaves a bound below the makespan",
          "[rules][bounds]") {
  // (j AND a) OR b, j needing 3 of 2 robots: only b can be done, optimal 5.
  auto s = spec_of("(j AND a) OR b", {{"j", 1}, {"a", 1}, {"b", 5}});
  make_joint(s, "j", 3, 3);
  double lb = bound(s, 2);
  CHECK_FALSE(std::isinf(lb));
  CHECK(lb <= 5);
}

TEST_CASE("bounds/an OR counts its cheapest alternative", "[rules][bounds]") {
  auto s = spec_of("a OR b", {{"a", 5}, {"b", 2}});
  CHECK(bound(s, 1) == 2);  // optimal: 2
}

TEST_CASE("bounds/an OR inside an AND counts its cheapest alternative's work", "[rules][bounds]") {
  // (a OR b) AND c with a=5, b=2, c=2, 2 robots: b and c side by side, optimal 2.
  auto s = spec_of("(a OR b) AND c", {{"a", 5}, {"b", 2}, {"c", 2}});
  CHECK(bound(s, 2) == 2);
  CHECK(bound(s, 1) == 4);  // optimal: 4
}

TEST_CASE("bounds/behaviors on different resources may overlap on one robot", "[rules][bounds]") {
  // One robot runs a (body) and b (arm) at once: optimal 2. On the same resource: 4.
  auto apart = spec_of("a AND b", {{"a", 2}, {"b", 2}});
  apart.behaviors.at("b").resources = {"arm"};
  CHECK(bound(apart, 1) == 2);
  auto together = spec_of("a AND b", {{"a", 2}, {"b", 2}});
  CHECK(bound(together, 1) == 4);
}

TEST_CASE("bounds/the busiest resource decides", "[rules][bounds]") {
  // a, b on the arm (2 each), c on the body (1): 1 robot, optimal 4 (arm serial, c beside).
  auto s = spec_of("a AND b AND c", {{"a", 2}, {"b", 2}, {"c", 1}});
  s.behaviors.at("a").resources = {"arm"};
  s.behaviors.at("b").resources = {"arm"};
  CHECK(bound(s, 1) == 4);
}

TEST_CASE("bounds/several roots: the bound stays below the makespan of doing them all", "[rules][bounds]") {
  // Roots a=2 and b=2 with one robot: optimal 4. The bound is at least each root's own.
  task_spec s = spec_of("a", {{"a", 2}});
  s.roots.push_back(task_from_expression("b").roots.front());
  add_default_behaviors(s);
  s.behaviors.at("b").duration = 2;
  double lb = bound(s, 1);
  CHECK(lb >= 2);
  CHECK(lb <= 4);
}

TEST_CASE("bounds/several roots: the longest root's critical path counts", "[rules][bounds]") {
  task_spec s = spec_of("a THEN b", {{"a", 3}, {"b", 3}});
  s.roots.push_back(task_from_expression("c").roots.front());
  add_default_behaviors(s);
  CHECK(bound(s, 4) == 6);  // optimal: 6 (c beside the chain)
}

// --- measure -------------------------------------------------------------------------------

TEST_CASE("bounds/measure: critical path and total work of each goal kind", "[rules][bounds]") {
  auto t =
      task_tree::build(spec_of("a THEN (b OR c) THEN (d AND e) THEN (f WHILE g)",
                               {{"a", 1}, {"b", 5}, {"c", 2}, {"d", 3}, {"e", 4}, {"f", 6}, {"g", 0.5}}));
  auto m = [&](const std::string& id) { return measure(t, t.find(id)); };
  CHECK(m("0.1").critical_path == 2);
  CHECK(m("0.1").total_work == 2);
  CHECK(m("0.2").critical_path == 4);
  CHECK(m("0.2").total_work == 7);
  CHECK(m("0.3").critical_path == 6);
  CHECK(m("0.3").total_work == 6.5);
  CHECK(m("0").critical_path == 1 + 2 + 4 + 6);
  CHECK(m("0").total_work == 1 + 2 + 7 + 6.5);
  CHECK(m("0").work_by_resource.at("body") == 16.5);
}

TEST_CASE("bounds/measure: work is kept per resource", "[rules][bounds]") {
  auto s = spec_of("a AND b AND c", {{"a", 2}, {"b", 3}, {"c", 1}});
  s.behaviors.at("b").resources = {"arm"};
  auto t = task_tree::build(s);
  auto w = measure(t, t.roots().front());
  CHECK(w.total_work == 6);
  CHECK(w.work_by_resource.at("body") == 3);
  CHECK(w.work_by_resource.at("arm") == 3);
}

// --- urgency -------------------------------------------------------------------------------

TEST_CASE("bounds/urgency is the chain of work that starts with the leaf", "[rules][bounds]") {
  auto t = task_tree::build(spec_of("a THEN (b AND c) THEN d", {{"a", 1}, {"b", 2}, {"c", 3}, {"d", 4}}));
  CHECK(urgency_of(t, "0.0") == 1 + 3 + 4);  // a, then the AND's longest child, then d
  CHECK(urgency_of(t, "0.1.0") == 2 + 4);
  CHECK(urgency_of(t, "0.1.1") == 3 + 4);
  CHECK(urgency_of(t, "0.2") == 4);
}

TEST_CASE("bounds/urgency adds the later steps of every THEN ancestor", "[rules][bounds]") {
  auto t = task_tree::build(spec_of("(a THEN b) THEN c", {{"a", 1}, {"b", 2}, {"c", 3}}));
  CHECK(urgency_of(t, "0.0.0") == 1 + 2 + 3);
  CHECK(urgency_of(t, "0.0.1") == 2 + 3);
  CHECK(urgency_of(t, "0.1") == 3);
}

TEST_CASE("bounds/urgency counts a later OR at its shortest alternative", "[rules][bounds]") {
  auto t = task_tree::build(spec_of("a THEN (b OR c)", {{"a", 1}, {"b", 5}, {"c", 2}}));
  CHECK(urgency_of(t, "0.0") == 3);
}

TEST_CASE("bounds/urgency passes through an AND to the THEN above it", "[rules][bounds]") {
  auto t = task_tree::build(spec_of("(a AND b) THEN c", {{"a", 1}, {"b", 2}, {"c", 3}}));
  CHECK(urgency_of(t, "0.0.0") == 1 + 3);
  CHECK(urgency_of(t, "0.0.1") == 2 + 3);
}

TEST_CASE("bounds/a leaf with no THEN above it: urgency is its duration", "[rules][bounds]") {
  auto t = task_tree::build(spec_of("a AND b", {{"a", 1.5}, {"b", 2}}));
  CHECK(urgency_of(t, "0.0") == 1.5);
}

TEST_CASE("bounds/urgency with measures computed once is the same", "[rules][bounds]") {
  auto t = task_tree::build(spec_of("a THEN (b AND c) THEN d", {{"a", 1}, {"b", 2}, {"c", 3}, {"d", 4}}));
  auto ms = measure_all(t);
  for (size_t i = 0; i < t.size(); ++i) {
    if (!t.at(static_cast<node_index>(i)).is_leaf()) continue;
    CHECK(urgency(t, static_cast<node_index>(i), ms) == urgency(t, static_cast<node_index>(i)));
  }
}
