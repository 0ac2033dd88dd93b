// WHILE(x, c) (docs/semantics.md §3): do x while maintaining c. Children: [x, c].
//
//   children                          | x                | c
//   x DONE                            | 0                | 0 (c is released)
//   c held (achieved or DONE, team)   | (a, enabled)     | (a, enabled)
//   c not held                        | (a·d, not en.)   | (a, enabled)
//   goal DONE/FAILED, or a = 0        | 0                | 0

#include <catch2/catch.hpp>

#include "rules_views.hpp"

using namespace teamtree::task;
using namespace teamtree::rules_test;

namespace {

std::vector<activation> while_of(activation in, const child_view& x, const child_view& c,
                                 const rule_params& p = {}) {
  return child_activations(node_kind::while_node, in, node_status::active, {x, c}, p);
}

}  // namespace

SCENARIO("while/x waits until its condition is held", "[rules][while]") {
  GIVEN("a WHILE whose condition nobody holds yet") {
    WHEN("the goal receives (1, enabled)") {
      auto out = while_of(full(), inactive(), inactive());
      THEN("c is enabled at 1 and x sees it coming at d = 0.5, not enabled") {
        CHECK(out == std::vector<activation>{waiting(0.5), enabled(1.0)});
      }
    }
  }
}

SCENARIO("while/x runs once c is achieved here", "[rules][while]") {
  GIVEN("a WHILE whose condition this robot maintains and holds") {
    WHEN("the goal receives (1, enabled)") {
      auto out = while_of(full(), inactive(), held_here());
      THEN("both x and c are enabled at 1") {
        CHECK(out == std::vector<activation>{enabled(1.0), enabled(1.0)});
      }
    }
  }
}

SCENARIO("while/c achieved at a peer enables x here", "[rules][while]") {
  GIVEN("a WHILE whose condition another robot maintains and holds") {
    WHEN("this robot's copy of the goal receives (1, enabled)") {
      auto out = while_of(full(), inactive(), held_elsewhere());
      THEN("x is enabled on this robot: achieved is team knowledge") {
        CHECK(out[0] == enabled(1.0));
        CHECK(out[1] == enabled(1.0));
      }
    }
  }
}

TEST_CASE("while/c DONE in the team view holds it", "[rules][while]") {
  auto out = while_of(full(), inactive(), done());
  CHECK(out[0] == enabled(1.0));
}

SCENARIO("while/x running here is suspended when c is lost", "[rules][while]") {
  GIVEN("x runs here and c's condition was lost (its maintainer restores it)") {
    WHEN("the goal receives (1, enabled)") {
      auto out = while_of(full(), active_here(), maintaining_not_held());
      THEN("x is not enabled (suspended) at a·d, c stays enabled") {
        CHECK(out == std::vector<activation>{waiting(0.5), enabled(1.0)});
      }
    }
  }
}

SCENARIO("while/x DONE releases c", "[rules][while]") {
  GIVEN("a WHILE whose x is DONE while c is held here") {
    WHEN("the goal receives (1, enabled)") {
      auto out = while_of(full(), done(), held_here());
      THEN("both get 0: the maintenance behavior is released") {
        CHECK(out == std::vector<activation>{nothing(), nothing()});
      }
    }
  }
}

TEST_CASE("while/a peer merely running c does not hold it", "[rules][while]") {
  // Held means achieved or DONE; a maintainer still making the condition true does not count.
  auto out = while_of(full(), inactive(), active_elsewhere());
  CHECK(out == std::vector<activation>{waiting(0.5), enabled(1.0)});
}

TEST_CASE("while/the decay parameter sets x's waiting level", "[rules][while]") {
  rule_params p;
  p.decay = 0.25;
  auto out = while_of(full(), inactive(), inactive(), p);
  CHECK(out == std::vector<activation>{waiting(0.25), enabled(1.0)});
}

TEST_CASE("while/levels scale with the input level", "[rules][while]") {
  CHECK(while_of(enabled(0.5), inactive(), inactive()) ==
        std::vector<activation>{waiting(0.25), enabled(0.5)});
  CHECK(while_of(enabled(0.5), inactive(), held_here()) ==
        std::vector<activation>{enabled(0.5), enabled(0.5)});
}

TEST_CASE("while/a WHILE that may not run yet enables neither child", "[rules][while]") {
  // §3 THEN: nothing under a later step starts early, the maintainer of c included.
  auto out = while_of(waiting(0.5), inactive(), held_elsewhere());
  REQUIRE(out.size() == 2);
  CHECK_FALSE(out[0].enabled);
  CHECK_FALSE(out[1].enabled);
}

TEST_CASE("while/a WHILE that may not run yet shows its level to c only, x at work keeps it",
          "[rules][while]") {
  // x would not be enabled before c holds, so it sees nothing of a later step's level; x
  // working here (an outer WHILE lost its condition) keeps a level, to suspend.
  auto idle = while_of(waiting(0.5), inactive(), inactive());
  CHECK(idle[0] == nothing());
  CHECK(idle[1] == waiting(0.5));
  auto working = while_of(waiting(0.5), active_here(), maintaining_not_held());
  CHECK(working[0].level > 0);
  CHECK_FALSE(working[0].enabled);
}

TEST_CASE("while/a DONE or FAILED goal or level 0 gives both children nothing", "[rules][while]") {
  std::vector<child_view> c{active_here(), held_here()};
  CHECK(child_activations(node_kind::while_node, full(), node_status::done, c) ==
        std::vector<activation>{nothing(), nothing()});
  CHECK(child_activations(node_kind::while_node, full(), node_status::failed, c) ==
        std::vector<activation>{nothing(), nothing()});
  CHECK(child_activations(node_kind::while_node, nothing(), node_status::active, c) ==
        std::vector<activation>{nothing(), nothing()});
}

TEST_CASE("while/while_rule is what child_activations applies to a live WHILE", "[rules][while]") {
  std::vector<child_view> c{active_here(), held_elsewhere()};
  CHECK(rules::while_rule(enabled(0.7), c, rule_params{}) ==
        child_activations(node_kind::while_node, enabled(0.7), node_status::active, c));
}
