#include "teamtree/task/expr.hpp"

#include <cctype>
#include <utility>

namespace teamtree::task {

std::string_view to_string(node_kind k) {
  switch (k) {
    case node_kind::then_node:
      return "THEN";
    case node_kind::or_node:
      return "OR";
    case node_kind::and_node:
      return "AND";
    case node_kind::while_node:
      return "WHILE";
    case node_kind::behavior:
      return "BEHAVIOR";
  }
  return "?";
}

std::string_view json_name(node_kind k) {
  switch (k) {
    case node_kind::then_node:
      return "then";
    case node_kind::or_node:
      return "or";
    case node_kind::and_node:
      return "and";
    case node_kind::while_node:
      return "while";
    case node_kind::behavior:
      return "behavior";
  }
  return "?";
}

std::optional<node_kind> operator_from_keyword(std::string_view word) {
  if (word.size() > 5) return std::nullopt;  // longer than any keyword
  std::string up;
  for (char c : word) up += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  if (up == "THEN") return node_kind::then_node;
  if (up == "OR") return node_kind::or_node;
  if (up == "AND") return node_kind::and_node;
  if (up == "WHILE") return node_kind::while_node;
  return std::nullopt;
}

bool same_tree(const expr& a, const expr& b) {
  // Iterative: trees built in code may be deeper than the parser allows.
  std::vector<std::pair<const expr*, const expr*>> todo{{&a, &b}};
  while (!todo.empty()) {
    auto [x, y] = todo.back();
    todo.pop_back();
    if (x->kind != y->kind || x->name != y->name || x->children.size() != y->children.size()) return false;
    for (size_t i = 0; i < x->children.size(); ++i) todo.emplace_back(&x->children[i], &y->children[i]);
  }
  return true;
}

}  // namespace teamtree::task
