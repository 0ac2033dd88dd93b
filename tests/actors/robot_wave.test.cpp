// The robot's wave counter (robot_wave.hpp): when a decision waits, exactly one party wakes it
// — the robot itself when nothing is in flight, or the handler that ends the wave — and a
// wait under steady traffic ends at the deadline.
#include "teamtree/actors/robot_wave.hpp"

#include <atomic>
#include <catch2/catch.hpp>
#include <chrono>
#include <thread>

using teamtree::actors::robot_wave;

TEST_CASE("a wave with nothing in flight lets the robot decide at once", "[actors][wave]") {
  robot_wave w;
  CHECK(w.wait());
  // Not waiting any more: a later message's end wakes nobody.
  w.sent();
  CHECK_FALSE(w.handled());
  CHECK(w.in_flight() == 0);
}

TEST_CASE("the handler that ends the wave wakes the waiting robot, once", "[actors][wave]") {
  robot_wave w;
  w.sent(3);
  CHECK_FALSE(w.wait());
  CHECK_FALSE(w.wait());  // already waiting: one wake for both
  CHECK_FALSE(w.handled());
  w.sent();  // the wave grows while the robot waits
  CHECK_FALSE(w.handled());
  CHECK_FALSE(w.handled());
  CHECK(w.handled());
  CHECK(w.in_flight() == 0);
  w.sent();
  CHECK_FALSE(w.handled());  // woken already
}

TEST_CASE("a wait that traffic keeps open ends at the first handler past the deadline", "[actors][wave]") {
  robot_wave w;
  w.sent(2);
  using clock = std::chrono::steady_clock;
  const auto deadline = teamtree::actors::settle_deadline;
  auto before = clock::now();
  REQUIRE_FALSE(w.wait());
  auto after = clock::now();
  // Within the deadline (the wait began no earlier than `before`), traffic does not end it.
  while (clock::now() < before + deadline / 2) {
    w.sent();
    CHECK_FALSE(w.handled());
  }
  // Past it (the wait began no later than `after`), the next handler wakes the robot though
  // one message is still in flight.
  while (clock::now() < after + deadline) {
  }
  w.sent();
  CHECK(w.handled());
  CHECK(w.in_flight() == 2);
  CHECK_FALSE(w.handled());
}

TEST_CASE("a wait racing the wave's last handler is woken exactly once", "[actors][wave]") {
  // Two threads meet at each round: one waits, the other ends the wave's only message.
  constexpr int rounds = 20000;
  robot_wave w;
  std::atomic<int> go{0}, done{0};
  std::atomic<int> handler_woke{0};
  std::thread handler([&] {
    for (int r = 1; r <= rounds; ++r) {
      while (go.load() < r) {
      }
      if (w.handled()) handler_woke.fetch_add(1);
      done.fetch_add(1);
    }
  });
  int lost = 0, twice = 0;
  for (int r = 1; r <= rounds; ++r) {
    w.sent();
    int before = handler_woke.load();
    go.store(r);
    bool robot_woke = w.wait();
    while (done.load() < r) {
    }
    bool by_handler = handler_woke.load() > before;
    lost += !robot_woke && !by_handler;
    twice += robot_woke && by_handler;
  }
  handler.join();
  CHECK(lost == 0);
  CHECK(twice == 0);
  CHECK(w.in_flight() == 0);
}
