// Waiting for the run to settle (run_env::notify_when_settled): a waiter is told when nothing
// but timers and jobs is in flight, or, under steady traffic, once its own deadline has passed.
// A robot's decision waits 2 ms at most; the end of a run waits up to 2 s for its releases. The
// second must not end with the first (it did: one deadline for all waiters, and a run reported
// a maintenance behavior still held that its robot released a moment later).
#include <catch2/catch.hpp>
#include <chrono>

#include "teamtree/actors/run_env.hpp"

using teamtree::actors::run_env;
using teamtree::actors::settled_atom;
using namespace std::chrono_literals;

namespace {

// Whether `who` has been told (without waiting).
bool told(caf::scoped_actor& who) {
  bool got = false;
  who->receive([&](settled_atom) { got = true; }, caf::after(std::chrono::seconds(0)) >> [] {});
  return got;
}

// Steady traffic: one message always in flight, others handled, until `robot` is told or the
// deadline passes. Returns whether it was told.
bool traffic_until_told(run_env& env, caf::scoped_actor& robot, std::chrono::milliseconds deadline) {
  auto until = std::chrono::steady_clock::now() + deadline;
  while (std::chrono::steady_clock::now() < until) {
    env.begin_work();
    env.handled();
    if (told(robot)) return true;
  }
  return false;
}

}  // namespace

TEST_CASE("settle wait/a short wait ends under steady traffic, a long one goes on until quiet", "[settle]") {
  caf::actor_system_config cfg;
  caf::actor_system sys{cfg};
  run_env env(false, 1.0);
  env.begin_work();  // a consequence in flight
  caf::scoped_actor driver{sys}, robot{sys};
  env.notify_when_settled(caf::actor_cast<caf::actor>(driver), 2s);
  env.notify_when_settled(caf::actor_cast<caf::actor>(robot));  // a robot's decision: 2 ms
  REQUIRE(traffic_until_told(env, robot, 5s));
  // Well past the robot's deadline, still traffic: the driver waits on.
  for (int i = 0; i < 1000; ++i) {
    env.begin_work();
    env.handled();
  }
  CHECK_FALSE(told(driver));
  env.handled();  // the last consequence: quiet
  bool got = false;
  driver->receive([&](settled_atom) { got = true; }, caf::after(5s) >> [] {});
  CHECK(got);
}

TEST_CASE("settle wait/a waiter that joins later keeps its own deadline", "[settle]") {
  caf::actor_system_config cfg;
  caf::actor_system sys{cfg};
  run_env env(false, 1.0);
  env.begin_work();
  caf::scoped_actor first{sys}, later{sys};
  env.notify_when_settled(caf::actor_cast<caf::actor>(first));
  REQUIRE(traffic_until_told(env, first, 5s));
  // The first was told at its deadline; a second robot now waits its own 2 ms, not none.
  auto asked = std::chrono::steady_clock::now();
  env.notify_when_settled(caf::actor_cast<caf::actor>(later));
  REQUIRE(traffic_until_told(env, later, 5s));
  CHECK(std::chrono::steady_clock::now() - asked >= teamtree::actors::settle_deadline);
}

TEST_CASE("settle wait/a run already quiet tells at once", "[settle]") {
  caf::actor_system_config cfg;
  caf::actor_system sys{cfg};
  run_env env(false, 1.0);
  caf::scoped_actor driver{sys};
  env.notify_when_settled(caf::actor_cast<caf::actor>(driver), 2s);
  bool got = false;
  driver->receive([&](settled_atom) { got = true; }, caf::after(5s) >> [] {});
  CHECK(got);
}
