// Joint engagement (docs/semantics.md §5): engaged = this robot and every peer that claims the
// behavior.
//
//   engaged              | verdict for this robot
//   < min_agents         | short of agents (waiting: paused, no progress)
//   min … max_agents     | runs
//   > max_agents         | withdraws if at least max_agents of the others outrank it
//                        | (higher score, then lower robot index)

#include <algorithm>
#include <catch2/catch.hpp>
#include <numeric>
#include <vector>

#include "rules_views.hpp"
#include "teamtree/task/peers.hpp"

using namespace teamtree::task;

namespace {

peer_report engaged_peer(int robot, double score = 1, double level = 0.5) {
  return peer_report{robot, node_status::active, level, score, 0, false};
}

/// What robot `me` (of the ranks given) sees: the others' claims.
joint_verdict verdict_of(const std::vector<rank>& team, int me, int min_agents, int max_agents) {
  peer_state s;
  rank mine{};
  for (const auto& r : team) {
    if (r.robot == me)
      mine = r;
    else
      s.apply(engaged_peer(r.robot, r.score));
  }
  return joint_engagement(s, mine, min_agents, max_agents);
}

}  // namespace

SCENARIO("joint/a robot alone is short of agents", "[rules][joint]") {
  GIVEN("a joint behavior needing 2 agents that only this robot runs") {
    peer_state s;
    WHEN("it checks its engagement") {
      auto v = joint_engagement(s, rank{1, 0}, 2, 3);
      THEN("it waits: engaged 1, short of agents, no withdrawal") {
        CHECK(v.engaged == 1);
        CHECK(v.short_of_agents);
        CHECK_FALSE(v.withdraw);
      }
    }
  }
}

TEST_CASE("joint/min_agents engaged is enough", "[rules][joint]") {
  auto v = verdict_of({{1, 0}, {1, 1}}, 0, 2, 3);
  CHECK(v.engaged == 2);
  CHECK_FALSE(v.short_of_agents);
  CHECK_FALSE(v.withdraw);
}

TEST_CASE("joint/one short of min_agents is still short", "[rules][joint]") {
  auto v = verdict_of({{1, 0}, {1, 1}}, 1, 3, 3);
  CHECK(v.engaged == 2);
  CHECK(v.short_of_agents);
}

TEST_CASE("joint/max_agents engaged keeps everyone, the outranked too", "[rules][joint]") {
  std::vector<rank> team{{0.9, 0}, {0.5, 1}, {0.1, 2}};
  for (int me = 0; me < 3; ++me) {
    auto v = verdict_of(team, me, 2, 3);
    INFO("robot " << me);
    CHECK(v.engaged == 3);
    CHECK_FALSE(v.withdraw);
  }
}

SCENARIO("joint/one too many: only the lowest-ranked withdraws", "[rules][joint]") {
  GIVEN("three robots engaged in a joint behavior admitting 2, with scores 0.9, 0.5, 0.1") {
    std::vector<rank> team{{0.5, 0}, {0.1, 1}, {0.9, 2}};
    WHEN("each checks its engagement") {
      THEN("robot 1 (score 0.1) withdraws, robots 0 and 2 stay") {
        CHECK_FALSE(verdict_of(team, 0, 2, 2).withdraw);
        CHECK(verdict_of(team, 1, 2, 2).withdraw);
        CHECK_FALSE(verdict_of(team, 2, 2, 2).withdraw);
        CHECK(verdict_of(team, 1, 2, 2).engaged == 3);
      }
    }
  }
}

SCENARIO("joint/equal scores: the highest robot index withdraws", "[rules][joint]") {
  GIVEN("three robots with equal scores engaged in a joint behavior admitting 2") {
    std::vector<rank> team{{0.5, 0}, {0.5, 1}, {0.5, 2}};
    THEN("robot 2 withdraws, robots 0 and 1 stay") {
      CHECK_FALSE(verdict_of(team, 0, 2, 2).withdraw);
      CHECK_FALSE(verdict_of(team, 1, 2, 2).withdraw);
      CHECK(verdict_of(team, 2, 2, 2).withdraw);
    }
  }
}

TEST_CASE("joint/two too many: the two lowest-ranked withdraw", "[rules][joint]") {
  std::vector<rank> team{{0.2, 0}, {0.8, 1}, {0.6, 2}, {0.4, 3}, {0.8, 4}};
  // Order: 1 (0.8), 4 (0.8), 2 (0.6), 3 (0.4), 0 (0.2); max 3: robots 3 and 0 withdraw.
  std::vector<bool> withdraws;
  for (int me = 0; me < 5; ++me) withdraws.push_back(verdict_of(team, me, 2, 3).withdraw);
  CHECK(withdraws == std::vector<bool>{true, false, false, true, false});
}

TEST_CASE("joint/exactly max_agents stay engaged, whatever the ties", "[rules][joint]") {
  std::vector<rank> team{{0.5, 0}, {0.5, 1}, {0.7, 2}, {0.5, 3}};
  int stay = 0;
  for (int me = 0; me < 4; ++me) stay += verdict_of(team, me, 1, 2).withdraw ? 0 : 1;
  CHECK(stay == 2);
  CHECK_FALSE(verdict_of(team, 2, 1, 2).withdraw);
  CHECK_FALSE(verdict_of(team, 0, 1, 2).withdraw);
}

TEST_CASE("joint/a lost robot no longer counts as engaged", "[rules][joint]") {
  peer_state s;
  s.apply(engaged_peer(1));
  s.drop_robot(1);
  auto v = joint_engagement(s, rank{1, 0}, 2, 2);
  CHECK(v.engaged == 1);
  CHECK(v.short_of_agents);
}

TEST_CASE("joint/a peer that went INACTIVE no longer counts as engaged", "[rules][joint]") {
  peer_state s;
  s.apply(engaged_peer(1));
  s.apply(engaged_peer(2));
  s.apply(peer_report{1, node_status::inactive, 0, 0, 0, false});
  auto v = joint_engagement(s, rank{1, 0}, 3, 3);
  CHECK(v.engaged == 2);
  CHECK(v.short_of_agents);
}

TEST_CASE("joint/a re-reporting peer is engaged once", "[rules][joint]") {
  peer_state s;
  s.apply(engaged_peer(1, 0.5, 0.5));
  s.apply(engaged_peer(1, 0.5, 0.75));
  CHECK(joint_engagement(s, rank{1, 0}, 2, 2).engaged == 2);
}

TEST_CASE("joint/who withdraws does not depend on the order claims arrive in", "[rules][joint]") {
  // Five robots engaged, max 3; order 1 (0.8), 4 (0.8), 2 (0.6), 3 (0.4), 0 (0.2): 3 and 0 withdraw.
  std::vector<rank> team{{0.2, 0}, {0.8, 1}, {0.6, 2}, {0.4, 3}, {0.8, 4}};
  for (const auto& me : team) {
    std::vector<rank> others;
    for (const auto& r : team)
      if (r.robot != me.robot) others.push_back(r);
    std::vector<size_t> order(others.size());
    std::iota(order.begin(), order.end(), 0);
    do {
      peer_state s;
      for (size_t i : order) s.apply(engaged_peer(others[i].robot, others[i].score));
      INFO("robot " << me.robot);
      CHECK(joint_engagement(s, me, 2, 3).withdraw == (me.robot == 0 || me.robot == 3));
    } while (std::next_permutation(order.begin(), order.end()));
  }
}
