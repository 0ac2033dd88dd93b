#pragma once
// Internal: reading typed fields out of yaml-cpp nodes, every error with file:line:col.

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "teamtree/task/diagnostic.hpp"
#include "teamtree/task/expr.hpp"
#include "teamtree/task/limits.hpp"
#include "teamtree/task/params.hpp"

namespace teamtree::task::detail {

class yaml_fields {
 public:
  explicit yaml_fields(std::string file) : file_(std::move(file)) {}

  const std::string& file() const { return file_; }
  /// The file's text, for mapping positions inside scalars.
  std::string& source() { return source_; }
  std::vector<diagnostic>& errors() { return errors_; }
  std::vector<diagnostic>& warnings() { return warnings_; }

  static source_pos pos_of(const YAML::Node& n) {
    auto m = n.Mark();
    if (m.line < 0) return {1, 1};  // a null node (empty file): its start
    return {m.line + 1, m.column + 1};
  }

  void error(const YAML::Node& at, std::string msg) { error(pos_of(at), std::move(msg)); }
  void error(source_pos p, std::string msg) {
    add_diagnostic(errors_, {severity::error, file_, p.line, p.col, std::move(msg)});
  }
  void warning(source_pos p, std::string msg) {
    add_diagnostic(warnings_, {severity::warning, file_, p.line, p.col, std::move(msg)});
  }
  /// Past limits::max_errors an error is only counted: callers may spare it an expensive
  /// message (a "did you mean" search).
  bool counting_only() const { return errors_.size() >= limits::max_errors; }

  /// Offsets where the lines of source() start, computed once.
  const std::vector<size_t>& line_starts();

  /// Checks that `map` is a map whose keys are all in `allowed`; names the unknown ones.
  bool check_keys(const YAML::Node& map, const std::vector<std::string>& allowed, const std::string& what);

  bool is_map(const YAML::Node& n, const std::string& what);
  /// Duplicate keys are errors (YAML would silently keep the last).
  bool check_unique_keys(const YAML::Node& map, const std::string& what);
  bool get_string(const YAML::Node& n, const std::string& what, std::string& out);
  bool get_double(const YAML::Node& n, const std::string& what, double& out, double min, double max);
  bool get_int(const YAML::Node& n, const std::string& what, int& out, int min);
  bool get_bool(const YAML::Node& n, const std::string& what, bool& out);
  /// Any value (task::value): a plain scalar is read as true/false, null, an integer, a number
  /// or else a string; a quoted one is a string; lists and maps nest (README "Limits").
  bool get_value(const YAML::Node& n, const std::string& what, value& out);
  /// A list of identifiers, or one identifier alone.
  bool get_names(const YAML::Node& n, const std::string& what, std::vector<std::string>& out,
                 bool allow_negation);

  /// The key node of `key` in `map` (for positions); `map` must be a map.
  static YAML::Node key_node(const YAML::Node& map, const std::string& key);

  /// False, with an error at the first entry past the limit, when the list or map `n` has
  /// more than `limit` entries (`entries` names them: "entries", "robots").
  bool check_length(const YAML::Node& n, size_t limit, const std::string& what,
                    const std::string& entries = "entries");
  /// False, with an error, when `s` is longer than limits::max_name_length characters or
  /// starts with limits::reserved_name_prefix.
  bool check_name(const YAML::Node& at, const std::string& s, const std::string& what);

 private:
  std::string file_;
  std::string source_;
  std::vector<size_t> line_starts_;
  std::vector<diagnostic> errors_;
  std::vector<diagnostic> warnings_;
};

}  // namespace teamtree::task::detail
