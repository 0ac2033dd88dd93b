// AND (docs/semantics.md §3): every child, in any order.
//
//   child                       | what it gets
//   DONE                        | 0
//   not DONE                    | (a, enabled)
//   active here                 | (a·(1+β), enabled): a robot keeps at what it started
//   goal DONE/FAILED, or a = 0  | 0

#include <catch2/catch.hpp>

#include "rules_views.hpp"

using namespace teamtree::task;
using namespace teamtree::rules_test;

namespace {

std::vector<activation> and_of(activation in, const std::vector<child_view>& c, const rule_params& p = {}) {
  return child_activations(node_kind::and_node, in, node_status::active, c, p);
}

}  // namespace

SCENARIO("and/every child not DONE may run at once", "[rules][and]") {
  GIVEN("an AND of three children, none started") {
    std::vector<child_view> c{inactive(), inactive(), inactive()};
    WHEN("the goal receives (1, enabled)") {
      auto out = and_of(full(), c);
      THEN("each gets (1, enabled)") {
        CHECK(out == std::vector<activation>{enabled(1.0), enabled(1.0), enabled(1.0)});
      }
    }
  }
}

SCENARIO("and/a DONE child gets nothing", "[rules][and]") {
  GIVEN("an AND whose middle child is DONE") {
    std::vector<child_view> c{inactive(), done(), inactive()};
    WHEN("the goal receives (1, enabled)") {
      auto out = and_of(full(), c);
      THEN("the DONE child gets 0, the others (1, enabled)") {
        CHECK(out == std::vector<activation>{enabled(1.0), nothing(), enabled(1.0)});
      }
    }
  }
}

SCENARIO("and/a child active here is boosted so the robot keeps at it", "[rules][and]") {
  GIVEN("an AND whose first child runs on this robot") {
    std::vector<child_view> c{active_here(), inactive()};
    WHEN("the goal receives (1, enabled)") {
      auto out = and_of(full(), c);
      THEN("it gets 1·(1+β) = 1.5, the other 1") {
        CHECK(out == std::vector<activation>{enabled(1.5), enabled(1.0)});
      }
    }
  }
}

TEST_CASE("and/a child a peer holds is not boosted here", "[rules][and]") {
  auto out = and_of(full(), {active_elsewhere(), inactive()});
  CHECK(out == std::vector<activation>{enabled(1.0), enabled(1.0)});
}

TEST_CASE("and/the boost parameter sets the active child's level", "[rules][and]") {
  rule_params p;
  p.boost = 0.25;
  auto out = and_of(full(), {inactive(), active_here()}, p);
  CHECK(out == std::vector<activation>{enabled(1.0), enabled(1.25)});
}

TEST_CASE("and/levels scale with the input level", "[rules][and]") {
  auto out = and_of(enabled(0.5), {active_here(), inactive(), done()});
  CHECK(out == std::vector<activation>{enabled(0.75), enabled(0.5), nothing()});
}

TEST_CASE("and/every child active here is boosted", "[rules][and]") {
  auto out = and_of(full(), {active_here(), active_here()});
  CHECK(out == std::vector<activation>{enabled(1.5), enabled(1.5)});
}

TEST_CASE("and/with every child DONE none is activated", "[rules][and]") {
  auto out = and_of(full(), {done(), done()});
  CHECK(out == std::vector<activation>{nothing(), nothing()});
}

TEST_CASE("and/an AND that may not run yet enables no child", "[rules][and]") {
  // §3 THEN: nothing under a later step starts early.
  auto out = and_of(waiting(0.5), {inactive(), inactive()});
  CHECK(out == std::vector<activation>{waiting(0.5), waiting(0.5)});
}

TEST_CASE("and/a DONE goal gives every child nothing", "[rules][and]") {
  auto out = child_activations(node_kind::and_node, full(), node_status::done, {done(), done()});
  CHECK(out == std::vector<activation>{nothing(), nothing()});
}

TEST_CASE("and/a FAILED goal gives every child nothing, its running child too", "[rules][and]") {
  auto out = child_activations(node_kind::and_node, full(), node_status::failed, {failed(), active_here()});
  CHECK(out == std::vector<activation>{nothing(), nothing()});
}

TEST_CASE("and/level 0 in gives every child nothing", "[rules][and]") {
  auto out =
      child_activations(node_kind::and_node, nothing(), node_status::active, {active_here(), inactive()});
  CHECK(out == std::vector<activation>{nothing(), nothing()});
}

TEST_CASE("and/and_rule is what child_activations applies to a live AND", "[rules][and]") {
  std::vector<child_view> c{active_here(), done(), inactive()};
  CHECK(rules::and_rule(enabled(0.6), c, rule_params{}) == and_of(enabled(0.6), c));
}
