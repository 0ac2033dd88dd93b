#pragma once
// Hand-made traces for the view tests, written as `--trace` writes them (docs/semantics.md,
// "The trace"): a header line for a task and robots, then one event a line.

#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "teamtree/view/trace_file.hpp"

namespace teamtree::testing {

struct node_row {
  std::string id, label, kind;  // kind as the writer spells it: AND, THEN, OR, WHILE, BEHAVIOR
  int parent;
  double duration = 0;
};

inline std::string header_line(const std::string& task, const std::vector<node_row>& nodes,
                               const std::vector<std::string>& robots, std::optional<double> lower_bound) {
  nlohmann::json ns = nlohmann::json::array();
  for (const auto& n : nodes) {
    nlohmann::json j{
        {"id", n.id}, {"label", n.label}, {"kind", n.kind}, {"collab", "shared"}, {"parent", n.parent}};
    if (n.kind == "BEHAVIOR") {
      j["duration"] = n.duration;
      j["collab"] = "exclusive";
    }
    ns.push_back(j);
  }
  nlohmann::json h{{"t", 0},     {"robot", "world"}, {"event", "task"}, {"detail", task},
                   {"trace", 1}, {"nodes", ns},      {"robots", robots}};
  h["lower_bound"] = lower_bound ? nlohmann::json(*lower_bound) : nlohmann::json(nullptr);
  return h.dump() + "\n";
}

/// An event line; `node` "" for robot- and world-level events (then no "node" or "name" key).
inline std::string event_line(double t, const std::string& robot, const std::string& node,
                              const std::string& name, const std::string& event,
                              const std::string& detail = "") {
  nlohmann::json j{{"t", t}, {"robot", robot}, {"event", event}};
  if (!node.empty()) {
    j["node"] = node;
    j["name"] = name;
  }
  if (!detail.empty()) j["detail"] = detail;
  return j.dump() + "\n";
}

inline view::trace_doc read_text_trace(const std::string& text, const std::string& origin = "t.jsonl") {
  std::istringstream in(text);
  return view::read_trace(in, origin);
}

/// The task job = fetch (grab THEN carry) AND THEN@0.1 (an unnamed THEN of `wipe_name` THEN polish),
/// for robots r1 and r2 and a lower bound of 6 s.
inline std::string job_header(const std::string& wipe_name = "wipe") {
  return header_line("job",
                     {{"0", "job", "AND", -1},
                      {"0.0", "fetch", "THEN", 0},
                      {"0.0.0", "grab", "BEHAVIOR", 1, 2},
                      {"0.0.1", "carry", "BEHAVIOR", 1, 3},
                      {"0.1", "THEN@0.1", "THEN", 0},
                      {"0.1.0", wipe_name, "BEHAVIOR", 4, 1},
                      {"0.1.1", "polish", "BEHAVIOR", 4, 1}},
                     {"r1", "r2"}, 6.0);
}

}  // namespace teamtree::testing
