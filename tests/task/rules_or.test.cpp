// OR (docs/semantics.md §3): one alternative completes.
//
//   children                              | what each child gets
//   some child with part of it DONE       | the first such child (a, enabled), every other 0
//   some child ACTIVE / here / elsewhere  | the first such child (a, enabled), every other 0
//   none                                  | every child not FAILED (a·(c_min+ε)/(c_i+ε), enabled),
//                                         | c_i its remaining work, c_min the least not FAILED
//   goal DONE/FAILED, or a = 0            | 0

#include <catch2/catch.hpp>

#include "rules_views.hpp"

using namespace teamtree::task;
using namespace teamtree::rules_test;

namespace {

constexpr double eps = 1e-9;

std::vector<activation> or_of(activation in, const std::vector<child_view>& c) {
  return child_activations(node_kind::or_node, in, node_status::active, c);
}

}  // namespace

SCENARIO("or/the cheapest alternative draws the most activation", "[rules][or]") {
  GIVEN("an OR of alternatives with remaining work 2, 4 and 8, none active") {
    std::vector<child_view> c{inactive(2), inactive(4), inactive(8)};
    WHEN("the goal receives (1, enabled)") {
      auto out = or_of(full(), c);
      THEN("each gets (c_min+ε)/(c_i+ε), all enabled") {
        REQUIRE(out.size() == 3);
        CHECK(out[0].level == Approx(1.0));
        CHECK(out[1].level == Approx((2 + eps) / (4 + eps)));
        CHECK(out[2].level == Approx((2 + eps) / (8 + eps)));
        CHECK(out[0].enabled);
        CHECK(out[1].enabled);
        CHECK(out[2].enabled);
      }
    }
  }
}

SCENARIO("or/the cheapest need not come first", "[rules][or]") {
  GIVEN("an OR whose last alternative is the cheapest") {
    std::vector<child_view> c{inactive(6), inactive(3)};
    WHEN("the goal receives (0.8, enabled)") {
      auto out = or_of(enabled(0.8), c);
      THEN("the last gets the full level, the first a share of it") {
        CHECK(out[0].level == Approx(0.8 * (3 + eps) / (6 + eps)));
        CHECK(out[1].level == Approx(0.8));
      }
    }
  }
}

TEST_CASE("or/equal alternatives draw equal activation", "[rules][or]") {
  auto out = or_of(full(), {inactive(5), inactive(5)});
  CHECK(out[0].level == Approx(1.0));
  CHECK(out[1].level == Approx(1.0));
  CHECK(out[0].enabled);
  CHECK(out[1].enabled);
}

TEST_CASE("or/an alternative with no work left does not divide by zero", "[rules][or]") {
  // ε keeps the ratio finite: the free alternative gets a, the other a tiny positive level.
  auto out = or_of(full(), {inactive(0), inactive(3)});
  CHECK(out[0].level == Approx(1.0));
  CHECK(out[1].level == Approx(eps / (3 + eps)));
  CHECK(out[1].level > 0);
  CHECK(out[1].enabled);
}

TEST_CASE("or/a FAILED alternative draws nothing and is not the cheapest", "[rules][or]") {
  // c_min is the least among children not FAILED, so a FAILED child with no work left does not
  // shrink the others.
  auto out = or_of(full(), {failed(0), inactive(2), inactive(4)});
  CHECK(out[0] == nothing());
  CHECK(out[1].level == Approx(1.0));
  CHECK(out[2].level == Approx((2 + eps) / (4 + eps)));
  CHECK(out[1].enabled);
  CHECK(out[2].enabled);
}

SCENARIO("or/an alternative active here takes the whole activation", "[rules][or]") {
  GIVEN("an OR whose second alternative runs here") {
    std::vector<child_view> c{inactive(1), active_here(5), inactive(1)};
    WHEN("the goal receives (1, enabled)") {
      auto out = or_of(full(), c);
      THEN("the second gets (1, enabled) although it is the dearest, the others 0") {
        CHECK(out == std::vector<activation>{nothing(), enabled(1.0), nothing()});
      }
    }
  }
}

SCENARIO("or/an alternative a peer holds takes the whole activation", "[rules][or]") {
  GIVEN("an OR whose third alternative a peer claims") {
    std::vector<child_view> c{inactive(1), inactive(1), active_elsewhere(1)};
    WHEN("the goal receives (1, enabled)") {
      auto out = or_of(full(), c);
      THEN("this robot does not open another alternative") {
        CHECK(out == std::vector<activation>{nothing(), nothing(), enabled(1.0)});
      }
    }
  }
}

TEST_CASE("or/a child whose status is ACTIVE counts as taken", "[rules][or]") {
  auto out = or_of(full(), {inactive(1), active_status_only(1)});
  CHECK(out == std::vector<activation>{nothing(), enabled(1.0)});
}

SCENARIO("or/of two taken alternatives the first in child order keeps it", "[rules][or]") {
  GIVEN("two robots took different alternatives before hearing of each other") {
    std::vector<child_view> c{inactive(1), active_elsewhere(1), active_here(1)};
    WHEN("this robot hears of the peer's earlier alternative") {
      auto out = or_of(full(), c);
      THEN("its own, later alternative loses its activation (its holder aborts)") {
        CHECK(out == std::vector<activation>{nothing(), enabled(1.0), nothing()});
      }
    }
  }
}

TEST_CASE("or/a taken alternative keeps it beside a FAILED one", "[rules][or]") {
  auto out = or_of(full(), {failed(), active_here(2)});
  CHECK(out == std::vector<activation>{nothing(), enabled(1.0)});
}

TEST_CASE("or/with every alternative FAILED none is activated", "[rules][or]") {
  // No child is not FAILED: no c_min, nothing to divide.
  auto out = or_of(full(), {failed(1), failed(2)});
  CHECK(out == std::vector<activation>{nothing(), nothing()});
}

TEST_CASE("or/an OR that may not run yet enables no alternative", "[rules][or]") {
  // §3 THEN: nothing under a later step starts early; an OR at such a step passes its level
  // down but enables nothing.
  auto out = or_of(waiting(0.5), {inactive(1), inactive(1)});
  REQUIRE(out.size() == 2);
  CHECK(out[0].level == Approx(0.5));
  CHECK(out[1].level == Approx(0.5));
  CHECK_FALSE(out[0].enabled);
  CHECK_FALSE(out[1].enabled);
}

TEST_CASE("or/a DONE or FAILED goal or level 0 gives every child nothing", "[rules][or]") {
  std::vector<child_view> c{inactive(1), active_here(1)};
  CHECK(child_activations(node_kind::or_node, full(), node_status::done, c) ==
        std::vector<activation>{nothing(), nothing()});
  CHECK(child_activations(node_kind::or_node, full(), node_status::failed, c) ==
        std::vector<activation>{nothing(), nothing()});
  CHECK(child_activations(node_kind::or_node, nothing(), node_status::active, c) ==
        std::vector<activation>{nothing(), nothing()});
}

TEST_CASE("or/or_rule is what child_activations applies to a live OR", "[rules][or]") {
  std::vector<child_view> c{inactive(3), inactive(1), failed(0)};
  auto direct = rules::or_rule(enabled(0.9), c, rule_params{});
  auto via = or_of(enabled(0.9), c);
  REQUIRE(direct.size() == via.size());
  for (size_t i = 0; i < via.size(); ++i) {
    CHECK(direct[i].level == Approx(via[i].level));
    CHECK(direct[i].enabled == via[i].enabled);
  }
}

SCENARIO("or/an alternative with part of it DONE keeps the OR, between its steps too", "[rules][or]") {
  GIVEN("alternative 2 of 3 has a DONE step and nobody on its next one yet") {
    WHEN("no other alternative is active") {
      auto out = or_of(full(), {inactive(2), progressed(1), inactive(2)});
      THEN("it alone is activated: nobody starts another alternative in the gap") {
        CHECK(out[0] == nothing());
        CHECK(out[1] == full());
        CHECK(out[2] == nothing());
      }
    }
    WHEN("the first alternative was started at the same moment (active elsewhere and here)") {
      THEN("the alternative with progress still keeps it") {
        CHECK(or_of(full(), {active_elsewhere(2), progressed(1), inactive(2)}) ==
              std::vector<activation>{nothing(), full(), nothing()});
        CHECK(or_of(full(), {active_here(2), progressed(1), inactive(2)}) ==
              std::vector<activation>{nothing(), full(), nothing()});
      }
    }
    WHEN("two alternatives have progress") {
      auto out = or_of(full(), {inactive(2), progressed(1), progressed(0.5)});
      THEN("the first in child order keeps it") {
        CHECK(out == std::vector<activation>{nothing(), full(), nothing()});
      }
    }
    WHEN("the alternative with progress FAILED") {
      auto f = progressed(1);
      f.status = node_status::failed;
      auto out = or_of(full(), {inactive(2), f, active_elsewhere(2)});
      THEN("its progress counts for nothing: the active one keeps it") {
        CHECK(out == std::vector<activation>{nothing(), nothing(), full()});
      }
    }
  }
}
