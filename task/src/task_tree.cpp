#include "teamtree/task/task_tree.hpp"

namespace teamtree::task {

std::string tree_node::label() const {
  if (!name.empty()) return name;
  return std::string(to_string(kind)) + "@" + id;
}

namespace {
void flatten(const task_spec& spec, const expr& e, const std::string& id, node_index parent,
             int depth, std::vector<tree_node>& out) {
  node_index me = static_cast<node_index>(out.size());
  tree_node n;
  n.id = id;
  n.kind = e.kind;
  n.parent = parent;
  n.depth = depth;
  n.pos = e.pos;
  if (e.kind == node_kind::behavior) {
    n.name = e.name;
    auto it = spec.behaviors.find(e.name);
    if (it != spec.behaviors.end()) {
      n.behavior = it->second;
    } else {
      n.behavior = spec.defaults;
      n.behavior.name = e.name;
    }
    n.collab = n.behavior.collab;
  } else {
    auto g = spec.goals.find(id);
    if (g != spec.goals.end()) {
      n.name = g->second.name;
      n.collab = g->second.collab;
    }
  }
  out.push_back(std::move(n));
  if (parent >= 0) out[static_cast<size_t>(parent)].children.push_back(me);
  for (size_t i = 0; i < e.children.size(); ++i)
    flatten(spec, e.children[i], id + "." + std::to_string(i), me, depth + 1, out);
}
}  // namespace

task_tree task_tree::build(const task_spec& spec) {
  task_tree t;
  t.name_ = spec.name;
  for (size_t r = 0; r < spec.roots.size(); ++r) {
    t.roots_.push_back(static_cast<node_index>(t.nodes_.size()));
    flatten(spec, spec.roots[r], std::to_string(r), -1, 0, t.nodes_);
  }
  return t;
}

node_index task_tree::find(const std::string& id) const {
  for (size_t i = 0; i < nodes_.size(); ++i)
    if (nodes_[i].id == id) return static_cast<node_index>(i);
  return -1;
}

}  // namespace teamtree::task
