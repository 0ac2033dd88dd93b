// THEN(c1…cn)
//   k = first child not DONE (team view)
//   ck        ← (a, enabled)
//   c(k+j)    ← (a·d^j, not enabled) for j ≤ lookahead: later steps see the task coming, never
//               start early; beyond the lookahead ← 0
//   c(<k)     ← 0 (DONE)
#include <algorithm>

#include "teamtree/task/activation.hpp"

namespace teamtree::task::rules {

std::vector<activation> then_rule(activation in, const std::vector<child_view>& c, const rule_params& p) {
  std::vector<activation> out(c.size());
  size_t k = 0;
  while (k < c.size() && c[k].status == node_status::done) ++k;
  double level = in.level;
  size_t last = std::min(c.size(), k + 1 + static_cast<size_t>(std::max(0, p.lookahead)));
  for (size_t i = k; i < last; ++i) {
    out[i] = activation{level, i == k && in.enabled};
    level *= p.decay;
  }
  return out;
}

}  // namespace teamtree::task::rules
