// The conflict verdict (docs/semantics.md §5, §2): of two robots holding the same node, the
// higher score keeps it, equal scores go to the lower robot index; both sides reach it from the
// two claims alone, whatever order they arrived in.
//
//   rule                    | this robot ...
//   exclusive_loser         | aborts when a peer's claim outranks its own (returns that claim)
//   may_contest             | may start a claimed leaf while it outranks every claim and the
//                           | oldest claim is younger than the window (window 0: never)
//   exclusive_goal_yields   | holding no claim: yields to any claim; holding one: to a lower index

#include <algorithm>
#include <catch2/catch.hpp>
#include <numeric>
#include <vector>

#include "rules_views.hpp"
#include "teamtree/task/peers.hpp"

using namespace teamtree::task;

namespace {

peer_report claim_of(int robot, double score, double since = 0) {
  return peer_report{robot, node_status::active, 0, score, since, false};
}

peer_state claims_from(const std::vector<peer_report>& reports) {
  peer_state s;
  for (const auto& r : reports) s.apply(r);
  return s;
}

claims_summary one_claim(int robot, double score, double since) {
  return claims_from({claim_of(robot, score, since)}).summary();
}

}  // namespace

// --- outranks ------------------------------------------------------------------------------

TEST_CASE("verdict/the higher score outranks", "[rules][verdict]") {
  CHECK(outranks(rank{0.9, 3}, rank{0.5, 0}));
  CHECK_FALSE(outranks(rank{0.5, 0}, rank{0.9, 3}));
}

TEST_CASE("verdict/equal scores go to the lower robot index", "[rules][verdict]") {
  CHECK(outranks(rank{0.5, 1}, rank{0.5, 2}));
  CHECK_FALSE(outranks(rank{0.5, 2}, rank{0.5, 1}));
}

TEST_CASE("verdict/nobody outranks itself", "[rules][verdict]") {
  CHECK_FALSE(outranks(rank{0.5, 1}, rank{0.5, 1}));
}

TEST_CASE("verdict/outranks is a strict total order on distinct robots", "[rules][verdict]") {
  // Scores with ties, robots all distinct.
  std::vector<rank> r{{0.5, 0}, {0.9, 1}, {0.5, 2}, {0.0, 3}, {0.9, 4}, {0.25, 5}, {0.5, 6}};
  for (const auto& a : r) {
    CHECK_FALSE(outranks(a, a));
    for (const auto& b : r) {
      if (a.robot == b.robot) continue;
      // Total and asymmetric: exactly one of the two wins.
      CHECK(outranks(a, b) != outranks(b, a));
      for (const auto& c : r)
        if (outranks(a, b) && outranks(b, c)) CHECK(outranks(a, c));  // transitive
    }
  }
}

// --- exclusive_loser -----------------------------------------------------------------------

TEST_CASE("verdict/an exclusive runner with no rival keeps its behavior", "[rules][verdict]") {
  CHECK(exclusive_loser(peer_state{}, rank{0.5, 1}) == nullptr);
}

TEST_CASE("verdict/an exclusive runner keeps its behavior against a weaker claim", "[rules][verdict]") {
  auto s = claims_from({claim_of(0, 0.4)});
  CHECK(exclusive_loser(s, rank{0.5, 1}) == nullptr);
}

TEST_CASE("verdict/an exclusive runner loses to a stronger claim, which it is told", "[rules][verdict]") {
  auto s = claims_from({claim_of(3, 0.9)});
  const claim* w = exclusive_loser(s, rank{0.5, 1});
  REQUIRE(w != nullptr);
  CHECK(w->robot == 3);
}

TEST_CASE("verdict/an exclusive runner loses an equal-score tie to a lower index", "[rules][verdict]") {
  auto s = claims_from({claim_of(0, 0.5)});
  REQUIRE(exclusive_loser(s, rank{0.5, 1}) != nullptr);
  CHECK(exclusive_loser(s, rank{0.5, 1})->robot == 0);
  auto t = claims_from({claim_of(2, 0.5)});
  CHECK(exclusive_loser(t, rank{0.5, 1}) == nullptr);
}

TEST_CASE("verdict/an exclusive runner outranked by several is told the strongest", "[rules][verdict]") {
  auto s = claims_from({claim_of(4, 0.7), claim_of(2, 0.9), claim_of(0, 0.1)});
  const claim* w = exclusive_loser(s, rank{0.5, 1});
  REQUIRE(w != nullptr);
  CHECK(w->robot == 2);
}

SCENARIO("verdict/both sides of a conflict agree on one winner", "[rules][verdict]") {
  GIVEN("robots 1 (score 0.6) and 2 (score 0.8) both running the same exclusive behavior") {
    rank r1{0.6, 1}, r2{0.8, 2};
    WHEN("each hears the other's claim") {
      auto at1 = claims_from({claim_of(2, 0.8)});
      auto at2 = claims_from({claim_of(1, 0.6)});
      THEN("robot 1 aborts and robot 2 keeps it") {
        CHECK(exclusive_loser(at1, r1) != nullptr);
        CHECK(exclusive_loser(at2, r2) == nullptr);
      }
    }
  }
}

SCENARIO("verdict/the winner does not depend on the order claims arrive in", "[rules][verdict]") {
  GIVEN("four robots claiming the same exclusive behavior, two with equal best scores") {
    const std::vector<peer_report> all{claim_of(0, 0.5, 1.0), claim_of(1, 0.8, 2.0), claim_of(2, 0.8, 0.5),
                                       claim_of(3, 0.3, 3.0)};
    WHEN("every robot hears the others' claims in every possible order") {
      THEN("exactly robot 1 keeps it, in every order, on every robot") {
        for (const auto& me : all) {
          std::vector<peer_report> others;
          for (const auto& r : all)
            if (r.robot != me.robot) others.push_back(r);
          std::vector<size_t> order(others.size());
          std::iota(order.begin(), order.end(), 0);
          do {
            peer_state s;
            for (size_t i : order) s.apply(others[i]);
            INFO("robot " << me.robot);
            bool keeps = exclusive_loser(s, rank{me.score, me.robot}) == nullptr;
            CHECK(keeps == (me.robot == 1));
          } while (std::next_permutation(order.begin(), order.end()));
        }
      }
    }
  }
}

TEST_CASE("verdict/the same claims in any order give the same strongest, oldest and contest",
          "[rules][verdict]") {
  std::vector<peer_report> reports{claim_of(2, 0.5, 0.010), claim_of(4, 0.9, 0.030), claim_of(1, 0.9, 0.020),
                                   claim_of(3, 0.2, 0.015)};
  std::vector<size_t> order(reports.size());
  std::iota(order.begin(), order.end(), 0);
  do {
    peer_state s;
    for (size_t i : order) s.apply(reports[i]);
    auto sum = s.summary();
    REQUIRE(sum.any);
    CHECK(sum.strongest.robot == 1);
    CHECK(sum.strongest.score == 0.9);
    CHECK(sum.oldest_since == 0.010);
    REQUIRE(s.strongest() != nullptr);
    CHECK(s.strongest()->robot == 1);
    CHECK(may_contest(sum, rank{1.0, 5}, 0.040, 0.050));
    CHECK_FALSE(may_contest(sum, rank{0.9, 5}, 0.040, 0.050));
  } while (std::next_permutation(order.begin(), order.end()));
}

// --- may_contest ---------------------------------------------------------------------------

SCENARIO("verdict/a better-placed robot may contest a young claim", "[rules][verdict]") {
  GIVEN("robot 1 claimed the job 10 ms ago with score 0.5, the window is 50 ms") {
    auto sum = one_claim(1, 0.5, 1.000);
    WHEN("robot 2 with score 0.8 decides") {
      THEN("it may still start the job") {
        CHECK(may_contest(sum, rank{0.8, 2}, 1.010, 0.050));
      }
    }
    WHEN("robot 2 with score 0.4 decides") {
      THEN("it may not") {
        CHECK_FALSE(may_contest(sum, rank{0.4, 2}, 1.010, 0.050));
      }
    }
  }
}

TEST_CASE("verdict/an equal score contests only from a lower robot index", "[rules][verdict]") {
  auto sum = one_claim(2, 0.5, 0.0);
  CHECK(may_contest(sum, rank{0.5, 1}, 0.001, 0.050));
  CHECK_FALSE(may_contest(sum, rank{0.5, 3}, 0.001, 0.050));
}

TEST_CASE("verdict/a claim older than the window is firm", "[rules][verdict]") {
  auto sum = one_claim(1, 0.5, 1.0);
  CHECK_FALSE(may_contest(sum, rank{0.9, 0}, 1.060, 0.050));
}

TEST_CASE("verdict/a claim exactly as old as the window is no longer younger than it",
          "[rules][verdict][bug]") {
  auto sum = one_claim(1, 0.5, 0.0);
  CHECK_FALSE(may_contest(sum, rank{0.9, 0}, 0.5, 0.5));
  CHECK(may_contest(sum, rank{0.9, 0}, 0.25, 0.5));
}

TEST_CASE("verdict/with window 0 claims are firm at once", "[rules][verdict]") {
  // The virtual clock: robots act one at a time, the better placed first (§7).
  auto sum = one_claim(1, 0.1, 2.0);
  CHECK_FALSE(may_contest(sum, rank{0.9, 0}, 2.0, 0.0));
}

TEST_CASE("verdict/the oldest claim decides the window", "[rules][verdict]") {
  // A young claim does not reopen a job another robot has held past the window.
  auto sum = claims_from({claim_of(1, 0.2, 0.0), claim_of(2, 0.3, 0.045)}).summary();
  CHECK_FALSE(may_contest(sum, rank{0.9, 0}, 0.060, 0.050));
}

TEST_CASE("verdict/a contester must outrank every claim, not only the oldest", "[rules][verdict]") {
  auto sum = claims_from({claim_of(1, 0.2, 0.000), claim_of(2, 0.8, 0.010)}).summary();
  CHECK_FALSE(may_contest(sum, rank{0.5, 0}, 0.020, 0.050));
  CHECK(may_contest(sum, rank{0.85, 3}, 0.020, 0.050));
}

// --- exclusive goals -----------------------------------------------------------------------

TEST_CASE("verdict/an exclusive goal with no peer claim does not yield", "[rules][verdict]") {
  CHECK_FALSE(exclusive_goal_yields(peer_state{}, false, 1));
  CHECK_FALSE(exclusive_goal_yields(peer_state{}, true, 1));
}

TEST_CASE("verdict/an exclusive goal holding no claim yields to any claim", "[rules][verdict]") {
  CHECK(exclusive_goal_yields(claims_from({claim_of(3, 0)}), false, 1));
  CHECK(exclusive_goal_yields(claims_from({claim_of(0, 0)}), false, 1));
}

TEST_CASE("verdict/an exclusive goal holding a claim yields only to a lower robot index",
          "[rules][verdict]") {
  CHECK(exclusive_goal_yields(claims_from({claim_of(0, 0)}), true, 1));
  CHECK_FALSE(exclusive_goal_yields(claims_from({claim_of(3, 0)}), true, 1));
  CHECK(exclusive_goal_yields(claims_from({claim_of(3, 0), claim_of(0, 0)}), true, 1));
}

TEST_CASE("verdict/exclusive goals rank by robot index alone, not score", "[rules][verdict]") {
  // Goals have no suitability: a higher score in a goal's claim does not matter.
  CHECK_FALSE(exclusive_goal_yields(claims_from({claim_of(3, 5.0)}), true, 1));
}

TEST_CASE("verdict/two robots holding one exclusive goal agree who yields", "[rules][verdict]") {
  auto at1 = claims_from({claim_of(2, 0)});
  auto at2 = claims_from({claim_of(1, 0)});
  CHECK_FALSE(exclusive_goal_yields(at1, true, 1));
  CHECK(exclusive_goal_yields(at2, true, 2));
}
