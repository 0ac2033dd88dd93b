#include <algorithm>
#include <limits>
#include <set>

#include "task_loader.hpp"
#include "teamtree/task/limits.hpp"
#include "teamtree/task/loader.hpp"
#include "teamtree/task/parser.hpp"
#include "teamtree/task/validate.hpp"
#include "yaml_input.hpp"

namespace teamtree::task {

namespace {

using detail::yaml_fields;

const std::vector<std::string> scenario_keys{"scenario", "team",   "description",   "task",
                                             "robots",   "world",  "events",        "clock",
                                             "seed",     "strict", "stall_timeout", "rules"};
const std::vector<std::string> robot_keys{"id",          "kind",        "capabilities", "position", "speed",
                                          "suitability", "description", "host",         "port"};
const std::vector<std::string> world_keys{"predicates", "values", "objects", "host", "port"};
const std::vector<std::string> event_keys{"at", "set", "values"};
const std::vector<std::string> clock_keys{"kind", "speed"};
const std::vector<std::string> rules_keys{"d", "beta", "lookahead"};

// The activation rules' parameters (docs/semantics.md §3); the task carries them to every robot.
void read_rules(const YAML::Node& n, yaml_fields& f, rule_params& out) {
  if (!f.check_keys(n, rules_keys, "'rules'")) return;
  if (n["d"]) f.get_double(n["d"], "'d' of 'rules'", out.decay, 0, rule_params::max_decay);
  if (n["beta"]) f.get_double(n["beta"], "'beta' of 'rules'", out.boost, 0, rule_params::max_boost);
  if (n["lookahead"] && f.get_int(n["lookahead"], "'lookahead' of 'rules'", out.lookahead, 0) &&
      out.lookahead > rule_params::max_lookahead) {
    f.error(n["lookahead"], "'lookahead' of 'rules' is " + std::to_string(out.lookahead) +
                                ": expected at most " + std::to_string(rule_params::max_lookahead));
  }
}

bool read_point(const YAML::Node& n, yaml_fields& f, const std::string& what, std::array<double, 2>& out) {
  const double inf = std::numeric_limits<double>::infinity();
  if (!n.IsSequence() || n.size() != 2) {
    f.error(n, "expected [x, y] for " + what);
    return false;
  }
  return f.get_double(n[0], "x of " + what, out[0], -inf, inf) &&
         f.get_double(n[1], "y of " + what, out[1], -inf, inf);
}

void read_predicates(const YAML::Node& n, yaml_fields& f, const std::string& what,
                     std::map<std::string, bool>& out) {
  if (!f.is_map(n, what + " (a map from predicate to true/false)")) return;
  if (!f.check_length(n, limits::max_list_length, what)) return;
  f.check_unique_keys(n, what);
  for (auto it = n.begin(); it != n.end(); ++it) {
    const std::string p = it->first.Scalar();
    if (!f.check_name(it->first, p, "a predicate name in " + what)) continue;
    if (!is_identifier(p)) {
      f.error(it->first, quote(p) + " is not a predicate name in " + what);
      continue;
    }
    bool v = false;
    if (f.get_bool(it->second, "predicate " + quote(p) + " in " + what, v)) out[p] = v;
  }
}

// World values (docs/semantics.md §6): names to any value (a value and a predicate may share a name: they are
// apart).
void read_values(const YAML::Node& n, yaml_fields& f, const std::string& what,
                 std::map<std::string, value>& out) {
  if (!f.is_map(n, what + " (a map from name to value)") ||
      !f.check_length(n, limits::max_list_length, what) || !f.check_unique_keys(n, what))
    return;
  for (auto it = n.begin(); it != n.end(); ++it) {
    const std::string name = it->first.Scalar();
    if (!f.check_name(it->first, name, "a value name in " + what)) continue;
    value v;
    if (!f.get_value(it->second, "value " + quote(name) + " of " + what, v)) continue;
    if (v.dump().size() > limits::max_value_bytes) {
      f.error(it->second, "value " + quote(name) + " of " + what + " is longer than " +
                              std::to_string(limits::max_value_bytes) + " bytes as JSON (the limit)");
      continue;
    }
    out[name] = std::move(v);
  }
}

// Robot ids seen so far, with the line of each: a team of max_robots checks each id once.
using robot_lines = std::map<std::string, int>;

void read_robot(const YAML::Node& n, yaml_fields& f, size_t index, scenario_spec& s, robot_lines& seen) {
  robot_spec r;
  r.pos = yaml_fields::pos_of(n);
  const std::string what = "robot " + std::to_string(index + 1);
  if (!f.check_keys(n, robot_keys, what)) {
    if (!n.IsMap()) return;
  }
  if (!n["id"]) {
    f.error(n, "missing 'id' of " + what);
    return;
  }
  if (!f.get_string(n["id"], "'id' of " + what, r.id)) return;
  if (!is_identifier(r.id))
    f.error(n["id"], "robot id " + quote(r.id) + " is not a name ([A-Za-z_][A-Za-z0-9_.-]*)");
  const std::string rw = "robot " + quote(r.id);
  if (n["capabilities"]) f.get_names(n["capabilities"], "'capabilities' of " + rw, r.capabilities, false);
  if (n["position"]) {
    std::array<double, 2> p{};
    if (read_point(n["position"], f, "'position' of " + rw, p)) r.position = p;
  }
  if (n["kind"]) {
    f.get_string(n["kind"], "'kind' of " + rw, r.kind);
    if (r.kind != "robot" && r.kind != "human")
      f.error(n["kind"], "unknown kind " + quote(r.kind) + " of " + rw + ": expected robot or human");
  }
  if (n["host"]) f.get_string(n["host"], "'host' of " + rw, r.host);
  if (n["port"]) f.get_int(n["port"], "'port' of " + rw, r.port, 1);
  if (r.port > 65535) f.error(n["port"], "'port' of " + rw + " is above 65535");
  if (n["speed"]) {
    f.get_double(n["speed"], "'speed' of " + rw, r.speed, 1e-9, std::numeric_limits<double>::infinity());
  }
  if (n["suitability"] && f.is_map(n["suitability"], "'suitability' of " + rw) &&
      f.check_length(n["suitability"], limits::max_list_length, "'suitability' of " + rw)) {
    for (auto it = n["suitability"].begin(); it != n["suitability"].end(); ++it) {
      double v = 0;
      const std::string name = it->first.Scalar();
      if (!f.check_name(it->first, name, "a behavior name in 'suitability' of " + rw)) continue;
      if (f.get_double(it->second, "suitability of " + rw + " for " + quote(name), v, 0,
                       std::numeric_limits<double>::infinity()))
        r.suitability[name] = v;
    }
  }
  auto [first, fresh] = seen.emplace(r.id, r.pos.line);
  if (!fresh)
    f.error(n["id"],
            "duplicate robot id " + quote(r.id) + " (first at line " + std::to_string(first->second) + ")");
  s.robots.push_back(std::move(r));
}

std::string dir_of(const std::string& path) {
  auto slash = path.find_last_of('/');
  return slash == std::string::npos ? std::string() : path.substr(0, slash + 1);
}

}  // namespace

scenario_spec load_scenario_file(const std::string& path) {
  return load_scenario_text(detail::read_input_file(path), path);
}

scenario_spec load_scenario_text(const std::string& text, const std::string& path) {
  return detail::load_scenario_yaml(detail::load_yaml_text(text, path), text, path);
}

task_or_scenario load_task_or_scenario_file(const std::string& path) {
  const std::string text = detail::read_input_file(path);
  const YAML::Node root = detail::load_yaml_text(text, path);
  task_or_scenario out;
  if (detail::is_scenario(root)) {
    out.scenario = detail::load_scenario_yaml(root, text, path);
    out.task = out.scenario->task;
  } else {
    out.task = detail::load_task_yaml(root, text, path);
  }
  return out;
}

}  // namespace teamtree::task

namespace teamtree::task::detail {

scenario_spec load_scenario_yaml(const YAML::Node& root, const std::string& text, const std::string& path) {
  yaml_fields f(path);
  f.source() = text;
  scenario_spec s;
  s.file = path;
  if (!root.IsMap()) {
    f.error(root, "expected a scenario: a map with 'scenario', 'task' and 'robots'");
    throw task_error(f.errors());
  }
  f.check_keys(root, scenario_keys, "the scenario");
  if (root["scenario"])
    f.get_string(root["scenario"], "'scenario'", s.name);
  else if (root["team"])
    f.get_string(root["team"], "'team'", s.name);
  else
    f.error(root, "missing 'scenario' (or 'team'): its name");
  if (root["team"]) f.get_string(root["team"], "'team'", s.team);
  if (s.team.empty()) s.team = s.name;

  // The task: a path relative to this file, or the task inline.
  if (!root["task"]) {
    f.error(root, "missing 'task': a task file's path or the task inline");
    throw task_error(f.errors());
  }
  YAML::Node t = root["task"];
  if (t.IsScalar()) {
    std::string task_path = t.Scalar();
    if (task_path.empty() || task_path[0] != '/') task_path = dir_of(path) + task_path;
    // The same checks as for any input file (regular, not too long), told at 'task:'.
    std::string task_text;
    if (auto why = detail::read_regular_file(task_path, task_text)) {
      f.error(t, "cannot open the task file " + quote(task_path, 1024) + ": " + *why);
      throw task_error(f.errors());
    }
    try {
      detail::check_input_size(task_text, task_path);
      s.task = load_task_text(task_text, task_path);
    } catch (const task_error& e) {
      for (const auto& d : e.diagnostics()) add_diagnostic(f.errors(), d);
      throw task_error(f.errors());
    }
  } else if (t.IsMap()) {
    try {
      s.task = detail::read_task(t, f);
    } catch (const task_error&) {
      throw task_error(f.errors());
    }
  } else {
    f.error(t, "expected a task file's path or the task inline for 'task'");
    throw task_error(f.errors());
  }

  if (!root["robots"]) {
    f.error(root, "missing 'robots': the team, a list of {id, capabilities, position, speed}");
  } else {
    YAML::Node rs = root["robots"];
    if (!rs.IsSequence() || rs.size() == 0) {
      f.error(rs, "expected a list of one or more robots for 'robots'");
    } else if (f.check_length(rs, limits::max_robots, "'robots'", "robots")) {
      robot_lines seen;
      s.robots.reserve(rs.size());
      size_t i = 0;
      for (auto it = rs.begin(); it != rs.end(); ++it, ++i) read_robot(*it, f, i, s, seen);
    }
  }
  if (root["world"] && f.check_keys(root["world"], world_keys, "'world'")) {
    YAML::Node w = root["world"];
    if (w["predicates"]) read_predicates(w["predicates"], f, "'world.predicates'", s.predicates);
    if (w["values"]) read_values(w["values"], f, "'world.values'", s.values);
    if (w["host"]) f.get_string(w["host"], "'world.host'", s.world_host);
    if (w["port"]) {
      f.get_int(w["port"], "'world.port'", s.world_port, 1);
      if (s.world_port > 65000)
        f.error(w["port"], "'world.port' must leave room for the robots' ports (at most 65000)");
    }
    if (w["objects"] && f.is_map(w["objects"], "'world.objects'") &&
        f.check_length(w["objects"], limits::max_list_length, "'world.objects'") &&
        f.check_unique_keys(w["objects"], "'world.objects'")) {
      for (auto it = w["objects"].begin(); it != w["objects"].end(); ++it) {
        std::array<double, 2> p{};
        const std::string name = it->first.Scalar();
        if (!f.check_name(it->first, name, "an object name in 'world.objects'")) continue;
        if (read_point(it->second, f, "object " + quote(name), p)) s.objects[name] = p;
      }
    }
  }
  if (root["events"]) {
    YAML::Node es = root["events"];
    if (!es.IsSequence())
      f.error(es, "expected a list of events for 'events'");
    else if (f.check_length(es, limits::max_list_length, "'events'"))
      for (size_t i = 0; i < es.size(); ++i) {
        YAML::Node e = es[i];
        const std::string what = "event " + std::to_string(i + 1);
        if (!f.check_keys(e, event_keys, what)) continue;
        world_event ev;
        ev.pos = yaml_fields::pos_of(e);
        if (!e["at"])
          f.error(e, "missing 'at' (world seconds) of " + what);
        else
          f.get_double(e["at"], "'at' of " + what, ev.at, 0, std::numeric_limits<double>::infinity());
        if (!e["set"] && !e["values"])
          f.error(e, "missing 'set' (predicates to change) or 'values' of " + what);
        if (e["set"]) read_predicates(e["set"], f, "'set' of " + what, ev.set);
        if (e["values"]) read_values(e["values"], f, "'values' of " + what, ev.values);
        s.events.push_back(ev);
      }
  }
  if (root["clock"] && f.check_keys(root["clock"], clock_keys, "'clock'")) {
    YAML::Node c = root["clock"];
    if (c["kind"]) {
      std::string k;
      f.get_string(c["kind"], "'kind' of 'clock'", k);
      if (k == "virtual")
        s.clock.kind = clock_kind::virtual_clock;
      else if (k == "real")
        s.clock.kind = clock_kind::real_clock;
      else
        f.error(c["kind"], "unknown clock " + quote(k) + ": expected virtual or real");
    }
    if (c["speed"])
      f.get_double(c["speed"], "'speed' of 'clock'", s.clock.speed, 1e-9,
                   std::numeric_limits<double>::infinity());
  }
  if (root["seed"]) {
    std::uint64_t seed = 0;
    if (root["seed"].IsScalar() && YAML::convert<std::uint64_t>::decode(root["seed"], seed) &&
        root["seed"].Scalar().find('-') == std::string::npos)
      s.seed = seed;
    else
      f.error(root["seed"], "expected a whole number from 0 to 2^64-1 for 'seed'");
  }
  if (root["strict"]) f.get_bool(root["strict"], "'strict'", s.strict);
  if (root["stall_timeout"])
    f.get_double(root["stall_timeout"], "'stall_timeout'", s.stall_timeout_s, 0,
                 std::numeric_limits<double>::infinity());
  if (root["rules"]) read_rules(root["rules"], f, s.task.rules);

  if (f.errors().empty()) {
    // The task read from its own file was validated alone; now against the team.
    auto diags = validate(s.task, &s);
    if (t.IsScalar()) {
      // The task file's own validation warned without knowing the world (a precondition
      // nothing in the task sets): those warnings are replaced by the ones against the team.
      auto alone = validate(s.task, nullptr);
      auto same = [](const diagnostic& a, const diagnostic& b) {
        return a.line == b.line && a.col == b.col && a.message == b.message;
      };
      auto& w = s.task.warnings;
      w.erase(std::remove_if(w.begin(), w.end(),
                             [&](const diagnostic& d) {
                               return std::any_of(alone.begin(), alone.end(),
                                                  [&](const diagnostic& a) { return same(a, d); });
                             }),
              w.end());
    }
    for (auto& d : diags) add_diagnostic(d.level == severity::error ? f.errors() : f.warnings(), d);
  }
  if (!f.errors().empty()) throw task_error(f.errors());
  for (const auto& w : f.warnings()) add_diagnostic(s.task.warnings, w);
  return s;
}

}  // namespace teamtree::task::detail
