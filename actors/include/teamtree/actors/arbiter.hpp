#pragma once
// The per-robot choice of DESIGN.md §5, free of actors: which eligible leaves to start.
//
// Eligible: enabled with a level above 0, not DONE or FAILED, not claimed by a peer, not running,
// preconditions true, capabilities present, resources free. Highest score = level × suitability
// first; ties to the higher urgency, then the lower node index. Several start at once only when
// their resources do not overlap.

#include <set>
#include <string>
#include <vector>

#include "teamtree/task/task_tree.hpp"

namespace teamtree::actors {

struct candidate {
  task::node_index node = 0;
  double level = 0;
  bool enabled = false;
  bool finished = false;  // DONE or FAILED
  bool claimed = false;
  bool running = false;
  bool preconditions = true;
  bool capable = true;
  const std::vector<std::string>* resources = nullptr;
  double suitability = 1;
  double urgency = 0;
  const std::vector<std::string>* capabilities = nullptr;  // required of the robot
};

/// What a robot knows of its team for spreading ties (§5): who is idle, who can do what.
struct team_view {
  int me = 0;
  std::vector<bool> idle;                                     // by robot index
  std::vector<const std::vector<std::string>*> capabilities;  // by robot index
};

/// The leaves to start now, best first. With a team view, tied best leaves are spread: the idle
/// robots able to run them, in robot-id order, take them in node-id order, one each; a robot
/// whose place is past the last tied leaf takes nothing now (the others' claims will change
/// what it sees).
std::vector<task::node_index> choose(const std::vector<candidate>& leaves, std::set<std::string> busy_resources,
                                     const team_view* team = nullptr);

/// For a stall: what each leaf that is wanted now (enabled, level > 0) waits for.
std::vector<std::string> explain_waits(const std::vector<candidate>& leaves, const task::task_tree& tree,
                                       const std::string& robot_id,
                                       const std::vector<std::vector<std::string>>& false_preconditions,
                                       const std::vector<std::vector<std::string>>& missing_capabilities,
                                       const std::vector<std::string>& joint_short);

}  // namespace teamtree::actors
