// Why a stalled team does nothing (docs/semantics.md §8): every robot says what blocks each leaf
// the task wants (blocks_of), and one sentence per node merges them (stall_reasons).
//
//   a wanted leaf (level > 0, not finished, not held by a peer, not running unless short)
//   blocked by                  | block kind
//   a precondition              | precondition (detail: the literal)
//   a capability it lacks       | capability (detail: the capability)
//   resources busy              | resources (detail: what holds them)
//   joint, engaged here, short  | short_engaged
//   not enabled                 | not_enabled
//
//   "lift (0.1) needs capability 'arm' that no robot has"
//   "pour (0.1.0) is not enabled anywhere: its WHILE (0.1) waits for hold (0.1.1), achieved by nobody"
//   "b (0.1) waits for precondition 'door_open'"

#include <catch2/catch.hpp>
#include <string>
#include <vector>

#include "rules_views.hpp"
#include "teamtree/task/choice.hpp"
#include "teamtree/task/task_spec.hpp"
#include "teamtree/task/task_tree.hpp"

using namespace teamtree::task;

namespace {

const std::vector<std::string> body{"body"};

candidate wanted(node_index n) {
  candidate c;
  c.node = n;
  c.level = 1;
  c.enabled = true;
  c.resources = &body;
  return c;
}

/// One robot's facts about a set of leaves, parallel to the leaves.
struct robot_facts {
  std::vector<candidate> leaves;
  std::vector<std::vector<std::string>> false_preconditions;
  std::vector<std::vector<std::string>> missing_capabilities;
  std::vector<std::string> joint_short;
  std::vector<std::string> busy_with;

  robot_facts& add(candidate c, std::vector<std::string> pre = {}, std::vector<std::string> caps = {},
                   std::string joint = {}, std::string busy = {}) {
    leaves.push_back(c);
    false_preconditions.push_back(std::move(pre));
    missing_capabilities.push_back(std::move(caps));
    joint_short.push_back(std::move(joint));
    busy_with.push_back(std::move(busy));
    return *this;
  }
  std::vector<leaf_block> blocks(int robot) const {
    return blocks_of(leaves, robot, false_preconditions, missing_capabilities, joint_short, busy_with);
  }
};

leaf_block block(node_index n, int robot, block_kind k, std::string detail = {}) {
  return leaf_block{n, robot, k, std::move(detail)};
}

node_index at(const task_tree& t, const std::string& id) {
  node_index i = t.find(id);
  REQUIRE(i >= 0);
  return i;
}

task_tree tree_of(const std::string& text) {
  return task_tree::build(task_from_expression(text));
}

candidate lacking_precondition(node_index n) {
  auto c = wanted(n);
  c.preconditions = false;
  return c;
}
candidate lacking_capability(node_index n) {
  auto c = wanted(n);
  c.capable = false;
  return c;
}
candidate not_enabled(node_index n) {
  auto c = wanted(n);
  c.enabled = false;
  c.level = 0.5;
  return c;
}

const std::vector<std::string> two_robots{"r1", "r2"};

}  // namespace

namespace Catch {
template <>
struct StringMaker<leaf_block> {
  static std::string convert(const leaf_block& b) {
    return "{node " + std::to_string(b.node) + ", robot " + std::to_string(b.robot) + ", " +
           to_string(b.kind) + ", '" + b.detail + "'}";
  }
};
}  // namespace Catch

namespace teamtree::task {
bool operator==(const leaf_block& a, const leaf_block& b) {
  return a.node == b.node && a.robot == b.robot && a.kind == b.kind && a.detail == b.detail;
}
}  // namespace teamtree::task

// --- blocks_of -----------------------------------------------------------------------------

TEST_CASE("stall/a false precondition blocks a leaf, naming the literal", "[rules][stall]") {
  robot_facts f;
  f.add(lacking_precondition(2), {"door_open"});
  CHECK(f.blocks(1) == std::vector<leaf_block>{block(2, 1, block_kind::precondition, "door_open")});
}

TEST_CASE("stall/a missing capability blocks a leaf, naming it", "[rules][stall]") {
  robot_facts f;
  f.add(lacking_capability(4), {}, {"arm"});
  CHECK(f.blocks(0) == std::vector<leaf_block>{block(4, 0, block_kind::capability, "arm")});
}

TEST_CASE("stall/a leaf that sees the task coming is blocked as not enabled", "[rules][stall]") {
  robot_facts f;
  f.add(not_enabled(3));
  auto b = f.blocks(0);
  REQUIRE(b.size() == 1);
  CHECK(b[0].node == 3);
  CHECK(b[0].kind == block_kind::not_enabled);
}

TEST_CASE("stall/an eligible leaf whose resources are busy names what holds them", "[rules][stall]") {
  robot_facts f;
  f.add(wanted(5), {}, {}, {}, "carry (0.2)");
  CHECK(f.blocks(1) == std::vector<leaf_block>{block(5, 1, block_kind::resources, "carry (0.2)")});
}

TEST_CASE("stall/a joint leaf engaged here and short of agents is blocked", "[rules][stall]") {
  robot_facts f;
  auto c = wanted(2);
  c.running = true;
  f.add(c, {}, {}, "needs 2 engaged at once");
  CHECK(f.blocks(0) ==
        std::vector<leaf_block>{block(2, 0, block_kind::short_engaged, "needs 2 engaged at once")});
}

TEST_CASE("stall/a joint leaf whose team has too few able robots is blocked as such", "[rules][stall]") {
  robot_facts f;
  f.add(wanted(2), {}, {}, "needs 3, the team has 2 able");
  CHECK(f.blocks(0) ==
        std::vector<leaf_block>{block(2, 0, block_kind::team_too_small, "needs 3, the team has 2 able")});
}

TEST_CASE("stall/every false precondition of a leaf is a block of its own", "[rules][stall]") {
  robot_facts f;
  f.add(lacking_precondition(2), {"door_open", "!busy"});
  CHECK(f.blocks(0) == std::vector<leaf_block>{block(2, 0, block_kind::precondition, "door_open"),
                                               block(2, 0, block_kind::precondition, "!busy")});
}

TEST_CASE("stall/leaves the task does not want are not blocks", "[rules][stall]") {
  robot_facts f;
  auto zero = lacking_precondition(1);
  zero.level = 0;
  auto finished = lacking_precondition(2);
  finished.finished = true;
  auto held = lacking_precondition(3);
  held.claimed = true;
  auto running = wanted(4);
  running.running = true;
  f.add(zero, {"p"}).add(finished, {"p"}).add(held, {"p"}).add(running);
  CHECK(f.blocks(0).empty());
}

TEST_CASE("stall/each wanted leaf of a robot is reported", "[rules][stall]") {
  robot_facts f;
  f.add(lacking_precondition(1), {"p"}).add(lacking_capability(2), {}, {"arm"});
  auto b = f.blocks(3);
  REQUIRE(b.size() == 2);
  CHECK(b[0] == block(1, 3, block_kind::precondition, "p"));
  CHECK(b[1] == block(2, 3, block_kind::capability, "arm"));
}

// --- stall_reasons -------------------------------------------------------------------------

SCENARIO("stall/a capability no robot has is said once", "[rules][stall]") {
  GIVEN("a AND lift, where neither robot has the arm lift needs") {
    auto t = tree_of("a AND lift");
    node_index lift = at(t, "0.1");
    std::vector<leaf_block> blocks{block(lift, 0, block_kind::capability, "arm"),
                                   block(lift, 1, block_kind::capability, "arm")};
    THEN("the reason is the §8 sentence") {
      CHECK(stall_reasons(blocks, t, two_robots) ==
            std::vector<std::string>{"lift (0.1) needs capability 'arm' that no robot has"});
    }
  }
}

SCENARIO("stall/a precondition that blocks every robot is said once", "[rules][stall]") {
  GIVEN("a AND b, where b waits for door_open on both robots") {
    auto t = tree_of("a AND b");
    node_index b = at(t, "0.1");
    std::vector<leaf_block> blocks{block(b, 0, block_kind::precondition, "door_open"),
                                   block(b, 1, block_kind::precondition, "door_open")};
    THEN("the reason is the §8 sentence") {
      CHECK(stall_reasons(blocks, t, two_robots) ==
            std::vector<std::string>{"b (0.1) waits for precondition 'door_open'"});
    }
  }
}

SCENARIO("stall/a WHILE's x not enabled anywhere names the condition nobody achieves", "[rules][stall]") {
  GIVEN("a AND (pour WHILE hold): pour not enabled on both robots, hold waiting for tap_open") {
    auto t = tree_of("a AND (pour WHILE hold)");
    node_index pour = at(t, "0.1.0");
    node_index hold = at(t, "0.1.1");
    std::vector<leaf_block> blocks{block(pour, 0, block_kind::not_enabled),
                                   block(pour, 1, block_kind::not_enabled),
                                   block(hold, 0, block_kind::precondition, "tap_open"),
                                   block(hold, 1, block_kind::precondition, "tap_open")};
    THEN("pour's sentence is the one of §8, then hold's own") {
      CHECK(stall_reasons(blocks, t, two_robots) ==
            std::vector<std::string>{"pour (0.1.0) is not enabled anywhere: its WHILE (0.1) waits for hold "
                                     "(0.1.1), achieved by nobody",
                                     "hold (0.1.1) waits for precondition 'tap_open'"});
    }
  }
}

SCENARIO("stall/a THEN successor waiting for its earlier step is not named", "[rules][stall]") {
  GIVEN("a THEN b, a waiting for precondition p, b not enabled on both robots") {
    auto t = tree_of("a THEN b");
    node_index a = at(t, "0.0");
    node_index b = at(t, "0.1");
    std::vector<leaf_block> blocks{
        block(a, 0, block_kind::precondition, "p"), block(b, 0, block_kind::not_enabled),
        block(a, 1, block_kind::precondition, "p"), block(b, 1, block_kind::not_enabled)};
    THEN("only a is named") {
      CHECK(stall_reasons(blocks, t, two_robots) ==
            std::vector<std::string>{"a (0.0) waits for precondition 'p'"});
    }
  }
}

TEST_CASE("stall/one sentence per node, in node order", "[rules][stall]") {
  auto t = tree_of("a AND b AND c");
  node_index a = at(t, "0.0"), c = at(t, "0.2");
  // Blocks arrive in any order (robot by robot); the reasons follow the node order.
  std::vector<leaf_block> blocks{
      block(c, 0, block_kind::precondition, "q"), block(a, 0, block_kind::precondition, "p"),
      block(c, 1, block_kind::precondition, "q"), block(a, 1, block_kind::precondition, "p")};
  CHECK(stall_reasons(blocks, t, two_robots) ==
        std::vector<std::string>{"a (0.0) waits for precondition 'p'", "c (0.2) waits for precondition 'q'"});
}

TEST_CASE("stall/reasons that differ by robot merge into one sentence for the node", "[rules][stall]") {
  // r1 lacks the arm, r2 has it but waits for the door: one sentence, the capability tied to r1.
  auto t = tree_of("a AND lift");
  node_index lift = at(t, "0.1");
  std::vector<leaf_block> blocks{block(lift, 0, block_kind::capability, "arm"),
                                 block(lift, 1, block_kind::precondition, "door_open")};
  auto reasons = stall_reasons(blocks, t, two_robots);
  REQUIRE(reasons.size() == 1);
  const std::string& s = reasons.front();
  INFO(s);
  CHECK(s.rfind("lift (0.1) ", 0) == 0);
  CHECK(s.find("'arm' that r1 lacks") != std::string::npos);
  CHECK(s.find("waits for precondition 'door_open'") != std::string::npos);
  // r2 is not blocked by the capability: it is not one "no robot has".
  CHECK(s.find("no robot has") == std::string::npos);
}

SCENARIO("stall/a WHILE that is itself a later THEN step is not named for its condition",
         "[rules][stall][bug]") {
  GIVEN("a THEN (pour WHILE hold): a waits for p; pour and hold not enabled on both robots") {
    auto t = tree_of("a THEN (pour WHILE hold)");
    node_index a = at(t, "0.0");
    node_index pour = at(t, "0.1.0");
    node_index hold = at(t, "0.1.1");
    std::vector<leaf_block> blocks;
    for (int r : {0, 1}) {
      blocks.push_back(block(a, r, block_kind::precondition, "p"));
      blocks.push_back(block(pour, r, block_kind::not_enabled));
      blocks.push_back(block(hold, r, block_kind::not_enabled));
    }
    THEN("only a is named: pour and hold wait for their earlier THEN step, not for each other") {
      CHECK(stall_reasons(blocks, t, two_robots) ==
            std::vector<std::string>{"a (0.0) waits for precondition 'p'"});
    }
  }
}

SCENARIO("stall/a THEN step whose earlier step is finished is named for its WHILE", "[rules][stall][bug]") {
  GIVEN("(x THEN y) WHILE hold: x DONE (no block), y not enabled on both robots, hold waiting for p") {
    auto t = tree_of("(x THEN y) WHILE hold");
    node_index y = at(t, "0.0.1");
    node_index hold = at(t, "0.1");
    std::vector<leaf_block> blocks;
    for (int r : {0, 1}) {
      blocks.push_back(block(y, r, block_kind::not_enabled));
      blocks.push_back(block(hold, r, block_kind::precondition, "p"));
    }
    THEN("y waits for hold, not for x: it is named, as pour is in §8") {
      CHECK(stall_reasons(blocks, t, two_robots) ==
            std::vector<std::string>{
                "y (0.0.1) is not enabled anywhere: its WHILE (0) waits for hold (0.1), achieved by nobody",
                "hold (0.1) waits for precondition 'p'"});
    }
  }
}

TEST_CASE("stall/two reasons for one node make one sentence", "[rules][stall]") {
  auto t = tree_of("a AND b");
  node_index b = at(t, "0.1");
  std::vector<leaf_block> blocks;
  for (int r : {0, 1}) {
    blocks.push_back(block(b, r, block_kind::precondition, "door_open"));
    blocks.push_back(block(b, r, block_kind::precondition, "lights_on"));
  }
  auto reasons = stall_reasons(blocks, t, two_robots);
  REQUIRE(reasons.size() == 1);
  INFO(reasons.front());
  CHECK(reasons.front().rfind("b (0.1) ", 0) == 0);
  CHECK(reasons.front().find("'door_open'") != std::string::npos);
  CHECK(reasons.front().find("'lights_on'") != std::string::npos);
}

TEST_CASE("stall/no blocks, no reasons", "[rules][stall]") {
  auto t = tree_of("a AND b");
  CHECK(stall_reasons({}, t, two_robots).empty());
}
