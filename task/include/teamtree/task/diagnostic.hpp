#pragma once
// Errors and warnings about task input, each with the place it refers to.

#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "teamtree/task/limits.hpp"

namespace teamtree::task {

enum class severity { warning, error };

struct diagnostic {
  severity level = severity::error;
  std::string file;  // empty for text given on the command line
  int line = 0;      // 1-based; 0 when the place is unknown
  int col = 0;
  std::string message;
  /// Non-zero for the one summary line of a list that reached limits::max_errors: this many
  /// more of its severity were counted but not kept; the line sits at the first of them.
  std::size_t omitted = 0;
};

/// "FILE:LINE:COL: error: message" (the compiler style editors understand).
std::string format(const diagnostic& d);

/// Appends `d` to `list`, keeping at most limits::max_errors of each severity: the rest are
/// counted in a summary line, "… and N more errors". A summary `d` adds its count.
void add_diagnostic(std::vector<diagnostic>& list, diagnostic d);

/// Thrown when input is invalid; carries every error found, not only the first (up to the
/// limit, then a summary line).
class task_error : public std::runtime_error {
 public:
  explicit task_error(std::vector<diagnostic> diags);
  explicit task_error(diagnostic d) : task_error(std::vector<diagnostic>{std::move(d)}) {}
  const std::vector<diagnostic>& diagnostics() const { return diags_; }

 private:
  struct capped_tag {};
  task_error(std::vector<diagnostic> diags, capped_tag);
  std::vector<diagnostic> diags_;
};

/// Levenshtein distance: insertions, deletions and substitutions of one character.
size_t edit_distance(const std::string& a, const std::string& b);

/// The candidate closest to `word` by edit distance, if it is close enough to be a likely typo.
/// Bounded work whatever the sizes: candidates past a fixed budget are not looked at.
std::string closest_match(const std::string& word, const std::vector<std::string>& candidates);

/// Input text as a message quotes it: 'text', at most `max_chars` characters (then "…", cut
/// between UTF-8 characters), control characters and bytes that are not UTF-8 written as
/// escapes, so that a message stays one line of valid UTF-8.
std::string quote(std::string_view text, std::size_t max_chars = limits::max_quoted_chars);

/// The same without the quotes: for text from elsewhere (a library's message) that may hold
/// input bytes.
std::string printable(std::string_view text, std::size_t max_chars = limits::max_quoted_chars);

/// The number of characters (UTF-8 code points; a stray byte counts as one) in `text`.
std::size_t utf8_length(std::string_view text);

}  // namespace teamtree::task
