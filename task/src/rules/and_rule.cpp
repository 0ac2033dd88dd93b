// AND(c1…cn)
//   every child not DONE   ← (a, enabled)
//   a child ACTIVE here    ← (a·(1+β), enabled): the robot keeps at what it started
#include "teamtree/task/activation.hpp"

namespace teamtree::task::rules {

activation and_step(activation in, const child_view& c, const rule_params& p) {
  if (c.status == node_status::done) return {};
  return activation{c.active_here ? in.level * (1 + p.boost) : in.level, in.enabled};
}

std::vector<activation> and_rule(activation in, const std::vector<child_view>& c, const rule_params& p) {
  std::vector<activation> out(c.size());
  for (size_t i = 0; i < c.size(); ++i) out[i] = and_step(in, c[i], p);
  return out;
}

}  // namespace teamtree::task::rules
