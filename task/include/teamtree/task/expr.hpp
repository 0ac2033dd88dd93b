#pragma once
// The task expression: a tree of goal operators over behavior leaves, as parsed.
// Plain data, no actors: the rest of teamtree builds on this.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace teamtree::task {

enum class node_kind { then_node, or_node, and_node, while_node, behavior };

/// "THEN", "OR", "AND", "WHILE" or "BEHAVIOR".
std::string_view to_string(node_kind k);
/// The same in lower case (then, or, and, while, behavior): how JSON names it (traces, the view).
std::string_view json_name(node_kind k);

/// The operator named by a keyword, in any case; nothing for other words.
std::optional<node_kind> operator_from_keyword(std::string_view word);

inline bool is_goal(node_kind k) {
  return k != node_kind::behavior;
}

/// 1-based line and column in the text a node came from.
struct source_pos {
  int line = 1;
  int col = 1;
};

// Copying and destroying an expr recurse over its children. Trees from the parser and the
// loaders nest about twice limits::max_depth at most (a nested YAML tree may end in an
// expression; validate() then refuses what is deeper than the limit), and every walk
// of the task layer is iterative; a much deeper tree built in code is for its builder to take
// apart level by level.
struct expr {
  node_kind kind = node_kind::behavior;
  std::string name;  // behavior name for leaves; empty for goals
  std::vector<expr> children;
  source_pos pos;

  static expr leaf(std::string name, source_pos pos = {}) {
    return expr{node_kind::behavior, std::move(name), {}, pos};
  }
  static expr goal(node_kind k, std::vector<expr> children, source_pos pos = {}) {
    return expr{k, {}, std::move(children), pos};
  }
};

/// Structural equality: kinds, names and children; positions are ignored.
bool same_tree(const expr& a, const expr& b);

}  // namespace teamtree::task
