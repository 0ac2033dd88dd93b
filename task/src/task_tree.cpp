#include "teamtree/task/task_tree.hpp"

namespace teamtree::task {

std::string tree_node::label() const {
  if (!name.empty()) return name;
  return std::string(to_string(kind)) + "@" + id;
}

namespace {
size_t count_nodes(const task_spec& spec) {
  size_t count = 0;
  std::vector<const expr*> todo;
  for (const auto& r : spec.roots) todo.push_back(&r);
  while (!todo.empty()) {
    const expr* e = todo.back();
    todo.pop_back();
    ++count;
    for (const auto& c : e->children) todo.push_back(&c);
  }
  return count;
}

tree_node make_node(const task_spec& spec, const expr& e, std::string id, node_index parent, int depth,
                    size_t slot) {
  tree_node n;
  n.id = std::move(id);
  n.slot = static_cast<int>(slot);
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
    auto g = spec.goals.find(n.id);
    if (g != spec.goals.end()) {
      n.name = g->second.name;
      n.collab = g->second.collab;
    }
  }
  return n;
}
}  // namespace

task_tree task_tree::build(const task_spec& spec) {
  task_tree t;
  t.name_ = spec.name;
  t.rules_ = spec.rules;
  // Pre-order with an explicit stack (a tree built in code may be deeper than the parser
  // allows). Children are pushed last first, so each comes off the stack after its elder
  // sibling's whole subtree; an id is its parent's plus one index, so ids cost their length.
  struct pending {
    const expr* e;
    node_index parent;
    size_t index;  // among the parent's children (or among the roots)
  };
  std::vector<pending> stack;
  for (size_t r = spec.roots.size(); r-- > 0;) stack.push_back({&spec.roots[r], -1, r});
  t.nodes_.reserve(count_nodes(spec));  // allocated once: a node is big
  while (!stack.empty()) {
    const pending p = stack.back();
    stack.pop_back();
    const node_index me = static_cast<node_index>(t.nodes_.size());
    if (p.parent < 0) {
      t.roots_.push_back(me);
      t.nodes_.push_back(make_node(spec, *p.e, std::to_string(p.index), -1, 0, p.index));
    } else {
      tree_node& parent = t.nodes_[static_cast<size_t>(p.parent)];
      std::string id = parent.id + "." + std::to_string(p.index);
      const int depth = parent.depth + 1;
      parent.children.push_back(me);
      t.nodes_.push_back(make_node(spec, *p.e, std::move(id), p.parent, depth, p.index));
    }
    const auto& kids = p.e->children;
    for (size_t i = kids.size(); i-- > 0;) stack.push_back({&kids[i], me, i});
  }
  return t;
}

node_index task_tree::find(const std::string& id) const {
  // The id is the path of child indices: walk it from its root instead of scanning every
  // node (validation looks up every goal id of the file).
  node_index at = -1;
  size_t i = 0;
  while (i <= id.size()) {
    size_t dot = id.find('.', i);
    if (dot == std::string::npos) dot = id.size();
    if (dot == i || dot - i > 9) return -1;
    size_t k = 0;
    for (size_t j = i; j < dot; ++j) {
      if (id[j] < '0' || id[j] > '9') return -1;
      k = k * 10 + static_cast<size_t>(id[j] - '0');
    }
    const std::vector<node_index>& among = at < 0 ? roots_ : nodes_[static_cast<size_t>(at)].children;
    if (k >= among.size()) return -1;
    at = among[k];
    i = dot + 1;
  }
  // "0.01" walks to "0.1": only the exact spelling names the node.
  return at >= 0 && nodes_[static_cast<size_t>(at)].id == id ? at : -1;
}

}  // namespace teamtree::task
