#include "teamtree/task/bounds.hpp"

#include <algorithm>

namespace teamtree::task {

namespace {
// The work a leaf takes: its duration (rules), or for the lower bound only what it surely
// takes: a timed behavior its duration; a condition waits for the world, a maintenance
// behavior may find its condition true, a registered kind (a blocking job, a controller) takes
// what it takes — 0 is all that is sure.
enum class leaf_work { duration, surely };
// One node from its children's measures.
work_measure combine(const task_tree& tree, node_index node, const std::vector<work_measure>& m, leaf_work w);
std::vector<work_measure> measure_all(const task_tree& tree, leaf_work w) {
  std::vector<work_measure> m(tree.size());
  // Pre-order puts children after their parent: walk backwards.
  for (size_t i = tree.size(); i-- > 0;) m[i] = combine(tree, static_cast<node_index>(i), m, w);
  // Then forwards, parents first: what follows a child of a THEN is what follows the THEN
  // plus its later siblings (a suffix sum, so a long THEN costs its length, not its square).
  for (size_t i = 0; i < tree.size(); ++i) {
    const tree_node& n = tree.at(static_cast<node_index>(i));
    double after = m[i].work_after;
    for (size_t k = n.children.size(); k-- > 0;) {
      auto c = static_cast<size_t>(n.children[k]);
      m[c].work_after = after;
      if (n.kind == node_kind::then_node) after += m[c].critical_path;
    }
  }
  return m;
}
}  // namespace

work_measure measure(const task_tree& tree, node_index node) {
  std::vector<work_measure> all = measure_all(tree);
  return all[static_cast<size_t>(node)];
}

std::vector<work_measure> measure_all(const task_tree& tree) {
  return measure_all(tree, leaf_work::duration);
}

namespace {
work_measure combine(const task_tree& tree, node_index node, const std::vector<work_measure>& all,
                     leaf_work w) {
  const tree_node& n = tree.at(node);
  if (n.is_leaf()) {
    double agents = n.collab == collaboration::joint ? n.behavior.min_agents : 1;
    double d = w == leaf_work::surely && n.behavior.kind != "timed" ? 0 : n.behavior.duration;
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
      case node_kind::behavior:
        break;
    }
    first = false;
  }
  return m;
}

}  // namespace

namespace {
// The fewest agents some joint behavior on every path demands (OR may avoid one), of every
// node, children before parents (no recursion: a tree built in code may be deep).
std::vector<int> agents_needed(const task_tree& tree) {
  std::vector<int> need(tree.size(), 1);
  for (size_t i = tree.size(); i-- > 0;) {
    const tree_node& n = tree.at(static_cast<node_index>(i));
    if (n.is_leaf()) {
      need[i] = n.collab == collaboration::joint ? n.behavior.min_agents : 1;
      continue;
    }
    int v = n.kind == node_kind::or_node ? std::numeric_limits<int>::max() : 1;
    for (node_index c : n.children) {
      int cn = need[static_cast<size_t>(c)];
      v = n.kind == node_kind::or_node ? std::min(v, cn) : std::max(v, cn);
    }
    need[i] = v;
  }
  return need;
}
}  // namespace

double lower_bound(const task_tree& tree, int robots, double max_speed) {
  if (robots < 1 || max_speed <= 0) return infeasible;
  double cp = 0;
  std::map<std::string, double> work;
  auto all = measure_all(tree, leaf_work::surely);
  auto need = agents_needed(tree);
  for (node_index r : tree.roots()) {
    if (need[static_cast<size_t>(r)] > robots) return infeasible;
    const work_measure& m = all[static_cast<size_t>(r)];
    cp = std::max(cp, m.critical_path);
    for (const auto& [res, w] : m.work_by_resource) work[res] += w;
  }
  // No robot works faster than the fastest: durations shrink by max_speed at most.
  double bound = cp;
  for (const auto& [res, w] : work) bound = std::max(bound, w / robots);
  return bound / max_speed;
}

double urgency(const task_tree& tree, node_index leaf) {
  return urgency(tree, leaf, measure_all(tree));
}

double urgency(const task_tree& tree, node_index leaf, const std::vector<work_measure>& measures) {
  return tree.at(leaf).behavior.duration + measures[static_cast<size_t>(leaf)].work_after;
}

}  // namespace teamtree::task
