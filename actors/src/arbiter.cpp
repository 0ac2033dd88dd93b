#include "teamtree/actors/arbiter.hpp"

#include <algorithm>

namespace teamtree::actors {

std::vector<task::node_index> choose(const std::vector<candidate>& leaves, std::set<std::string> busy) {
  std::vector<const candidate*> eligible;
  for (const auto& c : leaves)
    if (c.enabled && c.level > 0 && !c.finished && !c.claimed && !c.running && c.preconditions && c.capable)
      eligible.push_back(&c);
  std::sort(eligible.begin(), eligible.end(), [](const candidate* a, const candidate* b) {
    double sa = a->level * a->suitability, sb = b->level * b->suitability;
    if (sa != sb) return sa > sb;
    if (a->urgency != b->urgency) return a->urgency > b->urgency;
    return a->node < b->node;
  });
  std::vector<task::node_index> out;
  for (const candidate* c : eligible) {
    bool free = true;
    if (c->resources)
      for (const auto& r : *c->resources) free = free && !busy.count(r);
    if (!free) continue;
    if (c->resources) busy.insert(c->resources->begin(), c->resources->end());
    out.push_back(c->node);
  }
  return out;
}

std::vector<std::string> explain_waits(const std::vector<candidate>& leaves, const task::task_tree& tree,
                                       const std::string& robot_id,
                                       const std::vector<std::vector<std::string>>& false_pre,
                                       const std::vector<std::vector<std::string>>& missing_caps) {
  std::vector<std::string> out;
  for (size_t i = 0; i < leaves.size(); ++i) {
    const candidate& c = leaves[i];
    if (!c.enabled || c.level <= 0 || c.finished || c.running) continue;
    const task::tree_node& n = tree.at(c.node);
    std::string who = n.label() + " (" + n.id + ")";
    if (c.claimed) continue;  // a teammate has it: not blocked
    for (const auto& p : false_pre[i]) out.push_back(who + " waits for precondition '" + p + "'");
    for (const auto& cap : missing_caps[i])
      out.push_back(who + " needs capability '" + cap + "' that robot " + robot_id + " lacks");
    if (false_pre[i].empty() && missing_caps[i].empty())
      out.push_back(who + " waits for resources busy on robot " + robot_id);
  }
  return out;
}

}  // namespace teamtree::actors
