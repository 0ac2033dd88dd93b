#pragma once
// Internal: reading task and scenario input with its limits (limits.hpp): regular files
// only, at most max_file_bytes, YAML nesting and aliases checked before anything walks it.

#include <yaml-cpp/yaml.h>

#include <optional>
#include <string>
#include <string_view>

namespace teamtree::task::detail {

/// Reads at most limits::max_file_bytes + 1 bytes of a regular file into `text`. On failure
/// returns why, for a message ("No such file or directory", "it is a directory, not a
/// file", "it is a character device, not a regular file"); nothing is opened that is not a
/// regular file (a FIFO would block, /dev/zero never ends).
std::optional<std::string> read_regular_file(const std::string& path, std::string& text);

/// The text of a task or scenario file; throws task_error naming the file and the reason.
std::string read_input_file(const std::string& path);

/// Throws task_error when `text` is longer than limits::max_file_bytes, at the place where
/// the limit falls; `what` says what the text is ("file", "expression").
void check_input_size(std::string_view text, const std::string& file, const std::string& what = "file");

/// Parses YAML text after checking its size and nesting; a syntax error becomes a
/// diagnostic with its position; a document whose aliases spell out more than
/// limits::max_expanded_yaml is refused.
YAML::Node load_yaml_text(const std::string& text, const std::string& file);

}  // namespace teamtree::task::detail
