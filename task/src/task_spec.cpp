#include "teamtree/task/task_spec.hpp"

#include "teamtree/task/parser.hpp"
#include "yaml_input.hpp"

namespace teamtree::task {

task_spec task_from_expression(const std::string& text, const std::string& name) {
  task_spec spec;
  spec.name = name;
  detail::check_input_size(text, "<expr>", "expression");
  spec.roots.push_back(parse_expression(text, text_origin{"<expr>", 1, 1}));
  add_default_behaviors(spec);
  return spec;
}

void add_default_behaviors(task_spec& spec) {
  // Pre-order (the first use gives the position), with an explicit stack: no recursion.
  std::vector<const expr*> todo;
  for (size_t r = spec.roots.size(); r-- > 0;) todo.push_back(&spec.roots[r]);
  while (!todo.empty()) {
    const expr& e = *todo.back();
    todo.pop_back();
    if (e.kind == node_kind::behavior && !spec.behaviors.count(e.name)) {
      behavior_spec b = spec.defaults;
      b.name = e.name;
      b.pos = e.pos;
      spec.behaviors.emplace(e.name, b);
    }
    for (size_t i = e.children.size(); i-- > 0;) todo.push_back(&e.children[i]);
  }
}

}  // namespace teamtree::task
