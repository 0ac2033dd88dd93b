#include "teamtree/behaviors/behavior.hpp"

namespace teamtree::behaviors {

bool all_hold(const std::vector<std::string>& literals, const world_view& w) {
  for (const auto& text : literals) {
    task::literal l = task::parse_literal(text);
    if (w.holds(l.predicate) != l.value) return false;
  }
  return true;
}

bool behavior::preconditions_hold(const task::behavior_spec& spec, const world_view& w) const {
  return all_hold(spec.preconditions, w);
}

void apply_effects(const task::behavior_spec& spec, behavior_context& ctx) {
  for (const auto& text : spec.effects) {
    task::literal l = task::parse_literal(text);
    ctx.set(l.predicate, l.value);
  }
}

}  // namespace teamtree::behaviors
