#pragma once
// What the node actors of one robot share. Immutable once the robot has spawned them all.

#include <algorithm>
#include <caf/all.hpp>
#include <memory>
#include <string>
#include <vector>

#include "peer_links.hpp"
#include "teamtree/actors/messages.hpp"
#include "teamtree/actors/relay_tree.hpp"
#include "teamtree/actors/run_env.hpp"
#include "teamtree/actors/team_directory.hpp"
#include "teamtree/behaviors/controller_hub.hpp"
#include "teamtree/behaviors/registry.hpp"
#include "teamtree/task/task_tree.hpp"

namespace teamtree::actors {

/// Removes `robot` from a list of teammates still to answer; whether it was there.
inline bool drop_robot_from(std::vector<int>& robots, int robot) {
  auto it = std::find(robots.begin(), robots.end(), robot);
  if (it == robots.end()) return false;
  robots.erase(it);
  return true;
}

struct node_context {
  run_env* env = nullptr;
  std::shared_ptr<const task::task_tree> tree;
  int robot = 0;  // index in the team, in robot-id order
  std::string robot_id;
  double speed = 1.0;
  std::uint64_t seed = 1;
  const behaviors::registry* registry = nullptr;
  behaviors::controller_hub* hub = nullptr;  // the run's endpoint, if it has one
  bool person = false;                       // a person (kind human): served by their page
  caf::actor robot_actor;
  std::vector<caf::actor> nodes;  // by node index
  int team_size = 1;
  std::shared_ptr<const std::vector<task::robot_spec>> team;  // by index, for messages people read
  std::vector<double> initial_remaining;                      // per node: task::initial_remaining(tree)
  /// A team in one process: every robot's copies, by robot and node (null across processes).
  std::shared_ptr<const team_directory> directory;

  /// The parent of node i, or the robot for a root.
  const caf::actor& parent_of(task::node_index i) const {
    task::node_index p = tree->at(i).parent;
    return p < 0 ? robot_actor : nodes[static_cast<size_t>(p)];
  }
  /// The node's place among its parent's children (a root's among the roots).
  int slot_of(task::node_index i) const { return tree->at(i).slot; }
  /// Whether an OR lies above node i: only then does its remaining work matter upward
  /// (OR weighs its children by it), so only then is a change of it news for the parent.
  bool remaining_matters(task::node_index i) const;

  void trace(task::node_index node, std::string event, std::string detail = {}) const;
  /// The kind a controller must serve for leaf `i` to run here, or "" when it runs in the
  /// process: kind external (its base name), or any behavior of a person when the run has an
  /// endpoint.
  std::string outside_kind(task::node_index i) const;

  /// A robot's id for people ("#3" for an index outside the team).
  std::string robot_name(int index) const;

  /// A node actor's start, the same for goals and behaviors: ready for the robot, which
  /// starts no work before every node is.
  void enter_team(caf::event_based_actor* self) const;

  /// Whether node `me` takes peer message `m`: not its own, and well formed (a known node and
  /// robot, a status in range); bad input is named in the log and dropped. A message it takes
  /// in a team in one process is passed on first, along its origin's relay tree.
  template <class Self>
  bool takes(Self* self, task::node_index me, const peer_msg& m) const {
    if (!well_formed_peer(me, m)) return false;
    relay(self, m);
    return true;
  }

  /// Whether teammates answer claims and OR choices (peer_ack_msg): across processes, and in
  /// one process with the real clock — a loaded machine runs a copy late, and what it claimed
  /// before reading ours can come after a short run of ours has ended, as from another
  /// process. The virtual clock's robots decide at quiet points, where everything has arrived.
  bool answers_claims() const { return env->across_processes() || (!env->virtual_clock() && directory); }
  /// The teammates whose answers a new claim or choice of ours waits for: every linked copy
  /// across processes, every teammate in one process (none when claims are not answered).
  std::vector<int> answerers(const peer_links& links) const;
  /// Answers robot `to`'s claim or choice numbered `since` on node `me`, straight to its copy
  /// (in one process the claim came straight too: the real clock does not relay).
  template <class Self>
  void answer(Self* self, task::node_index me, int to, double since, const peer_links& links) const {
    peer_ack_msg a{me, robot, since};
    if (!env->across_processes()) {
      if (directory && to >= 0 && to < directory->robots()) env->send_peer(self, directory->node(to, me), a);
      return;
    }
    for (const auto& [r, node] : links.all())
      if (r == to) env->send_remote(self, node, a);
  }

  /// Sends a §4 message to the node's peer copies: in this process through the relay tree
  /// rooted here, in other processes straight to each linked copy.
  template <class Self>
  void tell_peers(Self* self, const peer_msg& m, const peer_links& links) const {
    relay(self, m);
    for (const auto& [r, node] : links.all()) {
      (void)r;
      env->send_remote(self, node, m);
    }
  }

 private:
  bool well_formed_peer(task::node_index me, const peer_msg& m) const;
  /// The copies of m's node that this robot passes m on to (relay_tree.hpp).
  template <class Self>
  void relay(Self* self, const peer_msg& m) const {
    if (!directory) return;
    for_each_relay_target(
        m.robot, robot, team_size, [&](int r) { env->send_peer(self, directory->node(r, m.node), m); },
        relay_fanout_for(env->virtual_clock(), team_size));
  }
};

using node_context_ptr = std::shared_ptr<const node_context>;

}  // namespace teamtree::actors
