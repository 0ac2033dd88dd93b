#include "teamtree/task/validate.hpp"

#include <functional>
#include <set>

#include "teamtree/task/task_tree.hpp"

namespace teamtree::task {

namespace {

struct checker {
  const task_spec& task;
  const scenario_spec* scenario;
  std::vector<diagnostic> out;

  void error(source_pos p, std::string msg) {
    out.push_back({severity::error, task.file, p.line, p.col, std::move(msg)});
  }
  void warning(source_pos p, std::string msg) {
    out.push_back({severity::warning, task.file, p.line, p.col, std::move(msg)});
  }
  void scenario_error(source_pos p, std::string msg) {
    out.push_back({severity::error, scenario->file, p.line, p.col, std::move(msg)});
  }

  void check_structure(const task_tree& tree) {
    for (const auto& n : tree.nodes()) {
      if (n.is_leaf()) continue;
      std::string where = std::string(to_string(n.kind)) + " node " + n.id;
      if (n.kind == node_kind::while_node && n.children.size() != 2)
        error(n.pos, where + " takes exactly two children (x and c), got " + std::to_string(n.children.size()));
      else if (n.children.empty())
        error(n.pos, "empty goal: " + where + " has no children");
      else if (n.children.size() == 1)
        error(n.pos, where + " has one child: a goal needs two or more");
    }
  }

  void check_goals(const task_tree& tree) {
    std::vector<std::string> ids;
    for (const auto& n : tree.nodes())
      if (!n.is_leaf()) ids.push_back(n.id);
    std::map<std::string, std::string> by_name;
    for (const auto& [id, g] : task.goals) {
      node_index i = tree.find(id);
      if (i < 0 || tree.at(i).is_leaf()) {
        std::string msg = "goal id '" + id + "' names no goal node of the tree";
        std::string near = closest_match(id, ids);
        if (!near.empty()) msg += ": did you mean '" + near + "'?";
        error(g.pos, msg);
        continue;
      }
      if (g.name.empty()) continue;
      auto [it, fresh] = by_name.emplace(g.name, id);
      if (!fresh) error(g.pos, "duplicate goal name '" + g.name + "' (nodes " + it->second + " and " + id + ")");
      if (task.behaviors.count(g.name))
        error(g.pos, "goal name '" + g.name + "' of node " + id + " is also a behavior's name");
    }
  }

  void check_behaviors(const task_tree& tree) {
    std::map<std::string, source_pos> used;  // behavior → first place in the tree
    for (const auto& n : tree.nodes())
      if (n.is_leaf()) used.emplace(n.name, n.pos);
    for (const auto& [name, b] : task.behaviors) {
      auto u = used.find(name);
      if (u == used.end()) {
        warning(b.pos, "behavior '" + name + "' is described but never used in the tree");
        continue;
      }
      source_pos p = b.described ? b.pos : u->second;
      if (b.collab == collaboration::joint && b.min_agents > b.max_agents)
        error(p, "joint behavior '" + name + "' has min_agents " + std::to_string(b.min_agents) +
                     " > max_agents " + std::to_string(b.max_agents));
      if ((b.kind == "condition" || b.kind == "maintain") && b.condition.empty())
        error(p, b.kind + " behavior '" + name + "' needs a 'condition' (a world predicate)");
      if (scenario && scenario->strict && !b.described)
        error(u->second, "behavior '" + name + "' is used in the tree but not described (the scenario is strict)");
      else if (!b.described && name.size() >= 3)
        // One edit from a described behavior: most likely a typo that would run with defaults.
        for (const auto& [other, ob] : task.behaviors)
          if (ob.described && edit_distance(name, other) == 1) {
            warning(u->second, "behavior '" + name + "' is used in the tree but not described (it runs with the "
                               "defaults): did you mean '" + other + "'?");
            break;
          }
    }
  }

  // A precondition that nothing can make hold: not the initial world, not an event, not an
  // effect, not a maintenance behavior. The behavior could never start.
  void check_preconditions() {
    if (!scenario) return;
    std::set<std::pair<std::string, bool>> can;  // (predicate, value) that some source sets
    for (const auto& [p, v] : scenario->predicates) can.insert({p, v});
    for (const auto& ev : scenario->events)
      for (const auto& [p, v] : ev.set) can.insert({p, v});
    for (const auto& [name, b] : task.behaviors) {
      for (const auto& e : b.effects) {
        literal l = parse_literal(e);
        can.insert({l.predicate, l.value});
      }
      if (b.kind == "maintain" && !b.condition.empty()) can.insert({b.condition, true});
    }
    for (const auto& [name, b] : task.behaviors)
      for (const auto& text : b.preconditions) {
        literal l = parse_literal(text);
        bool initially = scenario->predicates.count(l.predicate) ? scenario->predicates.at(l.predicate) == l.value : !l.value;
        if (initially || can.count({l.predicate, l.value})) continue;
        warning(b.pos, "behavior '" + name + "' has precondition '" + text +
                                                        "' that nothing can make hold (not the world, an event, an "
                                                        "effect or a maintenance behavior): it can never start");
      }
  }

  void check_team() {
    if (!scenario || scenario->robots.empty()) return;
    std::set<std::string> caps;
    for (const auto& r : scenario->robots) caps.insert(r.capabilities.begin(), r.capabilities.end());
    for (const auto& [name, b] : task.behaviors)
      for (const auto& c : b.capabilities)
        if (!caps.count(c)) error(b.pos, "behavior '" + name + "' needs capability '" + c + "' that no robot of scenario '" + scenario->name + "' has");
    for (const auto& r : scenario->robots)
      for (const auto& [bname, v] : r.suitability)
        if (!task.behaviors.count(bname)) {
          (void)v;
          scenario_error(r.pos, "robot '" + r.id + "' gives a suitability for '" + bname + "', which is no behavior of the task");
        }
    for (const auto& [name, b] : task.behaviors)
      if (!b.object.empty() && !scenario->objects.count(b.object))
        error(b.pos, "behavior '" + name + "' refers to object '" + b.object + "' that the scenario's world does not place");
  }
};

}  // namespace

std::vector<diagnostic> validate(const task_spec& task, const scenario_spec* scenario) {
  checker c{task, scenario, {}};
  task_tree tree = task_tree::build(task);
  c.check_structure(tree);
  c.check_goals(tree);
  c.check_behaviors(tree);
  c.check_team();
  c.check_preconditions();
  return c.out;
}

}  // namespace teamtree::task
