#pragma once
// Text escaped for XML and HTML, written once: the Gantt chart's SVG and the endpoint's pages.

#include <string>

namespace teamtree::view {

/// Escaped for XML text and attributes; control characters, which XML 1.0 cannot hold even
/// escaped, become U+FFFD. UTF-8 passes through as it is.
inline std::string xml_escape(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      case '\n':
        out += "&#10;";
        break;
      case '\t':
        out += ' ';
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20 || c == 0x7F)
          out += "\xEF\xBF\xBD";
        else
          out += c;
    }
  }
  return out;
}

}  // namespace teamtree::view
