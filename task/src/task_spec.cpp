#include "teamtree/task/task_spec.hpp"

#include <set>

#include "teamtree/task/parser.hpp"
#include "yaml_input.hpp"

namespace teamtree::task {

task_spec task_from_expression(const std::string& text, const std::string& name) {
  task_spec spec;
  spec.name = name;
  detail::check_input_size(text, "<expr>", "expression");
  spec.roots.push_back(parse_expression(text, text_origin{"<expr>", 1, 1}));
  auto errors = add_default_behaviors(spec);
  if (!errors.empty()) throw task_error(errors);
  return spec;
}

namespace {

// The spec of a leaf written as a call: its base's, with the arguments bound (docs/semantics.md §1 "Params").
std::optional<behavior_spec> instantiate(const task_spec& spec, const expr& leaf, const call& c,
                                         std::vector<diagnostic>& errors) {
  auto error = [&](std::string msg) {
    errors.push_back({severity::error, spec.file, leaf.pos.line, leaf.pos.col, std::move(msg)});
    return std::nullopt;
  };
  const behavior_spec& base = spec.behaviors.at(c.base);
  behavior_spec b = base;
  b.name = leaf.name;
  b.base = c.base;
  if (!base.described) b.pos = leaf.pos;
  size_t position = 0;
  for (const auto& a : c.args) {
    std::string key = a.key;
    if (key.empty()) {
      if (position >= base.param_order.size())
        return error(leaf.name + ": behavior " + quote(c.base) +
                     (base.param_order.empty() ? " declares no params, so its arguments must be named ("
                                               : " declares " + std::to_string(base.param_order.size()) +
                                                     " params, so the others must be named (") +
                     c.base + "(key=value))");
      key = base.param_order[position++];
    } else if (!base.param_order.empty() && !base.params.contains(key)) {
      std::string near = closest_match(key, base.param_order);
      return error(leaf.name + ": behavior " + quote(c.base) + " has no param " + quote(key) +
                   (near.empty() ? "" : ": did you mean " + quote(near) + "?"));
    }
    if (!b.params.contains(key)) b.param_order.push_back(key);
    b.params[key] = a.val;
  }
  return b;
}

// A param declared null has no default: every use must give it.
void check_required(const task_spec& spec, const expr& leaf, const behavior_spec& b,
                    std::vector<diagnostic>& errors) {
  for (const auto& key : b.param_order)
    if (b.params[key].is_null())
      errors.push_back({severity::error, spec.file, leaf.pos.line, leaf.pos.col,
                        quote(leaf.name) + " does not give param " + quote(key) + " of behavior " +
                            quote(b.base.empty() ? b.name : b.base) + ", which has no default (write " +
                            (b.base.empty() ? b.name : b.base) + "(" + key + "=…))"});
}

}  // namespace

std::vector<diagnostic> add_default_behaviors(task_spec& spec) {
  std::vector<diagnostic> errors;
  std::set<std::string> checked;
  auto add_default = [&](const std::string& name, source_pos pos) {
    if (spec.behaviors.count(name)) return;
    behavior_spec b = spec.defaults;
    b.name = name;
    b.pos = pos;
    spec.behaviors.emplace(name, b);
  };
  // Pre-order (the first use gives the position), with an explicit stack: no recursion.
  std::vector<const expr*> todo;
  for (size_t r = spec.roots.size(); r-- > 0;) todo.push_back(&spec.roots[r]);
  while (!todo.empty()) {
    const expr& e = *todo.back();
    todo.pop_back();
    if (e.kind == node_kind::behavior && checked.insert(e.name).second) {
      call_error err;
      if (auto c = parse_call(e.name, err)) {
        add_default(c->base, e.pos);
        if (auto b = instantiate(spec, e, *c, errors)) {
          check_required(spec, e, *b, errors);
          spec.behaviors[e.name] = std::move(*b);
        }
      } else {
        add_default(e.name, e.pos);
        check_required(spec, e, spec.behaviors.at(e.name), errors);
      }
    }
    for (size_t i = e.children.size(); i-- > 0;) todo.push_back(&e.children[i]);
  }
  return errors;
}

}  // namespace teamtree::task
