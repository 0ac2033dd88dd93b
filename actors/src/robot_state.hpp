#pragma once
// The state of the robot actor (robot.cpp), private to the actors library, and what the files
// of the robot share: its reaction to a change, and its quarantine after a freeze
// (robot_quarantine.cpp).

#include <caf/all.hpp>
#include <chrono>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "node_context.hpp"
#include "teamtree/actors/messages.hpp"
#include "teamtree/actors/robot.hpp"
#include "teamtree/task/choice.hpp"

namespace teamtree::actors {

struct robot_leaf {
  task::node_index node = 0;
  leaf_msg last;
  bool capable = true;
  std::vector<std::string> missing_capabilities;
  double suitability = 1;
  double urgency = 0;
  int able_in_team = 1;  // robots of the team with the capabilities (joint: need min_agents)
  std::unique_ptr<behaviors::behavior> probe;  // asked for preconditions_hold
  std::string outside_kind;                    // carried out by a controller serving this kind ("": here)
  bool served = true;                          // …and one is connected
  bool person_claimed = false;                 // a person said "I'll do this one"
};

struct robot_state {
  static inline const char* name = "teamtree.robot";
  robot_config cfg;
  std::shared_ptr<node_context> ctx;
  std::vector<robot_leaf> leaves;
  std::vector<int> leaf_index;  // per node of the tree: its place in `leaves`, -1 for a goal
  /// The place of leaf `n` in `leaves`; -1 for a goal or a node not in the tree.
  int leaf_of(task::node_index n) const {
    return n >= 0 && static_cast<size_t>(n) < leaf_index.size() ? leaf_index[static_cast<size_t>(n)] : -1;
  }
  robot_leaf& leaf(task::node_index n) { return leaves[static_cast<size_t>(leaf_of(n))]; }
  std::set<size_t> wanted;  // leaves enabled with a level, not finished, not full (by place)
  std::map<size_t, std::chrono::steady_clock::time_point> wanted_since;
  // Leaves whose last report is working, and not idle (holding, paused or working): the robot's
  // activity without a pass over its leaves at every report.
  int leaves_working = 0;
  int leaves_busy = 0;
  std::map<std::string, bool> world;
  std::map<std::string, std::string> values;  // the world\'s values as JSON, as this robot knows them
  std::set<std::string> busy_resources;
  // Started leaves and the resources they hold, with the start order that took them: a report
  // of the leaf older than that order does not release them.
  struct hold {
    std::vector<std::string> resources;
    std::uint64_t order = 0;
    bool ran = false;  // its leaf has said it runs (a release before that is a refusal)
  };
  std::map<task::node_index, hold> held;
  // Leaves that ended DONE here and whose goals may still hold this robot
  // (task/between_steps.hpp): told to let go once the robot decides to go on elsewhere, and
  // forgotten once that is told at their root or a leaf runs under the goal that still holds.
  struct finished_leaf {
    task::node_index node = 0;
    task::node_index anchor = -1;  // the goal that may still hold it, until a start under it runs
    int told_depth = 1 << 30;      // the depth of the highest goal told to let go for it
  };
  std::vector<finished_leaf> finished_here;
  std::uint64_t orders = 0;
  std::vector<task::node_status> roots;
  std::vector<task::node_index> chosen;
  std::optional<std::chrono::steady_clock::time_point> last_end;
  bool decide_pending = false;  // real clock: a decision is due
  // A stall's explanation: the leaves yet to answer the robot's ask, and the explanations owed.
  size_t asks_out = 0;
  int explanations_owed = 0;
  size_t ready_nodes = 0;
  bool ended = false;
  task::team_availability team;
  robot_activity activity = robot_activity::idle;
  robot_activity announced = robot_activity::idle;  // across processes: what teammates were told
  std::set<int> ready_teammates;  // across processes: linked with the whole team (team_ready_robots_msg)
  std::vector<robot_activity> teammates;    // by index: what each last said
  std::map<int, caf::actor> remote_robots;  // teammates in other processes, by index
  caf::actor courier;                       // across processes: hands teammates' peer messages to our nodes
  std::set<int> left;                       // teammates that said bye (their task was done)
  // After a freeze: the teammates that have not linked again yet (docs/semantics.md §8).
  std::set<int> awaiting;
  std::uint64_t freezes = 0;
  bool freeze_window = false;  // from a freeze to its quarantine deadline
  // In that window, a teammate whose link had ended the quarantine was lost: the link was one
  // that died while we were frozen (the link had not heard yet). Nothing new starts until it
  // links again or the deadline passes.
  bool relinking = false;
  // Across processes, after a freeze or at the start: the world has not yet sent its whole
  // state (the DONE of teammates that may have finished and left meanwhile, or our own from an
  // earlier run of this process). Nothing new starts meanwhile.
  bool awaiting_world = false;
  bool world_synced = false;  // it has, once at least
  std::string person_state;   // a person's: the last `state` sent to their page
};

using robot_ptr = caf::stateful_actor<robot_state>*;

/// Something changed: decide (real clock: after the messages already queued).
void changed(robot_ptr self);

// Activity news to and from the team (robot_team_news.cpp).
/// Robot-level news to the team: in this process along the relay tree of the robot it is about
/// (m.robot; relay_tree.hpp), to robots in other processes straight.
void tell_team(robot_ptr self, const robot_state_msg& m);
/// Whether teammate r doing `a` takes a place in spreading ties (is idle). Once this robot has
/// started, so have its teammates still starting that had linked with the whole team (the team
/// starts together): their idle news may still be on the way, and a robot that left them no
/// place raced them for the same jobs. One still meeting its team takes nothing yet.
bool takes_part(const robot_state& st, int r, robot_activity a);
/// Robot-level state to the team, on change: idle robots take part in spreading ties, and the
/// stall watchdog waits while anyone works. Only what leaves confirm counts: a start that the
/// leaf refuses never makes news.
void update_activity(robot_ptr self);
/// Across processes: tells the team what it does now, if it has not told them yet.
void announce_activity(robot_ptr self);
/// A teammate's activity news: passed on first (one process), then noted.
void on_teammate_state(robot_ptr self, const robot_state_msg& m);

// Between steps (robot_between_steps.cpp, docs/semantics.md §2).
/// Having decided: tells the goals that still hold it after a finished step, where nothing it
/// runs or has just started goes on, to let go. Whether it told any.
bool let_go_elsewhere(robot_ptr self);
/// The leaf `running` runs: the finished steps whose holding goal it runs under are settled.
void settle_finished(robot_state& st, task::node_index running);

// Controllers and people (robot_outside.cpp, docs/controller-protocol.md).
/// At spawn: which leaves go outside, whether they are served; hears the hub's news.
void attach_outside(robot_ptr self);
/// The hub's controllers changed: what is served now.
void refresh_served(robot_ptr self);
/// A person claims the leaf `node` (an id).
void on_person_claim(robot_ptr self, const std::string& node);
/// A person's robot: tells their page what is asked of them, what they could take, what the
/// team does (when it changed).
void publish_person_state(robot_ptr self);

/// After a freeze (docs/semantics.md §8): quarantine until the team's and the world's state is
/// known again; `end_quarantine(force)` at the deadline; the world has sent its whole state.
void on_frozen(robot_ptr self, double gap);
void end_quarantine(robot_ptr self, bool force);
void on_world_synced(robot_ptr self);
void on_await_state(robot_ptr self, const await_state_msg& m);
void on_state_wait_over(robot_ptr self);

}  // namespace teamtree::actors
