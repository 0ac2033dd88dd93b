// AND(c1…cn)
//   every child not DONE   ← (a, enabled)
//   a child ACTIVE here    ← (a·(1+β), enabled): the robot keeps at what it started
#include "teamtree/task/activation.hpp"

namespace teamtree::task::rules {

std::vector<activation> and_rule(activation in, const std::vector<child_view>& c, const rule_params& p) {
  std::vector<activation> out(c.size());
  for (size_t i = 0; i < c.size(); ++i) {
    if (c[i].status == node_status::done) continue;
    out[i] = activation{c[i].active_here ? in.level * (1 + p.boost) : in.level, in.enabled};
  }
  return out;
}

}  // namespace teamtree::task::rules
