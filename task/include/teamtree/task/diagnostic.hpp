#pragma once
// Errors and warnings about task input, each with the place it refers to.

#include <stdexcept>
#include <string>
#include <vector>

namespace teamtree::task {

enum class severity { warning, error };

struct diagnostic {
  severity level = severity::error;
  std::string file;  // empty for text given on the command line
  int line = 0;      // 1-based; 0 when the place is unknown
  int col = 0;
  std::string message;
};

/// "FILE:LINE:COL: error: message" (the compiler style editors understand).
std::string format(const diagnostic& d);

/// Thrown when input is invalid; carries every error found, not only the first.
class task_error : public std::runtime_error {
public:
  explicit task_error(std::vector<diagnostic> diags);
  explicit task_error(diagnostic d) : task_error(std::vector<diagnostic>{std::move(d)}) {}
  const std::vector<diagnostic>& diagnostics() const { return diags_; }

private:
  std::vector<diagnostic> diags_;
};

/// Levenshtein distance: insertions, deletions and substitutions of one character.
size_t edit_distance(const std::string& a, const std::string& b);

/// The candidate closest to `word` by edit distance, if it is close enough to be a likely typo.
std::string closest_match(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace teamtree::task
