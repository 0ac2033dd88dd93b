#pragma once
// Messages between the actors of a run: plain structs with inspect() naming every field,
// all registered in one place (register_messages). Node indexes are positions in the task
// table, equal on every robot of a team (same fingerprint).

#include <caf/all.hpp>
#include <cstdint>
#include <string>
#include <vector>

namespace teamtree::actors {

/// Parent → child (and robot → root): the activation level and whether it may run now.
struct activation_msg {
  double level = 0;
  bool enabled = false;
};

/// Child → parent (and root → robot), on change: the child's team view.
struct status_msg {
  std::int32_t slot = 0;     // the child's place among its parent's children
  std::uint8_t status = 0;   // task::node_status
  bool active_here = false;
  bool active_elsewhere = false;
  bool achieved = false;
  double remaining = 0;
  std::string fail_path;     // FAILED only: the failing nodes, outermost first
};

/// Leaf → robot, on change: what the arbiter needs to know of the leaf.
struct leaf_msg {
  std::int32_t node = 0;
  double level = 0;
  bool enabled = false;
  std::uint8_t status = 0;
  bool claimed = false;   // a peer holds it (exclusive)
  bool running = false;   // its behavior runs on this robot
};

/// Node copy → its peer copies on the other robots (DESIGN.md §4), on change:
///   DONE (level 0): peers adopt it; FAILED (0): likewise; ACTIVE exclusive (0): claimed;
///   ACTIVE shared or joint (a): peers add a; INACTIVE (0), once, when it leaves ACTIVE.
struct peer_msg {
  std::int32_t node = 0;
  std::int32_t robot = 0;
  std::uint8_t status = 0;
  double level = 0;
  double suitability = 0;  // of the claimant, for the §5 conflict rule
};

/// Robot → node: a peer copy of this node on another robot, reached directly (across
/// processes); the node tells it its whole state at once (a robot that joins or comes back
/// learns what is done and claimed).
struct peer_link_msg {
  std::int32_t robot = 0;
  caf::actor node;
};

/// A robot was lost (process died, connection timed out): its claims are dropped, its DONE
/// results stay. Link → robot → every node.
struct peer_lost_msg {
  std::int32_t robot = 0;
  bool finished = false;  // it ended normally (its task was done), rather than being lost
};

/// Link → robot: a teammate in another process passed the handshake.
struct team_link_msg {
  std::int32_t robot = 0;
  caf::actor robot_actor;
  std::vector<caf::actor> nodes;  // its node directory, by node index
};

/// Robot → its teammates, on change: whether it runs nothing (for spreading ties, §5).
struct robot_idle_msg {
  std::int32_t robot = 0;
  bool idle = true;
};

/// Robot → leaf: start the behavior; or stop it (abort).
struct start_msg {
  std::int32_t node = 0;
  std::vector<std::string> world_true;  // the predicates that hold, as the robot knows them
  double suitability = 1;               // this robot's, for conflicts with peers
};
struct abort_msg {
  std::int32_t node = 0;
  std::string why;
};

/// Clock → actor: a timer scheduled by the actor came due.
struct timer_msg {
  std::uint64_t token = 0;
};

/// Actor → virtual clock: call me back at world time `at`. key orders events of one instant.
struct schedule_msg {
  double at = 0;
  caf::actor target;
  std::int64_t key_robot = 0;
  std::int64_t key_node = 0;
  std::uint64_t token = 0;
};
struct unschedule_msg {
  caf::actor target;
  std::uint64_t token = 0;
};

/// Robot/world: a write to the world and the update the world sends its subscribers.
struct world_set_msg {
  std::string predicate;
  bool value = false;
};
struct world_update_msg {
  std::string predicate;
  bool value = false;
};
struct world_subscribe_msg {
  caf::actor subscriber;
};

/// Virtual clock → robots: decide (compute choices at a quiescent point), then act on them.
struct decide_msg {
  std::uint64_t round = 0;
};
struct act_msg {
  std::uint64_t round = 0;
};
/// Robot → virtual clock: the answer to decide.
struct decided_msg {
  std::int32_t robot = 0;
  bool changed = false;
  double score = 0;  // of its best choice: the better-placed robot acts first
};

/// Clock → robots at a stall, and the robots' answer: what each blocked node waits for.
struct explain_msg {};
struct explanation_msg {
  std::int32_t robot = 0;
  std::vector<std::string> waits;
};

/// Robot → run driver: the task ended on this robot's view.
struct task_end_msg {
  std::int32_t robot = 0;
  std::uint8_t outcome = 0;  // 0 done, 1 failed, 2 stalled
  std::string reason;
};

/// A blocking job's result, worker → leaf.
struct job_done_msg {
  std::uint64_t token = 0;
  bool failed = false;
  std::string reason;
};

template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, activation_msg& x) {
  return f(caf::meta::type_name("activation_msg"), x.level, x.enabled);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, status_msg& x) {
  return f(caf::meta::type_name("status_msg"), x.slot, x.status, x.active_here, x.active_elsewhere,
           x.achieved, x.remaining, x.fail_path);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, leaf_msg& x) {
  return f(caf::meta::type_name("leaf_msg"), x.node, x.level, x.enabled, x.status, x.claimed, x.running);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, peer_msg& x) {
  return f(caf::meta::type_name("peer_msg"), x.node, x.robot, x.status, x.level, x.suitability);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, peer_link_msg& x) {
  return f(caf::meta::type_name("peer_link_msg"), x.robot, x.node);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, peer_lost_msg& x) {
  return f(caf::meta::type_name("peer_lost_msg"), x.robot, x.finished);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, team_link_msg& x) {
  return f(caf::meta::type_name("team_link_msg"), x.robot, x.robot_actor, x.nodes);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, robot_idle_msg& x) {
  return f(caf::meta::type_name("robot_idle_msg"), x.robot, x.idle);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, start_msg& x) {
  return f(caf::meta::type_name("start_msg"), x.node, x.world_true, x.suitability);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, abort_msg& x) {
  return f(caf::meta::type_name("abort_msg"), x.node, x.why);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, timer_msg& x) {
  return f(caf::meta::type_name("timer_msg"), x.token);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, schedule_msg& x) {
  return f(caf::meta::type_name("schedule_msg"), x.at, x.target, x.key_robot, x.key_node, x.token);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, unschedule_msg& x) {
  return f(caf::meta::type_name("unschedule_msg"), x.target, x.token);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, world_set_msg& x) {
  return f(caf::meta::type_name("world_set_msg"), x.predicate, x.value);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, world_update_msg& x) {
  return f(caf::meta::type_name("world_update_msg"), x.predicate, x.value);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, world_subscribe_msg& x) {
  return f(caf::meta::type_name("world_subscribe_msg"), x.subscriber);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, decide_msg& x) {
  return f(caf::meta::type_name("decide_msg"), x.round);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, act_msg& x) {
  return f(caf::meta::type_name("act_msg"), x.round);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, decided_msg& x) {
  return f(caf::meta::type_name("decided_msg"), x.robot, x.changed, x.score);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, explain_msg&) {
  return f(caf::meta::type_name("explain_msg"));
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, explanation_msg& x) {
  return f(caf::meta::type_name("explanation_msg"), x.robot, x.waits);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, task_end_msg& x) {
  return f(caf::meta::type_name("task_end_msg"), x.robot, x.outcome, x.reason);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, job_done_msg& x) {
  return f(caf::meta::type_name("job_done_msg"), x.token, x.failed, x.reason);
}

/// Registers every message type of this module with the actor system's config.
void register_messages(caf::actor_system_config& cfg);

}  // namespace teamtree::actors
