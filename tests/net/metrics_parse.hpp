#pragma once
// A strict reader of the Prometheus text exposition format (0.0.4), written from the format's
// description for the tests: every line a `# HELP`, a `# TYPE` or a sample; a family's HELP
// and TYPE once each, before its samples; counters named *_total; a histogram's _bucket lines
// with le, cumulative, +Inf last and equal to _count; label values with only \\ \" \n escapes.
// What breaks a rule is an error, named with its line.

#include <cmath>
#include <cstdlib>
#include <map>
#include <optional>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace teamtree::testing {

struct prom_sample {
  std::string name;
  std::map<std::string, std::string> labels;
  double value = 0;
};

struct prom_doc {
  std::map<std::string, std::string> types, helps;
  std::vector<prom_sample> samples;
  std::vector<std::string> errors;

  /// The value of the sample `name` whose labels include `labels`, if exactly one matches.
  std::optional<double> value(const std::string& name,
                              const std::map<std::string, std::string>& labels = {}) const {
    std::optional<double> found;
    for (const auto& s : samples) {
      if (s.name != name) continue;
      bool match = true;
      for (const auto& [k, v] : labels) {
        auto it = s.labels.find(k);
        if (it == s.labels.end() || it->second != v) match = false;
      }
      if (!match) continue;
      if (found) return std::nullopt;  // ambiguous
      found = s.value;
    }
    return found;
  }
  /// Every sample of `name` summed.
  double sum(const std::string& name) const {
    double t = 0;
    for (const auto& s : samples)
      if (s.name == name) t += s.value;
    return t;
  }
  std::vector<const prom_sample*> of(const std::string& name) const {
    std::vector<const prom_sample*> out;
    for (const auto& s : samples)
      if (s.name == name) out.push_back(&s);
    return out;
  }
  std::string error_text() const {
    std::string s;
    for (const auto& e : errors) s += e + "\n";
    return s;
  }
};

inline std::optional<double> prom_value(const std::string& t) {
  if (t == "+Inf") return HUGE_VAL;
  if (t == "-Inf") return -HUGE_VAL;
  if (t == "NaN") return std::nan("");
  if (t.empty()) return std::nullopt;
  char* end = nullptr;
  double v = std::strtod(t.c_str(), &end);
  if (*end != '\0') return std::nullopt;
  return v;
}

inline prom_doc parse_prometheus(const std::string& text) {
  prom_doc d;
  static const std::regex name_re("[a-zA-Z_:][a-zA-Z0-9_:]*");
  static const std::regex label_re("[a-zA-Z_][a-zA-Z0-9_]*");
  std::istringstream in(text);
  std::string line;
  int n = 0;
  auto err = [&](const std::string& why) {
    d.errors.push_back("line " + std::to_string(n) + ": " + why + ": " + line);
  };
  if (text.empty() || text.back() != '\n') {
    n = 0;
    err("the text does not end with a line feed");
  }
  // The family a sample belongs to: a histogram's _bucket/_sum/_count are its own.
  auto family_of = [&](const std::string& name) {
    for (const char* suffix : {"_bucket", "_sum", "_count"}) {
      const std::string s = suffix;
      if (name.size() > s.size() && name.compare(name.size() - s.size(), s.size(), s) == 0) {
        std::string base = name.substr(0, name.size() - s.size());
        auto t = d.types.find(base);
        if (t != d.types.end() && t->second == "histogram") return base;
      }
    }
    return name;
  };
  std::map<std::string, std::vector<prom_sample>> buckets;  // histogram → its _bucket samples
  while (std::getline(in, line)) {
    ++n;
    if (line.empty()) {
      err("an empty line");
      continue;
    }
    if (line[0] == '#') {
      std::istringstream w(line);
      std::string hash, kind, name;
      w >> hash >> kind >> name;
      if (hash != "#" || (kind != "HELP" && kind != "TYPE")) continue;  // a comment
      if (!std::regex_match(name, name_re)) err("not a metric name");
      std::string rest;
      std::getline(w, rest);
      if (!rest.empty() && rest[0] == ' ') rest.erase(0, 1);
      if (kind == "HELP") {
        if (d.helps.count(name)) err("a second HELP");
        if (d.types.count(name)) err("HELP after TYPE");
        for (size_t i = 0; i < rest.size(); ++i)
          if (rest[i] == '\\' && (i + 1 >= rest.size() || (rest[i + 1] != '\\' && rest[i + 1] != 'n')))
            err("a bad escape in HELP");
          else if (rest[i] == '\\')
            ++i;
        d.helps[name] = rest;
      } else {
        if (d.types.count(name)) err("a second TYPE");
        if (rest != "counter" && rest != "gauge" && rest != "histogram" && rest != "summary" &&
            rest != "untyped")
          err("an unknown type");
        if (rest == "counter" && (name.size() < 6 || name.compare(name.size() - 6, 6, "_total") != 0))
          err("a counter not named *_total");
        for (const auto& s : d.samples)
          if (family_of(s.name) == name) err("TYPE after the family's samples");
        d.types[name] = rest;
      }
      continue;
    }
    prom_sample s;
    size_t i = 0;
    while (i < line.size() && line[i] != '{' && line[i] != ' ') ++i;
    s.name = line.substr(0, i);
    if (!std::regex_match(s.name, name_re)) err("not a metric name");
    if (i < line.size() && line[i] == '{') {
      ++i;
      while (i < line.size() && line[i] != '}') {
        size_t eq = line.find('=', i);
        if (eq == std::string::npos) {
          err("a label without =");
          break;
        }
        std::string key = line.substr(i, eq - i);
        if (!std::regex_match(key, label_re)) err("not a label name");
        i = eq + 1;
        if (i >= line.size() || line[i] != '"') {
          err("a label value not quoted");
          break;
        }
        ++i;
        std::string v;
        bool closed = false;
        for (; i < line.size(); ++i) {
          char c = line[i];
          if (c == '"') {
            closed = true;
            ++i;
            break;
          }
          if (c == '\\') {
            if (i + 1 >= line.size()) break;
            char e = line[++i];
            if (e == '\\')
              v += '\\';
            else if (e == '"')
              v += '"';
            else if (e == 'n')
              v += '\n';
            else
              err("a bad escape in a label value");
          } else {
            v += c;
          }
        }
        if (!closed) {
          err("a label value not closed");
          break;
        }
        if (s.labels.count(key)) err("a label twice");
        s.labels[key] = v;
        if (i < line.size() && line[i] == ',') ++i;
      }
      if (i >= line.size() || line[i] != '}') {
        err("labels not closed");
        continue;
      }
      ++i;
    }
    if (i >= line.size() || line[i] != ' ') {
      err("no space before the value");
      continue;
    }
    auto v = prom_value(line.substr(i + 1));
    if (!v) {
      err("not a value (or a timestamp, which teamtree never writes)");
      continue;
    }
    s.value = *v;
    const std::string fam = family_of(s.name);
    if (!d.types.count(fam)) err("a sample before its family's TYPE");
    if (!d.helps.count(fam)) err("a sample without its family's HELP");
    if (d.types.count(fam) && d.types[fam] == "histogram" && s.name == fam + "_bucket") {
      if (!s.labels.count("le")) err("a bucket without le");
      buckets[fam].push_back(s);
    }
    d.samples.push_back(std::move(s));
  }
  for (const auto& [fam, bs] : buckets) {
    double last = -1, last_le = -HUGE_VAL;
    for (const auto& b : bs) {
      auto le = prom_value(b.labels.at("le"));
      if (!le || *le <= last_le) d.errors.push_back(fam + ": buckets not in ascending le");
      if (le) last_le = *le;
      if (b.value < last) d.errors.push_back(fam + ": buckets not cumulative");
      last = b.value;
    }
    if (bs.empty() || bs.back().labels.at("le") != "+Inf") d.errors.push_back(fam + ": no +Inf bucket last");
    auto count = d.value(fam + "_count");
    if (!count || !d.value(fam + "_sum")) d.errors.push_back(fam + ": no _sum or _count");
    if (count && !bs.empty() && bs.back().value != *count)
      d.errors.push_back(fam + ": +Inf bucket is not _count");
  }
  return d;
}

}  // namespace teamtree::testing
