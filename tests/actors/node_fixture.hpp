#pragma once
// One node actor of one robot's tree, alone: its robot, its parent and its children are probes,
// and its context is made here (what the robot would give it), so a test can feed it an
// activation, a child's status or a peer's report and read what it sends.

#include <memory>
#include <string>
#include <tuple>
#include <vector>

#include "actor_fixture.hpp"
#include "behavior_node.hpp"
#include "goal_node.hpp"
#include "node_context.hpp"
#include "teamtree/actors/messages.hpp"
#include "teamtree/task/activation.hpp"
#include "teamtree/task/task_spec.hpp"

namespace teamtree::testing::actors {

namespace ta = teamtree::actors;
namespace tt = teamtree::task;

/// Where the node's teammates are: in other processes (reached through links, as a robot of a
/// team across processes), or in this process (reached through the team's directory).
enum class teammates { other_processes, this_process };

class node_fixture : public actor_fixture {
 public:
  /// The tree of `expr` with `rules`; node `me` under test, the others probes; a team of
  /// `team_size` robots, this one robot 0 ("r1"), with the real clock. With teammates in this
  /// process, each teammate's copy of node `me` is a probe too (copy(r)).
  node_fixture(const std::string& expr, tt::node_index me, int team_size = 1, tt::rule_params rules = {},
               teammates where = teammates::other_processes)
      : env_(
            false, 1.0,
            where == teammates::this_process ? ta::run_env::counting::whole_run : ta::run_env::counting::off),
        me_(me) {
    auto spec = tt::task_from_expression(expr);
    spec.rules = rules;
    auto tree = std::make_shared<const tt::task_tree>(tt::task_tree::build(spec));
    auto ctx = std::make_shared<ta::node_context>();
    ctx->env = &env_;
    ctx->tree = tree;
    ctx->robot_id = "r1";
    ctx->registry = &registry_;
    ctx->team_size = team_size;
    auto team = std::make_shared<std::vector<teamtree::task::robot_spec>>(static_cast<size_t>(team_size));
    for (int r = 0; r < team_size; ++r) (*team)[static_cast<size_t>(r)].id = "r" + std::to_string(r + 1);
    ctx->team = team;
    ctx->initial_remaining = tt::initial_remaining(*tree);
    boxes_.resize(tree->size());
    ctx->nodes.resize(tree->size());
    for (size_t i = 0; i < tree->size(); ++i) {
      if (static_cast<tt::node_index>(i) == me) continue;
      std::tie(ctx->nodes[i], boxes_[i]) = probe();
    }
    if (where == teammates::this_process) {
      auto dir = std::make_shared<ta::team_directory>(team_size, static_cast<int>(tree->size()));
      copies_.resize(static_cast<size_t>(team_size));
      for (int r = 1; r < team_size; ++r) {
        auto [copy, box] = probe();
        dir->set_node(r, me, copy);
        copies_[static_cast<size_t>(r)] = box;
      }
      ctx->directory = dir;
    }
    auto world = probe();
    world_ = world.second;
    // The robot spawns its nodes (linked); here a probe does, and stands in for the robot.
    ctx->robot_actor = caf::actor{};
    ctx_ = ctx;
    auto [robot, box] = probe_spawning(
        [this, ctx, world = world.first](caf::event_based_actor* self) {
          ctx->robot_actor = caf::actor_cast<caf::actor>(self);
          return ctx_->tree->at(me_).is_leaf()
                     ? ta::spawn_behavior_node(self, ctx, me_, caf::actor_cast<ta::world_api>(world))
                     : ta::spawn_goal_node(self, ctx, me_);
        },
        node_);
    robot_ = box;
    (void)robot;
  }

  ~node_fixture() { stop(); }
  node_fixture(const node_fixture&) = delete;
  node_fixture& operator=(const node_fixture&) = delete;

  const tt::task_tree& tree() const { return *ctx_->tree; }
  ta::run_env& env() { return env_; }
  /// What the node's robot, the world, and node `i` (a probe) received.
  inbox& robot() { return *robot_; }
  inbox& world() { return *world_; }
  inbox& node(tt::node_index i) { return *boxes_.at(static_cast<size_t>(i)); }
  /// What teammate r's copy of the node (a probe) received: teammates in this process only.
  inbox& copy(int r) { return *copies_.at(static_cast<size_t>(r)); }

  /// Sends `m` to the node under test and handles everything that follows.
  template <class T>
  void tell(const T& m) {
    caf::anon_send(node_, m);
    run();
  }

 private:
  ta::run_env env_;
  behaviors::registry registry_ = behaviors::registry::with_builtins();
  tt::node_index me_;
  std::shared_ptr<const ta::node_context> ctx_;
  std::vector<inbox_ptr> boxes_;
  std::vector<inbox_ptr> copies_;  // by robot: teammates' copies in this process
  inbox_ptr robot_, world_;
  caf::actor node_;
};

}  // namespace teamtree::testing::actors
