// What a robot tells its goals after it decided, about the steps it finished
// (docs/semantics.md §2, "Between steps"; task/between_steps.hpp).
#include <algorithm>
#include <vector>

#include "robot_state.hpp"
#include "teamtree/actors/messages.hpp"
#include "teamtree/task/between_steps.hpp"

namespace teamtree::actors {

// Having decided: the goals that held this robot after a step it finished, where nothing it
// runs or has just started goes on, let go (task/between_steps.hpp). The goal shared with a
// start keeps holding until that leaf runs (its report supersedes the hold) or is refused (the
// robot then comes back here without it).
bool let_go_elsewhere(robot_ptr self) {
  auto& st = self->state;
  if (st.finished_here.empty()) return false;
  bool told = false;
  const auto& tree = *st.ctx->tree;
  std::vector<task::node_index> working;
  working.reserve(st.held.size());
  for (const auto& [n, h] : st.held) working.push_back(n);
  auto gone =
      std::remove_if(st.finished_here.begin(), st.finished_here.end(), [&](robot_state::finished_leaf& f) {
        if (tree.at(f.node).parent < 0) return true;
        auto target = task::let_go_target(tree, f.node, working);
        if (!target) {
          f.anchor = tree.at(f.node).parent;
          return false;
        }
        int d = tree.at(*target).depth;
        if (d < f.told_depth) {
          f.told_depth = d;
          // Below a shared goal the robot goes on next to the target: its INACTIVE is held there
          // until the start's ACTIVE arrives (two paths to that goal, in either order).
          st.cfg.env->send_node(self, st.ctx->nodes[static_cast<size_t>(*target)],
                                let_go_msg{*target, tree.at(*target).parent >= 0});
          told = true;
        }
        f.anchor = tree.at(*target).parent;
        return f.anchor < 0;  // told at its root: nothing holds it any more
      });
  st.finished_here.erase(gone, st.finished_here.end());
  return told;
}

// A leaf runs: the finished leaves whose holding goal it runs under are settled (its report
// supersedes the hold there; above, the goals are active through it).
void settle_finished(robot_state& st, task::node_index running) {
  const auto& tree = *st.ctx->tree;
  auto under = [&](task::node_index goal) {
    for (task::node_index a = tree.at(running).parent; a >= 0; a = tree.at(a).parent)
      if (a == goal) return true;
    return false;
  };
  st.finished_here.erase(std::remove_if(st.finished_here.begin(), st.finished_here.end(),
                                        [&](const robot_state::finished_leaf& f) { return under(f.anchor); }),
                         st.finished_here.end());
}

}  // namespace teamtree::actors
