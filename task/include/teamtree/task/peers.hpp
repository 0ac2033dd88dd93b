#pragma once
// The peer rules of docs/semantics.md §4–§5 as pure functions: what one node copy knows of its
// copies on the other robots, what is news for them, and who wins when two robots hold the same
// node. The node actors call these; they hold no rule of their own.
//
//   a peer's report          → what it changes in this copy's team view (peer_state::apply)
//   DONE / FAILED at a peer  → adopted for good (DONE only grows)
//   ACTIVE at a peer         → a claim: (level, score, since, achieved)
//   INACTIVE at a peer       → its claim is dropped
//   a peer lost or left      → its claims are dropped, its DONE stays; late claims from it are
//                              ignored until it is linked again (revive)

#include <vector>

#include "teamtree/task/activation.hpp"

namespace teamtree::task {

/// One robot's rank for a node it holds or wants: the verdict of §5 compares these.
struct rank {
  double score = 0;  // level × suitability when it claimed (goals: 0)
  int robot = 0;     // index in the team, in robot-id order
};

/// The conflict verdict: the higher score wins, then the lower robot index. Both sides of a
/// conflict reach it from the two ranks alone, whatever order the claims arrived in.
bool outranks(const rank& a, const rank& b);

/// What a peer copy reports of itself (one §4 message).
struct peer_report {
  int robot = 0;
  node_status status = node_status::inactive;
  double level = 0;       // shared or joint: the level it adds; exclusive: 0
  double score = 0;       // its rank's score
  double since = 0;       // world time its claim began
  bool achieved = false;  // a maintenance leaf whose condition holds there
};

struct claim {
  int robot = 0;
  double level = 0;
  double score = 0;
  double since = 0;
  bool achieved = false;
  rank rank_of() const { return rank{score, robot}; }
};

/// What a robot's arbiter needs of a node's claims to decide whether it may contest them.
struct claims_summary {
  bool any = false;
  rank strongest;           // the claim that outranks the others
  double oldest_since = 0;  // the earliest claim's start
};

/// What one node copy knows of its peer copies.
class peer_state {
 public:
  /// Takes a peer's report; false when it changes nothing.
  bool apply(const peer_report& m);
  /// Drops the claim of a robot that was lost or left; its DONE stays. Until revive(), later
  /// claims from it are ignored (nobody would drop them).
  bool drop_robot(int robot);
  void revive(int robot);

  bool done() const { return done_; }
  bool failed() const { return failed_; }
  bool claimed() const { return !claims_.empty(); }
  const std::vector<claim>& claims() const { return claims_; }
  /// Some peer holding the node reports its maintained condition achieved.
  bool achieved() const;
  /// Σ of the levels that ACTIVE shared or joint peers sent.
  double level_sum() const;
  /// The claim that outranks every other (nullptr when none).
  const claim* strongest() const;
  claims_summary summary() const;
  /// The lowest robot index among the claims (INT_MAX when none).
  int first_claimant() const;

 private:
  bool done_ = false;
  bool failed_ = false;
  std::vector<claim> claims_;  // sorted by robot
  std::vector<int> gone_;      // robots lost or left, not linked again
};

/// The sending side: what was last told to the peers, so that only news is sent.
class peer_news {
 public:
  /// True (and remembered) when (s, level, achieved) is news by §4: DONE and FAILED once,
  /// ACTIVE on entry and on a change of level or achieved, INACTIVE once on leaving ACTIVE,
  /// nothing while inactive.
  bool news(node_status s, double level, bool achieved = false);

 private:
  node_status status_ = node_status::inactive;
  double level_ = 0;
  bool achieved_ = false;
};

/// An exclusive goal: whether this copy gives way to a peer's claim. It yields to any claim
/// while it holds none, and to a claim of a lower robot index while it holds one (goals have no
/// suitability: rank by robot index alone).
bool exclusive_goal_yields(const peer_state& peers, bool claimed_here, int me);

/// An exclusive behavior this robot runs: whether a peer's claim makes it abort (the peer
/// outranks it). Returns the winning claim, or nullptr when this robot keeps it.
const claim* exclusive_loser(const peer_state& peers, const rank& me);

/// May this robot start an exclusive behavior that peers hold? Only when it outranks every
/// claim and every claim is younger than the contest window (world seconds; 0: never): a claim
/// made within the time claims need to cross the team can still be contested by a better-placed
/// robot, so the verdict does not depend on who decided first.
bool may_contest(const claims_summary& claims, const rank& me, double now, double window);

/// A joint behavior this robot is engaged in: withdraw when more than max_agents are engaged
/// and at least max_agents of them outrank it; short of agents while fewer than min_agents are.
struct joint_verdict {
  bool withdraw = false;
  bool short_of_agents = false;
  int engaged = 1;
};
joint_verdict joint_engagement(const peer_state& peers, const rank& me, int min_agents, int max_agents);

}  // namespace teamtree::task
