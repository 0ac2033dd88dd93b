#pragma once
// Text for SVG: XML escaping, numbers printed one way (so that the same chart is the same bytes),
// and cutting a label to a width. Internal to teamtree::view.

#include <cstddef>
#include <cstdio>
#include <string>

#include "teamtree/view/xml_escape.hpp"

namespace teamtree::view::detail {

/// Text from the trace that the chart repeats is cut, so that its size is bounded by its bars
/// and marks: names (robots, behaviors, goals, node ids) to this many characters, details (why
/// an abort, what the world changed) to more, and a merged mark lists the first few.
inline constexpr std::size_t max_name = 64;
inline constexpr std::size_t max_detail = 160;
inline constexpr std::size_t max_titles_merged = 3;

/// Escaped for SVG text and attributes (xml_escape.hpp).
inline std::string xml(const std::string& s) {
  return xml_escape(s);
}

/// A coordinate: two decimals, never "-0.00".
inline std::string num(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  std::string s = buf;
  if (s == "-0.00") s = "0.00";
  return s;
}

inline std::size_t code_points(const std::string& s) {
  std::size_t n = 0;
  for (unsigned char c : s) n += (c & 0xC0) != 0x80;
  return n;
}

/// At most `max` characters, cut between UTF-8 sequences, with "…" when cut.
inline std::string shorten(const std::string& s, std::size_t max) {
  if (code_points(s) <= max) return s;
  std::size_t seen = 0, i = 0;
  for (; i < s.size(); ++i) {
    if ((static_cast<unsigned char>(s[i]) & 0xC0) != 0x80 && seen++ == max - 1) break;
  }
  return s.substr(0, i) + "…";
}

/// Roughly how wide text is in a sans-serif font of `size` pixels (to place labels; a browser's
/// font may differ a little).
inline double text_width(const std::string& s, double size) {
  return static_cast<double>(code_points(s)) * size * 0.58;
}

}  // namespace teamtree::view::detail
