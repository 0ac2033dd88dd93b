#pragma once
// Internal: positions inside a YAML scalar mapped back to the file. A tree expression may be a
// quoted, plain multi-line or block scalar; yaml-cpp hands over the decoded text, whose
// non-space characters appear in the file in the same order from the scalar's mark on.

#include <string>
#include <vector>

#include "teamtree/task/expr.hpp"

namespace teamtree::task::detail {

class scalar_positions {
 public:
  /// mark_line and mark_col are yaml-cpp's 0-based mark of the scalar; source_line_starts
  /// are the offsets of the source's lines (computed once a file: a nested tree has a scalar
  /// a leaf) and must outlive this object.
  scalar_positions(const std::string& source, const std::vector<size_t>& source_line_starts, int mark_line,
                   int mark_col, const std::string& decoded);

  /// A 1-based position in the decoded text → the 1-based position in the file.
  source_pos map(source_pos in_decoded) const;

  /// Maps every position of a parsed tree.
  void map_tree(expr& e) const;

 private:
  source_pos file_pos(size_t offset) const;

  const std::vector<size_t>& source_line_starts_;
  std::vector<size_t> decoded_line_starts_;
  std::vector<long> to_source_;  // per decoded character; -1 for whitespace
  size_t mapped_end_ = 0;        // characters from here on are not mapped
  long last_mapped_ = -1;        // the source offset of the last mapped one
  size_t mark_offset_ = 0;
};

}  // namespace teamtree::task::detail
