// The relay tree a team in one process passes each change along (relay_tree.hpp): every robot
// hears a change once, a robot passes it on to at most k, and no robot is more than
// ⌈log_k((k − 1)·R + 1)⌉ − 1 hops from the change's origin.
#include "teamtree/actors/relay_tree.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <queue>
#include <vector>

using teamtree::actors::for_each_relay_target;
using teamtree::actors::relay_fanout;
using teamtree::actors::relay_hops;

namespace {

// Floods a change from `origin` the way the actors do (each robot passes on what it hears) and
// returns how often each robot heard it and from how far.
struct flood {
  std::vector<int> heard, hops;
  int most_sent = 0;
};

flood spread(int origin, int team, int fanout) {
  flood f{std::vector<int>(static_cast<size_t>(team), 0), std::vector<int>(static_cast<size_t>(team), -1), 0};
  std::queue<int> q;
  q.push(origin);
  f.hops[static_cast<size_t>(origin)] = 0;
  while (!q.empty()) {
    int r = q.front();
    q.pop();
    int sent = 0;
    for_each_relay_target(
        origin, r, team,
        [&](int to) {
          ++sent;
          ++f.heard[static_cast<size_t>(to)];
          f.hops[static_cast<size_t>(to)] = f.hops[static_cast<size_t>(r)] + 1;
          q.push(to);
        },
        fanout);
    f.most_sent = std::max(f.most_sent, sent);
  }
  return f;
}

int depth_bound(int team, int k) {
  // The smallest d with 1 + k + … + k^d ≥ team.
  long reach = 1, level = 1;
  int d = 0;
  while (reach < team) {
    level *= k;
    reach += level;
    ++d;
  }
  return d;
}

}  // namespace

TEST_CASE("every robot hears a change once, and never its own", "[relay]") {
  for (int k : {1, 2, 3, relay_fanout, 16})
    for (int team : {1, 2, 3, 9, 10, 17, 64, 100, 333}) {
      for (int origin : {0, 1, team / 2, team - 1}) {
        if (origin >= team) continue;
        auto f = spread(origin, team, k);
        INFO("k " << k << ", team " << team << ", origin " << origin);
        CHECK(f.heard[static_cast<size_t>(origin)] == 0);
        for (int r = 0; r < team; ++r)
          if (r != origin) REQUIRE(f.heard[static_cast<size_t>(r)] == 1);
        CHECK(f.most_sent <= k);
        int deepest = 0;
        for (int r = 0; r < team; ++r) {
          CHECK(f.hops[static_cast<size_t>(r)] == relay_hops(origin, r, team, k));
          deepest = std::max(deepest, f.hops[static_cast<size_t>(r)]);
        }
        CHECK(deepest == depth_bound(team, k));
      }
    }
}

TEST_CASE("a team of up to k + 1 robots hears every change straight from its origin", "[relay]") {
  for (int team = 2; team <= relay_fanout + 1; ++team)
    for (int origin = 0; origin < team; ++origin) {
      std::vector<int> told;
      for_each_relay_target(origin, origin, team, [&](int r) { told.push_back(r); });
      CHECK(told.size() == static_cast<size_t>(team - 1));
      for (int r = 0; r < team; ++r)
        if (r != origin) {
          std::vector<int> theirs;
          for_each_relay_target(origin, r, team, [&](int x) { theirs.push_back(x); });
          CHECK(theirs.empty());
        }
    }
}

TEST_CASE("10,000 robots: 8 sends a robot a change, 5 hops at most", "[relay]") {
  auto f = spread(4321, 10000, relay_fanout);
  CHECK(f.most_sent == 8);
  CHECK(*std::max_element(f.hops.begin(), f.hops.end()) == 5);
  long total = 0;
  for (int h : f.heard) total += h;
  CHECK(total == 9999);
}

TEST_CASE("out-of-range robots are told nothing", "[relay]") {
  int calls = 0;
  auto count = [&](int) { ++calls; };
  for_each_relay_target(-1, 0, 10, count);
  for_each_relay_target(10, 0, 10, count);
  for_each_relay_target(0, 10, 10, count);
  for_each_relay_target(0, -3, 10, count);
  for_each_relay_target(0, 0, 1, count);
  CHECK(calls == 0);
}

TEST_CASE("the real clock's origin tells every teammate itself; the virtual clock's uses the tree",
          "[relay]") {
  using teamtree::actors::relay_fanout_for;
  for (int team : {2, 9, 10, 586, 10000}) {
    INFO("team " << team);
    CHECK(relay_fanout_for(true, team) == relay_fanout);
    auto f = spread(team / 3, team, relay_fanout_for(false, team));
    CHECK(f.most_sent == team - 1);
    CHECK(*std::max_element(f.hops.begin(), f.hops.end()) == 1);
    for (int r = 0; r < team; ++r)
      if (r != team / 3) CHECK(f.heard[static_cast<size_t>(r)] == 1);
  }
}
