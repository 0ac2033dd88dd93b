#include "teamtree/task/validate.hpp"

#include <set>

#include "teamtree/task/limits.hpp"
#include "teamtree/task/task_tree.hpp"

namespace teamtree::task {

namespace {

struct checker {
  const task_spec& task;
  const scenario_spec* scenario;
  std::vector<diagnostic> out;

  size_t errors = 0;

  void error(source_pos p, std::string msg) {
    ++errors;
    add_diagnostic(out, {severity::error, task.file, p.line, p.col, std::move(msg)});
  }
  void warning(source_pos p, std::string msg) {
    add_diagnostic(out, {severity::warning, task.file, p.line, p.col, std::move(msg)});
  }
  void scenario_error(source_pos p, std::string msg) {
    ++errors;
    add_diagnostic(out, {severity::error, scenario->file, p.line, p.col, std::move(msg)});
  }
  // Past the limit an error is only counted: spare it an expensive message.
  bool counting_only() const { return errors >= limits::max_errors; }

  // Depth and size before anything walks the tree; loaders check them as they read, but a
  // nested tree may hold expressions, and trees built in code are checked here alone.
  bool check_limits() {
    struct pending {
      const expr* e;
      int level;
    };
    std::vector<pending> todo;
    for (size_t r = task.roots.size(); r-- > 0;) todo.push_back({&task.roots[r], 1});
    size_t nodes = 0;
    while (!todo.empty()) {
      const pending p = todo.back();
      todo.pop_back();
      if (p.level > limits::max_depth) {
        error(p.e->pos, "nesting deeper than " + std::to_string(limits::max_depth) + " levels (the limit)");
        return false;
      }
      if (++nodes > limits::max_nodes) {
        error(p.e->pos, "more than " + std::to_string(limits::max_nodes) + " nodes (the limit)");
        return false;
      }
      for (size_t i = p.e->children.size(); i-- > 0;) todo.push_back({&p.e->children[i], p.level + 1});
    }
    return true;
  }

  void check_structure(const task_tree& tree) {
    for (const auto& n : tree.nodes()) {
      if (n.is_leaf()) continue;
      std::string where = std::string(to_string(n.kind)) + " node " + n.id;
      if (n.kind == node_kind::while_node && n.children.size() != 2)
        error(n.pos,
              where + " takes exactly two children (x and c), got " + std::to_string(n.children.size()));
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
        std::string msg = "goal id " + quote(id) + " names no goal node of the tree";
        std::string near = counting_only() ? "" : closest_match(id, ids);
        if (!near.empty()) msg += ": did you mean " + quote(near) + "?";
        error(g.pos, msg);
        continue;
      }
      if (g.name.empty()) continue;
      auto [it, fresh] = by_name.emplace(g.name, id);
      if (!fresh)
        error(g.pos, "duplicate goal name " + quote(g.name) + " (nodes " + it->second + " and " + id + ")");
      if (task.behaviors.count(g.name))
        error(g.pos, "goal name " + quote(g.name) + " of node " + id + " is also a behavior's name");
    }
  }

  void check_behaviors(const task_tree& tree) {
    std::map<std::string, source_pos> used;  // behavior → first place in the tree
    for (const auto& n : tree.nodes())
      if (n.is_leaf()) {
        used.emplace(n.name, n.pos);
        if (!n.behavior.base.empty()) used.emplace(n.behavior.base, n.pos);
      }
    for (const auto& [name, b] : task.behaviors) {
      if (!b.base.empty()) continue;  // an instance, goto(table): checked as its base, goto
      auto u = used.find(name);
      if (u == used.end()) {
        warning(b.pos, "behavior " + quote(name) + " is described but never used in the tree");
        continue;
      }
      source_pos p = b.described ? b.pos : u->second;
      if (b.collab == collaboration::joint && b.min_agents > b.max_agents)
        error(p, "joint behavior " + quote(name) + " has min_agents " + std::to_string(b.min_agents) +
                     " > max_agents " + std::to_string(b.max_agents));
      if ((b.kind == "condition" || b.kind == "maintain") && b.condition.empty())
        error(p, b.kind + " behavior " + quote(name) + " needs a 'condition' (a world predicate)");
      if (b.kind == "command" && b.command.empty())
        error(p, "command behavior " + quote(name) + " needs a 'command' ([program, argument, …])");
      if (scenario && scenario->strict && !b.described)
        error(u->second,
              "behavior " + quote(name) + " is used in the tree but not described (the scenario is strict)");
      else if (!b.described && name.size() >= 3)
        warn_one_edit(name, u->second);
    }
  }

  // A tree name with no description one edit from a described behavior: most likely a typo
  // that would run with the defaults. (A budget keeps a huge task cheap: it is a courtesy.)
  size_t one_edit_budget = 2000000;
  void warn_one_edit(const std::string& name, source_pos where) {
    for (const auto& [other, ob] : task.behaviors) {
      if (!ob.described) continue;
      size_t gap = other.size() > name.size() ? other.size() - name.size() : name.size() - other.size();
      if (gap > 1) continue;
      size_t cost = (name.size() + 1) * (other.size() + 1);
      if (cost > one_edit_budget) return;
      one_edit_budget -= cost;
      if (edit_distance(name, other) != 1) continue;
      warning(where, "behavior " + quote(name) +
                         " is used in the tree but not described (it runs with the "
                         "defaults): did you mean " +
                         quote(other) + "?");
      return;
    }
  }

  // A precondition that nothing can make hold: not the initial world, not an event, not an
  // effect, not a maintenance behavior. The behavior could never start.
  // A bare task file has no world yet: warn too, saying that its scenario must set it.
  void check_preconditions() {
    std::set<std::pair<std::string, bool>> can;  // (predicate, value) that some source sets
    if (scenario) {
      for (const auto& [p, v] : scenario->predicates) can.insert({p, v});
      for (const auto& ev : scenario->events)
        for (const auto& [p, v] : ev.set) can.insert({p, v});
    }
    for (const auto& [name, b] : task.behaviors) {
      for (const auto& e : b.effects) {
        literal l = parse_literal(e);
        can.insert({l.predicate, l.value});
      }
      if (b.kind == "maintain" && !b.condition.empty()) can.insert({b.condition, true});
    }
    for (const auto& [name, b] : task.behaviors)
      for (const auto& text : b.base.empty() ? b.preconditions : std::vector<std::string>{}) {
        literal l = parse_literal(text);
        bool initially = scenario && scenario->predicates.count(l.predicate)
                             ? scenario->predicates.at(l.predicate) == l.value
                             : !l.value;  // absent predicates are false
        if (initially || can.count({l.predicate, l.value})) continue;
        if (scenario)
          warning(b.pos,
                  "behavior " + quote(name) + " has precondition " + quote(text) +
                      " that nothing can make hold (not the world, an event, an effect or a maintenance "
                      "behavior): it can never start");
        else
          warning(b.pos,
                  "behavior " + quote(name) + " has precondition " + quote(text) +
                      " that nothing in the task can make hold: the world or the events of its scenario "
                      "must, or it can never start");
      }
  }

  void check_team() {
    if (!scenario || scenario->robots.empty()) return;
    std::set<std::string> caps;
    for (const auto& r : scenario->robots) caps.insert(r.capabilities.begin(), r.capabilities.end());
    for (const auto& [name, b] : task.behaviors)
      for (const auto& c : b.base.empty() ? b.capabilities : std::vector<std::string>{})
        if (!caps.count(c))
          error(b.pos, "behavior " + quote(name) + " needs capability " + quote(c) +
                           " that no robot of scenario " + quote(scenario->name) + " has");
    for (const auto& r : scenario->robots)
      for (const auto& [bname, v] : r.suitability)
        if (!task.behaviors.count(bname)) {
          (void)v;
          scenario_error(r.pos, "robot " + quote(r.id) + " gives a suitability for " + quote(bname) +
                                    ", which is no behavior of the task");
        }
    for (const auto& [name, b] : task.behaviors)
      if (b.base.empty() && !b.object.empty() && !scenario->objects.count(b.object))
        error(b.pos, "behavior " + quote(name) + " refers to object " + quote(b.object) +
                         " that the scenario's world does not place");
  }
};

}  // namespace

std::vector<diagnostic> validate(const task_spec& task, const scenario_spec* scenario) {
  checker c{task, scenario, {}};
  if (!c.check_limits()) return c.out;
  task_tree tree = task_tree::build(task);
  c.check_structure(tree);
  c.check_goals(tree);
  c.check_behaviors(tree);
  c.check_team();
  c.check_preconditions();
  return c.out;
}

}  // namespace teamtree::task
