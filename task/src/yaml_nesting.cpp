#include "yaml_nesting.hpp"

#include <string>
#include <vector>

namespace teamtree::task::detail {

namespace {

bool blank(char c) {
  return c == ' ' || c == '\t' || c == '\r';
}

// One pass over the lines. Block collections are a stack of (column, sequence or map); flow
// brackets count on top of them; what is inside a scalar is skipped.
class nesting_scan {
 public:
  nesting_scan(std::string_view text, int max) : t_(text), max_(max) {}

  std::optional<source_pos> run() {
    size_t b = 0;
    if (t_.substr(0, 3) == "\xef\xbb\xbf") b = 3;  // a byte order mark
    while (b <= t_.size() && !found_) {
      size_t e = t_.find('\n', b);
      if (e == std::string_view::npos) e = t_.size();
      line_start_ = b;
      scan_line(b, e);
      ++line_;
      b = e + 1;
    }
    return found_;
  }

 private:
  struct open_node {
    int col;
    bool seq;
  };

  int col_of(size_t p) const { return static_cast<int>(p - line_start_); }
  size_t skip_blanks(size_t p, size_t e) const {
    while (p < e && blank(t_[p])) ++p;
    return p;
  }
  bool indicator(size_t p, size_t e) const { return p + 1 == e || blank(t_[p + 1]); }

  void check(int depth, size_t p) {
    if (depth > max_ && !found_) found_ = source_pos{line_, col_of(p) + 1};
  }

  void scan_line(size_t b, size_t e) {
    size_t p = skip_blanks(b, e);
    const bool empty = p == e;
    if (block_scalar_parent_ >= -1) {
      // A block scalar's lines are those indented more than its parent, and blank ones.
      if (empty || col_of(p) > block_scalar_parent_) return;
      block_scalar_parent_ = -2;
    }
    if (quote_) {
      p = scan_quoted(b, e);
      if (quote_ || p >= e) return;
      if (flow_ > 0) scan_flow(p, e);
      return;
    }
    if (flow_ > 0) {
      scan_flow(b, e);
      return;
    }
    if (empty || t_[p] == '#') return;
    if (p == b && (t_.substr(b, 3) == "---" || t_.substr(b, 3) == "...") &&
        (b + 3 == e || blank(t_[b + 3]))) {
      block_.clear();  // a new document
      scan_value(b + 3, e, -1);
      return;
    }
    scan_block(p, e);
  }

  // A line of block context from its first character: "- " and "? " items, then a key, then
  // a value.
  void scan_block(size_t p, size_t e) {
    int parent = -1;
    while (p < e && (t_[p] == '-' || t_[p] == '?') && indicator(p, e)) {
      open(col_of(p), t_[p] == '-', p);
      parent = col_of(p);
      p = skip_blanks(p + 1, e);
    }
    if (p == e) return;
    size_t after_key = key_end(p, e);
    if (after_key != std::string_view::npos) {
      open(col_of(p), false, p);
      parent = col_of(p);
      p = after_key;
    }
    scan_value(p, e, parent);
  }

  void open(int col, bool seq, size_t p) {
    // A sequence may sit at its parent key's column; anything else at a column closes
    // what is deeper, and at the same column of the same kind it is a sibling.
    while (!block_.empty() &&
           (block_.back().col > col || (block_.back().col == col && block_.back().seq && !seq)))
      block_.pop_back();
    if (!block_.empty() && block_.back().col == col && block_.back().seq == seq) return;
    block_.push_back({col, seq});
    check(static_cast<int>(block_.size()) + 1, p);  // and what it holds
  }

  // Just past the ':' of "key:" when the line's content from p is a key, else npos.
  size_t key_end(size_t p, size_t e) const {
    size_t q = p;
    if (t_[q] == '"' || t_[q] == '\'') {
      const char quote = t_[q];
      for (++q; q < e; ++q) {
        if (quote == '"' && t_[q] == '\\') {
          ++q;
          continue;
        }
        if (t_[q] == quote) {
          if (quote == '\'' && q + 1 < e && t_[q + 1] == '\'') {
            ++q;
            continue;
          }
          break;
        }
      }
      if (q >= e) return std::string_view::npos;
      q = skip_blanks(q + 1, e);
      return q < e && t_[q] == ':' && indicator(q, e) ? q + 1 : std::string_view::npos;
    }
    if (t_[q] == '[' || t_[q] == '{' || t_[q] == '|' || t_[q] == '>' || t_[q] == '#')
      return std::string_view::npos;
    for (; q < e; ++q) {
      if (t_[q] == '#' && q > p && blank(t_[q - 1])) return std::string_view::npos;
      if (t_[q] == ':' && indicator(q, e)) return q + 1;
    }
    return std::string_view::npos;
  }

  // A node's value from p: properties, then a block scalar, a quoted scalar, a flow
  // collection or a plain scalar.
  void scan_value(size_t p, size_t e, int parent) {
    p = skip_blanks(p, e);
    while (p < e && (t_[p] == '&' || t_[p] == '!')) {  // anchor, tag
      while (p < e && !blank(t_[p])) ++p;
      p = skip_blanks(p, e);
    }
    if (p == e || t_[p] == '#') return;
    check(static_cast<int>(block_.size()) + 1, p);
    if (t_[p] == '|' || t_[p] == '>') {
      block_scalar_parent_ = parent;
    } else if (t_[p] == '"' || t_[p] == '\'') {
      quote_ = t_[p];
      scan_quoted(p + 1, e);
    } else if (t_[p] == '[' || t_[p] == '{') {
      scan_flow(p, e);
    }
  }

  // Inside flow brackets, which may span lines.
  void scan_flow(size_t p, size_t e) {
    for (; p < e && !found_; ++p) {
      const char c = t_[p];
      if (c == '"' || c == '\'') {
        quote_ = c;
        p = scan_quoted(p + 1, e);
        if (quote_ || p >= e) return;
        --p;
      } else if (c == '#' && (p == line_start_ || blank(t_[p - 1]))) {
        return;
      } else if (c == '[' || c == '{') {
        ++flow_;
        check(static_cast<int>(block_.size()) + flow_ + 1, p);
      } else if (c == ']' || c == '}') {
        if (flow_ > 0 && --flow_ == 0) return;  // back in block context: the rest is no node
      }
    }
  }

  // Inside a quoted scalar (quote_); returns the position after its closing quote, or e
  // with quote_ still set when the scalar goes on to the next line.
  size_t scan_quoted(size_t p, size_t e) {
    for (; p < e; ++p) {
      if (quote_ == '"' && t_[p] == '\\') {
        ++p;
        continue;
      }
      if (t_[p] != quote_) continue;
      if (quote_ == '\'' && p + 1 < e && t_[p + 1] == '\'') {
        ++p;
        continue;
      }
      quote_ = 0;
      return p + 1;
    }
    return e;
  }

  std::string_view t_;
  int max_;
  int line_ = 1;
  size_t line_start_ = 0;
  std::vector<open_node> block_;
  int flow_ = 0;
  char quote_ = 0;                // a quoted scalar goes on past the line's end
  int block_scalar_parent_ = -2;  // >= -1: in a block scalar of a node at this column
  std::optional<source_pos> found_;
};

}  // namespace

std::optional<source_pos> yaml_nesting_beyond(std::string_view text, int max) {
  return nesting_scan(text, max).run();
}

}  // namespace teamtree::task::detail
