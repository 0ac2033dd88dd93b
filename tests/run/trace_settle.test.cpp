// A virtual-clock trace keeps each goal's status where it settled in a step of the clock (one
// instant and round), not the order-dependent statuses on the way (sim/trace_settle.hpp).
#include "teamtree/sim/trace_settle.hpp"

#include <catch2/catch.hpp>

#include "teamtree/task/task_spec.hpp"
#include "teamtree/task/task_tree.hpp"

using teamtree::actors::trace_event;
using teamtree::sim::settle_goal_statuses;

namespace {

// "a THEN (b AND c)": node 0 the THEN, 1 = a, 2 the AND, 3 = b, 4 = c.
teamtree::task::task_tree tree() {
  return teamtree::task::task_tree::build(teamtree::task::task_from_expression("a THEN (b AND c)"));
}

trace_event ev(double t, std::uint64_t round, int robot, int node, const char* what,
               const char* detail = "") {
  return trace_event{t, round, robot, node, what, detail, 0};
}

std::vector<std::string> lines(const std::vector<trace_event>& tr) {
  std::vector<std::string> out;
  for (const auto& e : tr)
    out.push_back(std::to_string(e.t) + " r" + std::to_string(e.round) + " #" + std::to_string(e.robot) +
                  " n" + std::to_string(e.node) + " " + e.event);
  return out;
}

}  // namespace

TEST_CASE("a goal's statuses within one step settle to the last", "[trace][settle]") {
  auto t = tree();
  REQUIRE(t.at(0).kind == teamtree::task::node_kind::then_node);
  REQUIRE(t.at(2).kind == teamtree::task::node_kind::and_node);
  REQUIRE(t.at(3).is_leaf());
  // One order of two children's reports: INACTIVE, then DONE; the other: straight to DONE.
  std::vector<trace_event> one{ev(0, 1, 0, 2, "active"), ev(5, 3, 0, 2, "inactive"), ev(5, 3, 0, 2, "done")};
  std::vector<trace_event> other{ev(0, 1, 0, 2, "active"), ev(5, 3, 0, 2, "done")};
  settle_goal_statuses(one, t);
  settle_goal_statuses(other, t);
  CHECK(lines(one) == lines(other));
  CHECK(lines(one).size() == 2);
  CHECK(one.back().event == "done");
}

TEST_CASE("a flap that ends where it began leaves nothing", "[trace][settle]") {
  auto t = tree();
  std::vector<trace_event> tr{ev(0, 1, 0, 2, "active"), ev(2, 2, 0, 2, "inactive"), ev(2, 2, 0, 2, "active")};
  settle_goal_statuses(tr, t);
  CHECK(lines(tr) == std::vector<std::string>{lines({ev(0, 1, 0, 2, "active")})});
  std::vector<trace_event> first{ev(0, 1, 0, 0, "active"), ev(0, 1, 0, 0, "inactive")};
  settle_goal_statuses(first, t);
  CHECK(first.empty());  // INACTIVE before its first event
}

TEST_CASE("steps, robots, leaves and other events are kept as they are", "[trace][settle]") {
  auto t = tree();
  std::vector<trace_event> tr{
      ev(1, 1, 0, 2, "active"), ev(1, 1, 0, 3, "start"),       ev(1, 1, 1, 2, "active"),
      ev(2, 2, 0, 3, "end"),    ev(2, 2, 0, 3, "done"),        ev(2, 2, 0, 2, "inactive"),
      ev(2, 3, 0, 2, "active"), ev(3, 4, 0, 4, "failed", "x"), ev(3, 4, 0, -1, "inactive")};
  auto want = lines(tr);
  settle_goal_statuses(tr, t);
  CHECK(lines(tr) == want);
}
