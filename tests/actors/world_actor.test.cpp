// The world actor (sim/src/world_actor.cpp), alone, on the deterministic scheduler: robots
// subscribe and write predicates; every change, and only a change, goes to every subscriber.

#include "teamtree/sim/world_actor.hpp"

#include <catch2/catch.hpp>

#include "actor_fixture.hpp"
#include "teamtree/actors/messages.hpp"

using namespace teamtree::testing::actors;
namespace ta = teamtree::actors;
namespace ts = teamtree::sim;
using ta::world_set_msg;
using ta::world_subscribe_msg;
using ta::world_update_msg;

namespace {

struct world_fixture : actor_fixture {
  explicit world_fixture(bool send_state = false)
      : world(keep(caf::actor_cast<caf::actor>(
            ts::spawn_world(sys(), &env, std::map<std::string, bool>{{"door_open", true}}, {},
                            std::vector<teamtree::task::world_event>{}, send_state, std::string("crew"))))) {
    run();
  }
  ~world_fixture() { stop(); }  // before env goes
  template <class T>
  void tell(const T& m) {
    caf::anon_send(world, m);
    run();
  }
  ta::run_env env{false, 1.0, ta::run_env::counting::off};
  caf::actor world;
};

bool is(const world_update_msg& m, const std::string& p, bool v) {
  return m.predicate == p && m.value == v;
}

}  // namespace

SCENARIO("world_actor/a change goes to every subscriber, once, and only a change", "[actors][world]") {
  GIVEN("a world where door_open holds, with two subscribers") {
    world_fixture w;
    auto [r1, box1] = w.probe();
    auto [r2, box2] = w.probe();
    w.tell(world_subscribe_msg{r1});
    w.tell(world_subscribe_msg{r2});
    THEN("in one process a subscriber is told nothing on subscribing") {
      CHECK(box1->got.empty());
    }
    WHEN("a robot sets cup_held") {
      w.tell(world_set_msg{"cup_held", true});
      THEN("both hear cup_held=true, and the trace records it") {
        REQUIRE(box1->count<world_update_msg>() == 1);
        CHECK(is(box1->of<world_update_msg>()[0], "cup_held", true));
        REQUIRE(box2->count<world_update_msg>() == 1);
        auto trace = w.env.log().sorted();
        REQUIRE(trace.size() == 1);
        CHECK(trace[0].detail == "cup_held=true");
      }
    }
    WHEN("a robot sets what already holds, or clears what was never set") {
      w.tell(world_set_msg{"door_open", true});
      w.tell(world_set_msg{"lights_on", false});
      THEN("nobody hears anything") {
        CHECK(box1->got.empty());
        CHECK(box2->got.empty());
      }
    }
    WHEN("r1 subscribes again (it reconnected) and door_open is cleared") {
      w.tell(world_subscribe_msg{r1});
      w.tell(world_set_msg{"door_open", false});
      THEN("r1 hears it once: its subscription was replaced, not doubled") {
        REQUIRE(box1->count<world_update_msg>() == 1);
        CHECK(is(box1->of<world_update_msg>()[0], "door_open", false));
      }
    }
  }
}

SCENARIO("world_actor/across processes a subscriber gets the whole world", "[actors][world]") {
  GIVEN("a world that sends its state on subscribing (the world process)") {
    world_fixture w(true);
    auto [r1, box1] = w.probe();
    WHEN("a robot subscribes") {
      w.tell(world_subscribe_msg{r1});
      THEN("it hears every predicate, then that that was all (a robot back from a freeze waits for it)") {
        REQUIRE(box1->count<world_update_msg>() == 1);
        CHECK(is(box1->of<world_update_msg>()[0], "door_open", true));
        REQUIRE(box1->got.size() == 2);
        CHECK(box1->got.back().match_elements<ta::world_synced_atom>());
      }
      AND_WHEN("it subscribes again") {
        box1->clear();
        w.tell(world_subscribe_msg{r1});
        THEN("it hears the whole world again") {
          CHECK(box1->count<world_update_msg>() == 1);
          CHECK(box1->count<ta::world_synced_atom>() == 1);
        }
      }
    }
  }
}

SCENARIO("done marks name a node and a robot, and nothing else parses as one", "[actors][world][done]") {
  // docs/semantics.md §8: across processes the world remembers the team's DONE as predicates.
  std::int32_t node = -1, robot = -1;
  CHECK(ta::done_mark(12, 3) == "teamtree.done/12/3");
  CHECK(ta::parse_done_mark(ta::done_mark(12, 3), node, robot));
  CHECK(node == 12);
  CHECK(robot == 3);
  for (const char* p :
       {"cup_held", "teamtree.done/", "teamtree.done/1", "teamtree.done/1/", "teamtree.done/a/1",
        "teamtree.done/1/2/3", "teamtree.done/-1/2", "teamtree.done/1/99999999999", "teamtree.done/1/2x"}) {
    INFO(p);
    CHECK_FALSE(ta::parse_done_mark(p, node, robot));
  }
}
