// WHILE(x, c): do x while maintaining c
//   c achieved (team view) → x ← (a, enabled), c ← (a, enabled): c stays maintained
//   otherwise              → x ← (a·d, not enabled) (x suspended), c ← (a, enabled)
//   x DONE                 → c ← 0: c is released
#include "teamtree/task/activation.hpp"

namespace teamtree::task::rules {

std::vector<activation> while_rule(activation in, const std::vector<child_view>& c, const rule_params& p) {
  std::vector<activation> out(c.size());
  if (c.size() != 2) return out;
  const child_view& x = c[0];
  const child_view& cond = c[1];
  if (x.status == node_status::done) return out;
  bool held = cond.achieved || cond.status == node_status::done;
  out[1] = activation{in.level, in.enabled};
  out[0] = held ? activation{in.level, in.enabled} : activation{in.level * p.decay, false};
  return out;
}

}  // namespace teamtree::task::rules
