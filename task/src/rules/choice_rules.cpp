// A robot's choice (docs/semantics.md §5) and the team's stall reasons (§6).
#include <algorithm>
#include <cmath>
#include <map>

#include "teamtree/task/choice.hpp"
#include "teamtree/task/peers.hpp"

namespace teamtree::task {

namespace {
// Robot r has every capability behavior b needs.
bool able(const robot_spec& r, const behavior_spec& b) {
  for (const auto& c : b.capabilities)
    if (std::find(r.capabilities.begin(), r.capabilities.end(), c) == r.capabilities.end()) return false;
  return true;
}
}  // namespace

std::vector<int> able_in_team(const task_tree& tree, const std::vector<robot_spec>& team) {
  std::vector<int> out(tree.size(), 0);
  for (size_t i = 0; i < tree.size(); ++i) {
    const auto& n = tree.at(static_cast<node_index>(i));
    if (!n.is_leaf()) continue;
    for (const auto& r : team) out[i] += able(r, n.behavior);
  }
  return out;
}

double suitability_for(const behavior_spec& b, const robot_spec& r, const object_places& objects) {
  auto o = r.suitability.find(b.name);
  if (o == r.suitability.end() && !b.base.empty()) o = r.suitability.find(b.base);  // goto(table): goto's
  double s = o != r.suitability.end() ? o->second : b.suitability;
  if (!b.object.empty() && r.position) {
    auto it = objects.find(b.object);
    if (it != objects.end()) {
      double dx = it->second[0] - (*r.position)[0], dy = it->second[1] - (*r.position)[1];
      s /= 1 + std::sqrt(dx * dx + dy * dy);
    }
  }
  return s;
}

namespace {

// The idle teammates able to run `b`: how many are better placed for it than this robot (they
// take the tied leaves before it), and how many there are with this one.
struct team_places {
  size_t ahead = 0;
  size_t able = 1;
};
team_places place_in_team(const team_availability& t, const behavior_spec& b, node_index node) {
  team_places p;
  auto me_index = static_cast<size_t>(t.me);
  if (t.ranking && static_cast<size_t>(node) < t.ranking->size()) {
    const leaf_ranking& l = (*t.ranking)[static_cast<size_t>(node)];
    size_t n = std::min(t.idle.size(), t.robots->size());
    bool me_counted = t.idle[me_index] && l.able[me_index];  // counted below; I am not a teammate
    if (l.suitability.empty()) {  // equal suitabilities: the lower index is the better placed
      p.ahead = t.idle.count_below(std::min(me_index, n), &l.able);
      p.able += t.idle.count_below(n, &l.able) - (me_counted ? 1 : 0);
      return p;
    }
    rank me{l.suitability[me_index], t.me};
    t.idle.for_each(&l.able, [&](size_t r) {
      if (r >= n || r == me_index) return;
      ++p.able;
      p.ahead += outranks(rank{l.suitability[r], static_cast<int>(r)}, me);
    });
    return p;
  }
  static const object_places none;
  const auto& objects = t.objects ? *t.objects : none;
  const auto& robots = *t.robots;
  rank me{suitability_for(b, robots[me_index], objects), t.me};
  for (size_t r = 0; r < t.idle.size() && r < robots.size(); ++r) {
    if (r == me_index || !t.idle[r] || !able(robots[r], b)) continue;
    ++p.able;
    p.ahead += outranks(rank{suitability_for(b, robots[r], objects), static_cast<int>(r)}, me);
  }
  return p;
}
}  // namespace

team_ranking rank_team(const task_tree& tree, const std::vector<robot_spec>& team,
                       const object_places& objects) {
  team_ranking out(tree.size());
  for (size_t i = 0; i < tree.size(); ++i) {
    const tree_node& n = tree.at(static_cast<node_index>(i));
    if (!n.is_leaf()) continue;
    leaf_ranking& l = out[i];
    l.able.assign(team.size(), false);
    l.suitability.resize(team.size());
    bool all_equal = true;
    for (size_t r = 0; r < team.size(); ++r) {
      l.able.set(r, able(team[r], n.behavior));
      l.suitability[r] = suitability_for(n.behavior, team[r], objects);
      all_equal = all_equal && l.suitability[r] == l.suitability[0];
    }
    if (all_equal) l.suitability = {};
  }
  return out;
}

std::string to_string(block_kind k) {
  switch (k) {
    case block_kind::precondition:
      return "precondition";
    case block_kind::capability:
      return "capability";
    case block_kind::resources:
      return "resources";
    case block_kind::team_too_small:
      return "team_too_small";
    case block_kind::short_engaged:
      return "short_engaged";
    case block_kind::not_enabled:
      return "not_enabled";
    case block_kind::stuck:
      return "stuck";
    case block_kind::no_controller:
      return "no_controller";
  }
  return "?";
}

bool eligible(const candidate& c) {
  return c.enabled && c.level > 0 && !c.finished && !c.claimed && !c.running && c.preconditions && c.capable;
}

bool alternatives(const task_tree& tree, node_index a, node_index b) {
  while (tree.at(a).depth > tree.at(b).depth) a = tree.at(a).parent;
  while (tree.at(b).depth > tree.at(a).depth) b = tree.at(b).parent;
  if (a == b) return false;  // one under the other: not alternatives
  while (tree.at(a).parent != tree.at(b).parent) {
    a = tree.at(a).parent;
    b = tree.at(b).parent;
  }
  node_index lca = tree.at(a).parent;  // -1: different roots
  return lca >= 0 && tree.at(lca).kind == node_kind::or_node;
}

std::vector<node_index> choose(const std::vector<candidate>& leaves, std::set<std::string> busy,
                               const team_availability* team, const task_tree* tree) {
  std::vector<const candidate*> best;
  for (const auto& c : leaves)
    if (eligible(c)) best.push_back(&c);
  std::sort(best.begin(), best.end(), [](const candidate* a, const candidate* b) {
    if (a->score() != b->score()) return a->score() > b->score();
    if (a->urgency != b->urgency) return a->urgency > b->urgency;
    return a->node < b->node;
  });
  auto alternative_of_any = [&](const candidate* c, const std::vector<const candidate*>& taken) {
    return tree && std::any_of(taken.begin(), taken.end(),
                               [&](const candidate* t) { return alternatives(*tree, c->node, t->node); });
  };
  std::set<node_index> theirs;  // tied leaves spread to other robots
  if (team && team->robots && !best.empty() && busy.empty() && best.front()->spec && best.front()->spread) {
    // Spread ties among the idle robots that are able (this one is idle: nothing is busy). One
    // tied leaf is spread too: two idle robots must not both reach for it.
    auto tied_end = std::find_if(best.begin(), best.end(), [&](const candidate* c) {
      return c->score() != best.front()->score() || c->urgency != best.front()->urgency;
    });
    std::vector<const candidate*> tied(best.begin(), tied_end);
    std::sort(tied.begin(), tied.end(),
              [](const candidate* a, const candidate* b) { return a->node < b->node; });
    std::vector<const candidate*> spread;
    for (const candidate* c : tied)
      if (!alternative_of_any(c, spread)) spread.push_back(c);
    auto places = place_in_team(*team, *spread.front()->spec, spread.front()->node);
    const candidate* mine = nullptr;
    size_t first_place = 0;
    for (const candidate* c : spread) {
      size_t n = static_cast<size_t>(std::max(1, c->slots));
      if (places.ahead >= first_place && places.ahead < first_place + n)
        mine = c;
      else if (first_place < places.able)
        theirs.insert(c->node);
      first_place += n;
    }
    if (!mine) return {};
    std::stable_partition(best.begin(), best.end(), [&](const candidate* c) { return c == mine; });
  }
  std::vector<node_index> out;
  std::vector<const candidate*> taken;
  for (const candidate* c : best) {
    // Leaves spread to others are theirs; a second alternative of one OR would be aborted.
    if (theirs.count(c->node) || alternative_of_any(c, taken)) continue;
    bool free = true;
    if (c->resources)
      for (const auto& r : *c->resources) free = free && !busy.count(r);
    if (!free) continue;
    if (c->resources) busy.insert(c->resources->begin(), c->resources->end());
    out.push_back(c->node);
    taken.push_back(c);
  }
  return out;
}

std::vector<leaf_block> blocks_of(const std::vector<candidate>& leaves, int robot,
                                  const std::vector<std::vector<std::string>>& false_pre,
                                  const std::vector<std::vector<std::string>>& missing_caps,
                                  const std::vector<std::string>& joint_short,
                                  const std::vector<std::string>& busy_with,
                                  const std::vector<std::string>& stuck,
                                  const std::vector<std::string>& unserved) {
  std::vector<leaf_block> out;
  for (size_t i = 0; i < leaves.size(); ++i) {
    const candidate& c = leaves[i];
    if (c.level <= 0 || c.finished) continue;
    if (c.running && i < stuck.size() && !stuck[i].empty()) {
      out.push_back({c.node, robot, block_kind::stuck, stuck[i]});
      continue;
    }
    if (c.running || c.claimed) {
      // Under way here or at a teammate; only a joint behavior short of agents is stuck.
      if (!joint_short[i].empty()) out.push_back({c.node, robot, block_kind::short_engaged, joint_short[i]});
      continue;
    }
    if (!c.enabled) {
      out.push_back({c.node, robot, block_kind::not_enabled, {}});
      continue;
    }
    for (const auto& p : false_pre[i]) out.push_back({c.node, robot, block_kind::precondition, p});
    for (const auto& cap : missing_caps[i]) out.push_back({c.node, robot, block_kind::capability, cap});
    if (!joint_short[i].empty()) out.push_back({c.node, robot, block_kind::team_too_small, joint_short[i]});
    const bool no_controller = i < unserved.size() && !unserved[i].empty();
    if (no_controller) out.push_back({c.node, robot, block_kind::no_controller, unserved[i]});
    if (false_pre[i].empty() && missing_caps[i].empty() && joint_short[i].empty() && !no_controller)
      out.push_back({c.node, robot, block_kind::resources, busy_with[i]});
  }
  return out;
}

namespace {

std::string who(const task_tree& tree, node_index n) {
  return tree.at(n).label() + " (" + tree.at(n).id + ")";
}

// A leaf that no robot may run yet: the WHILE whose condition it waits for, if that is why.
// A THEN step whose earlier step still has something blocked waits for that step, which is
// named on its own; a THEN step whose earlier steps are all clear waits for something above.
std::string not_enabled_reason(const task_tree& tree, node_index leaf, const std::set<node_index>& blocked) {
  node_index child = leaf;
  for (node_index p = tree.at(leaf).parent; p >= 0; child = p, p = tree.at(p).parent) {
    const tree_node& pn = tree.at(p);
    if (pn.kind != node_kind::then_node) continue;
    for (node_index sibling : pn.children) {
      if (sibling == child) break;
      if (blocked.count(sibling)) return {};
    }
  }
  child = leaf;
  for (node_index p = tree.at(leaf).parent; p >= 0; child = p, p = tree.at(p).parent) {
    const tree_node& pn = tree.at(p);
    if (pn.kind == node_kind::while_node && pn.children.size() == 2 && pn.children[0] == child)
      return who(tree, leaf) + " is not enabled anywhere: its WHILE (" + pn.id + ") waits for " +
             who(tree, pn.children[1]) + ", achieved by nobody";
  }
  return {};
}

std::string join(const std::vector<std::string>& xs, const std::string& sep) {
  std::string out;
  for (size_t i = 0; i < xs.size(); ++i) out += (i ? sep : "") + xs[i];
  return out;
}

}  // namespace

std::vector<std::string> stall_reasons(const std::vector<leaf_block>& blocks, const task_tree& tree,
                                       const std::vector<std::string>& robot_ids) {
  std::map<node_index, std::vector<const leaf_block*>> by_node;
  for (const auto& b : blocks) by_node[b.node].push_back(&b);
  auto robot_name = [&](int r) {
    return r >= 0 && static_cast<size_t>(r) < robot_ids.size() ? robot_ids[static_cast<size_t>(r)]
                                                               : "#" + std::to_string(r);
  };
  // Nodes with something blocked in their subtree (a not-enabled leaf counts too: it waits).
  std::set<node_index> blocked;
  for (const auto& b : blocks)
    for (node_index n = b.node; n >= 0 && blocked.insert(n).second; n = tree.at(n).parent) {
    }
  std::vector<std::string> out;
  for (const auto& [node, bs] : by_node) {
    std::set<int> robots, not_enabled;
    for (const auto* b : bs) {
      robots.insert(b->robot);
      if (b->kind == block_kind::not_enabled) not_enabled.insert(b->robot);
    }
    if (not_enabled.size() == robots.size()) {
      // Nowhere enabled: named only when a WHILE's condition is why.
      auto r = not_enabled_reason(tree, node, blocked);
      if (!r.empty()) out.push_back(r);
      continue;
    }
    // Reasons shared by every robot that has the node enabled are said once, for the team.
    std::map<std::pair<block_kind, std::string>, std::vector<int>> groups;
    size_t enabled_robots = robots.size() - not_enabled.size();
    for (const auto* b : bs)
      if (b->kind != block_kind::not_enabled) groups[{b->kind, b->detail}].push_back(b->robot);
    std::vector<std::string> parts;
    for (const auto& [key, rs] : groups) {
      const auto& [kind, detail] = key;
      bool all = rs.size() == enabled_robots;
      std::vector<std::string> names;
      for (int r : rs) names.push_back(robot_name(r));
      std::string on = all && enabled_robots > 1 ? "every robot" : join(names, ", ");
      switch (kind) {
        case block_kind::precondition:
          parts.push_back("waits for precondition '" + detail + "'");
          break;
        case block_kind::capability:
          parts.push_back(all ? "needs capability '" + detail + "' that " +
                                    (enabled_robots > 1 ? "no robot has" : "robot " + on + " lacks")
                              : "needs capability '" + detail + "' that " + on + " lack" +
                                    (rs.size() == 1 ? "s" : ""));
          break;
        case block_kind::resources:
          parts.push_back(std::string("waits for resources busy on ") +
                          (rs.size() == 1 ? "robot " : "robots ") + join(names, ", ") +
                          (detail.empty() ? "" : " (" + detail + ")"));
          break;
        case block_kind::team_too_small:
          parts.push_back("is a joint behavior short of agents: " + detail);
          break;
        case block_kind::short_engaged:
          parts.push_back("is a joint behavior short of agents: " + detail + " (engaged: " + on + ")");
          break;
        case block_kind::stuck:
          parts.push_back("runs on " + on + " and waits for " + detail);
          break;
        case block_kind::no_controller:
          parts.push_back("waits for a controller that serves '" + detail + "' on " + on +
                          " (none is connected to the endpoint: docs/controller-protocol.md)");
          break;
        case block_kind::not_enabled:
          break;
      }
    }
    // A precondition is the world's, the same for all: say it once.
    std::sort(parts.begin(), parts.end());
    parts.erase(std::unique(parts.begin(), parts.end()), parts.end());
    out.push_back(who(tree, node) + " " + join(parts, "; and "));
  }
  return out;
}

}  // namespace teamtree::task
