#pragma once
// The sequential model behind oracle::run (oracle.hpp), in the order of docs/semantics.md:
// its state and its steps here; oracle_model.cpp sets it up, runs the instants of §7 and the
// reactions of running leaves; oracle_views.cpp derives the team views and activations
// (§2, §3); oracle_choosing.cpp chooses and starts (§5). Section numbers are that page's.
//
// State: per robot and leaf a copy (running, suspended, progress, attempts, maintain phase);
// the world's predicates; a queue of scheduled events. Everything a node's parent sees (its
// team view, §2) and every activation (§3) is recomputed from that state; after every act or
// event the reactions of running leaves (abort, release, suspend, resume, adopt DONE) are applied
// until nothing changes: that is the quiescent point of the runtime (§7).

#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "oracle.hpp"

namespace teamtree::oracle::detail {

using task::collaboration;
using task::node_index;
using task::node_kind;

enum class status { inactive, active, done, failed };
enum class leaf_kind { timed, condition, maintain };

struct activation {
  double a = 0;
  bool e = false;
};

/// One robot's copy of one leaf.
struct copy_state {
  bool running = false;
  bool suspended = false;    // not enabled (§3)
  bool progressing = false;  // a timer is pending
  bool waiting = false;      // joint, fewer than min_agents engaged (§5)
  bool done = false;         // own status DONE
  bool failed = false;       // own status FAILED
  double work_left = 0;      // world seconds of work at speed 1
  double seg_start = 0;
  std::uint64_t timer = 0;  // token of the pending timer, 0 for none
  double timer_at = 0;
  int starts = 0;
  int failures = 0;
  bool achieved = false;  // maintain: condition achieved and reported
  bool working = false;   // maintain: making or restoring its condition
};

struct leaf_info {
  leaf_kind kind = leaf_kind::timed;
  double duration = 1;
  std::vector<task::literal> pre, eff;
  std::set<std::string> res;
  bool joint = false;
  int min_agents = 1, max_agents = 1;
  double failure_rate = 0;
  int max_retries = 2;
  std::string cond;
  double urgency = 0;
  int able = 0;  // robots with its capabilities
};

struct event_key {
  double t;
  int robot;
  int node;
  std::uint64_t token;
  bool operator<(const event_key& o) const {
    if (t != o.t) return t < o.t;
    if (robot != o.robot) return robot < o.robot;
    if (node != o.node) return node < o.node;
    return token < o.token;
  }
};

struct choice_item {
  node_index n;
  double score;
};

class model {
 public:
  model(const task::scenario_spec& s, const options& o);

  result run();

 private:
  // ---------------------------------------------------------------- views (§2, §3)

  bool holds(const std::string& p) const;
  bool holds(const task::literal& l) const;

  void compute_views();

  status goal_status(int r, node_index n) const;

  /// §2: an exclusive goal yields to any peer's claim while it holds none itself, and to the
  /// claim of a peer with a lower robot index while it holds one.
  bool yields(int r, node_index n) const;

  bool active_elsewhere(int r, node_index n) const;

  void child_activations(int r, node_index n, double peers_add);

  /// §3 levels of joint nodes: the input plus the levels its ACTIVE peers report. A leaf acts on
  /// the activation it receives (§3 "A leaf receives its activation ...: level 0: the run is
  /// aborted"): with input level 0 it is withdrawn, whatever its peers add.
  double seen_level(int r, node_index n) const;

  // ---------------------------------------------------------------- reactions

  void trace(int r, node_index n, const std::string& ev, const std::string& detail = "");

  void credit(int r, node_index n);

  void stop_timer(int r, node_index n);

  void end_run(int r, node_index n);

  void succeed(int r, node_index n);

  /// §2 between steps: robot r has decided; every goal under which it runs nothing, and has
  /// started nothing in this decision (`started`: a start that ended at once counts), lets go of
  /// what its children held.
  bool let_go(int r, const std::set<node_index>& started = {});

  void world_set(const std::string& p, bool v);

  void propagate();

  void update_progress();

  void deliver(const event_key& k);

  void check_end();

  void give_up(const std::string& why);

  // ---------------------------------------------------------------- choosing (§5)

  bool runs_nothing(int r) const;

  bool claimed(int r, node_index n) const;

  std::vector<choice_item> choose(int r) const;

  /// Two leaves under different children of one OR (their nearest common ancestor is an OR).
  bool alternatives(node_index a, node_index b) const;

  node_index common_ancestor(node_index a, node_index b) const;

  bool start(int r, node_index n);

  void rounds();

  const task::scenario_spec& s_;
  options opt_;
  task::task_tree tree_;
  std::vector<task::robot_spec> robots_;
  int R_ = 0, N_ = 0;
  std::uint64_t seed_ = 1;
  std::vector<leaf_info> leaf_;
  std::vector<double> cp_;
  std::vector<std::vector<double>> suit_;
  std::vector<std::vector<char>> capable_;
  std::vector<std::vector<copy_state>> c_;
  std::vector<std::vector<status>> status_;
  std::vector<std::vector<char>> gclaim_;  // exclusive goals: claimed on this robot (§2)
  std::vector<std::vector<char>> held_;    // DONE through this robot's work, held by its parent (§2)
  std::vector<std::vector<activation>> act_;
  std::vector<double> remaining_;
  std::vector<char> progressed_;  // part of it DONE (team view)
  std::vector<char> any_done_, any_failed_, achieved_;
  std::vector<int> nrunning_;
  std::map<std::string, bool> world_;
  std::set<event_key> queue_;
  double now_ = 0;
  std::uint64_t next_token_ = 1;
  bool ended_ = false;
  result res_;
};

}  // namespace teamtree::oracle::detail
