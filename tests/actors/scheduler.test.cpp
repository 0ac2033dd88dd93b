// The scheduler of a run (teamtree/actors/scheduler.hpp) on real threads: every job runs once,
// whatever the fan-out, the threads, the policy; the system shuts down with work queued.
#include "teamtree/actors/scheduler.hpp"

#include <atomic>
#include <caf/all.hpp>
#include <catch2/catch.hpp>
#include <chrono>

using namespace teamtree::actors;

namespace {

using hit_atom = caf::atom_constant<caf::atom("hit")>;

// (Spawned with an argument: CAF 0.17 dereferences a null tuple for a spawn without one, which
// UBSan reports.)

struct counter {
  std::atomic<long> hits{0};
  // Waits (deadline: `within`) until at least n hits have been counted.
  bool reaches(long n, std::chrono::seconds within) {
    auto deadline = std::chrono::steady_clock::now() + within;
    while (hits.load() < n && std::chrono::steady_clock::now() < deadline) std::this_thread::yield();
    return hits.load() >= n;
  }
};

// Counts each hit and sends one back to the actor the hit names (the sender, or itself).
caf::behavior counting_echo(caf::event_based_actor* self, counter* c) {
  return {[c, self](hit_atom, const caf::actor& to) {
    c->hits.fetch_add(1);
    self->send(to, hit_atom::value, to);
  }};
}

// One actor wakes `width` others `rounds` times over (as a claim wakes a node's copies on every
// robot); each counts its message and answers; the fan-out actor counts the answers.
long fan_out(scheduler_policy policy, std::size_t threads, int width, int rounds) {
  caf::actor_system_config cfg;
  configure_scheduler(cfg, policy, threads);
  cfg.set("logger.verbosity", caf::atom("quiet"));
  counter c;
  {
    caf::actor_system sys{cfg};
    std::vector<caf::actor> leaves;
    for (int i = 0; i < width; ++i) leaves.push_back(sys.spawn(counting_echo, &c));
    // The hub starts the next round once every leaf has answered the last.
    auto hub = sys.spawn(
        [width, rounds](caf::event_based_actor* self,
                        const std::vector<caf::actor>* leaves) -> caf::behavior {
          auto answers = std::make_shared<int>(0);
          auto round = std::make_shared<int>(1);
          return {[=](hit_atom, const caf::actor&) {
            if (++*answers < width || *round == rounds) return;
            *answers = 0;
            ++*round;
            for (const auto& l : *leaves) self->send(l, hit_atom::value, caf::actor_cast<caf::actor>(self));
          }};
        },
        &leaves);
    for (const auto& l : leaves) caf::anon_send(l, hit_atom::value, hub);
    c.reaches(static_cast<long>(width) * rounds, std::chrono::seconds(60));
    caf::anon_send_exit(hub, caf::exit_reason::kill);
    for (const auto& l : leaves) caf::anon_send_exit(l, caf::exit_reason::kill);
  }
  return c.hits.load();
}

}  // namespace

TEST_CASE("scheduler/every job of a wide fan-out runs once, with stealing", "[scheduler]") {
  CHECK(fan_out(scheduler_policy::stealing, 2, 20000, 5) == 100000);
}

TEST_CASE("scheduler/one worker steals from nobody and runs everything", "[scheduler]") {
  CHECK(fan_out(scheduler_policy::stealing, 1, 5000, 3) == 15000);
}

TEST_CASE("scheduler/four workers on a machine of fewer cores", "[scheduler]") {
  CHECK(fan_out(scheduler_policy::stealing, 4, 5000, 3) == 15000);
}

TEST_CASE("scheduler/sharing runs the same work", "[scheduler]") {
  CHECK(fan_out(scheduler_policy::sharing, 2, 5000, 3) == 15000);
}

TEST_CASE("scheduler/a system ends while jobs are still queued", "[scheduler]") {
  // Leaves wake each other without end; the system's end must not wait for them or lose one.
  caf::actor_system_config cfg;
  configure_scheduler(cfg, scheduler_policy::stealing, 2);
  cfg.set("logger.verbosity", caf::atom("quiet"));
  counter c;
  {
    caf::actor_system sys{cfg};
    std::vector<caf::actor> ring;
    for (int i = 0; i < 1000; ++i) ring.push_back(sys.spawn(counting_echo, &c));
    for (const auto& a : ring) caf::anon_send(a, hit_atom::value, a);
    REQUIRE(c.reaches(100000, std::chrono::seconds(60)));
    for (const auto& a : ring) caf::anon_send_exit(a, caf::exit_reason::kill);
  }  // ~actor_system: every worker stops, the jobs still queued are released
  CHECK(c.hits.load() >= 100000);
}
