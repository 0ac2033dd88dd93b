#pragma once
// What one robot starts (docs/semantics.md §5), and why a stalled team does nothing (§6), as
// pure functions of what the robot knows.
//
// Eligible: enabled with a level above 0, not DONE or FAILED, not claimed by a peer (or a claim
// it may contest), not running, preconditions true, capabilities present, resources free.
// Highest score = level × suitability first; ties to the higher urgency, then the lower node
// index; tied best leaves are spread over the idle able robots. Several start at once only when
// their resources do not overlap.

#include <array>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "teamtree/task/robot_set.hpp"
#include "teamtree/task/scenario_spec.hpp"
#include "teamtree/task/task_tree.hpp"

namespace teamtree::task {

using object_places = std::map<std::string, std::array<double, 2>>;

/// Suitability of a behavior for a robot: the spec's (or the robot's override), divided by
/// 1 + the distance from the robot to the behavior's object when both are placed.
double suitability_for(const behavior_spec& b, const robot_spec& r, const object_places& objects);

struct candidate {
  node_index node = 0;
  double level = 0;
  bool enabled = false;
  bool finished = false;  // DONE or FAILED
  bool claimed = false;   // a peer holds it and it may not be contested (joint: full)
  bool running = false;
  bool preconditions = true;
  bool capable = true;
  const std::vector<std::string>* resources = nullptr;
  double suitability = 1;
  double urgency = 0;
  const behavior_spec* spec = nullptr;
  int slots = 1;  // places it takes in spreading: a joint behavior, the agents it still needs
  /// Spread among idle teammates when tied. False when whether a teammate can run it is not
  /// known here (a controller's behavior: served on this robot, maybe not on theirs): deferring
  /// to a teammate that cannot would stall the team; two that can are settled by the verdict.
  bool spread = true;
  double score() const { return level * suitability; }
};

/// Eligible by §5, resources aside.
bool eligible(const candidate& c);

/// What spreading ties needs of a team per leaf and does not change during a run, computed
/// once for all the robots of a process: who is able, and how well placed each robot is.
struct leaf_ranking {
  robot_set able;                   // the robots with every capability the leaf needs
  std::vector<double> suitability;  // by robot index; empty when every robot's is the same
};
using team_ranking = std::vector<leaf_ranking>;  // by node index; empty entries for goals

/// The ranking of `team` for each leaf of `tree`: O(leaves × robots), once.
team_ranking rank_team(const task_tree& tree, const std::vector<robot_spec>& team,
                       const object_places& objects);

/// What a robot knows of its team for spreading ties: who is idle, who can do what, where.
struct team_availability {
  int me = 0;
  robot_set idle;  // by robot index: runs nothing and is there (not lost, not gone)
  const std::vector<robot_spec>* robots = nullptr;  // by robot index
  const object_places* objects = nullptr;
  /// rank_team(…) of `robots` and `objects`: a robot's place then costs a popcount over the
  /// team's bits, not a suitability a teammate (null: computed a teammate at a time).
  const team_ranking* ranking = nullptr;
};

/// By node index: how many robots of `team` have every capability a leaf needs (0 for goals).
std::vector<int> able_in_team(const task_tree& tree, const std::vector<robot_spec>& team);

/// Two leaves under different children of an OR: only one of them can be of use.
bool alternatives(const task_tree& tree, node_index a, node_index b);

/// The leaves to start now, best first. With a team, the best leaves (those tied for the best
/// score) are spread: the idle robots able to run them take them one each, in node-id order,
/// the better placed for the first of them first (suitability, then robot id); a robot whose
/// place is past the last tied leaf takes nothing now (the others' claims will change what it
/// sees). So two idle robots never reach for the same leaf, and the better placed gets it.
/// A joint leaf takes as many places as it still needs agents, so helpers gather on one joint
/// behavior instead of waiting on two. Of tied leaves that are alternatives of one OR only the
/// first counts. The tied leaves spread to other robots are theirs: this robot does not take
/// them too. Spreading applies only while this robot runs nothing.
/// With a tree, a robot never starts two alternatives of one OR at once.
std::vector<node_index> choose(const std::vector<candidate>& leaves, std::set<std::string> busy_resources,
                               const team_availability* team = nullptr, const task_tree* tree = nullptr);

/// Why a leaf that the task wants does not run on one robot (for a stall report).
enum class block_kind {
  precondition,    // detail: the literal that does not hold
  capability,      // detail: the capability this robot lacks
  resources,       // detail: what runs on this robot and holds them
  team_too_small,  // joint: fewer able robots than min_agents; detail: "needs N, has M"
  short_engaged,   // joint: engaged here, waiting for more agents; detail: "N of M"
  not_enabled,     // it sees the task coming but may not run yet
  stuck,           // it runs here with nothing pending: detail: what it waits for
  no_controller,   // carried out outside, and no controller serves it here: detail: its kind
};

std::string to_string(block_kind k);

struct leaf_block {
  node_index node = 0;
  int robot = 0;
  block_kind kind = block_kind::precondition;
  std::string detail;
};

/// What blocks each wanted leaf on one robot: every leaf that is wanted (level above 0, not
/// finished, not held by a peer, not running here unless short of agents or stuck). The
/// vectors are per leaf, aligned with `leaves`; `stuck` (may be empty) names what a leaf that
/// runs here with nothing pending waits for ("condition 'door_open'"), empty when it is not.
std::vector<leaf_block> blocks_of(const std::vector<candidate>& leaves, int robot,
                                  const std::vector<std::vector<std::string>>& false_preconditions,
                                  const std::vector<std::vector<std::string>>& missing_capabilities,
                                  const std::vector<std::string>& joint_short,
                                  const std::vector<std::string>& busy_with,
                                  const std::vector<std::string>& stuck = {},
                                  const std::vector<std::string>& unserved = {});

/// The team's reason for a stall from every robot's blocks: one sentence per blocked node, in
/// node order, saying what it waits for across the team ("pour (0.1.0) is not enabled
/// anywhere: its WHILE (0.1) waits for hold (0.1.1), achieved by nobody"; "lift (0.1) needs
/// capability 'arm' that no robot has"; "b (0.1) waits for precondition 'door_open'").
std::vector<std::string> stall_reasons(const std::vector<leaf_block>& blocks, const task_tree& tree,
                                       const std::vector<std::string>& robot_ids);

}  // namespace teamtree::task
