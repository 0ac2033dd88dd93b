// THEN(c1…cn)
//   k = first child not DONE (team view)
//   ck        ← (a, enabled)
//   c(k+j)    ← (a·d^j, not enabled) for j ≤ lookahead: later steps see the task coming, never
//               start early; beyond the lookahead ← 0
//   c(<k)     ← 0 (DONE)
#include <algorithm>

#include "teamtree/task/activation.hpp"

namespace teamtree::task {

index_range then_window(size_t first_open, size_t children, const rule_params& p) {
  auto ahead = static_cast<size_t>(std::max(0, p.lookahead));  // bounded: rule_params::max_lookahead
  return {std::min(first_open, children), std::min(children, first_open + 1 + ahead)};
}

}  // namespace teamtree::task

namespace teamtree::task::rules {

activation then_step(activation in, size_t first_open, size_t i, const rule_params& p) {
  if (i < first_open || i - first_open > static_cast<size_t>(std::max(0, p.lookahead))) return {};
  double level = in.level;
  for (size_t j = first_open; j < i; ++j) level *= p.decay;  // as a product, step by step
  return activation{level, i == first_open && in.enabled};
}

std::vector<activation> then_rule(activation in, const std::vector<child_view>& c, const rule_params& p) {
  std::vector<activation> out(c.size());
  size_t k = 0;
  while (k < c.size() && c[k].status == node_status::done) ++k;
  auto w = then_window(k, c.size(), p);
  for (size_t i = w.first; i < w.last; ++i) out[i] = then_step(in, k, i, p);
  return out;
}

}  // namespace teamtree::task::rules
