// Reading a trace back (docs/semantics.md, "The trace"): the header, then one event a line.
// Every line is bounded before it is parsed, so a huge or endless input costs at most a line's
// limit of memory beyond the events kept.

#include "teamtree/view/trace_file.hpp"

#include <sys/stat.h>

#include <array>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <unordered_map>

#include "teamtree/task/limits.hpp"

namespace teamtree::view {

namespace {

using json = nlohmann::json;

// Lines of at most `limit` bytes (without the newline), read in blocks: std::getline alone
// would hold an endless line in memory before we could refuse it.
class line_reader {
 public:
  explicit line_reader(std::istream& in) : in_(in) {}

  // False at the end of the input; throws (via too_long) when a line passes `limit`.
  template <class TooLong>
  bool next(std::string& line, std::size_t limit, TooLong too_long) {
    line.clear();
    bool any = false;
    for (;;) {
      if (pos_ == len_) {
        if (!in_) return any;
        in_.read(buf_.data(), static_cast<std::streamsize>(buf_.size()));
        len_ = static_cast<std::size_t>(in_.gcount());
        pos_ = 0;
        if (len_ == 0) return any;
      }
      any = true;
      const char* start = buf_.data() + pos_;
      const void* nl = std::memchr(start, '\n', len_ - pos_);
      std::size_t n = nl ? static_cast<std::size_t>(static_cast<const char*>(nl) - start) : len_ - pos_;
      if (line.size() + n > limit) too_long();
      line.append(start, n);
      pos_ += n;
      if (nl) {
        ++pos_;
        return true;
      }
    }
  }

 private:
  std::istream& in_;
  std::array<char, 64 * 1024> buf_{};
  std::size_t pos_ = 0, len_ = 0;
};

std::string with_commas(std::size_t n) {
  std::string s = std::to_string(n);
  for (int i = static_cast<int>(s.size()) - 3; i > 0; i -= 3) s.insert(static_cast<std::size_t>(i), ",");
  return s;
}

std::string bytes_text(std::size_t n) {
  if (n % (1024 * 1024) == 0) return std::to_string(n / (1024 * 1024)) + " MiB";
  if (n % 1024 == 0) return std::to_string(n / 1024) + " KiB";
  return with_commas(n) + " bytes";
}

std::string time_text(double t) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.6g s", t);
  return buf;
}

bool blank(const std::string& s) {
  return s.find_first_not_of(" \t\r") == std::string::npos;
}

// Brackets nested deeper than the limit, outside strings: told before nlohmann builds the value.
bool too_deep(const std::string& s) {
  int depth = 0;
  bool in_string = false, escaped = false;
  for (char c : s) {
    if (in_string) {
      if (escaped)
        escaped = false;
      else if (c == '\\')
        escaped = true;
      else if (c == '"')
        in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > max_trace_nesting) return true;
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
  return false;
}

// Where we are, for the messages.
struct place {
  const std::string& origin;
  std::size_t line = 0;
  [[noreturn]] void fail(const std::string& why) const {
    throw std::runtime_error(origin + ":" + std::to_string(line) + ": " + why);
  }
};

json parse_line(const std::string& text, const place& at) {
  if (too_deep(text))
    at.fail("JSON nested deeper than " + std::to_string(max_trace_nesting) + " levels (the limit)");
  try {
    json j = json::parse(text);
    if (!j.is_object()) at.fail("not a JSON object: each line of a trace is one");
    return j;
  } catch (const json::parse_error& e) {
    std::string what = e.what();
    auto colon = what.find(": ");  // after "[json.exception.parse_error.101] parse error at ..."
    at.fail("not JSON (at byte " + std::to_string(e.byte) +
            "): " + (colon == std::string::npos ? what : what.substr(colon + 2)));
  }
}

std::string text_field(const json& j, const char* key, bool required, const place& at, const char* what) {
  auto it = j.find(key);
  if (it == j.end() || it->is_null()) {
    if (required) at.fail(std::string(what) + " has no \"" + key + "\"");
    return {};
  }
  if (!it->is_string()) at.fail(std::string(what) + "'s \"" + key + "\" is not a string");
  return it->get<std::string>();
}

double number_field(const json& j, const char* key, const place& at, const char* what) {
  auto it = j.find(key);
  if (it == j.end()) at.fail(std::string(what) + " has no \"" + key + "\"");
  if (!it->is_number()) at.fail(std::string(what) + "'s \"" + key + "\" is not a number");
  double v = it->get<double>();
  if (!std::isfinite(v) || v < 0) at.fail(std::string(what) + "'s \"" + key + "\" is not a time ≥ 0");
  if (v > max_trace_seconds)
    at.fail(std::string(what) + "'s \"" + key + "\" is past " + time_text(max_trace_seconds) +
            " (the limit)");
  return v;
}

std::string lower(std::string s) {
  for (auto& c : s)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  return s;
}

void read_nodes(const json& h, trace_doc& doc, std::unordered_map<std::string, int>& index, const place& at) {
  auto it = h.find("nodes");
  if (it == h.end() || !it->is_array()) at.fail("the header has no \"nodes\" array");
  if (it->size() > task::limits::max_nodes)
    at.fail("the header lists " + with_commas(it->size()) + " nodes: more than " +
            with_commas(task::limits::max_nodes) + " (the limit)");
  for (const auto& n : *it) {
    std::string what = "node #" + std::to_string(doc.nodes.size()) + " of the header";
    if (!n.is_object()) at.fail(what + " is not an object");
    trace_node tn;
    tn.id = text_field(n, "id", true, at, what.c_str());
    tn.label = text_field(n, "label", true, at, what.c_str());
    tn.kind = lower(text_field(n, "kind", true, at, what.c_str()));
    tn.collab = lower(text_field(n, "collab", false, at, what.c_str()));
    if (tn.kind != "then" && tn.kind != "or" && tn.kind != "and" && tn.kind != "while" &&
        tn.kind != "behavior")
      at.fail(what + " has kind \"" + tn.kind + "\": not then, or, and, while or behavior");
    auto p = n.find("parent");
    if (p == n.end() || !p->is_number_integer()) at.fail(what + "'s \"parent\" is not an index");
    long long parent = p->get<long long>();
    // Pre-order: a parent comes before its children, so the tree has no cycle.
    if (parent < -1 || parent >= static_cast<long long>(doc.nodes.size()))
      at.fail(what + "'s parent " + std::to_string(parent) + " is not an earlier node (or -1)");
    if (parent >= 0 && doc.nodes[static_cast<std::size_t>(parent)].kind == "behavior")
      at.fail(what + "'s parent " + std::to_string(parent) + " is a behavior");
    tn.parent = static_cast<int>(parent);
    if (n.contains("duration")) tn.duration = number_field(n, "duration", at, what.c_str());
    if (!index.emplace(tn.id, static_cast<int>(doc.nodes.size())).second)
      at.fail(what + " has the id \"" + tn.id + "\" of an earlier node");
    doc.nodes.push_back(std::move(tn));
  }
}

void read_header(const json& h, trace_doc& doc, std::unordered_map<std::string, int>& index,
                 const place& at) {
  if (h.value("event", json()) != "task" || !h.contains("trace"))
    at.fail(
        "not a teamtree trace: its first line is not the task header {\"event\":\"task\",\"trace\":1,...} "
        "(a trace of a teamtree older than trace format 1?)");
  const json& v = h["trace"];
  if (!v.is_number_integer() || v.get<long long>() != 1)
    at.fail("trace format " + v.dump() + ": this teamtree reads format 1");
  doc.task = text_field(h, "detail", false, at, "the header");
  read_nodes(h, doc, index, at);
  auto r = h.find("robots");
  if (r == h.end() || !r->is_array()) at.fail("the header has no \"robots\" array");
  if (r->size() > task::limits::max_robots)
    at.fail("the header lists " + with_commas(r->size()) + " robots: more than " +
            with_commas(task::limits::max_robots) + " (the limit)");
  for (const auto& id : *r) {
    if (!id.is_string())
      at.fail("robot #" + std::to_string(doc.robots.size()) + " of the header is not a string");
    doc.robots.push_back(id.get<std::string>());
  }
  auto lb = h.find("lower_bound");
  if (lb != h.end() && !lb->is_null()) doc.lower_bound = number_field(h, "lower_bound", at, "the header");
}

trace_line read_event(const json& j, const trace_doc& doc, const std::unordered_map<std::string, int>& index,
                      const place& at) {
  if (j.contains("trace") && j.value("event", json()) == "task")
    at.fail("a second task header: one trace a file (were two traces joined?)");
  trace_line e;
  e.t = number_field(j, "t", at, "the event");
  e.robot = text_field(j, "robot", true, at, "the event");
  e.event = text_field(j, "event", true, at, "the event");
  e.node = text_field(j, "node", false, at, "the event");
  e.name = text_field(j, "name", false, at, "the event");
  e.detail = text_field(j, "detail", false, at, "the event");
  if (!e.node.empty()) {
    auto it = index.find(e.node);
    if (it == index.end()) at.fail("node \"" + e.node + "\" is not a node of the header's task");
    e.node_index = it->second;
    if (e.name.empty()) e.name = doc.nodes[static_cast<std::size_t>(it->second)].label;
  }
  return e;
}

}  // namespace

int trace_doc::find(const std::string& node_id) const {
  for (std::size_t i = 0; i < nodes.size(); ++i)
    if (nodes[i].id == node_id) return static_cast<int>(i);
  return -1;
}

trace_doc read_trace(std::istream& in, const std::string& origin) {
  return read_trace(in, origin, trace_limits{});
}

trace_doc read_trace(std::istream& in, const std::string& origin, const trace_limits& limits) {
  trace_doc doc;
  std::unordered_map<std::string, int> index;
  line_reader reader(in);
  place at{origin};
  bool have_header = false;
  std::string text;
  for (;;) {
    std::size_t limit = have_header ? limits.line_bytes : limits.header_bytes;
    ++at.line;
    bool more = reader.next(text, limit, [&] {
      at.fail(std::string(have_header ? "an event line" : "the header line") + " longer than " +
              bytes_text(limit) + " (the limit)");
    });
    if (!more) break;
    if (blank(text)) continue;
    json j = parse_line(text, at);
    if (!have_header) {
      read_header(j, doc, index, at);
      have_header = true;
      continue;
    }
    if (doc.events.size() >= limits.events)
      at.fail("more than " + with_commas(limits.events) + " events (the limit)");
    trace_line e = read_event(j, doc, index, at);
    if (!doc.events.empty() && e.t < doc.events.back().t)
      at.fail("time goes back (" + time_text(e.t) + " after " + time_text(doc.events.back().t) +
              "): a trace's events are in world-time order");
    doc.events.push_back(std::move(e));
  }
  if (in.bad()) throw std::runtime_error(origin + ": cannot read (" + std::strerror(errno) + ")");
  if (!have_header) throw std::runtime_error(origin + ":1: empty: not a teamtree trace (no task header)");
  return doc;
}

trace_doc read_trace_file(const std::string& path) {
  if (path == "-") return read_trace(std::cin, "<stdin>");
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0)
    throw std::runtime_error(path + ": cannot read (" + std::strerror(errno) + ")");
  if (!S_ISREG(st.st_mode))
    throw std::runtime_error(path + ": not a regular file (a directory, device or FIFO is not a trace)");
  std::ifstream f(path, std::ios::binary);
  if (!f) throw std::runtime_error(path + ": cannot read (" + std::strerror(errno) + ")");
  return read_trace(f, path);
}

}  // namespace teamtree::view
