#pragma once
// The task as a flat table of nodes with their ids: what every robot holds a copy of.
//
// Node identity is data, never parsed from names: the id is the path of child indices from
// the root ("0", "0.1", "0.1.2"); with several roots, root i is "i".

#include <string>
#include <vector>

#include "teamtree/task/behavior_spec.hpp"
#include "teamtree/task/task_spec.hpp"

namespace teamtree::task {

using node_index = int;

struct tree_node {
  std::string id;
  node_kind kind = node_kind::behavior;
  std::string name;  // behavior name for leaves; the goal's name (may be empty) for goals
  collaboration collab = collaboration::shared;
  node_index parent = -1;
  std::vector<node_index> children;
  int depth = 0;
  int slot = 0;            // its place among its parent's children (a root: among the roots)
  behavior_spec behavior;  // leaves only
  source_pos pos;

  bool is_leaf() const { return kind == node_kind::behavior; }
  /// The name for humans: the goal's name, the behavior's, or KIND@id for unnamed goals.
  std::string label() const;
};

class task_tree {
 public:
  /// Flattens the spec in pre-order; a node's index is its place in that order.
  static task_tree build(const task_spec& spec);

  const std::vector<tree_node>& nodes() const { return nodes_; }
  const tree_node& at(node_index i) const { return nodes_.at(static_cast<size_t>(i)); }
  const std::vector<node_index>& roots() const { return roots_; }
  size_t size() const { return nodes_.size(); }
  /// -1 when no node has that id.
  node_index find(const std::string& id) const;
  const std::string& name() const { return name_; }
  /// The activation rules' parameters every goal node of this tree applies.
  const rule_params& rules() const { return rules_; }

 private:
  std::string name_;
  rule_params rules_;
  std::vector<tree_node> nodes_;
  std::vector<node_index> roots_;
};

}  // namespace teamtree::task
