#include "teamtree/task/task_spec.hpp"

#include <functional>

#include "teamtree/task/parser.hpp"

namespace teamtree::task {

task_spec task_from_expression(const std::string& text, const std::string& name) {
  task_spec spec;
  spec.name = name;
  spec.roots.push_back(parse_expression(text, text_origin{"<expr>", 1, 1}));
  add_default_behaviors(spec);
  return spec;
}

void add_default_behaviors(task_spec& spec) {
  std::function<void(const expr&)> visit = [&](const expr& e) {
    if (e.kind == node_kind::behavior) {
      if (!spec.behaviors.count(e.name)) {
        behavior_spec b = spec.defaults;
        b.name = e.name;
        b.pos = e.pos;
        spec.behaviors.emplace(e.name, b);
      }
    }
    for (const auto& c : e.children) visit(c);
  };
  for (const auto& r : spec.roots) visit(r);
}

}  // namespace teamtree::task
