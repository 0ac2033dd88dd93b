// What one robot starts (docs/semantics.md §5).
//
//   eligible     | enabled, level > 0, not finished, not claimed, not running, preconditions
//                | hold, capable (resources aside)
//   order        | score = level × suitability (higher first), urgency (higher), node index (lower)
//   starting     | walk the order, start each leaf whose resources are free, taking them
//   spreading    | idle robot only: tied best leaves (score and urgency) in node order; its place =
//                | idle, present, capable teammates that outrank it (suitability, robot index);
//                | place past the last tied leaf: start nothing; else the tied leaf at its place first
//   suitability  | the spec's or the robot's override, / (1 + distance to the object) when both placed

#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <map>
#include <optional>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "rules_views.hpp"
#include "teamtree/task/choice.hpp"

using namespace teamtree::task;

namespace {

const std::vector<std::string> body{"body"};
const std::vector<std::string> arm{"arm"};
const std::vector<std::string> wheels{"wheels"};
const std::vector<std::string> body_and_arm{"body", "arm"};

/// An eligible leaf at node `n` on the body resource, level 1, suitability 1.
candidate ready(node_index n, double level = 1, const std::vector<std::string>& res = body) {
  candidate c;
  c.node = n;
  c.level = level;
  c.enabled = true;
  c.resources = &res;
  return c;
}

candidate with_urgency(candidate c, double u) {
  c.urgency = u;
  return c;
}

candidate of_behavior(candidate c, const behavior_spec& b, double suitability = 1) {
  c.spec = &b;
  c.suitability = suitability;
  return c;
}

behavior_spec behavior(const std::string& name, std::vector<std::string> caps = {}, std::string object = {}) {
  behavior_spec b;
  b.name = name;
  b.capabilities = std::move(caps);
  b.object = std::move(object);
  return b;
}

robot_spec robot(const std::string& id, std::vector<std::string> caps = {},
                 std::map<std::string, double> suitability = {},
                 std::optional<std::array<double, 2>> position = std::nullopt) {
  robot_spec r;
  r.id = id;
  r.capabilities = std::move(caps);
  r.suitability = std::move(suitability);
  r.position = position;
  return r;
}

std::vector<node_index> pick(const std::vector<candidate>& leaves, std::set<std::string> busy = {}) {
  return choose(leaves, std::move(busy));
}

/// A team of robots for spreading, and what one of them knows of who is idle.
struct team {
  std::vector<robot_spec> robots;
  object_places objects;
  team_availability as(int me, robot_set idle) const {
    return team_availability{me, std::move(idle), &robots, &objects};
  }
};

}  // namespace

// --- eligible ------------------------------------------------------------------------------

TEST_CASE("choice/an enabled leaf with a level is eligible", "[rules][choice]") {
  CHECK(eligible(ready(0)));
}

TEST_CASE("choice/each condition of §5 alone makes a leaf ineligible", "[rules][choice]") {
  auto c = ready(0);
  c.level = 0;
  CHECK_FALSE(eligible(c));
  c = ready(0);
  c.enabled = false;
  CHECK_FALSE(eligible(c));
  c = ready(0);
  c.finished = true;
  CHECK_FALSE(eligible(c));
  c = ready(0);
  c.claimed = true;
  CHECK_FALSE(eligible(c));
  c = ready(0);
  c.running = true;
  CHECK_FALSE(eligible(c));
  c = ready(0);
  c.preconditions = false;
  CHECK_FALSE(eligible(c));
  c = ready(0);
  c.capable = false;
  CHECK_FALSE(eligible(c));
}

TEST_CASE("choice/a not-enabled leaf is ineligible even with a high level", "[rules][choice]") {
  auto c = ready(0, 5.0);
  c.enabled = false;
  CHECK_FALSE(eligible(c));
}

TEST_CASE("choice/eligibility does not look at resources", "[rules][choice]") {
  auto c = ready(0, 1, arm);
  CHECK(eligible(c));
}

// --- choose: order -------------------------------------------------------------------------

TEST_CASE("choice/only eligible leaves are chosen", "[rules][choice]") {
  auto claimed = ready(1, 1, arm);
  claimed.claimed = true;
  auto not_enabled = ready(2, 1, wheels);
  not_enabled.enabled = false;
  CHECK(pick({claimed, not_enabled, ready(3, 0.5, body)}) == std::vector<node_index>{3});
}

TEST_CASE("choice/the higher score is chosen first: level times suitability", "[rules][choice]") {
  auto a = ready(1, 1.0, body);
  a.suitability = 0.5;          // score 0.5
  auto b = ready(2, 0.8, arm);  // score 0.8
  CHECK(pick({a, b}) == std::vector<node_index>{2, 1});
}

TEST_CASE("choice/equal scores go to the higher urgency", "[rules][choice]") {
  CHECK(pick({with_urgency(ready(1, 1, body), 2), with_urgency(ready(2, 1, arm), 5)}) ==
        std::vector<node_index>{2, 1});
}

TEST_CASE("choice/equal score and urgency go to the lower node index", "[rules][choice]") {
  CHECK(pick({ready(7, 1, body), ready(3, 1, arm), ready(5, 1, wheels)}) == std::vector<node_index>{3, 5, 7});
}

TEST_CASE("choice/score outweighs urgency", "[rules][choice]") {
  CHECK(pick({with_urgency(ready(1, 0.5, body), 100), with_urgency(ready(2, 1, arm), 1)}) ==
        std::vector<node_index>{2, 1});
}

// --- choose: resources ---------------------------------------------------------------------

TEST_CASE("choice/two leaves on one resource: only the best starts", "[rules][choice]") {
  CHECK(pick({ready(1, 0.5), ready(2, 1.0)}) == std::vector<node_index>{2});
}

TEST_CASE("choice/leaves on different resources start together", "[rules][choice]") {
  CHECK(pick({ready(1, 1, body), ready(2, 1, arm), ready(3, 1, wheels)}) == std::vector<node_index>{1, 2, 3});
}

TEST_CASE("choice/a leaf overlapping a chosen one in any resource is skipped", "[rules][choice]") {
  // 1 takes body and arm; 2 needs arm; 3 needs wheels.
  CHECK(pick({ready(1, 1.0, body_and_arm), ready(2, 0.9, arm), ready(3, 0.8, wheels)}) ==
        std::vector<node_index>{1, 3});
}

TEST_CASE("choice/resources busy on this robot are not free", "[rules][choice]") {
  CHECK(pick({ready(1, 1.0, body), ready(2, 0.5, arm)}, {"body"}) == std::vector<node_index>{2});
  CHECK(pick({ready(1, 1.0, body_and_arm)}, {"arm"}).empty());
}

TEST_CASE("choice/nothing eligible: nothing chosen", "[rules][choice]") {
  auto c = ready(1);
  c.running = true;
  CHECK(pick({c}).empty());
  CHECK(pick({}).empty());
}

// --- choose: spreading ---------------------------------------------------------------------

SCENARIO("choice/of two idle robots only the better placed reaches for a single best leaf",
         "[rules][choice][spread]") {
  GIVEN("two idle, equally able robots r1 and r2, one best leaf and a worse one") {
    team t{{robot("r1"), robot("r2")}, {}};
    auto pick_b = behavior("pick");
    auto place_b = behavior("place");
    std::vector<candidate> leaves{of_behavior(ready(3, 1.0), pick_b), of_behavior(ready(5, 0.5), place_b)};
    WHEN("r1 (robot 0) chooses") {
      auto at = t.as(0, {true, true});
      THEN("it takes the best leaf") {
        CHECK(choose(leaves, {}, &at) == std::vector<node_index>{3});
      }
    }
    WHEN("r2 (robot 1) chooses") {
      auto at = t.as(1, {true, true});
      THEN("its place is past the only tied leaf: it starts nothing now, not even the worse leaf") {
        CHECK(choose(leaves, {}, &at).empty());
      }
    }
  }
}

SCENARIO("choice/two tied leaves are spread over two idle robots in node order", "[rules][choice][spread]") {
  GIVEN("two idle robots and two tied leaves on the body resource") {
    team t{{robot("r1"), robot("r2")}, {}};
    auto b = behavior("pick");
    std::vector<candidate> leaves{of_behavior(ready(6), b), of_behavior(ready(2), b)};
    THEN("robot 0 takes the lower node index, robot 1 the other") {
      auto at0 = t.as(0, {true, true});
      auto at1 = t.as(1, {true, true});
      CHECK(choose(leaves, {}, &at0) == std::vector<node_index>{2});
      CHECK(choose(leaves, {}, &at1) == std::vector<node_index>{6});
    }
  }
}

TEST_CASE("choice/leaves that are not eligible take no part in the tie", "[rules][choice][spread]") {
  // A claimed leaf with a higher score does not make the two eligible leaves "not the best".
  team t{{robot("r1"), robot("r2")}, {}};
  auto b = behavior("pick");
  auto held = of_behavior(ready(1, 2.0), b);
  held.claimed = true;
  std::vector<candidate> leaves{held, of_behavior(ready(3), b), of_behavior(ready(5), b)};
  auto at = t.as(1, {true, true});
  CHECK(choose(leaves, {}, &at) == std::vector<node_index>{5});
}

TEST_CASE("choice/a third idle robot past two tied leaves starts nothing", "[rules][choice][spread]") {
  team t{{robot("r1"), robot("r2"), robot("r3")}, {}};
  auto b = behavior("pick");
  std::vector<candidate> leaves{of_behavior(ready(2), b), of_behavior(ready(6), b)};
  auto at = t.as(2, {true, true, true});
  CHECK(choose(leaves, {}, &at).empty());
}

TEST_CASE("choice/leaves tied in score but not urgency are not spread", "[rules][choice][spread]") {
  // The tie is for score and urgency: robot 1 is second for the single most urgent leaf.
  team t{{robot("r1"), robot("r2")}, {}};
  auto b = behavior("pick");
  std::vector<candidate> leaves{of_behavior(with_urgency(ready(2), 3), b),
                                of_behavior(with_urgency(ready(4), 2), b)};
  auto at = t.as(1, {true, true});
  CHECK(choose(leaves, {}, &at).empty());
}

SCENARIO("choice/the better-placed idle teammate goes first", "[rules][choice][spread]") {
  GIVEN("robot 0 with suitability 1 and robot 2 with an override of 2 for 'pick', both idle") {
    team t{{robot("r1"), robot("r2"), robot("r3", {}, {{"pick", 2.0}})}, {}};
    auto b = behavior("pick");
    WHEN("robot 0 chooses among one best leaf") {
      auto at = t.as(0, {true, false, true});
      std::vector<candidate> leaves{of_behavior(ready(1), b, 1.0)};
      THEN("robot 2 outranks it for 'pick' despite its higher index: robot 0 starts nothing") {
        CHECK(choose(leaves, {}, &at).empty());
      }
    }
    WHEN("robot 2 chooses") {
      auto at = t.as(2, {true, false, true});
      std::vector<candidate> leaves{of_behavior(ready(1), b, 2.0)};
      THEN("it takes the leaf") {
        CHECK(choose(leaves, {}, &at) == std::vector<node_index>{1});
      }
    }
  }
}

TEST_CASE("choice/a lower robot index does not outrank a better suitability", "[rules][choice][spread]") {
  // Robot 0 is less suited to 'pick' (override 0.5): robot 1 is placed first.
  team t{{robot("r1", {}, {{"pick", 0.5}}), robot("r2")}, {}};
  auto b = behavior("pick");
  auto at0 = t.as(0, {true, true});
  auto at1 = t.as(1, {true, true});
  CHECK(choose({of_behavior(ready(1), b, 0.5)}, {}, &at0).empty());
  CHECK(choose({of_behavior(ready(1), b, 1.0)}, {}, &at1) == std::vector<node_index>{1});
}

TEST_CASE("choice/a teammate closer to the object is better placed", "[rules][choice][spread]") {
  team t{{robot("r1", {}, {}, std::array<double, 2>{0, 0}), robot("r2", {}, {}, std::array<double, 2>{9, 0})},
         {{"crate", {10, 0}}}};
  auto b = behavior("lift", {}, "crate");
  auto at0 = t.as(0, {true, true});
  auto at1 = t.as(1, {true, true});
  CHECK(choose({of_behavior(ready(1), b, 1.0 / 11)}, {}, &at0).empty());
  CHECK(choose({of_behavior(ready(1), b, 1.0 / 2)}, {}, &at1) == std::vector<node_index>{1});
}

TEST_CASE("choice/a lost teammate holds no place", "[rules][choice][spread]") {
  team t{{robot("r1"), robot("r2")}, {}};
  auto b = behavior("pick");
  auto at = t.as(1, {false, true});  // robot 0 lost: not idle
  CHECK(choose({of_behavior(ready(1), b)}, {}, &at) == std::vector<node_index>{1});
}

TEST_CASE("choice/a busy teammate holds no place", "[rules][choice][spread]") {
  team t{{robot("r1"), robot("r2"), robot("r3")}, {}};
  auto b = behavior("pick");
  auto at = t.as(2, {false, true, true});  // robot 0 runs something
  std::vector<candidate> leaves{of_behavior(ready(1), b), of_behavior(ready(4), b)};
  CHECK(choose(leaves, {}, &at) == std::vector<node_index>{4});
}

TEST_CASE("choice/a teammate without the behavior's capabilities holds no place", "[rules][choice][spread]") {
  team t{{robot("r1", {"wheels"}), robot("r2", {"arm"})}, {}};
  auto b = behavior("lift", {"arm"});
  auto at = t.as(1, {true, true});
  CHECK(choose({of_behavior(ready(1), b)}, {}, &at) == std::vector<node_index>{1});
}

TEST_CASE("choice/a robot that runs something does not spread", "[rules][choice][spread]") {
  // Robot 1 runs a behavior on its arm; an idle robot 0 outranks it, yet robot 1 takes the best
  // leaf its free body can run.
  team t{{robot("r1"), robot("r2")}, {}};
  auto b = behavior("pick");
  auto at = t.as(1, {true, false});
  CHECK(choose({of_behavior(ready(1, 1, body), b)}, {"arm"}, &at) == std::vector<node_index>{1});
}

TEST_CASE("choice/without a team there is no spreading", "[rules][choice][spread]") {
  auto b = behavior("pick");
  CHECK(choose({of_behavior(ready(3), b), of_behavior(ready(1), b)}, {}, nullptr) ==
        std::vector<node_index>{1});
}

TEST_CASE("choice/a tied leaf spread to a teammate is theirs, even on a free resource",
          "[rules][choice][spread]") {
  // Two idle robots, two tied leaves on different resources: each takes its own. Taking the
  // other's too would make both start it (an instant behavior then completes twice).
  team t{{robot("r1"), robot("r2")}, {}};
  auto b = behavior("pick");
  std::vector<candidate> leaves{of_behavior(ready(2, 1, body), b), of_behavior(ready(4, 1, arm), b)};
  auto second = t.as(1, {true, true});
  auto first = t.as(0, {true, true});
  CHECK(choose(leaves, {}, &second) == std::vector<node_index>{4});
  CHECK(choose(leaves, {}, &first) == std::vector<node_index>{2});
}

TEST_CASE("choice/tied leaves beyond the idle robots are free for the walk", "[rules][choice][spread]") {
  // One idle robot, two tied leaves on different resources: nobody else will take the second.
  team t{{robot("r1"), robot("r2")}, {}};
  auto b = behavior("pick");
  std::vector<candidate> leaves{of_behavior(ready(2, 1, body), b), of_behavior(ready(4, 1, arm), b)};
  auto alone = t.as(0, {true, false});
  CHECK(choose(leaves, {}, &alone) == std::vector<node_index>{2, 4});
}

// --- suitability_for -----------------------------------------------------------------------

TEST_CASE("choice/suitability is the behavior's when nothing is placed", "[rules][choice][suitability]") {
  auto b = behavior("pick");
  b.suitability = 0.8;
  CHECK(suitability_for(b, robot("r1"), {}) == 0.8);
}

TEST_CASE("choice/the robot's override replaces the behavior's suitability", "[rules][choice][suitability]") {
  auto b = behavior("pick");
  b.suitability = 0.8;
  CHECK(suitability_for(b, robot("r1", {}, {{"pick", 2.5}}), {}) == 2.5);
  CHECK(suitability_for(b, robot("r1", {}, {{"place", 2.5}}), {}) == 0.8);
}

TEST_CASE("choice/suitability is divided by 1 + the distance to the object", "[rules][choice][suitability]") {
  auto b = behavior("lift", {}, "crate");
  b.suitability = 0.6;
  object_places objects{{"crate", {3, 4}}};
  CHECK(suitability_for(b, robot("r1", {}, {}, std::array<double, 2>{0, 0}), objects) == Approx(0.6 / 6));
}

TEST_CASE("choice/an override is divided by the distance too", "[rules][choice][suitability]") {
  auto b = behavior("lift", {}, "crate");
  object_places objects{{"crate", {1, 1}}};
  CHECK(suitability_for(b, robot("r1", {}, {{"lift", 3.0}}, std::array<double, 2>{1, 3}), objects) ==
        Approx(3.0 / 3));
}

TEST_CASE("choice/no distance unless both robot and object are placed", "[rules][choice][suitability]") {
  auto b = behavior("lift", {}, "crate");
  b.suitability = 0.6;
  object_places objects{{"crate", {3, 4}}};
  CHECK(suitability_for(b, robot("r1"), objects) == 0.6);  // robot has no position
  CHECK(suitability_for(b, robot("r1", {}, {}, std::array<double, 2>{0, 0}), {}) ==
        0.6);  // object not placed
  auto unplaced = behavior("pick");
  unplaced.suitability = 0.6;
  CHECK(suitability_for(unplaced, robot("r1", {}, {}, std::array<double, 2>{0, 0}), objects) == 0.6);
}

TEST_CASE("choice/a robot on the object keeps its full suitability", "[rules][choice][suitability]") {
  auto b = behavior("lift", {}, "crate");
  b.suitability = 0.6;
  object_places objects{{"crate", {2, 2}}};
  CHECK(suitability_for(b, robot("r1", {}, {}, std::array<double, 2>{2, 2}), objects) == 0.6);
}

TEST_CASE("choice/a leaf carried outside is not left to a teammate that ranks first",
          "[rules][choice][spread]") {
  // Spread, r2 would leave the single tied leaf to r1 (ahead of it); when whether r1's
  // controllers serve it is not known (spread = false), r2 reaches for it; the verdict settles
  // a clash.
  team t{{robot("r1"), robot("r2")}, {}};
  auto b = behavior("lift");
  auto at = t.as(1, {true, true});
  std::vector<candidate> spread{of_behavior(ready(3), b)};
  CHECK(choose(spread, {}, &at).empty());
  auto outside = of_behavior(ready(3), b);
  outside.spread = false;
  CHECK(choose({outside}, {}, &at) == std::vector<node_index>{3});
}

// --- the team's ranking ---------------------------------------------------------------------

TEST_CASE("choice/with the team's ranking a robot chooses as it does a teammate at a time",
          "[rules][choice][spread][ranking]") {
  // The ranking (rank_team) is what a big team uses; the teammate-at-a-time path is the
  // reference. Random teams of 1 to 150 robots (capabilities, suitability overrides, positions),
  // random idle sets, every robot choosing among tied leaves of several kinds.
  task_spec spec = task_from_expression("a AND b AND c AND d AND e AND f");
  spec.behaviors["a"] = behavior("a");
  spec.behaviors["b"] = behavior("b", {"arm"});
  spec.behaviors["c"] = behavior("c", {}, "crate");
  spec.behaviors["d"] = behavior("d", {"arm", "wheels"}, "crate");
  spec.behaviors["e"] = behavior("e");
  spec.behaviors["f"] = behavior("f", {"wheels"});
  add_default_behaviors(spec);
  task_tree tree = task_tree::build(spec);
  std::mt19937 rng(7);
  auto coin = [&](double p) { return std::uniform_real_distribution<double>(0, 1)(rng) < p; };
  int compared = 0, spread_away = 0;
  for (int trial = 0; trial < 300; ++trial) {
    int n = 1 + static_cast<int>(rng() % 150);
    team t;
    bool placed = coin(0.5), overrides = coin(0.5);
    for (int r = 0; r < n; ++r) {
      std::vector<std::string> caps;
      if (coin(0.7)) caps.push_back("arm");
      if (coin(0.5)) caps.push_back("wheels");
      std::map<std::string, double> suit;
      if (overrides && coin(0.3)) suit["a"] = coin(0.5) ? 2.0 : 0.5;
      std::optional<std::array<double, 2>> pos;
      if (placed) pos = std::array<double, 2>{double(rng() % 5), double(rng() % 5)};
      t.robots.push_back(robot("r" + std::to_string(r), caps, suit, pos));
    }
    t.objects["crate"] = {2, 2};
    team_ranking ranking = rank_team(tree, t.robots, t.objects);
    robot_set idle;
    idle.assign(static_cast<size_t>(n), false);
    for (int r = 0; r < n; ++r) idle.set(static_cast<size_t>(r), coin(0.8));
    for (int me = 0; me < n; ++me) {
      auto reference = t.as(me, idle);
      reference.idle.set(static_cast<size_t>(me), true);
      auto ranked = reference;
      ranked.ranking = &ranking;
      // Tied leaves: some of one kind, each of its own node, as the robot would offer them.
      std::vector<candidate> leaves;
      for (size_t i = 0; i < tree.size(); ++i) {
        const tree_node& node = tree.at(static_cast<node_index>(i));
        if (!node.is_leaf() || coin(0.4)) continue;
        // Suitability 1 in the candidate: tied scores, so that places decide.
        leaves.push_back(
            of_behavior(ready(static_cast<node_index>(i), 1, coin(0.5) ? body : arm), node.behavior));
      }
      if (leaves.empty()) continue;
      auto want = choose(leaves, {}, &reference, &tree);
      CHECK(choose(leaves, {}, &ranked, &tree) == want);
      ++compared;
      spread_away += want.empty();
    }
  }
  CHECK(compared > 10000);
  CHECK(spread_away > 1000);  // the cases where places decide something were exercised
}

TEST_CASE("choice/a robot set counts its members below an index across word boundaries",
          "[rules][robot_set]") {
  robot_set s, mask;
  s.assign(130, true);
  mask.assign(130, false);
  for (size_t i = 0; i < 130; i += 2) mask.set(i, true);
  CHECK(s.count_below(0) == 0);
  CHECK(s.count_below(64) == 64);
  CHECK(s.count_below(65) == 65);
  CHECK(s.count_below(1000) == 130);  // past the end: every member
  CHECK(s.count_below(129, &mask) == 65);
  s.set(128, false);
  CHECK(s.count_below(130, &mask) == 64);
  CHECK_FALSE(s[128]);
  CHECK_FALSE(s[500]);  // past the end: not a member
  std::vector<size_t> seen;
  s.for_each(&mask, [&](size_t r) { seen.push_back(r); });
  CHECK(seen.size() == 64);
  CHECK(seen.back() == 126);
}
