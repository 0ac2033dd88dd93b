#include "teamtree/task/dot.hpp"

namespace teamtree::task {

namespace {
std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}
std::string dot_id(const tree_node& n) { return quoted("n" + n.id); }
}  // namespace

std::string to_dot(const task_tree& tree) {
  std::string out = "digraph " + quoted(tree.name().empty() ? "task" : tree.name()) + " {\n";
  out += "  node [fontname=\"Helvetica\"];\n  edge [arrowhead=none];\n";
  for (const auto& n : tree.nodes()) {
    std::string label, attrs;
    if (n.is_leaf()) {
      label = n.name + "\\n" + n.id;
      attrs = "shape=ellipse";
      if (n.collab == collaboration::joint) {
        label += "\\njoint " + std::to_string(n.behavior.min_agents) + ".." + std::to_string(n.behavior.max_agents);
        attrs += ", peripheries=2";
      } else if (n.behavior.kind == "maintain") {
        label += "\\nmaintain";
      }
    } else {
      label = std::string(to_string(n.kind));
      if (!n.name.empty()) label += "\\n" + n.name;
      label += "\\n" + n.id;
      attrs = "shape=box, style=rounded";
      if (n.collab == collaboration::exclusive) attrs = "shape=box, style=\"rounded,bold\"";
    }
    std::string escaped_label = "\"";
    for (char c : label) {
      if (c == '"') escaped_label += '\\';
      escaped_label += c;
    }
    escaped_label += "\"";
    out += "  " + dot_id(n) + " [label=" + escaped_label + ", " + attrs + "];\n";
  }
  for (const auto& n : tree.nodes()) {
    for (size_t i = 0; i < n.children.size(); ++i) {
      const tree_node& c = tree.at(n.children[i]);
      out += "  " + dot_id(n) + " -> " + dot_id(c);
      if (n.kind == node_kind::while_node && i == 1) out += " [style=dashed, label=\"while\"]";
      out += ";\n";
    }
  }
  return out + "}\n";
}

}  // namespace teamtree::task
