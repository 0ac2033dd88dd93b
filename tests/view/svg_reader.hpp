#pragma once
// The SVG of a chart read as XML-ish text for the tests: its elements with their attributes, and
// whether every tag that opens also closes. Enough for SVG that teamtree writes (no CDATA, no
// comments, attributes in double quotes); not a general XML parser.

#include <map>
#include <regex>
#include <string>
#include <vector>

namespace teamtree::testing {

struct svg_element {
  std::string tag;
  std::map<std::string, std::string> attrs;
  std::string text;  // the text right after the opening tag, up to the next tag

  std::string attr(const std::string& name) const {
    auto it = attrs.find(name);
    return it == attrs.end() ? "" : it->second;
  }
  double num(const std::string& name) const { return std::stod(attr(name)); }
  /// `cls` is one of the words of the class attribute.
  bool has_class(const std::string& cls) const {
    std::string c = " " + attr("class") + " ";
    return c.find(" " + cls + " ") != std::string::npos;
  }
};

inline std::vector<svg_element> svg_elements(const std::string& svg) {
  std::vector<svg_element> out;
  static const std::regex tag(R"(<([A-Za-z][\w:-]*)((?:\s+[\w:-]+="[^"]*")*)\s*(/?)>([^<]*))");
  static const std::regex attr(R"re(([\w:-]+)="([^"]*)")re");
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), tag); it != std::sregex_iterator(); ++it) {
    svg_element e;
    e.tag = (*it)[1];
    std::string attrs = (*it)[2];
    for (auto a = std::sregex_iterator(attrs.begin(), attrs.end(), attr); a != std::sregex_iterator(); ++a)
      e.attrs[(*a)[1]] = (*a)[2];
    e.text = (*it)[4];
    out.push_back(std::move(e));
  }
  return out;
}

/// Elements with the class word `cls` (and, when given, the tag).
inline std::vector<svg_element> with_class(const std::vector<svg_element>& all, const std::string& cls,
                                           const std::string& tag = "") {
  std::vector<svg_element> out;
  for (const auto& e : all)
    if (e.has_class(cls) && (tag.empty() || e.tag == tag)) out.push_back(e);
  return out;
}

/// "" when every opening tag is closed in order, else what is wrong; also refuses a raw '<' or
/// '&' that starts no tag or entity.
inline std::string xml_balance(const std::string& svg) {
  std::vector<std::string> stack;
  static const std::regex any(
      R"(<(/?)([A-Za-z][\w:-]*)[^<>]*?(/?)>|<\?xml[^>]*\?>|(<)|(&(?![a-z]+;|#[0-9]+;)))");
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), any); it != std::sregex_iterator(); ++it) {
    const auto& m = *it;
    if (m[4].matched) return "a raw '<' at byte " + std::to_string(m.position());
    if (m[5].matched) return "a raw '&' at byte " + std::to_string(m.position());
    if (!m[2].matched) continue;  // the XML declaration
    std::string name = m[2];
    if (m[1].length()) {
      if (stack.empty() || stack.back() != name) return "</" + name + "> closes nothing open";
      stack.pop_back();
    } else if (!m[3].length()) {
      stack.push_back(name);
    }
  }
  return stack.empty() ? "" : "<" + stack.back() + "> is not closed";
}

}  // namespace teamtree::testing
