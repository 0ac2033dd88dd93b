#pragma once
// What one node copy knows of its peer copies on the other robots (DESIGN.md §4), and what it
// last told them, so that it tells them only changes.

#include <cstdint>
#include <vector>

#include "teamtree/actors/messages.hpp"
#include "teamtree/task/activation.hpp"

namespace teamtree::actors {

class peer_view {
public:
  struct claim {
    int robot = 0;
    double level = 0;
    double suitability = 0;
  };

  /// Takes a peer's message; false when it changes nothing.
  bool apply(const peer_msg& m);
  /// Drops every claim of a robot that was lost or left; DONE results stay. Until it is linked
  /// again (revive), claims still in flight from it are ignored: nobody would drop them.
  bool drop_robot(int robot);
  void revive(int robot);

  bool done() const { return done_; }
  bool failed() const { return failed_; }
  const std::vector<claim>& claims() const { return claims_; }
  bool claimed() const { return !claims_.empty(); }
  /// Σ of the levels that ACTIVE shared or joint peers sent.
  double level_sum() const;
  /// The lowest robot index among the claims (INT_MAX when none).
  int first_claimant() const;

private:
  bool done_ = false;
  bool failed_ = false;
  std::vector<claim> claims_;  // sorted by robot
  std::vector<int> gone_;      // robots lost or left, not linked again
};

/// Peer copies reached directly (in other processes), by robot.
class peer_links {
public:
  /// False when that robot's copy was already linked (to the same actor).
  bool add(int robot, caf::actor node);
  void remove(int robot);
  const std::vector<std::pair<int, caf::actor>>& all() const { return links_; }

private:
  std::vector<std::pair<int, caf::actor>> links_;
};

/// The sending side: the last (status, level) told to the peers.
class peer_told {
public:
  /// True (and remembered) when (s, level) is news for the peers by the §4 rules: DONE and
  /// FAILED once, ACTIVE on entry (and on a level change for shared/joint), INACTIVE once on
  /// leaving ACTIVE, nothing while inactive.
  bool news(task::node_status s, double level);

private:
  task::node_status status_ = task::node_status::inactive;
  double level_ = 0;
};

}  // namespace teamtree::actors
