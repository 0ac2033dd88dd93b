#include "task_loader.hpp"

#include <limits>
#include <regex>
#include <set>

#include "scalar_positions.hpp"
#include "teamtree/task/limits.hpp"
#include "teamtree/task/loader.hpp"
#include "teamtree/task/parser.hpp"
#include "teamtree/task/validate.hpp"
#include "yaml_input.hpp"

namespace teamtree::task::detail {

namespace {

const std::vector<std::string> task_keys{"task", "description", "tree", "goals", "defaults", "behaviors"};
const std::vector<std::string> behavior_keys{
    "kind",          "duration",   "preconditions", "effects",     "capabilities", "resources",
    "collaboration", "min_agents", "max_agents",    "suitability", "failure_rate", "max_retries",
    "object",        "condition",  "description",   "params",      "command",      "timeout"};
const std::vector<std::string> goal_keys{"name", "collaboration", "description"};

bool read_collaboration(const YAML::Node& n, yaml_fields& f, collaboration& out) {
  std::string s;
  if (!f.get_string(n, "collaboration", s)) return false;
  if (s == "exclusive")
    out = collaboration::exclusive;
  else if (s == "shared")
    out = collaboration::shared;
  else if (s == "joint")
    out = collaboration::joint;
  else {
    std::string msg = "unknown collaboration " + quote(s) + ": expected exclusive, shared or joint";
    std::string near = closest_match(s, {"exclusive", "shared", "joint"});
    if (!near.empty()) msg += " (did you mean '" + near + "'?)";
    f.error(n, msg);
    return false;
  }
  return true;
}

// `params:` on top of the defaults' (a key given again takes its new value, in its old place).
void read_params(const YAML::Node& n, yaml_fields& f, behavior_spec& b, const std::string& what) {
  if (!f.is_map(n, what + " (a map from name to value)")) return;
  value all;
  if (!f.get_value(n, what, all)) return;
  if (all.dump().size() > limits::max_value_bytes) {
    f.error(n, what + " is longer than " + std::to_string(limits::max_value_bytes) +
                   " bytes as JSON (the limit)");
    return;
  }
  for (auto it = n.begin(); it != n.end(); ++it) {
    const std::string key = it->first.Scalar();
    if (!is_identifier(key)) {
      f.error(it->first, quote(key) + " is not a parameter name ([A-Za-z_][A-Za-z0-9_.-]*) in " + what);
      continue;
    }
    if (!b.params.contains(key)) b.param_order.push_back(key);
    b.params[key] = all[key];
  }
}

void read_command(const YAML::Node& n, yaml_fields& f, behavior_spec& b, const std::string& what) {
  if (!n.IsSequence() || n.size() == 0) {
    f.error(n, "expected a list [program, argument, …] for " + what);
    return;
  }
  if (!f.check_length(n, limits::max_list_length, what)) return;
  b.command.clear();
  for (auto it = n.begin(); it != n.end(); ++it) {
    std::string arg;
    if (!it->IsScalar()) {
      f.error(*it, "expected a string in " + what);
      return;
    }
    arg = it->Scalar();
    if (arg.size() > limits::max_call_length) {
      f.error(*it, "an argument of " + what + " is longer than " + std::to_string(limits::max_call_length) +
                       " characters (the limit)");
      return;
    }
    b.command.push_back(arg);
  }
  if (b.command.front().empty()) f.error(n, "empty program name in " + what);
}

// Fills `b` from the map `n`, on top of what `b` already holds (the defaults).
void read_behavior(const YAML::Node& n, yaml_fields& f, behavior_spec& b, const std::string& what) {
  if (!f.check_keys(n, behavior_keys, what)) {
    if (!n.IsMap()) return;
  }
  const double inf = std::numeric_limits<double>::infinity();
  bool min_given = false, max_given = false;
  for (auto it = n.begin(); it != n.end(); ++it) {
    const std::string key = it->first.Scalar();
    YAML::Node v = it->second;
    const std::string field = quote(key) + " of " + what;
    if (key == "kind") {
      f.get_string(v, field, b.kind);
      if (!b.kind.empty() && !is_identifier(b.kind)) f.error(v, "expected a behavior kind name for " + field);
    } else if (key == "duration")
      f.get_double(v, field, b.duration, 0, inf);
    else if (key == "preconditions")
      f.get_names(v, field, b.preconditions, true);
    else if (key == "effects")
      f.get_names(v, field, b.effects, true);
    else if (key == "capabilities")
      f.get_names(v, field, b.capabilities, false);
    else if (key == "resources")
      f.get_names(v, field, b.resources, false);
    else if (key == "collaboration")
      read_collaboration(v, f, b.collab);
    else if (key == "min_agents")
      min_given = f.get_int(v, field, b.min_agents, 1);
    else if (key == "max_agents")
      max_given = f.get_int(v, field, b.max_agents, 1);
    else if (key == "suitability")
      f.get_double(v, field, b.suitability, 0, inf);
    else if (key == "failure_rate")
      f.get_double(v, field, b.failure_rate, 0, 1);
    else if (key == "max_retries")
      f.get_int(v, field, b.max_retries, 0);
    else if (key == "object")
      f.get_string(v, field, b.object);
    else if (key == "condition")
      f.get_string(v, field, b.condition);
    else if (key == "params")
      read_params(v, f, b, field);
    else if (key == "command")
      read_command(v, f, b, field);
    else if (key == "timeout")
      f.get_double(v, field, b.timeout, 0, inf);
  }
  // A joint behavior needs two unless told otherwise; it admits as many as it needs.
  if (b.collab == collaboration::joint) {
    if (!min_given && b.min_agents < 2) b.min_agents = 2;
    if (!max_given && b.max_agents < b.min_agents) b.max_agents = b.min_agents;
  } else if (b.collab == collaboration::shared && !max_given) {
    b.max_agents = std::numeric_limits<int>::max();
  }
}

size_t count_nodes(const expr& e) {
  size_t n = 0;
  std::vector<const expr*> todo{&e};
  while (!todo.empty()) {
    const expr* x = todo.back();
    todo.pop_back();
    ++n;
    for (const auto& c : x->children) todo.push_back(&c);
  }
  return n;
}

// The tree as an expression or as nested maps. Recursion follows the nesting of the maps,
// which stops at limits::max_depth levels; every node read counts towards limits::max_nodes.
struct tree_reader {
  yaml_fields& f;
  task_spec& spec;
  size_t nodes = 0;

  [[noreturn]] void fail(const YAML::Node& n, std::string msg) {
    f.error(n, std::move(msg));
    throw task_error(f.errors());
  }

  void count(const YAML::Node& n, size_t more) {
    nodes += more;
    if (nodes > limits::max_nodes)
      fail(n, "more than " + std::to_string(limits::max_nodes) + " nodes (the limit)");
  }

  expr read(const YAML::Node& n, const std::string& id, int level = 1) {
    if (level > limits::max_depth)
      fail(n, "nesting deeper than " + std::to_string(limits::max_depth) + " levels (the limit)");
    if (n.IsScalar()) {
      // Parsed as decoded; positions mapped back to the file (quoted, multi-line, block).
      scalar_positions where(f.source(), f.line_starts(), n.Mark().line, n.Mark().column, n.Scalar());
      try {
        expr e = parse_expression(n.Scalar(), text_origin{f.file(), 1, 1});
        where.map_tree(e);
        count(n, count_nodes(e));
        return e;
      } catch (const task_error& err) {
        std::vector<diagnostic> mapped = err.diagnostics();
        for (auto& d : mapped) {
          // The message may name other positions (" at L:C"): map them all.
          static const std::regex at_pos(" at ([0-9]+):([0-9]+)");
          std::string msg;
          auto last = d.message.cbegin();
          for (std::sregex_iterator it(d.message.begin(), d.message.end(), at_pos), end; it != end; ++it) {
            source_pos fp = where.map({std::stoi((*it)[1]), std::stoi((*it)[2])});
            msg.append(last, d.message.cbegin() + it->position());
            msg += " at " + std::to_string(fp.line) + ":" + std::to_string(fp.col);
            last = d.message.cbegin() + it->position() + it->length();
          }
          msg.append(last, d.message.cend());
          d.message = msg;
          source_pos fp = where.map({d.line, d.col});
          d.line = fp.line;
          d.col = fp.col;
        }
        throw task_error(mapped);
      }
    }
    if (!n.IsMap())
      fail(n, "expected an expression or a map with one operator (then, or, and, while) for node " + id);
    count(n, 1);
    std::optional<node_kind> kind;
    YAML::Node children;
    goal_spec goal;
    bool has_goal = false;
    for (auto it = n.begin(); it != n.end(); ++it) {
      const std::string key = it->first.Scalar();
      if (auto k = operator_from_keyword(key)) {
        if (kind) f.error(it->first, "node " + id + " has two operators: nest them instead");
        kind = k;
        children = it->second;
      } else if (key == "name") {
        has_goal = f.get_string(it->second, "'name' of node " + id, goal.name);
      } else if (key == "collaboration") {
        has_goal = read_collaboration(it->second, f, goal.collab) || has_goal;
      } else if (key != "description") {
        std::string near = f.counting_only()
                               ? ""
                               : closest_match(key, {"then", "or", "and", "while", "name", "collaboration"});
        f.error(it->first, "unknown key " + quote(key) + " in node " + id +
                               (near.empty() ? ": expected then, or, and, while, name or collaboration"
                                             : ": did you mean '" + near + "'?"));
      }
    }
    if (!kind) fail(n, "node " + id + " names no operator: expected one of then, or, and, while");
    source_pos pos = yaml_fields::pos_of(n);
    if (!children.IsSequence())
      fail(children, "expected a list of children for " + std::string(to_string(*kind)) + " node " + id);
    std::vector<expr> kids;
    size_t i = 0;
    for (auto it = children.begin(); it != children.end(); ++it, ++i)
      kids.push_back(read(*it, id + "." + std::to_string(i), level + 1));
    // Arity (WHILE binary, no empty or one-child goals) is checked by validate(), at the node.
    if (has_goal) {
      goal.pos = pos;
      spec.goals[id] = goal;
    }
    return expr::goal(*kind, std::move(kids), pos);
  }
};

void read_goals(const YAML::Node& n, yaml_fields& f, task_spec& spec) {
  if (!f.is_map(n, "'goals' (a map from node id to name)")) return;
  if (!f.check_length(n, limits::max_nodes, "'goals'")) return;
  for (auto it = n.begin(); it != n.end(); ++it) {
    const std::string id = it->first.Scalar();
    goal_spec g;
    g.pos = yaml_fields::pos_of(it->first);
    YAML::Node v = it->second;
    if (!f.check_name(it->first, id, "goal id")) continue;
    const std::string shown = printable(id);  // the key is input: any bytes
    if (v.IsScalar()) {
      if (!f.get_string(v, "the name of goal " + shown, g.name)) continue;
    } else if (v.IsMap()) {
      f.check_keys(v, goal_keys, "goal " + shown);
      if (v["name"]) f.get_string(v["name"], "'name' of goal " + shown, g.name);
      if (v["collaboration"]) read_collaboration(v["collaboration"], f, g.collab);
    } else {
      f.error(v, "expected a name or {name, collaboration} for goal " + shown);
      continue;
    }
    if (spec.goals.count(id)) f.error(it->first, "goal " + shown + " is named twice");
    spec.goals[id] = g;
  }
}

}  // namespace

task_spec read_task(const YAML::Node& root, yaml_fields& f) {
  task_spec spec;
  spec.file = f.file();
  if (!root.IsMap()) {
    f.error(root, "expected a task: a map with 'task', 'tree' and 'behaviors'");
    throw task_error(f.errors());
  }
  f.check_keys(root, task_keys, "the task");
  if (root["task"])
    f.get_string(root["task"], "'task'", spec.name);
  else
    f.error(root, "missing 'task': the task's name");
  if (!root["tree"]) {
    f.error(root, "missing 'tree': an expression such as \"a THEN (b OR c)\" or a nested tree");
    throw task_error(f.errors());
  }
  if (root["defaults"]) read_behavior(root["defaults"], f, spec.defaults, "'defaults'");

  tree_reader reader{f, spec};
  YAML::Node tree = root["tree"];
  try {
    if (tree.IsSequence()) {
      size_t i = 0;
      for (auto it = tree.begin(); it != tree.end(); ++it, ++i)
        spec.roots.push_back(reader.read(*it, std::to_string(i)));
      if (spec.roots.empty()) f.error(tree, "empty 'tree': expected at least one root");
    } else {
      spec.roots.push_back(reader.read(tree, "0"));
    }
  } catch (const task_error& e) {
    // A parse error ends reading the tree; report it beside what came before.
    for (const auto& d : e.diagnostics()) {
      bool seen = false;
      for (const auto& have : f.errors()) seen = seen || (have.message == d.message && have.line == d.line);
      if (!seen) add_diagnostic(f.errors(), d);
    }
    throw task_error(f.errors());
  }

  if (root["goals"]) read_goals(root["goals"], f, spec);

  if (root["behaviors"] && f.is_map(root["behaviors"], "'behaviors' (a map from name to spec)") &&
      f.check_length(root["behaviors"], limits::max_nodes, "'behaviors'")) {
    YAML::Node bs = root["behaviors"];
    f.check_unique_keys(bs, "'behaviors'");
    for (auto it = bs.begin(); it != bs.end(); ++it) {
      const std::string name = it->first.Scalar();
      if (!f.check_name(it->first, name, "behavior name")) continue;
      if (!is_identifier(name)) {
        f.error(it->first, quote(name) + " is not a behavior name ([A-Za-z_][A-Za-z0-9_.-]*)");
        continue;
      }
      behavior_spec b = spec.defaults;
      b.name = name;
      b.described = true;
      b.pos = yaml_fields::pos_of(it->first);
      if (it->second.IsNull()) {
        // `name:` alone: described, all defaults.
      } else {
        read_behavior(it->second, f, b, "behavior " + quote(name));
      }
      spec.behaviors[name] = b;
    }
  }
  for (auto& d : add_default_behaviors(spec)) add_diagnostic(f.errors(), d);
  return spec;
}

task_spec load_task_yaml(const YAML::Node& root, const std::string& text, const std::string& file) {
  yaml_fields f(file);
  f.source() = text;
  task_spec spec = read_task(root, f);
  auto diags = validate(spec, nullptr);
  for (auto& d : diags) add_diagnostic(d.level == severity::error ? f.errors() : f.warnings(), d);
  if (!f.errors().empty()) throw task_error(f.errors());
  spec.warnings = f.warnings();
  return spec;
}

bool is_scenario(const YAML::Node& root) {
  return root.IsMap() && (root["scenario"] || root["team"]);
}

}  // namespace teamtree::task::detail

namespace teamtree::task {

task_spec load_task_text(const std::string& text, const std::string& file) {
  return detail::load_task_yaml(detail::load_yaml_text(text, file), text, file);
}

task_spec load_task_file(const std::string& path) {
  return load_task_text(detail::read_input_file(path), path);
}

bool is_scenario_file(const std::string& path) {
  return detail::is_scenario(detail::load_yaml_text(detail::read_input_file(path), path));
}

}  // namespace teamtree::task
