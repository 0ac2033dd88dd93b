#include "trace_gaps.hpp"

namespace teamtree::bench {

std::vector<double> end_to_start_gaps_us(const sim::run_report& report, const task::task_tree& tree) {
  std::vector<double> gaps;
  double last_end = -1;
  for (const auto& e : report.trace) {
    if (e.node < 0 || !tree.at(e.node).is_leaf()) continue;
    if (e.event == "end") last_end = e.t;
    if (e.event == "start" && last_end >= 0) {
      gaps.push_back((e.t - last_end) * 1e6);
      last_end = -1;
    }
  }
  return gaps;
}

}  // namespace teamtree::bench
