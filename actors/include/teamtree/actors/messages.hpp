#pragma once
// Messages between the actors of a run: plain structs with inspect() naming every field,
// all registered in one place (register_messages). Node indexes are positions in the task
// table, equal on every robot of a team (same fingerprint).

#include <caf/all.hpp>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "teamtree/task/activation.hpp"
#include "teamtree/task/choice.hpp"

namespace teamtree::task {
// Task-model types that travel in messages (found by argument-dependent lookup).
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, leaf_block& x) {
  return f(caf::meta::type_name("leaf_block"), x.node, x.robot, x.kind, x.detail);
}
}  // namespace teamtree::task

namespace teamtree::actors {

/// The run → the virtual clock: nothing is in flight.
using quiescent_atom = caf::atom_constant<caf::atom("quiescent")>;

/// How the task ended on a robot's view, and for a run.
enum class task_outcome : std::uint8_t { done, failed, stalled };
std::string to_string(task_outcome o);

/// A leaf on its robot: not running; running and making progress (a timer or a job of its
/// behavior is pending); running with nothing pending (a maintenance behavior holding its
/// condition, a condition behavior waiting for the world); running but paused (its WHILE's
/// condition is lost, or a joint behavior short of agents).
enum class leaf_phase : std::uint8_t { idle, working, holding, paused };
std::string to_string(leaf_phase p);

/// A robot for its teammates: runs nothing (takes part in spreading ties), runs something that
/// makes progress, or only holds or waits (the stall watchdog needs the difference).
/// What a robot does, as its teammates see it. `starting`: a robot process still meeting its
/// team (its join wait): linked, but it takes nothing yet, so it holds no place in spreading.
enum class robot_activity : std::uint8_t { idle, working, holding, starting };
std::string to_string(robot_activity a);

/// Parent → child (and robot → root): the activation level and whether it may run now.
struct activation_msg {
  double level = 0;
  bool enabled = false;
  /// The child's last report (status_msg::seq) the parent had when it chose this. A withdrawal
  /// (level 0) chosen before the parent knew that the child had started is stale: the child
  /// keeps running until the parent, answering the start, says again (docs/semantics.md §3).
  std::uint32_t seen = 0;
  /// Real clock: a run under this activation may not complete yet — an OR above keeps it while
  /// a teammate has not answered its choice or works on a later alternative (task/or_choices.hpp).
  bool hold = false;
};

/// Child → parent (and root → robot), on change: the child's team view.
struct status_msg {
  std::int32_t slot = 0;  // the child's place among its parent's children
  task::node_status status = task::node_status::inactive;
  bool active_here = false;
  bool active_elsewhere = false;
  bool achieved = false;
  double remaining = 0;
  std::string fail_path;    // FAILED only: the failing nodes, outermost first
  bool progressed = false;  // part of it is DONE (task::child_view::progressed)
  std::uint32_t seq = 0;    // numbers the node's reports to its parent, from 1
  bool held_here = false;   // DONE through this robot's work (task::child_view::held_here)
  /// Real clock: a start under the node asks for the parent's answer, given however the view
  /// stands (docs/semantics.md §3, "A start the parent has not seen").
  bool asks = false;
};

/// The report of a node in slot `slot` whose team view is `v`, numbered `seq`.
inline status_msg status_of(std::int32_t slot, const task::child_view& v, std::uint32_t seq) {
  status_msg m;
  m.slot = slot;
  m.status = v.status;
  m.active_here = v.active_here;
  m.active_elsewhere = v.active_elsewhere;
  m.achieved = v.achieved;
  m.remaining = v.remaining;
  m.progressed = v.progressed;
  m.seq = seq;
  m.held_here = v.held_here;
  return m;
}

/// The team view a status_msg reports (status_of's inverse).
inline task::child_view view_of(const status_msg& m) {
  task::child_view v;
  v.status = m.status;
  v.active_here = m.active_here;
  v.active_elsewhere = m.active_elsewhere;
  v.achieved = m.achieved;
  v.remaining = m.remaining;
  v.progressed = m.progressed;
  v.held_here = m.held_here;
  return v;
}

/// Robot → goal: the robot decided to go on elsewhere after a step under this goal; release
/// what it held here (task/between_steps.hpp).
struct let_go_msg {
  std::int32_t node = 0;
  /// The robot went on under this goal's parent (a start there is on its way): the goal's
  /// INACTIVE is held by its parent until that start's ACTIVE supersedes it.
  bool handed_over = false;
};

/// Robot → each of its leaves, before it explains a stall: tell me your whole state (a leaf
/// tells its level while not enabled only so, not at each change: a THEN's next step sees the
/// task coming at every step, and only a stall's explanation reads it).
using leaf_ask_atom = caf::atom_constant<caf::atom("tt_lask")>;

/// Leaf → robot, on change: what the arbiter needs to know of the leaf.
struct leaf_msg {
  std::int32_t node = 0;
  double level = 0;
  bool enabled = false;
  task::node_status status = task::node_status::inactive;
  leaf_phase phase = leaf_phase::idle;
  std::uint64_t order = 0;   // the last start order the leaf has handled (start_msg::order)
  bool full = false;         // joint: max_agents peers are engaged
  std::int32_t engaged = 0;  // joint: peers engaged in it
  // Exclusive: the peers' claims, so that the robot can tell whether it may contest them.
  bool claims = false;
  double claim_score = 0;  // of the strongest claim
  std::int32_t claim_robot = 0;
  double claim_since = 0;    // of the oldest claim
  bool answers_ask = false;  // the answer to leaf_ask_atom
};

/// Node copy → its peer copies on the other robots (docs/semantics.md §4), on change:
///   DONE (level 0): peers adopt it; FAILED (0): likewise; ACTIVE exclusive (0): claimed;
///   ACTIVE shared or joint (a): peers add a; INACTIVE (0), once, when it leaves ACTIVE;
///   a maintenance leaf's claim also says whether its condition is achieved.
struct peer_msg {
  std::int32_t node = 0;
  std::int32_t robot = 0;
  task::node_status status = task::node_status::inactive;
  double level = 0;
  double score = 0;         // the claimant's level × suitability, for the §5 verdict
  double since = 0;         // world time the claim began
  bool achieved = false;    // maintenance: the condition holds there
  bool sync = false;        // the whole state, sent on (re)linking; INACTIVE when nothing to tell
  std::string reason = {};  // FAILED: why, so every robot's report can say it (≤ max_peer_reason)
  /// An OR copy (real clock): the alternative it works on (-1: none; task/or_choices.hpp),
  /// numbered by `since`, which its teammates' answers (peer_ack_msg) echo.
  std::int32_t choice = -1;
};

/// A behavior node's copy → a teammate's copy that claimed it: "your claim (the run that began
/// at `since`) has reached me"; an OR copy's likewise for a teammate's choice (peer_msg::choice). One
/// connection between two processes keeps its order, so every claim this copy made before it is known to the
/// claimant once it arrives: a run across processes completes only when every linked teammate has answered
/// its claim.
struct peer_ack_msg {
  std::int32_t node = 0;
  std::int32_t robot = 0;  // who answers
  double since = 0;        // the claim's start, as the claim said it
};

/// A peer's failure reason is cut to this many bytes when sent, and refused when longer.
inline constexpr std::size_t max_peer_reason = 1024;

/// A peer message that may be taken in by node `me` of a team of `team_size`: its node, a
/// teammate's index, a status in range and finite numbers. Anything else is bad input.
bool well_formed(const peer_msg& m, std::int32_t me, std::int32_t team_size);

/// Robot → its leaves after this process was frozen: hold back every completion until each of
/// these teammates has sent its state again (a sync peer_msg), or quarantine_over_msg says stop
/// waiting (force: the deadline passed, the missing teammates are presumed gone).
struct quarantine_msg {
  std::vector<std::int32_t> awaiting;
};
struct quarantine_over_msg {
  bool force = false;
};

/// Driver → robot → its leaves, in a team across processes, before go: the teammates linked
/// while this robot met the team. Each tells every node its whole state (our hello asked for
/// it), and a leaf starts and completes nothing until each has — or until the robot's deadline
/// (quarantine_over_msg{force}). A robot that restarts (or joins a running team) must not redo
/// what was finished, nor take what a teammate holds, because its decision was quicker than
/// the team's news.
struct await_state_msg {
  std::vector<std::int32_t> robots;
};
/// Robot → itself: the wait of await_state_msg is over (those missing are presumed gone). It
/// ends no freeze's quarantine: a process frozen meanwhile gets this late, maybe first.
using state_wait_over_atom = caf::atom_constant<caf::atom("tt_swover")>;

/// Robot → node: the copies of this node on another robot (across processes) are reached
/// through that robot's courier, which hands them what they are sent; the node tells its
/// copy its whole state at once (a robot that joins or comes back learns what is done and
/// claimed).
struct peer_link_msg {
  std::int32_t robot = 0;
  caf::actor node;  // the teammate's courier
  /// Also a state with nothing to tell (INACTIVE): the copy waits for it (after its freeze, or
  /// ours). On a first link nothing said means INACTIVE, and a team of R processes would send
  /// R²·nodes messages to say so.
  bool full = false;
};

/// Robot → its behavior node: this robot completed the node in an earlier run of its process
/// (the world remembers it: a restart after the team had finished and left). DONE, adopted.
struct done_before_msg {
  std::int32_t node = 0;
};
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, done_before_msg& x) {
  return f(caf::meta::type_name("done_before_msg"), x.node);
}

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
  caf::actor courier;  // its nodes' peer messages go there
  bool full = false;   // every node tells its whole state (peer_link_msg::full)
};

/// Robot → its teammates, on change: what it is doing (idle robots take part in spreading
/// ties, §5; the stall watchdog waits while anyone is working).
struct robot_state_msg {
  std::int32_t robot = 0;
  robot_activity activity = robot_activity::idle;
};

/// Driver → robot (a team across processes): these teammates have linked with the whole team
/// and start with it (before go, and for each that does so later): until their own word that
/// they are idle arrives, they take part in spreading ties.
struct team_ready_robots_msg {
  std::vector<std::int32_t> robots;
};

/// Robot → leaf: start the behavior; or stop it (abort).
struct start_msg {
  std::int32_t node = 0;
  std::uint64_t order = 0;                    // numbers the robot's starts: the leaf's reports say
                                              // which it has seen, so a report older than a start
                                              // does not release what the start holds
  std::vector<std::string> world_true;        // the predicates that hold, as the robot knows them
  double suitability = 1;                     // this robot's, for conflicts with peers
  std::map<std::string, std::string> values;  // the world's values as JSON, as the robot knows them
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
/// A world value (docs/semantics.md §6 "World values"), as JSON text: a write to the world and, the same
/// message, the update the world sends its subscribers.
struct world_value_msg {
  std::string name;
  std::string json;
};
/// World → subscriber in another process, after the whole state it sends on each subscription:
/// a robot back from a freeze knows then what the world remembers (the team's DONE).
using world_synced_atom = caf::atom_constant<caf::atom("tt_wsync")>;
/// Hub → robot (docs/controller-protocol.md): its controllers changed; a person claims a leaf
/// (its node id follows).
using controllers_atom = caf::atom_constant<caf::atom("tt_ctrls")>;
using person_claim_atom = caf::atom_constant<caf::atom("tt_pclaim")>;
/// What robots say to the world: the world actor itself (sim::world_actor) or, in a robot
/// process, its proxy for the world in another process (net::world_proxy).
using world_api = caf::typed_actor<caf::reacts_to<world_subscribe_msg>, caf::reacts_to<world_set_msg>,
                                   caf::reacts_to<world_value_msg>>;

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

/// Clock → robots at a stall, and the robots' answer: what blocks each wanted leaf there.
struct explain_msg {};
struct explanation_msg {
  std::int32_t robot = 0;
  std::vector<task::leaf_block> blocks;
};

/// Robot → run driver: the task ended on this robot's view.
struct task_end_msg {
  std::int32_t robot = 0;
  task_outcome outcome = task_outcome::done;
  std::string reason;
};

/// Any thread → leaf: run `fn` inside the leaf, in the run `generation` if it is still on
/// (behavior_context::inbox). Never leaves the process.
struct closure_msg {
  std::uint64_t generation = 0;
  std::shared_ptr<std::function<void()>> fn;
};

/// A blocking job's result, worker → leaf; wall_s is how long it took.
struct job_done_msg {
  std::uint64_t token = 0;
  bool failed = false;
  std::string reason;
  double wall_s = 0;
};

template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, activation_msg& x) {
  return f(caf::meta::type_name("activation_msg"), x.level, x.enabled, x.seen, x.hold);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, status_msg& x) {
  return f(caf::meta::type_name("status_msg"), x.slot, x.status, x.active_here, x.active_elsewhere,
           x.achieved, x.remaining, x.fail_path, x.progressed, x.seq, x.held_here, x.asks);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, let_go_msg& x) {
  return f(caf::meta::type_name("let_go_msg"), x.node, x.handed_over);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, leaf_msg& x) {
  return f(caf::meta::type_name("leaf_msg"), x.node, x.level, x.enabled, x.status, x.phase, x.order, x.full,
           x.engaged, x.claims, x.claim_score, x.claim_robot, x.claim_since, x.answers_ask);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, peer_msg& x) {
  return f(caf::meta::type_name("peer_msg"), x.node, x.robot, x.status, x.level, x.score, x.since, x.achieved,
           x.sync, x.reason, x.choice);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, peer_ack_msg& x) {
  return f(caf::meta::type_name("peer_ack_msg"), x.node, x.robot, x.since);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, quarantine_msg& x) {
  return f(caf::meta::type_name("quarantine_msg"), x.awaiting);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, quarantine_over_msg& x) {
  return f(caf::meta::type_name("quarantine_over_msg"), x.force);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, await_state_msg& x) {
  return f(caf::meta::type_name("await_state_msg"), x.robots);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, peer_link_msg& x) {
  return f(caf::meta::type_name("peer_link_msg"), x.robot, x.node, x.full);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, peer_lost_msg& x) {
  return f(caf::meta::type_name("peer_lost_msg"), x.robot, x.finished);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, team_link_msg& x) {
  return f(caf::meta::type_name("team_link_msg"), x.robot, x.robot_actor, x.courier, x.full);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, robot_state_msg& x) {
  return f(caf::meta::type_name("robot_state_msg"), x.robot, x.activity);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, team_ready_robots_msg& x) {
  return f(caf::meta::type_name("team_ready_robots_msg"), x.robots);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, start_msg& x) {
  return f(caf::meta::type_name("start_msg"), x.node, x.order, x.world_true, x.suitability, x.values);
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
typename Inspector::result_type inspect(Inspector& f, world_value_msg& x) {
  return f(caf::meta::type_name("world_value_msg"), x.name, x.json);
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
  return f(caf::meta::type_name("explanation_msg"), x.robot, x.blocks);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, task_end_msg& x) {
  return f(caf::meta::type_name("task_end_msg"), x.robot, x.outcome, x.reason);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, job_done_msg& x) {
  return f(caf::meta::type_name("job_done_msg"), x.token, x.failed, x.reason, x.wall_s);
}

/// The world remembers the team's DONE across processes: a robot that completes a behavior
/// sets the world predicate "teamtree.done/NODE/ROBOT". A robot frozen or cut off until its
/// teammates had finished and left finds it there when it resubscribes, instead of redoing the
/// work alone (docs/semantics.md §8). The prefix is task::limits::reserved_name_prefix: no task
/// may name a predicate so.
std::string done_mark(std::int32_t node, std::int32_t robot);
/// Node and robot of a done mark; false for any other predicate.
bool parse_done_mark(const std::string& predicate, std::int32_t& node, std::int32_t& robot);

/// A teammate's state that may be taken in by a team of `team_size`.
bool well_formed(const robot_state_msg& m, std::int32_t team_size);

/// Registers every message type of this module with the actor system's config.
void register_messages(caf::actor_system_config& cfg);

/// The virtual clock's interface (sim::virtual_clock): the run tells it when it falls quiet;
/// leaves schedule and unschedule their timers; robots say what they decided and, at a stall,
/// what blocks them.
using clock_api = caf::typed_actor<caf::reacts_to<quiescent_atom>, caf::reacts_to<schedule_msg>,
                                   caf::reacts_to<unschedule_msg>, caf::reacts_to<decided_msg>,
                                   caf::reacts_to<explanation_msg>>;

}  // namespace teamtree::actors

// Local only: a closure cannot be serialized, and never has to be.
CAF_ALLOW_UNSAFE_MESSAGE_TYPE(teamtree::actors::closure_msg)
