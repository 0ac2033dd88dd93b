#include "teamtree/task/fingerprint.hpp"

#include <cstdint>
#include <cstdio>

#include "teamtree/task/printer.hpp"

namespace teamtree::task {

namespace {
std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}
std::string list(const std::vector<std::string>& xs) {
  std::string out = "[";
  for (size_t i = 0; i < xs.size(); ++i) out += (i ? "," : "") + xs[i];
  return out + "]";
}
}  // namespace

std::string canonical_form(const task_spec& task) {
  std::string out;
  for (size_t i = 0; i < task.roots.size(); ++i)
    out += "root " + std::to_string(i) + " " + to_prefix(task.roots[i]) + "\n";
  for (const auto& [id, g] : task.goals)
    if (g.collab != collaboration::shared)
      out += "goal " + id + " " + std::string(to_string(g.collab)) + "\n";
  for (const auto& [name, b] : task.behaviors) {  // std::map: sorted by name
    out += "behavior " + name + " kind=" + b.kind + " duration=" + num(b.duration) +
           " pre=" + list(b.preconditions) + " eff=" + list(b.effects) + " caps=" + list(b.capabilities) +
           " res=" + list(b.resources) + " collab=" + std::string(to_string(b.collab)) +
           " agents=" + std::to_string(b.min_agents) + ".." + std::to_string(b.max_agents) +
           " suit=" + num(b.suitability) + " fail=" + num(b.failure_rate) +
           " retries=" + std::to_string(b.max_retries) + " object=" + b.object + " cond=" + b.condition;
    // Fields that came later only when set: the fingerprints of older tasks stay as they were.
    if (!b.params.empty()) {
      out += " params=" + b.params.dump();
      out += " order=" + list(b.param_order);
    }
    if (!b.base.empty()) out += " base=" + b.base;
    if (!b.command.empty()) out += " command=" + value(b.command).dump();
    if (b.timeout > 0) out += " timeout=" + num(b.timeout);
    out += "\n";
  }
  // Only rules other than the defaults: a task's fingerprint stays what it was before they
  // could be set, and a robot running other rules is refused at the handshake.
  if (task.rules != rule_params{})
    out += "rules d=" + num(task.rules.decay) + " beta=" + num(task.rules.boost) +
           " lookahead=" + std::to_string(task.rules.lookahead) + "\n";
  return out;
}

std::string fingerprint(const task_spec& task) {
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char c : canonical_form(task)) {
    h ^= c;
    h *= 1099511628211ull;
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

}  // namespace teamtree::task
