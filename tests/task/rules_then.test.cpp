// THEN (docs/semantics.md §3): the first child not DONE runs, the next `lookahead` steps see the
// task coming (a·dʲ, not enabled), every other child gets 0.
//
//   children                 | c1            | c2               | c3
//   none DONE                | (a, enabled)  | (a·d, not en.)   | 0
//   c1 DONE                  | 0             | (a, enabled)     | (a·d, not en.)
//   c1, c2 DONE              | 0             | 0                | (a, enabled)
//   goal DONE/FAILED, or a=0 | 0             | 0                | 0

#include <catch2/catch.hpp>

#include "rules_views.hpp"

using namespace teamtree::task;
using namespace teamtree::rules_test;

namespace {

std::vector<activation> then_of(activation in, const std::vector<child_view>& c, const rule_params& p = {}) {
  return child_activations(node_kind::then_node, in, node_status::active, c, p);
}

}  // namespace

SCENARIO("then/the first step runs and the next one sees it coming", "[rules][then]") {
  GIVEN("a THEN of three steps, none DONE") {
    std::vector<child_view> c{inactive(), inactive(), inactive()};
    WHEN("the goal receives (1, enabled)") {
      auto out = then_of(full(), c);
      THEN("c1 is enabled at 1, c2 waits at d = 0.5, c3 gets nothing") {
        CHECK(out == std::vector<activation>{enabled(1.0), waiting(0.5), nothing()});
      }
    }
  }
}

SCENARIO("then/a DONE step passes the run to its successor", "[rules][then]") {
  GIVEN("a THEN of three steps whose first is DONE") {
    std::vector<child_view> c{done(), inactive(), inactive()};
    WHEN("the goal receives (1, enabled)") {
      auto out = then_of(full(), c);
      THEN("the DONE step gets 0, c2 is enabled, c3 waits at d") {
        CHECK(out == std::vector<activation>{nothing(), enabled(1.0), waiting(0.5)});
      }
    }
  }
}

SCENARIO("then/the last step has no lookahead beyond it", "[rules][then]") {
  GIVEN("a THEN whose first two steps are DONE") {
    std::vector<child_view> c{done(), done(), inactive()};
    WHEN("the goal receives (1, enabled)") {
      auto out = then_of(full(), c);
      THEN("only the last step is activated") {
        CHECK(out == std::vector<activation>{nothing(), nothing(), enabled(1.0)});
      }
    }
  }
}

SCENARIO("then/a later step never starts early, even when it is active here", "[rules][then]") {
  GIVEN("a THEN whose second step is active here while the first is not DONE") {
    std::vector<child_view> c{inactive(), active_here(), inactive()};
    WHEN("the goal receives (1, enabled)") {
      auto out = then_of(full(), c);
      THEN("the second step stays not enabled (it is suspended), the first runs") {
        CHECK(out[0] == enabled(1.0));
        CHECK(out[1] == waiting(0.5));
      }
    }
  }
}

SCENARIO("then/a step DONE at a peer counts as DONE here", "[rules][then]") {
  GIVEN("a THEN whose first step another robot completed (team view DONE, never active here)") {
    child_view by_peer = done();
    std::vector<child_view> c{by_peer, inactive()};
    WHEN("the goal receives (1, enabled)") {
      auto out = then_of(full(), c);
      THEN("the second step is enabled on this robot") {
        CHECK(out[1] == enabled(1.0));
      }
    }
  }
}

SCENARIO("then/a step active elsewhere does not move the run past it", "[rules][then]") {
  GIVEN("a THEN whose first step a peer is doing") {
    std::vector<child_view> c{active_elsewhere(), inactive()};
    WHEN("the goal receives (1, enabled)") {
      auto out = then_of(full(), c);
      THEN("the first step is still the enabled one, the second waits") {
        CHECK(out == std::vector<activation>{enabled(1.0), waiting(0.5)});
      }
    }
  }
}

TEST_CASE("then/levels scale with the input level", "[rules][then]") {
  auto out = then_of(enabled(0.8), {inactive(), inactive(), inactive()});
  CHECK(out == std::vector<activation>{enabled(0.8), waiting(0.4), nothing()});
}

TEST_CASE("then/a step that may not run yet enables nothing under it", "[rules][then]") {
  // §3: "Nothing under a THEN starts before its earlier siblings are DONE on some robot": a
  // THEN that is itself a later step of an outer THEN receives (a·d, not enabled) and must not
  // let its own first step run. Its first step sees the task coming; its later ones get nothing
  // until it is enabled (their levels would change at every step above, read by nobody).
  auto out = then_of(waiting(0.5), {inactive(), inactive()});
  CHECK(out == std::vector<activation>{waiting(0.5), nothing()});
  CHECK(then_of(waiting(0.5), {done(), inactive(), inactive()}) ==
        std::vector<activation>{nothing(), waiting(0.5), nothing()});
}

TEST_CASE("then/a step suspended while it works keeps its working child's level", "[rules][then]") {
  // A THEN that is a WHILE's x, when c is lost: the child working here must hear (a, not
  // enabled) to suspend, not 0 (an abort). A later child working here (it started before its
  // robot heard of a change) keeps it too.
  CHECK(then_of(waiting(0.5), {active_here(), inactive()}) ==
        std::vector<activation>{waiting(0.5), nothing()});
  auto late = then_of(waiting(0.5), {inactive(), active_here()});
  CHECK(late[0] == waiting(0.5));
  CHECK(late[1].level > 0);
  CHECK_FALSE(late[1].enabled);
}

TEST_CASE("then/lookahead 2 shows two later steps at a·d and a·d²", "[rules][then]") {
  rule_params p;
  p.lookahead = 2;
  auto out = then_of(full(), {inactive(), inactive(), inactive(), inactive()}, p);
  CHECK(out == std::vector<activation>{enabled(1.0), waiting(0.5), waiting(0.25), nothing()});
}

TEST_CASE("then/lookahead 0 shows no later step", "[rules][then]") {
  rule_params p;
  p.lookahead = 0;
  auto out = then_of(full(), {inactive(), inactive(), inactive()}, p);
  CHECK(out == std::vector<activation>{enabled(1.0), nothing(), nothing()});
}

TEST_CASE("then/the decay parameter sets the later step's level", "[rules][then]") {
  rule_params p;
  p.decay = 0.25;
  auto out = then_of(full(), {done(), inactive(), inactive()}, p);
  CHECK(out == std::vector<activation>{nothing(), enabled(1.0), waiting(0.25)});
}

TEST_CASE("then/with every step DONE no step is activated", "[rules][then]") {
  // No first child not DONE: nothing to run, whatever status the caller passes.
  auto out = then_of(full(), {done(), done()});
  CHECK(out == std::vector<activation>{nothing(), nothing()});
}

TEST_CASE("then/a DONE goal gives every child nothing", "[rules][then]") {
  auto out = child_activations(node_kind::then_node, full(), node_status::done, {done(), done()});
  CHECK(out == std::vector<activation>{nothing(), nothing()});
}

TEST_CASE("then/a FAILED goal gives every child nothing", "[rules][then]") {
  auto out = child_activations(node_kind::then_node, full(), node_status::failed, {failed(), inactive()});
  CHECK(out == std::vector<activation>{nothing(), nothing()});
}

TEST_CASE("then/level 0 in gives every child nothing", "[rules][then]") {
  auto out =
      child_activations(node_kind::then_node, nothing(), node_status::active, {active_here(), inactive()});
  CHECK(out == std::vector<activation>{nothing(), nothing()});
}

TEST_CASE("then/an INACTIVE goal still activates its first step", "[rules][then]") {
  // A goal is INACTIVE until some child is active here; it must pass its activation down for
  // anything to start.
  auto out = child_activations(node_kind::then_node, full(), node_status::inactive, {inactive(), inactive()});
  CHECK(out == std::vector<activation>{enabled(1.0), waiting(0.5)});
}

TEST_CASE("then/then_rule is what child_activations applies to a live THEN", "[rules][then]") {
  std::vector<child_view> c{done(), active_here(), inactive(), inactive()};
  CHECK(rules::then_rule(enabled(0.7), c, rule_params{}) == then_of(enabled(0.7), c));
}
