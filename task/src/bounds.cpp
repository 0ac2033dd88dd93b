#include "teamtree/task/bounds.hpp"

#include <algorithm>

namespace teamtree::task {

namespace {
// The work a leaf takes: its duration (rules), or for the lower bound only what it surely
// takes: a condition waits for the world, a maintenance behavior may find its condition true.
enum class leaf_work { duration, surely };
// One node from its children's measures.
work_measure combine(const task_tree& tree, node_index node, const std::vector<work_measure>& m, leaf_work w);
std::vector<work_measure> measure_all(const task_tree& tree, leaf_work w) {
  std::vector<work_measure> m(tree.size());
  // Pre-order puts children after their parent: walk backwards.
  for (size_t i = tree.size(); i-- > 0;) m[i] = combine(tree, static_cast<node_index>(i), m, w);
  return m;
}
}  // namespace

work_measure measure(const task_tree& tree, node_index node) {
  std::vector<work_measure> all = measure_all(tree);
  return all[static_cast<size_t>(node)];
}

std::vector<work_measure> measure_all(const task_tree& tree) { return measure_all(tree, leaf_work::duration); }

namespace {
work_measure combine(const task_tree& tree, node_index node, const std::vector<work_measure>& all, leaf_work w) {
  const tree_node& n = tree.at(node);
  if (n.is_leaf()) {
    double agents = n.collab == collaboration::joint ? n.behavior.min_agents : 1;
    bool waits = n.behavior.kind == "condition" || n.behavior.kind == "maintain";
    double d = w == leaf_work::surely && waits ? 0 : n.behavior.duration;
    work_measure m{d, d * agents, {}};
    for (const auto& r : n.behavior.resources) m.work_by_resource[r] += m.total_work;
    return m;
  }
  work_measure m;
  bool first = true;
  for (node_index c : n.children) {
    const work_measure& cm = all[static_cast<size_t>(c)];
    switch (n.kind) {
      case node_kind::then_node:
        m.critical_path += cm.critical_path;
        m.total_work += cm.total_work;
        for (const auto& [r, w] : cm.work_by_resource) m.work_by_resource[r] += w;
        break;
      case node_kind::and_node:
      case node_kind::while_node:
        m.critical_path = std::max(m.critical_path, cm.critical_path);
        m.total_work += cm.total_work;
        for (const auto& [r, w] : cm.work_by_resource) m.work_by_resource[r] += w;
        break;
      case node_kind::or_node:
        // Each measure takes its own cheapest child: every one stays a lower bound.
        m.critical_path = first ? cm.critical_path : std::min(m.critical_path, cm.critical_path);
        m.total_work = first ? cm.total_work : std::min(m.total_work, cm.total_work);
        if (first) {
          m.work_by_resource = cm.work_by_resource;
        } else {
          for (auto& [r, w] : m.work_by_resource) {
            auto it = cm.work_by_resource.find(r);
            w = it == cm.work_by_resource.end() ? 0 : std::min(w, it->second);
          }
        }
        break;
      case node_kind::behavior: break;
    }
    first = false;
  }
  return m;
}

}  // namespace

namespace {
// The fewest agents some joint behavior on every path demands (OR may avoid one).
int agents_needed(const task_tree& tree, node_index node) {
  const tree_node& n = tree.at(node);
  if (n.is_leaf()) return n.collab == collaboration::joint ? n.behavior.min_agents : 1;
  int need = n.kind == node_kind::or_node ? std::numeric_limits<int>::max() : 1;
  for (node_index c : n.children) {
    int cn = agents_needed(tree, c);
    need = n.kind == node_kind::or_node ? std::min(need, cn) : std::max(need, cn);
  }
  return need;
}
}  // namespace

double lower_bound(const task_tree& tree, int robots, double max_speed) {
  if (robots < 1 || max_speed <= 0) return infeasible;
  double cp = 0;
  std::map<std::string, double> work;
  auto all = measure_all(tree, leaf_work::surely);
  for (node_index r : tree.roots()) {
    if (agents_needed(tree, r) > robots) return infeasible;
    const work_measure& m = all[static_cast<size_t>(r)];
    cp = std::max(cp, m.critical_path);
    for (const auto& [res, w] : m.work_by_resource) work[res] += w;
  }
  // No robot works faster than the fastest: durations shrink by max_speed at most.
  double bound = cp;
  for (const auto& [res, w] : work) bound = std::max(bound, w / robots);
  return bound / max_speed;
}

double urgency(const task_tree& tree, node_index leaf) { return urgency(tree, leaf, measure_all(tree)); }

double urgency(const task_tree& tree, node_index leaf, const std::vector<work_measure>& measures) {
  double u = tree.at(leaf).behavior.duration;
  node_index child = leaf;
  for (node_index p = tree.at(leaf).parent; p >= 0; child = p, p = tree.at(p).parent) {
    const tree_node& pn = tree.at(p);
    if (pn.kind != node_kind::then_node) continue;
    bool after = false;
    for (node_index c : pn.children) {
      if (after) u += measures[static_cast<size_t>(c)].critical_path;
      after = after || c == child;
    }
  }
  return u;
}

}  // namespace teamtree::task
