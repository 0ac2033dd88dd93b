#pragma once
// The state of a behavior node actor (behavior_node.cpp): private to the actors library.

#include <caf/all.hpp>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "node_context.hpp"
#include "stale_withdrawal.hpp"
#include "teamtree/actors/messages.hpp"
#include "teamtree/behaviors/behavior.hpp"
#include "teamtree/task/peers.hpp"

namespace teamtree::actors {

class leaf_context;

/// Where a behavior node's run stands: none; running (maybe paused); confirming — the
/// behavior succeeded and waits before it is DONE: out the claim window (an early success, real
/// clock), or for the verdict on a claim it contested.
enum class run_phase : std::uint8_t { none, running, confirming };

/// After a freeze, or while meeting the team (docs/semantics.md §8): the teammates whose state
/// a leaf waits for, those whose whole state has come, and what came meanwhile, held back.
/// Apart from its leaf: a team in one process never needs it, and 10,000 robots × 100 nodes
/// would carry its 300 bytes a node for nothing.
struct leaf_sync {
  std::set<int> awaiting;
  std::vector<bool> synced_from;  // by robot: its whole state has come since we started
  std::optional<start_msg> start;
  std::vector<std::uint64_t> timers;
  std::vector<job_done_msg> jobs;
  std::vector<std::shared_ptr<std::function<void()>>> closures;  // from outside (inbox)
  bool release = false;  // a release (maintenance ends done) came meanwhile
  bool confirm = false;  // an early success's claim window ended meanwhile
};

struct leaf_state {
  static inline const char* name = "teamtree.behavior";
  node_context_ptr ctx;
  task::node_index me = 0;
  task::activation input;
  task::node_status status = task::node_status::inactive;
  // A run: started, possibly paused for either of two reasons (both may hold at once),
  // possibly holding its condition.
  run_phase phase = run_phase::none;
  bool running() const { return phase != run_phase::none; }
  bool suspended = false;    // WHILE's condition lost: not enabled
  bool waiting = false;      // joint: short of agents
  bool impl_paused = false;  // the behavior is paused (suspended or waiting)
  bool achieved = false;     // maintenance: its condition holds here
  double suitability = 1;    // this robot's, from the arbiter
  double score = 0;          // level × suitability when the run started: our rank's score
  double started_at = 0;
  std::uint64_t order = 0;  // the last start order handled
  // What a success waits for before it counts (run_phase::confirming, awaiting_answers):
  //  - the teammates whose claims this run contested when it started (task::may_contest),
  //    until each has withdrawn, or has ended it first (adopted as DONE);
  //  - with the real clock, the teammates that have not yet answered this run's claim
  //    (peer_ack_msg): until then a claim they made unaware of ours may still be on its way;
  //  - with the real clock, the parent's answer to the start (start_answered): the robot may
  //    have started the run from a view the parent had yet to correct.
  std::vector<int> contested;
  std::vector<int> unanswered;
  bool awaiting_answers = false;
  //  - with the real clock, an OR above that holds it (activation_msg::hold, task/or_choices.hpp).
  std::uint32_t parent_seen = 0;  // the latest stamp of the parent's activations
  bool hold = false;              // the parent's last activation said: hold
  int failures = 0;
  std::string fail_reason;
  int attempts = 0;
  std::unique_ptr<behaviors::behavior> impl;
  std::unique_ptr<leaf_context> run;          // the context of the current run
  std::map<std::string, bool> world;          // the robot's view, while running
  std::map<std::string, std::string> values;  // and of the world's values, as JSON
  world_api world_actor;
  // What was last reported, so that only changes are sent. Before the first report the parent
  // and the robot hold the view an idle leaf has (the parent: the leaf's whole work still to
  // do), so a first report that says nothing new is not sent (a later step's leaf, given its
  // not-enabled level, would tell both).
  task::child_view last_view;
  leaf_msg last_leaf;
  bool leaf_reported = true;
  report_numbers reports;                    // numbers the reports to the parent (stale_withdrawal.hpp)
  std::optional<task::activation> withheld;  // a stale withdrawal (stale_withdrawal.hpp)
  task::peer_state peers;
  task::peer_news told;
  peer_links links;  // peer copies in other processes
  bool remaining_matters = false;
  std::unique_ptr<leaf_sync> sync;  // made at first need (sync_of)
  int done_by = -1;                 // the teammate whose DONE we adopted: the world hears it if it is lost
  ~leaf_state();
};

using leaf_ptr = caf::stateful_actor<leaf_state>*;

inline leaf_sync& sync_of(leaf_state& st) {
  if (!st.sync) st.sync = std::make_unique<leaf_sync>();
  return *st.sync;
}

inline const task::behavior_spec& spec_of(const leaf_state& st) {
  return st.ctx->tree->at(st.me).behavior;
}
inline bool is_exclusive(const leaf_state& st) {
  return st.ctx->tree->at(st.me).collab == task::collaboration::exclusive;
}

// What a leaf tells (leaf_report.cpp): its peer copies, its parent and its robot, each what is
// news for it. robot_word::later: the robot's word waits for the next report of this handler (a
// start tells the robot once, after the behavior's start(), not also just before it).
enum class robot_word { now, later };
void report(leaf_ptr self, robot_word robot = robot_word::now);
/// What the robot hears of the leaf (report's last part), when it is news or `asked`.
void tell_robot(leaf_ptr self, bool asked);
/// Why this leaf failed, as a teammate's report will say it (bounded: a peer refuses longer).
std::string peer_reason(const leaf_state& st);

// What a success waits for, and the answers to teammates' claims (leaf_answers.cpp).
bool completion_open(const leaf_state& st);
bool wants_answer(const leaf_state& st, const peer_msg& m);
void answer_claim(leaf_ptr self, const peer_msg& m);
void drop_unanswered(leaf_state& st, int robot);

// What a run's context tells its leaf (behavior_node.cpp).
void on_run_succeeded(leaf_ptr self);
void on_run_failed(leaf_ptr self, std::string reason);
void on_run_achieved(leaf_ptr self, bool holds);

}  // namespace teamtree::actors
