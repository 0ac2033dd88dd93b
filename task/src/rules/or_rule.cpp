// OR(c1…cn)
//   a child not FAILED with part of it DONE → the first such child ← (a, enabled); others ← 0
//   else a child ACTIVE (here or at a peer) → the first such child not FAILED ← (a, enabled); others ← 0
//   otherwise                              → every child not FAILED ← (a·c_min/c_i, enabled)
//   c_i: the work child i still needs; the cheapest path draws the most activation, and
//   whichever can run first still runs (opportunism). An OR completes one alternative, and once
//   part of one is DONE it keeps to it: between two of its steps nobody starts another.
#include <algorithm>
#include <limits>

#include "teamtree/task/activation.hpp"

namespace teamtree::task::rules {

std::vector<activation> or_rule(activation in, const std::vector<child_view>& c, const rule_params&) {
  std::vector<activation> out(c.size());
  auto keep = [&](bool (*engaged)(const child_view&)) {
    for (size_t i = 0; i < c.size(); ++i) {
      if (c[i].status == node_status::failed) continue;  // a claim left on a failed child is void
      if (engaged(c[i])) {
        out[i] = activation{in.level, in.enabled};
        return true;  // the lower id keeps it; the other paths' holders get 0 and abort
      }
    }
    return false;
  };
  if (keep([](const child_view& v) { return v.progressed; })) return out;
  if (keep([](const child_view& v) {
        return v.status == node_status::active || v.active_here || v.active_elsewhere;
      }))
    return out;
  double c_min = std::numeric_limits<double>::infinity();
  for (const auto& ch : c)
    if (ch.status != node_status::failed) c_min = std::min(c_min, ch.remaining);
  // Zero-work children would divide by zero; an epsilon keeps equal children equal.
  const double eps = 1e-9;
  for (size_t i = 0; i < c.size(); ++i) {
    if (c[i].status == node_status::failed) continue;
    out[i] = activation{in.level * (c_min + eps) / (c[i].remaining + eps), in.enabled};
  }
  return out;
}

}  // namespace teamtree::task::rules
