#include "yaml_fields.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <set>
#include <sstream>

#include "teamtree/task/parser.hpp"

namespace teamtree::task::detail {

YAML::Node yaml_fields::key_node(const YAML::Node& map, const std::string& key) {
  for (auto it = map.begin(); it != map.end(); ++it)
    if (it->first.IsScalar() && it->first.Scalar() == key) return it->first;
  return YAML::Node();
}

bool yaml_fields::check_unique_keys(const YAML::Node& map, const std::string& what) {
  std::set<std::string> seen;
  bool ok = true;
  for (auto it = map.begin(); it != map.end(); ++it) {
    if (!it->first.IsScalar()) continue;
    if (seen.insert(it->first.Scalar()).second) continue;
    error(it->first, "duplicate key " + quote(it->first.Scalar()) + " in " + what);
    ok = false;
  }
  return ok;
}

bool yaml_fields::is_map(const YAML::Node& n, const std::string& what) {
  if (n.IsMap()) return true;
  error(n, "expected a map for " + what);
  return false;
}

bool yaml_fields::check_keys(const YAML::Node& map, const std::vector<std::string>& allowed,
                             const std::string& what) {
  if (!is_map(map, what)) return false;
  bool ok = check_unique_keys(map, what);
  for (auto it = map.begin(); it != map.end(); ++it) {
    const std::string key = it->first.IsScalar() ? it->first.Scalar() : "?";
    bool known = false;
    for (const auto& a : allowed) known = known || a == key;
    if (known) continue;
    std::string msg = "unknown key " + quote(key) + " in " + what;
    std::string near = counting_only() ? "" : closest_match(key, allowed);
    if (!near.empty())
      msg += ": did you mean '" + near + "'?";
    else {
      msg += " (expected one of:";
      for (const auto& a : allowed) msg += " " + a;
      msg += ")";
    }
    error(it->first, msg);
    ok = false;
  }
  return ok;
}

bool yaml_fields::get_string(const YAML::Node& n, const std::string& what, std::string& out) {
  if (!n.IsScalar()) {
    error(n, "expected a string for " + what);
    return false;
  }
  // Every string field is a name of some kind (descriptions are never read).
  if (!check_name(n, n.Scalar(), what)) return false;
  out = n.Scalar();
  return true;
}

bool yaml_fields::check_name(const YAML::Node& at, const std::string& s, const std::string& what) {
  if (s.rfind(limits::reserved_name_prefix, 0) == 0) {
    error(at, what + " starts with '" + limits::reserved_name_prefix +
                  "', which is reserved for the runtime: " + quote(s));
    return false;
  }
  if (s.size() <= limits::max_name_length || utf8_length(s) <= limits::max_name_length) return true;
  error(at, what + " is longer than " + std::to_string(limits::max_name_length) +
                " characters (the limit): " + quote(s));
  return false;
}

bool yaml_fields::check_length(const YAML::Node& n, size_t limit, const std::string& what,
                               const std::string& entries) {
  if (!(n.IsSequence() || n.IsMap()) || n.size() <= limit) return true;
  // The place of the first entry past the limit.
  YAML::Node first_over;
  size_t i = 0;
  for (auto it = n.begin(); it != n.end() && i <= limit; ++it, ++i)
    if (i == limit) first_over = n.IsMap() ? it->first : YAML::Node(*it);
  error(first_over ? pos_of(first_over) : pos_of(n),
        "more than " + std::to_string(limit) + " " + entries + " in " + what + " (the limit)");
  return false;
}

const std::vector<size_t>& yaml_fields::line_starts() {
  if (line_starts_.empty()) {
    line_starts_.push_back(0);
    for (size_t i = 0; i < source_.size(); ++i)
      if (source_[i] == '\n') line_starts_.push_back(i + 1);
  }
  return line_starts_;
}

namespace {
// A plain scalar as YAML 1.2's core schema types it; quoted scalars (tag "!") are strings.
value scalar_value(const YAML::Node& n) {
  const std::string& s = n.Scalar();
  if (n.Tag() == "!") return s;
  if (s == "true" || s == "True" || s == "TRUE") return true;
  if (s == "false" || s == "False" || s == "FALSE") return false;
  if (s.empty() || s == "~" || s == "null" || s == "Null" || s == "NULL") return nullptr;
  char* end = nullptr;
  errno = 0;
  long long i = std::strtoll(s.c_str(), &end, 10);
  if (end && *end == '\0' && errno == 0 && (std::isdigit(static_cast<unsigned char>(s[0])) || s[0] == '-'))
    return i;
  double d = std::strtod(s.c_str(), &end);
  if (end && *end == '\0' && std::isfinite(d) &&
      (std::isdigit(static_cast<unsigned char>(s[0])) || s[0] == '-' || s[0] == '.' || s[0] == '+'))
    return d;
  return s;
}
}  // namespace

bool yaml_fields::get_value(const YAML::Node& n, const std::string& what, value& out) {
  // Depth is bounded by the pre-scan (limits::max_yaml_depth); size by the caller.
  if (n.IsScalar() || n.IsNull()) {
    out = n.IsNull() ? value(nullptr) : scalar_value(n);
  } else if (n.IsSequence()) {
    if (!check_length(n, limits::max_list_length, what)) return false;
    out = value::array();
    size_t i = 0;
    for (auto it = n.begin(); it != n.end(); ++it, ++i) {
      value v;
      if (!get_value(*it, what + "[" + std::to_string(i) + "]", v)) return false;
      out.push_back(std::move(v));
    }
  } else if (n.IsMap()) {
    if (!check_length(n, limits::max_list_length, what) || !check_unique_keys(n, what)) return false;
    out = value::object();
    for (auto it = n.begin(); it != n.end(); ++it) {
      if (!it->first.IsScalar()) {
        error(it->first, "expected a name as a key of " + what);
        return false;
      }
      const std::string key = it->first.Scalar();
      if (!check_name(it->first, key, "a key of " + what)) return false;
      value v;
      if (!get_value(it->second, what + "." + key, v)) return false;
      out[key] = std::move(v);
    }
  } else {
    error(n, "expected a value for " + what);
    return false;
  }
  if (out.is_string() && !check_name(n, out.get_ref<const std::string&>(), what)) return false;
  return true;
}

bool yaml_fields::get_double(const YAML::Node& n, const std::string& what, double& out, double min,
                             double max) {
  double v = 0;
  if (!n.IsScalar() || !YAML::convert<double>::decode(n, v)) {
    error(n, "expected a number for " + what);
    return false;
  }
  if (!std::isfinite(v)) {
    error(n, "expected a finite number for " + what + ", not " + quote(n.Scalar()));
    return false;
  }
  if (!(v >= min && v <= max)) {
    std::ostringstream s;
    s << what << " is " << v << ": expected a number in [" << min << ", " << max << "]";
    error(n, s.str());
    return false;
  }
  out = v;
  return true;
}

bool yaml_fields::get_int(const YAML::Node& n, const std::string& what, int& out, int min) {
  int v = 0;
  if (!n.IsScalar() || !YAML::convert<int>::decode(n, v)) {
    error(n, "expected a whole number for " + what);
    return false;
  }
  if (v < min) {
    error(n, what + " is " + std::to_string(v) + ": expected at least " + std::to_string(min));
    return false;
  }
  out = v;
  return true;
}

bool yaml_fields::get_bool(const YAML::Node& n, const std::string& what, bool& out) {
  bool v = false;
  if (!n.IsScalar() || !YAML::convert<bool>::decode(n, v)) {
    error(n, "expected true or false for " + what);
    return false;
  }
  out = v;
  return true;
}

bool yaml_fields::get_names(const YAML::Node& n, const std::string& what, std::vector<std::string>& out,
                            bool allow_negation) {
  std::vector<YAML::Node> items;
  if (n.IsScalar())
    items.push_back(n);
  else if (n.IsSequence()) {
    if (!check_length(n, limits::max_list_length, what)) return false;
    for (const auto& i : n) items.push_back(i);
  } else {
    error(n, "expected a list of names for " + what);
    return false;
  }
  bool ok = true;
  out.clear();
  for (const auto& i : items) {
    std::string s = i.IsScalar() ? i.Scalar() : "";
    std::string bare = allow_negation && !s.empty() && s[0] == '!' ? s.substr(1) : s;
    if (i.IsScalar() && !check_name(i, bare, "a name in " + what)) {
      ok = false;
      continue;
    }
    if (!i.IsScalar() || !is_identifier(bare)) {
      error(i, "expected a name ([A-Za-z_][A-Za-z0-9_.-]*" +
                   std::string(allow_negation ? ", '!' to negate" : "") + ") in " + what);
      ok = false;
      continue;
    }
    out.push_back(s);
  }
  return ok;
}

}  // namespace teamtree::task::detail
