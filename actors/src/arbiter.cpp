#include "teamtree/actors/arbiter.hpp"

#include <algorithm>

namespace teamtree::actors {

namespace {
bool able(const team_view& t, size_t robot, const std::vector<std::string>* needs) {
  if (!needs) return true;
  const auto* has = t.capabilities[robot];
  for (const auto& c : *needs)
    if (!has || std::find(has->begin(), has->end(), c) == has->end()) return false;
  return true;
}
}  // namespace

std::vector<task::node_index> choose(const std::vector<candidate>& leaves, std::set<std::string> busy,
                                     const team_view* team) {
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
  if (team && !eligible.empty() && busy.empty()) {
    // Spread ties among the idle robots that are able (this one is idle: nothing is busy).
    auto tied_end = std::find_if(eligible.begin(), eligible.end(), [&](const candidate* c) {
      return c->level * c->suitability != eligible.front()->level * eligible.front()->suitability ||
             c->urgency != eligible.front()->urgency;
    });
    size_t tied = static_cast<size_t>(tied_end - eligible.begin());
    if (tied > 1) {
      std::sort(eligible.begin(), tied_end, [](const candidate* a, const candidate* b) { return a->node < b->node; });
      size_t place = 0;
      for (size_t r = 0; r < team->idle.size() && static_cast<int>(r) < team->me; ++r)
        place += team->idle[r] && able(*team, r, eligible.front()->capabilities);
      if (place >= tied) return {};
      std::rotate(eligible.begin(), eligible.begin() + static_cast<long>(place), eligible.begin() + static_cast<long>(place) + 1);
    }
  }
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
                                       const std::vector<std::vector<std::string>>& missing_caps,
                                       const std::vector<std::string>& joint_short) {
  std::vector<std::string> out;
  for (size_t i = 0; i < leaves.size(); ++i) {
    const candidate& c = leaves[i];
    if (!c.enabled || c.level <= 0 || c.finished) continue;
    if ((c.running || c.claimed) && joint_short[i].empty()) continue;  // under way here or at a teammate
    const task::tree_node& n = tree.at(c.node);
    std::string who = n.label() + " (" + n.id + ")";
    if (c.running || c.claimed) {
      out.push_back(who + " " + joint_short[i]);
      continue;
    }
    for (const auto& p : false_pre[i]) out.push_back(who + " waits for precondition '" + p + "'");
    for (const auto& cap : missing_caps[i])
      out.push_back(who + " needs capability '" + cap + "' that robot " + robot_id + " lacks");
    if (!joint_short[i].empty()) out.push_back(who + " " + joint_short[i]);
    if (false_pre[i].empty() && missing_caps[i].empty() && joint_short[i].empty())
      out.push_back(who + " waits for resources busy on robot " + robot_id);
  }
  return out;
}

}  // namespace teamtree::actors
