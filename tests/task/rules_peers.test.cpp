// What one node copy keeps of its peers' reports, and what it tells them (docs/semantics.md §4).
//
//   report / event        | peer_state
//   DONE, FAILED          | adopted for good
//   ACTIVE (a claim)      | the robot's claim (level, score, since, achieved), replacing its older one
//   INACTIVE              | the robot's claim dropped
//   robot lost or left    | its claim dropped, DONE/FAILED kept; its late claims ignored until revive
//
//   peer_news: DONE and FAILED once, ACTIVE on entry and on a change of level or achieved,
//   INACTIVE once on leaving ACTIVE, nothing while inactive.

#include <catch2/catch.hpp>
#include <climits>

#include "rules_views.hpp"
#include "teamtree/task/peers.hpp"

using namespace teamtree::task;
using namespace teamtree::rules_test;

namespace {

peer_report claim_of(int robot, double score = 1, double since = 0, double level = 0, bool achieved = false) {
  return peer_report{robot, node_status::active, level, score, since, achieved};
}
peer_report done_by(int robot) {
  return peer_report{robot, node_status::done, 0, 0, 0, false};
}
peer_report failed_at(int robot) {
  return peer_report{robot, node_status::failed, 0, 0, 0, false};
}
peer_report inactive_at(int robot) {
  return peer_report{robot, node_status::inactive, 0, 0, 0, false};
}

const claim* claim_by(const peer_state& s, int robot) {
  for (const auto& c : s.claims())
    if (c.robot == robot) return &c;
  return nullptr;
}

}  // namespace

// --- DONE and FAILED ----------------------------------------------------------------------

SCENARIO("peers/DONE is adopted for good", "[rules][peers]") {
  GIVEN("a copy that hears DONE from a peer") {
    peer_state s;
    CHECK(s.apply(done_by(2)));
    REQUIRE(s.done());
    WHEN("the same or another peer later reports INACTIVE, ACTIVE or FAILED") {
      s.apply(inactive_at(2));
      s.apply(claim_of(3));
      s.apply(failed_at(3));
      s.drop_robot(2);
      THEN("the node stays DONE") {
        CHECK(s.done());
      }
    }
  }
}

TEST_CASE("peers/a second DONE changes nothing", "[rules][peers]") {
  peer_state s;
  REQUIRE(s.apply(done_by(1)));
  CHECK_FALSE(s.apply(done_by(1)));
  CHECK_FALSE(s.apply(done_by(2)));
  CHECK(s.done());
}

TEST_CASE("peers/FAILED at a peer is adopted", "[rules][peers]") {
  peer_state s;
  CHECK(s.apply(failed_at(1)));
  CHECK(s.failed());
  CHECK_FALSE(s.done());
  s.apply(inactive_at(1));
  CHECK(s.failed());
}

TEST_CASE("peers/a fresh copy knows nothing of its peers", "[rules][peers]") {
  peer_state s;
  CHECK_FALSE(s.done());
  CHECK_FALSE(s.failed());
  CHECK_FALSE(s.claimed());
  CHECK_FALSE(s.achieved());
  CHECK(s.level_sum() == 0);
  CHECK(s.strongest() == nullptr);
  CHECK_FALSE(s.summary().any);
  CHECK(s.first_claimant() == INT_MAX);
}

// --- claims --------------------------------------------------------------------------------

SCENARIO("peers/an ACTIVE report is a claim with what it says", "[rules][peers]") {
  GIVEN("a copy with no claims") {
    peer_state s;
    WHEN("robot 2 reports ACTIVE with level 0.5, score 0.8, since 3, achieved") {
      CHECK(s.apply(claim_of(2, 0.8, 3.0, 0.5, true)));
      THEN("the copy holds exactly that claim") {
        REQUIRE(s.claims().size() == 1);
        const claim& c = s.claims().front();
        CHECK(c.robot == 2);
        CHECK(c.level == 0.5);
        CHECK(c.score == 0.8);
        CHECK(c.since == 3.0);
        CHECK(c.achieved);
        CHECK(s.claimed());
      }
    }
  }
}

SCENARIO("peers/a claim is replaced by the same robot's newer report", "[rules][peers]") {
  GIVEN("robot 1's claim with score 0.5 since 1") {
    peer_state s;
    s.apply(claim_of(1, 0.5, 1.0, 0.5));
    WHEN("robot 1 reports ACTIVE again with score 0.9 since 2") {
      CHECK(s.apply(claim_of(1, 0.9, 2.0, 0.25)));
      THEN("there is still one claim, with the new values") {
        REQUIRE(s.claims().size() == 1);
        CHECK(s.claims().front().score == 0.9);
        CHECK(s.claims().front().since == 2.0);
        CHECK(s.claims().front().level == 0.25);
        CHECK(s.level_sum() == 0.25);
      }
    }
  }
}

TEST_CASE("peers/the same claim twice changes nothing", "[rules][peers]") {
  peer_state s;
  REQUIRE(s.apply(claim_of(1, 0.5, 1.0)));
  CHECK_FALSE(s.apply(claim_of(1, 0.5, 1.0)));
  CHECK(s.claims().size() == 1);
}

TEST_CASE("peers/claims of several robots are kept sorted by robot", "[rules][peers]") {
  peer_state s;
  s.apply(claim_of(5));
  s.apply(claim_of(1));
  s.apply(claim_of(3));
  REQUIRE(s.claims().size() == 3);
  CHECK(s.claims()[0].robot == 1);
  CHECK(s.claims()[1].robot == 3);
  CHECK(s.claims()[2].robot == 5);
  CHECK(s.first_claimant() == 1);
}

SCENARIO("peers/INACTIVE drops the robot's claim", "[rules][peers]") {
  GIVEN("claims from robots 1 and 2") {
    peer_state s;
    s.apply(claim_of(1, 1, 0, 0.5));
    s.apply(claim_of(2, 1, 0, 0.25));
    WHEN("robot 1 reports INACTIVE") {
      CHECK(s.apply(inactive_at(1)));
      THEN("only robot 2's claim is left") {
        REQUIRE(s.claims().size() == 1);
        CHECK(s.claims().front().robot == 2);
        CHECK(s.level_sum() == 0.25);
        CHECK(s.first_claimant() == 2);
      }
    }
  }
}

TEST_CASE("peers/INACTIVE from a robot that holds no claim changes nothing", "[rules][peers]") {
  peer_state s;
  s.apply(claim_of(1));
  CHECK_FALSE(s.apply(inactive_at(2)));
  CHECK(s.claims().size() == 1);
}

// --- lost robots ---------------------------------------------------------------------------

SCENARIO("peers/a lost robot's claim is dropped and its late claims ignored until revive", "[rules][peers]") {
  GIVEN("robot 2's claim") {
    peer_state s;
    s.apply(claim_of(2, 0.7, 1.0, 0.5, true));
    WHEN("robot 2 is lost") {
      CHECK(s.drop_robot(2));
      THEN("its claim is gone") {
        CHECK_FALSE(s.claimed());
        CHECK(claim_by(s, 2) == nullptr);
        CHECK_FALSE(s.achieved());
        CHECK(s.level_sum() == 0);
      }
      AND_WHEN("a claim from robot 2 still in flight arrives") {
        CHECK_FALSE(s.apply(claim_of(2, 0.7, 1.5)));
        THEN("it is ignored") {
          CHECK_FALSE(s.claimed());
        }
      }
      AND_WHEN("robot 2 is linked again and claims anew") {
        s.revive(2);
        CHECK(s.apply(claim_of(2, 0.7, 4.0)));
        THEN("its claim counts again") {
          REQUIRE(claim_by(s, 2) != nullptr);
          CHECK(claim_by(s, 2)->since == 4.0);
        }
      }
    }
  }
}

TEST_CASE("peers/a lost robot's DONE stays", "[rules][peers]") {
  peer_state s;
  s.apply(done_by(2));
  s.drop_robot(2);
  CHECK(s.done());
}

TEST_CASE("peers/a DONE from a lost robot still in flight is adopted", "[rules][peers]") {
  // Only its claims are ignored until it links again (§4); DONE only grows.
  peer_state s;
  s.apply(claim_of(2));
  s.drop_robot(2);
  CHECK(s.apply(done_by(2)));
  CHECK(s.done());
}

TEST_CASE("peers/dropping one robot keeps the others' claims", "[rules][peers]") {
  peer_state s;
  s.apply(claim_of(1));
  s.apply(claim_of(2));
  s.drop_robot(1);
  REQUIRE(s.claims().size() == 1);
  CHECK(s.claims().front().robot == 2);
  CHECK(s.apply(claim_of(3)));
  CHECK(s.claims().size() == 2);
}

TEST_CASE("peers/dropping a robot that holds no claim changes nothing", "[rules][peers]") {
  peer_state s;
  s.apply(claim_of(1));
  CHECK_FALSE(s.drop_robot(2));
  CHECK(s.claims().size() == 1);
}

// --- team knowledge ------------------------------------------------------------------------

TEST_CASE("peers/achieved is team knowledge: any peer that holds the condition", "[rules][peers]") {
  peer_state s;
  s.apply(claim_of(1, 1, 0, 0, false));
  CHECK_FALSE(s.achieved());
  s.apply(claim_of(2, 1, 0, 0, true));
  CHECK(s.achieved());
}

TEST_CASE("peers/achieved follows its maintainer's newer report of 'lost'", "[rules][peers]") {
  peer_state s;
  s.apply(claim_of(1, 1, 0, 0, true));
  REQUIRE(s.achieved());
  CHECK(s.apply(claim_of(1, 1, 0, 0, false)));
  CHECK_FALSE(s.achieved());
}

TEST_CASE("peers/achieved goes with the maintainer's INACTIVE", "[rules][peers]") {
  peer_state s;
  s.apply(claim_of(1, 1, 0, 0, true));
  s.apply(inactive_at(1));
  CHECK_FALSE(s.achieved());
}

TEST_CASE("peers/level_sum adds the levels of every claim", "[rules][peers]") {
  peer_state s;
  s.apply(claim_of(1, 1, 0, 0.5));
  s.apply(claim_of(2, 1, 0, 0.25));
  s.apply(claim_of(4, 1, 0, 1.0));
  CHECK(s.level_sum() == 1.75);
}

TEST_CASE("peers/strongest is the claim with the highest score", "[rules][peers]") {
  peer_state s;
  s.apply(claim_of(1, 0.4));
  s.apply(claim_of(2, 0.9));
  s.apply(claim_of(3, 0.6));
  REQUIRE(s.strongest() != nullptr);
  CHECK(s.strongest()->robot == 2);
}

TEST_CASE("peers/strongest of equal scores is the lowest robot index", "[rules][peers]") {
  peer_state s;
  s.apply(claim_of(4, 0.5));
  s.apply(claim_of(2, 0.5));
  s.apply(claim_of(3, 0.5));
  REQUIRE(s.strongest() != nullptr);
  CHECK(s.strongest()->robot == 2);
}

TEST_CASE("peers/summary gives the strongest rank and the oldest start", "[rules][peers]") {
  peer_state s;
  s.apply(claim_of(1, 0.4, 5.0));
  s.apply(claim_of(3, 0.9, 7.0));
  s.apply(claim_of(2, 0.6, 2.0));
  auto sum = s.summary();
  CHECK(sum.any);
  CHECK(sum.strongest.robot == 3);
  CHECK(sum.strongest.score == 0.9);
  CHECK(sum.oldest_since == 2.0);
}

// --- peer_news -----------------------------------------------------------------------------

TEST_CASE("news/nothing is news while inactive", "[rules][peers][news]") {
  peer_news n;
  CHECK_FALSE(n.news(node_status::inactive, 0));
  CHECK_FALSE(n.news(node_status::inactive, 0));
}

TEST_CASE("news/ACTIVE is news on entry, not when repeated", "[rules][peers][news]") {
  peer_news n;
  CHECK(n.news(node_status::active, 0.5));
  CHECK_FALSE(n.news(node_status::active, 0.5));
}

TEST_CASE("news/ACTIVE with a new level or achieved is news", "[rules][peers][news]") {
  peer_news n;
  REQUIRE(n.news(node_status::active, 0.5));
  CHECK(n.news(node_status::active, 0.25));
  CHECK(n.news(node_status::active, 0.25, true));
  CHECK_FALSE(n.news(node_status::active, 0.25, true));
  CHECK(n.news(node_status::active, 0.25, false));
}

TEST_CASE("news/INACTIVE is news once, on leaving ACTIVE", "[rules][peers][news]") {
  peer_news n;
  REQUIRE(n.news(node_status::active, 1));
  CHECK(n.news(node_status::inactive, 0));
  CHECK_FALSE(n.news(node_status::inactive, 0));
  CHECK(n.news(node_status::active, 1));
}

TEST_CASE("news/DONE is news once", "[rules][peers][news]") {
  peer_news n;
  REQUIRE(n.news(node_status::active, 1));
  CHECK(n.news(node_status::done, 0));
  CHECK_FALSE(n.news(node_status::done, 0));
}

TEST_CASE("news/FAILED is news once, also without ACTIVE before", "[rules][peers][news]") {
  peer_news n;
  CHECK(n.news(node_status::failed, 0));
  CHECK_FALSE(n.news(node_status::failed, 0));
}
