#include "scalar_positions.hpp"

#include <algorithm>
#include <cctype>

namespace teamtree::task::detail {

namespace {
std::vector<size_t> line_starts(const std::string& s) {
  std::vector<size_t> out{0};
  for (size_t i = 0; i < s.size(); ++i)
    if (s[i] == '\n') out.push_back(i + 1);
  return out;
}

bool is_space(char c) {
  return std::isspace(static_cast<unsigned char>(c)) != 0;
}

// How many other characters the source may hold before a decoded one (quotes, an escape
// such as \u00e9, a comment marker): past that, the scalar has ended or was decoded from
// escapes, and mapping stops, so that each scalar costs about its own length.
constexpr size_t max_skipped = 12;
}  // namespace

scalar_positions::scalar_positions(const std::string& source, const std::vector<size_t>& source_line_starts,
                                   int mark_line, int mark_col, const std::string& decoded)
    : source_line_starts_(source_line_starts), decoded_line_starts_(line_starts(decoded)) {
  if (mark_line >= 0 && static_cast<size_t>(mark_line) < source_line_starts_.size())
    mark_offset_ = std::min(source.size(), source_line_starts_[static_cast<size_t>(mark_line)] +
                                               static_cast<size_t>(std::max(0, mark_col)));
  to_source_.assign(decoded.size(), -1);
  size_t cursor = mark_offset_;
  for (size_t i = 0; i < decoded.size(); ++i) {
    if (is_space(decoded[i])) continue;
    size_t skipped = 0, found = cursor;
    while (found < source.size() && source[found] != decoded[i] && skipped <= max_skipped) {
      if (!is_space(source[found])) ++skipped;
      ++found;
    }
    if (found == source.size() || skipped > max_skipped) break;  // escapes: stop mapping
    to_source_[i] = static_cast<long>(found);
    last_mapped_ = to_source_[i];
    mapped_end_ = i + 1;
    cursor = found + 1;
  }
}

source_pos scalar_positions::file_pos(size_t offset) const {
  auto it = std::upper_bound(source_line_starts_.begin(), source_line_starts_.end(), offset);
  size_t line = static_cast<size_t>(it - source_line_starts_.begin());  // 1-based
  return {static_cast<int>(line), static_cast<int>(offset - source_line_starts_[line - 1]) + 1};
}

source_pos scalar_positions::map(source_pos p) const {
  size_t line = static_cast<size_t>(std::max(1, p.line));
  if (line > decoded_line_starts_.size()) line = decoded_line_starts_.size();
  size_t i = decoded_line_starts_[line - 1] + static_cast<size_t>(std::max(1, p.col)) - 1;
  if (i < to_source_.size() && to_source_[i] >= 0) return file_pos(static_cast<size_t>(to_source_[i]));
  // Whitespace or the end: just after the nearest mapped character before it (past the
  // mapped part, its last character: no walk back over a long unmapped rest).
  if (i >= mapped_end_)
    return last_mapped_ >= 0 ? file_pos(static_cast<size_t>(last_mapped_) + 1) : file_pos(mark_offset_);
  for (size_t j = i; j-- > 0;)
    if (to_source_[j] >= 0) return file_pos(static_cast<size_t>(to_source_[j]) + 1);
  return file_pos(mark_offset_);
}

void scalar_positions::map_tree(expr& e) const {
  std::vector<expr*> todo{&e};  // no recursion: the parser's depth limit is not this code's
  while (!todo.empty()) {
    expr* x = todo.back();
    todo.pop_back();
    x->pos = map(x->pos);
    for (auto& c : x->children) todo.push_back(&c);
  }
}

}  // namespace teamtree::task::detail
