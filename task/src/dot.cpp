#include "teamtree/task/dot.hpp"

namespace teamtree::task {

namespace {
// Appends s in double quotes, escaping quotes and backslashes.
void append_quoted(std::string& out, const std::string& s) {
  out += '"';
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  out += '"';
}
void append_dot_id(std::string& out, const tree_node& n) {
  out += "\"n";
  out += n.id;  // ids are digits and dots: nothing to escape
  out += '"';
}
}  // namespace

// Every id is written where it appears and nothing is copied per level, so the text costs
// what its ids are long: linear in the tree for a bounded depth.
std::string to_dot(const task_tree& tree) {
  // Sized up front: one big text grown by doubling costs copies and page faults.
  size_t size = 128 + tree.name().size();
  for (const auto& n : tree.nodes()) size += 3 * n.id.size() + n.name.size() + 96;
  std::string out;
  out.reserve(size);
  out += "digraph ";
  append_quoted(out, tree.name().empty() ? "task" : tree.name());
  out += " {\n  node [fontname=\"Helvetica\"];\n  edge [arrowhead=none];\n";
  std::string label;
  for (const auto& n : tree.nodes()) {
    const char* attrs = nullptr;
    std::string joint;
    label.clear();
    if (n.is_leaf()) {
      label += n.name;
      label += "\\n";
      label += n.id;
      attrs = "shape=ellipse";
      if (n.collab == collaboration::joint) {
        label += "\\njoint " + std::to_string(n.behavior.min_agents) + ".." +
                 std::to_string(n.behavior.max_agents);
        attrs = "shape=ellipse, peripheries=2";
      } else if (n.behavior.kind == "maintain") {
        label += "\\nmaintain";
      }
    } else {
      label += to_string(n.kind);
      if (!n.name.empty()) {
        label += "\\n";
        label += n.name;
      }
      label += "\\n";
      label += n.id;
      attrs = n.collab == collaboration::exclusive ? "shape=box, style=\"rounded,bold\""
                                                   : "shape=box, style=rounded";
    }
    out += "  ";
    append_dot_id(out, n);
    out += " [label=\"";
    for (char c : label) {
      if (c == '"') out += '\\';
      out += c;
    }
    out += "\", ";
    out += attrs;
    out += "];\n";
  }
  for (const auto& n : tree.nodes()) {
    for (size_t i = 0; i < n.children.size(); ++i) {
      out += "  ";
      append_dot_id(out, n);
      out += " -> ";
      append_dot_id(out, tree.at(n.children[i]));
      if (n.kind == node_kind::while_node && i == 1) out += " [style=dashed, label=\"while\"]";
      out += ";\n";
    }
  }
  out += "}\n";
  return out;
}

}  // namespace teamtree::task
