#include "teamtree/task/params.hpp"

#include <cctype>

#include "teamtree/task/limits.hpp"
#include "teamtree/task/parser.hpp"

namespace teamtree::task {

namespace {

bool space(char c) {
  return std::isspace(static_cast<unsigned char>(c)) != 0;
}
// A bare word runs to a space or a character that separates arguments.
bool bare_char(char c) {
  return !space(c) && c != ',' && c != '(' && c != ')' && c != '=' && c != '"' && c != '[' && c != ']' &&
         c != '{' && c != '}';
}
bool word_start(char c) {
  return std::isalpha(static_cast<unsigned char>(c)) || c == '_' || c == '/';
}
bool is_bare_word(std::string_view w) {
  if (w.empty() || !word_start(w[0])) return false;
  for (char c : w)
    if (!bare_char(c) || static_cast<unsigned char>(c) >= 0x80) return false;
  return w != "true" && w != "false" && w != "null";
}

class call_reader {
 public:
  call_reader(std::string_view text, call_error& err) : t_(text), err_(err) {}

  std::optional<call> read() {
    const size_t open = t_.find('(');
    if (open == std::string_view::npos) return std::nullopt;
    call c;
    c.base = std::string(t_.substr(0, open));
    if (!is_identifier(c.base)) return fail(0, "expected a behavior name before '('");
    i_ = open + 1;
    skip();
    if (at(')')) {
      ++i_;
      return finish(c);
    }
    for (;;) {
      skip();
      call_arg a;
      const size_t start = i_;
      if (i_ < t_.size() && word_start(t_[i_])) {
        // A key if '=' follows the word, else a bare-word value.
        size_t j = i_;
        while (j < t_.size() && bare_char(t_[j])) ++j;
        size_t k = j;
        while (k < t_.size() && space(t_[k])) ++k;
        if (k < t_.size() && t_[k] == '=') {
          a.key = std::string(t_.substr(i_, j - i_));
          if (!is_identifier(a.key)) return fail(start, "expected a parameter name before '='");
          for (const auto& other : c.args)
            if (other.key == a.key) return fail(start, "parameter '" + a.key + "' is given twice");
          i_ = k + 1;
          skip();
        }
      }
      if (a.key.empty())
        for (const auto& other : c.args)
          if (!other.key.empty()) return fail(start, "a positional argument after a named one");
      auto v = read_value();
      if (!v) return std::nullopt;
      a.val = std::move(*v);
      c.args.push_back(std::move(a));
      skip();
      if (at(',')) {
        ++i_;
        continue;
      }
      if (at(')')) {
        ++i_;
        return finish(c);
      }
      if (i_ >= t_.size()) return fail(i_, "expected ')' to close the arguments of '" + c.base + "'");
      return fail(i_, "expected ',' or ')' after an argument");
    }
  }

 private:
  std::optional<call> finish(call& c) {
    skip();
    if (i_ != t_.size()) return fail(i_, "unexpected text after the arguments of '" + c.base + "'");
    return std::move(c);
  }
  std::nullopt_t fail(size_t at, std::string msg) {
    err_ = {at, std::move(msg)};
    return std::nullopt;
  }
  bool at(char c) const { return i_ < t_.size() && t_[i_] == c; }
  void skip() {
    while (i_ < t_.size() && space(t_[i_])) ++i_;
  }

  std::optional<value> read_value() {
    const size_t start = i_;
    if (i_ >= t_.size() || at(')') || at(',')) return fail(i_, "expected a value");
    const char c = t_[i_];
    if (c == '"' || c == '[' || c == '{') {
      // JSON: scan to its end, then parse.
      const size_t j = balanced_end(t_, i_);
      if (j == std::string_view::npos)
        return fail(start, c == '"' ? "unterminated string" : "unterminated JSON value");
      i_ = j + 1;
      value v = value::parse(t_.substr(start, i_ - start), nullptr, false);
      if (v.is_discarded()) return fail(start, "not a valid JSON value");
      return v;
    }
    size_t j = i_;
    while (j < t_.size() && bare_char(t_[j])) ++j;
    const std::string_view w = t_.substr(i_, j - i_);
    if (w.empty()) return fail(start, "expected a value");
    i_ = j;
    if (w == "true") return value(true);
    if (w == "false") return value(false);
    if (is_bare_word(w)) return value(std::string(w));
    value v = value::parse(w, nullptr, false);
    if (!v.is_discarded() && v.is_number()) return v;
    return fail(start, "expected a number, true, false, a name, a \"string\" or JSON");
  }

  std::string_view t_;
  call_error& err_;
  size_t i_ = 0;
};

}  // namespace

std::optional<call> parse_call(std::string_view text, call_error& error) {
  return call_reader(text, error).read();
}

std::string value_text(const value& v) {
  if (v.is_string() && is_bare_word(v.get_ref<const std::string&>())) return v.get<std::string>();
  return v.dump(-1, ' ', false, value::error_handler_t::replace);
}

std::string call_text(const call& c) {
  std::string out = c.base + "(";
  for (size_t i = 0; i < c.args.size(); ++i) {
    if (i) out += ", ";
    if (!c.args[i].key.empty()) out += c.args[i].key + "=";
    out += value_text(c.args[i].val);
  }
  return out + ")";
}

std::string_view value_type_name(const value& v) {
  switch (v.type()) {
    case value::value_t::null:
      return "null";
    case value::value_t::boolean:
      return "a boolean";
    case value::value_t::number_integer:
    case value::value_t::number_unsigned:
      return "an integer";
    case value::value_t::number_float:
      return "a number";
    case value::value_t::string:
      return "a string";
    case value::value_t::array:
      return "a list";
    case value::value_t::object:
      return "a map";
    default:
      return "a value";
  }
}

std::size_t balanced_end(std::string_view text, std::size_t start, std::size_t max) {
  std::string open;  // the closers expected, innermost last
  bool in_string = false;
  for (std::size_t j = start; j < text.size() && j - start < max; ++j) {
    const char c = text[j];
    if (in_string) {
      if (c == '\\')
        ++j;
      else if (c == '"')
        in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '(' || c == '[' || c == '{') {
      open += c == '(' ? ')' : c == '[' ? ']' : '}';
    } else if (c == ')' || c == ']' || c == '}') {
      if (open.empty() || open.back() != c) return std::string_view::npos;  // closes what is not open
      open.pop_back();
    }
    if (!in_string && open.empty()) return j;
  }
  return std::string_view::npos;
}

}  // namespace teamtree::task
