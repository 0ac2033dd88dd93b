// oracle::run and its trace as text; the model itself is oracle_model.hpp.

#include "oracle.hpp"

#include <algorithm>
#include <cstdio>
#include <sstream>

#include "oracle_model.hpp"

namespace teamtree::oracle {

std::string_view to_string(outcome o) {
  switch (o) {
    case outcome::done:
      return "done";
    case outcome::failed:
      return "failed";
    case outcome::stalled:
      return "stalled";
  }
  return "?";
}

std::vector<task::robot_spec> team_in_order(const task::scenario_spec& scenario) {
  auto robots = scenario.robots;
  if (robots.empty()) {
    task::robot_spec r;
    r.id = "r1";
    robots.push_back(r);
  }
  std::stable_sort(robots.begin(), robots.end(), [](const task::robot_spec& a, const task::robot_spec& b) {
    return task::robot_id_less(a.id, b.id);
  });
  return robots;
}

result run(const task::scenario_spec& scenario, const options& opt) {
  return detail::model(scenario, opt).run();
}

std::string format_trace(const result& r, const task::scenario_spec& scenario) {
  auto tree = task::task_tree::build(scenario.task);
  std::ostringstream out;
  out << "oracle: " << to_string(r.result) << " (" << r.reason << ") makespan " << r.makespan << "\n";
  for (const auto& e : r.trace) {
    char t[32];
    std::snprintf(t, sizeof t, "%8.3f", e.t);
    out << "[" << t << "] " << (e.robot >= 0 ? r.robots.at(static_cast<size_t>(e.robot)).id : "world") << " "
        << e.event;
    if (e.node >= 0) out << " " << tree.at(e.node).label() << " (" << tree.at(e.node).id << ")";
    if (!e.detail.empty()) out << " " << e.detail;
    out << "\n";
  }
  for (const auto& rb : r.robots) {
    out << "robot " << rb.id << ":";
    for (auto& b : rb.behaviors) out << " " << b;
    out << "\n";
  }
  return out.str();
}

}  // namespace teamtree::oracle
