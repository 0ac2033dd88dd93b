#include "teamtree/task/diagnostic.hpp"

#include <algorithm>
#include <cstdio>

#include "teamtree/task/limits.hpp"
#include "utf8.hpp"

namespace teamtree::task {

std::string format(const diagnostic& d) {
  std::string out;
  if (!d.file.empty()) out += d.file + ":";
  if (d.line > 0) out += std::to_string(d.line) + ":" + std::to_string(d.col) + ":";
  if (!out.empty()) out += " ";
  out += d.level == severity::error ? "error: " : "warning: ";
  out += d.message;
  return out;
}

namespace {
std::string summary_message(severity level, std::size_t omitted) {
  const char* what = level == severity::error ? "error" : "warning";
  return "… and " + std::to_string(omitted) + " more " + what + (omitted == 1 ? "" : "s") +
         " (the limit is " + std::to_string(limits::max_errors) + " " + what + "s)";
}
}  // namespace

void add_diagnostic(std::vector<diagnostic>& list, diagnostic d) {
  std::size_t shown = 0;
  diagnostic* summary = nullptr;
  for (auto& have : list) {
    if (have.level != d.level) continue;
    if (have.omitted > 0)
      summary = &have;
    else
      ++shown;
  }
  const std::size_t count = d.omitted > 0 ? d.omitted : 1;
  if (d.omitted == 0 && !summary && shown < limits::max_errors) {
    list.push_back(std::move(d));
    return;
  }
  if (!summary) {
    // The first one left out gives the summary its place.
    d.omitted = 0;
    d.message.clear();
    list.push_back(std::move(d));
    summary = &list.back();
  }
  summary->omitted += count;
  summary->message = summary_message(summary->level, summary->omitted);
}

namespace {
std::string join_messages(const std::vector<diagnostic>& diags) {
  std::string out;
  for (const auto& d : diags) {
    if (!out.empty()) out += '\n';
    out += format(d);
  }
  return out;
}

std::vector<diagnostic> capped(std::vector<diagnostic> diags) {
  std::size_t errors = 0, warnings = 0;
  for (const auto& d : diags) (d.level == severity::error ? errors : warnings) += 1;
  if (errors <= limits::max_errors && warnings <= limits::max_errors) return diags;
  std::vector<diagnostic> out;
  for (auto& d : diags) add_diagnostic(out, std::move(d));
  return out;
}
}  // namespace

task_error::task_error(std::vector<diagnostic> diags) : task_error(capped(std::move(diags)), capped_tag{}) {}

task_error::task_error(std::vector<diagnostic> diags, capped_tag)
    : std::runtime_error(join_messages(diags)), diags_(std::move(diags)) {}

namespace {
// Edit distance, or `bound` when it is at least `bound` (then the rows stop early).
size_t edit_distance(const std::string& a, const std::string& b, size_t bound) {
  std::vector<size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    size_t row_min = cur[0];
    for (size_t j = 1; j <= b.size(); ++j) {
      size_t subst = prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, subst});
      row_min = std::min(row_min, cur[j]);
    }
    if (row_min >= bound) return bound;
    std::swap(prev, cur);
  }
  return std::min(prev[b.size()], bound);
}
}  // namespace

size_t edit_distance(const std::string& a, const std::string& b) {
  return edit_distance(a, b, std::max(a.size(), b.size()) + 1);
}

std::string closest_match(const std::string& word, const std::vector<std::string>& candidates) {
  std::string best;
  size_t best_d = std::max<size_t>(2, word.size() / 3) + 1;  // farther than this is no typo
  // A budget of compared characters keeps a long list (every goal id of a big tree) cheap;
  // a suggestion is a courtesy, and 100 errors may each ask for one.
  size_t budget = 200000;
  for (const auto& c : candidates) {
    const size_t gap = c.size() > word.size() ? c.size() - word.size() : word.size() - c.size();
    if (gap >= best_d) continue;  // the distance is at least the difference in length
    const size_t cost = (word.size() + 1) * (c.size() + 1);
    if (cost > budget) break;
    budget -= cost;
    size_t d = edit_distance(word, c, best_d);
    if (d < best_d) {
      best_d = d;
      best = c;
    }
  }
  return best;
}

std::string quote(std::string_view text, std::size_t max_chars) {
  return "'" + printable(text, max_chars) + "'";
}

std::string printable(std::string_view text, std::size_t max_chars) {
  std::string out;
  size_t chars = 0;
  for (size_t i = 0; i < text.size();) {
    if (chars == max_chars) {
      out += "…";
      break;
    }
    const unsigned char c = static_cast<unsigned char>(text[i]);
    const size_t n = detail::utf8_sequence(text, i);
    if (n == 1 && c >= 0x20 && c != 0x7f) {
      out += static_cast<char>(c);
    } else if (n > 1) {
      out.append(text.substr(i, n));
    } else if (c == '\n') {
      out += "\\n";
    } else if (c == '\t') {
      out += "\\t";
    } else {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02x", c);
      out += buf;
    }
    i += n == 0 ? 1 : n;
    ++chars;
  }
  return out;
}

std::size_t utf8_length(std::string_view text) {
  std::size_t chars = 0;
  for (size_t i = 0; i < text.size(); ++chars) {
    const size_t n = detail::utf8_sequence(text, i);
    i += n == 0 ? 1 : n;
  }
  return chars;
}

}  // namespace teamtree::task
