#pragma once
// Behavior parameters (docs/semantics.md §1 "Params"): the values a behavior spec declares under
// `params:` and the arguments a leaf of the tree gives them, as in `goto(table)` or
// `goto(to=sink, speed=0.5)`. A leaf with arguments is an instance of its behavior: a spec of
// its own, named by the call's canonical text, with those params bound.

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace teamtree::task {

/// A parameter or world value: a number, string, boolean, list or map (JSON's data model).
using value = nlohmann::json;

/// One argument of a call: positional (key empty) or named (key=value).
struct call_arg {
  std::string key;
  value val;
};

/// A leaf written as a call: `base(args…)`.
struct call {
  std::string base;
  std::vector<call_arg> args;
};

/// A problem in a call's text, at a byte offset of it.
struct call_error {
  size_t offset = 0;
  std::string message;
};

/// Reads `base(arg, key=value, …)`. Values: numbers, true/false, bare words (strings such as
/// table or kitchen/shelf-2), "quoted strings" (JSON escapes), JSON lists and maps. Text
/// without '(' is a plain name: nothing (no call), `error` untouched.
std::optional<call> parse_call(std::string_view text, call_error& error);

/// The index of the character that closes what opens at text[start] ('(', '[', '{' or '"'):
/// brackets balanced and matched outside JSON strings (with their escapes). npos when nothing
/// closes it within `max` characters of start (or before the end), or a bracket closes what
/// is not open.
std::size_t balanced_end(std::string_view text, std::size_t start, std::size_t max = std::string_view::npos);

/// The call's canonical text: `base(a, k=v)`, values written as they would be read back
/// (a bare word where one reads back the same, JSON otherwise).
std::string call_text(const call& c);

/// A value as written in a call or a message: a bare word for a string that reads back as
/// itself, JSON otherwise.
std::string value_text(const value& v);

/// "a number", "a string", … for messages.
std::string_view value_type_name(const value& v);

}  // namespace teamtree::task
