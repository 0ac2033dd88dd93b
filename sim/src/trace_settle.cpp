#include "teamtree/sim/trace_settle.hpp"

#include <map>
#include <string>
#include <utility>

namespace teamtree::sim {

namespace {

bool is_status(const std::string& e) {
  return e == "active" || e == "inactive" || e == "done" || e == "failed";
}

}  // namespace

void settle_goal_statuses(std::vector<actors::trace_event>& trace, const task::task_tree& tree) {
  auto goal_status = [&](const actors::trace_event& e) {
    return e.node >= 0 && static_cast<size_t>(e.node) < tree.size() && !tree.at(e.node).is_leaf() &&
           is_status(e.event);
  };
  std::map<std::pair<int, int>, std::string> before;  // (robot, goal) → its settled status
  std::vector<actors::trace_event> out;
  out.reserve(trace.size());
  for (size_t i = 0; i < trace.size();) {
    const auto& e = trace[i];
    if (!goal_status(e)) {
      out.push_back(std::move(trace[i++]));
      continue;
    }
    // This goal's status events of this step: contiguous in the sorted trace.
    size_t last = i;
    size_t j = i;
    for (; j < trace.size() && trace[j].t == e.t && trace[j].round == e.round && trace[j].robot == e.robot &&
           trace[j].node == e.node;
         ++j)
      if (goal_status(trace[j])) last = j;
    auto& was = before.try_emplace({e.robot, e.node}, "inactive").first->second;
    for (size_t k = i; k < j; ++k) {
      if (goal_status(trace[k]) && k != last) continue;
      if (k == last) {
        if (trace[k].event == was) continue;
        was = trace[k].event;
      }
      out.push_back(std::move(trace[k]));
    }
    i = j;
  }
  trace = std::move(out);
}

}  // namespace teamtree::sim
