// `teamtree check FILE | --expr EXPR`: validates a task and shows it.

#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "commands.hpp"
#include "task_input.hpp"
#include "teamtree/behaviors/registry.hpp"
#include "teamtree/task/bounds.hpp"
#include "teamtree/task/fingerprint.hpp"
#include "teamtree/task/printer.hpp"
#include "teamtree/task/task_tree.hpp"

namespace teamtree::cli {

namespace {

struct check_options {
  task_source src;
  int robots = 0;  // 0: the scenario's team, else 1
  std::string format = "tree";
};

std::string seconds(double s) {
  if (std::isinf(s)) return "infeasible";
  std::ostringstream o;
  o << s << " s";
  return o.str();
}

std::string node_line(const task::tree_node& n) {
  std::string line(static_cast<size_t>(n.depth) * 2, ' ');
  line += n.id + "  ";
  if (n.is_leaf()) {
    line += n.name + "  " + std::string(task::to_string(n.collab));
    if (n.collab == task::collaboration::joint)
      line += " " + std::to_string(n.behavior.min_agents) + ".." + std::to_string(n.behavior.max_agents);
    std::ostringstream d;
    d << n.behavior.duration;
    line += "  " + n.behavior.kind + " " + d.str() + " s";
  } else {
    line += std::string(task::to_string(n.kind));
    if (!n.name.empty()) line += "  " + n.name;
    line += "  " + std::string(task::to_string(n.collab));
  }
  return line;
}

nlohmann::json to_json(const task::task_spec& spec, const task::task_tree& tree, int robots, double bound) {
  nlohmann::json j;
  j["task"] = spec.name;
  j["fingerprint"] = task::fingerprint(spec);
  j["nodes"] = nlohmann::json::array();
  for (const auto& n : tree.nodes()) {
    nlohmann::json jn{{"id", n.id},
                      {"kind", std::string(task::to_string(n.kind))},
                      {"collaboration", std::string(task::to_string(n.collab))}};
    if (!n.name.empty()) jn["name"] = n.name;
    if (n.is_leaf()) {
      jn["duration"] = n.behavior.duration;
      if (n.collab == task::collaboration::joint) {
        jn["min_agents"] = n.behavior.min_agents;
        jn["max_agents"] = n.behavior.max_agents;
      }
    }
    if (n.parent >= 0) jn["parent"] = tree.at(n.parent).id;
    j["nodes"].push_back(jn);
  }
  j["prefix"] = nlohmann::json::array();
  j["infix"] = nlohmann::json::array();
  for (const auto& r : spec.roots) {
    j["prefix"].push_back(task::to_prefix(r));
    j["infix"].push_back(task::to_infix(r));
  }
  j["robots"] = robots;
  if (std::isinf(bound))
    j["lower_bound"] = nullptr;
  else
    j["lower_bound"] = bound;
  return j;
}

int run_check(const check_options& o) {
  auto loaded = load_or_report(o.src);
  if (!loaded) return bad_input;
  task_input& in = *loaded;
  try {
    // What run would refuse, check refuses too.
    behaviors::registry::with_builtins().check_kinds(in.task);
  } catch (const std::exception& e) {
    print_errors(e);
    return bad_input;
  }
  task::task_tree tree = task::task_tree::build(in.task);
  int robots =
      o.robots > 0
          ? o.robots
          : (in.scenario && !in.scenario->robots.empty() ? static_cast<int>(in.scenario->robots.size()) : 1);
  double fastest = 1;
  if (in.scenario && !in.scenario->robots.empty()) {
    fastest = 0;
    for (const auto& r : in.scenario->robots) fastest = std::max(fastest, r.speed);
  }
  double bound = task::lower_bound(tree, robots, fastest);
  if (o.format == "prefix" || o.format == "infix") {
    for (const auto& r : in.task.roots)
      std::cout << (o.format == "prefix" ? task::to_prefix(r) : task::to_infix(r)) << "\n";
    return ok;
  }
  if (o.format == "json") {
    std::cout << to_json(in.task, tree, robots, bound).dump(2) << "\n";
    return ok;
  }
  size_t goals = 0;
  for (const auto& n : tree.nodes()) goals += n.is_leaf() ? 0 : 1;
  std::cout << "task " << in.task.name;
  if (in.scenario)
    std::cout << " (scenario " << in.scenario->name << ", " << in.scenario->robots.size() << " robots)";
  std::cout << "\n";
  for (const auto& n : tree.nodes()) std::cout << node_line(n) << "\n";
  std::cout << "fingerprint " << task::fingerprint(in.task) << "\n"
            << "nodes " << tree.size() << " (" << goals << " goals, " << tree.size() - goals
            << " behaviors)\n"
            << "lower bound " << seconds(bound) << " for " << robots << (robots == 1 ? " robot" : " robots")
            << "\n";
  return ok;
}

}  // namespace

command add_check_command(CLI::App& app) {
  auto o = std::make_shared<check_options>();
  CLI::App* sub =
      app.add_subcommand("check", "Validate a task or scenario file (or an expression) and show its tree");
  add_task_source(sub, o->src);
  sub->add_option("--robots,-n", o->robots, "Team size for the lower bound (default: the scenario's, else 1)")
      ->check(CLI::PositiveNumber);
  sub->add_option("--format,-f", o->format, "Output: tree (default), prefix, infix or json")
      ->check(CLI::IsMember({"tree", "prefix", "infix", "json"}));
  return [o] { return run_check(*o); };
}

}  // namespace teamtree::cli
