#pragma once
// What the tests of docs/semantics.md §5, "What a success waits for", across processes share
// (answers_freeze.test.cpp, answers_race.test.cpp): a launch of the team, read back as its
// merged JSON report and merged trace, and the check that every leaf was completed once — in
// `completions`, in one robot's `nodes`, and by one `end` in the trace — with no robot starting
// a leaf it already knew done.

#include <signal.h>

#include <catch2/catch.hpp>
#include <iomanip>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "net_support.hpp"

namespace teamtree::testing::answers {

using namespace std::chrono_literals;

struct trace_event {
  double t = 0;
  std::string robot, node, name, event, detail;
};

inline std::vector<trace_event> read_trace(const fs::path& p, bool& header) {
  std::vector<trace_event> out;
  header = false;
  std::istringstream in(slurp(p));
  for (std::string line; std::getline(in, line);) {
    if (line.empty()) continue;
    auto j = nlohmann::json::parse(line, nullptr, false);
    if (j.is_discarded() || !j.is_object()) continue;
    if (j.value("event", "") == "task") {
      header = true;
      continue;
    }
    auto str = [&](const char* k) {
      return j.contains(k) && j[k].is_string() ? j[k].get<std::string>() : "";
    };
    out.push_back({j.value("t", -1.0), str("robot"), str("node"), str("name"), str("event"), str("detail")});
  }
  return out;
}

inline std::string text_of(const trace_event& e) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(3) << e.t << " " << e.robot << " " << e.event
    << (e.name.empty() ? "" : " " + e.name) << (e.node.empty() ? "" : " (" + e.node + ")")
    << (e.detail.empty() ? "" : ": " + e.detail);
  return s.str();
}

// The trace's events about leaves and robots (goals' statuses left out), one a line.
inline std::string excerpt_of(const std::vector<trace_event>& trace, size_t limit = 400) {
  std::string s;
  size_t n = 0;
  for (const auto& e : trace) {
    if (e.event == "active" || e.event == "inactive" ||
        (e.event == "done" && e.name.find('@') != std::string::npos))
      continue;
    if (++n > limit) {
      s += "  …\n";
      break;
    }
    s += "  " + text_of(e) + "\n";
  }
  return s;
}

// Launch's stdout lines ("[r1] [    4.45] r1 start x (0.1)") with their "[id] " prefix removed.
inline std::vector<live_event> launch_events(const std::string& out) {
  static const std::regex prefix(R"(^\[[A-Za-z0-9_]+\] )");
  std::string unprefixed;
  std::istringstream in(out);
  for (std::string l; std::getline(in, l);)
    unprefixed += std::regex_replace(l, prefix, "", std::regex_constants::format_first_only) + "\n";
  return parse_events(unprefixed);
}

inline bool printed(const process& l, const std::string& robot, const std::string& event,
                    const std::string& label) {
  for (const auto& e : launch_events(l.out()))
    if (e.robot == robot && e.event == event && e.label == label) return true;
  return false;
}

// A stopped child must not outlive a failed check stopped: SIGCONT on the way out.
struct continue_at_exit {
  pid_t pid = -1;
  ~continue_at_exit() {
    if (pid > 0) ::kill(pid, SIGCONT);
  }
};

// What one launch left: its exit code, the merged report and trace, its output.
struct launched {
  std::optional<int> code;
  nlohmann::json report;
  std::vector<trace_event> trace;
  bool trace_header = false;
  std::string output;
  double wall = 0;
};

inline void collect(net_team& t, process& l, launched& o, seconds_d timeout, clock_type::time_point started) {
  o.code = l.wait(timeout);
  o.wall = seconds_d(clock_type::now() - started).count();
  if (!o.code) l.signal(SIGINT);  // net_team's destructor kills what is left
  o.output = t.output("launch");
  o.report = read_json(t.dir() / "team-report.json");
  o.trace = read_trace(t.dir() / "team-trace.jsonl", o.trace_header);
}

inline std::vector<std::string> launch_args(const std::string& team, const net_team& t,
                                            const std::string& loss) {
  return {"launch",         team,
          "--json",         (t.dir() / "team-report.json").string(),
          "--trace",        (t.dir() / "team-trace.jsonl").string(),
          "--loss-timeout", loss,
          "--timeout",      "60"};
}

// node → robots, from the report's `completions`.
inline std::map<std::string, std::vector<std::string>> completions_of(const nlohmann::json& r) {
  std::map<std::string, std::vector<std::string>> out;
  if (r.is_object() && r.contains("completions") && r["completions"].is_object())
    for (const auto& [node, who] : r["completions"].items())
      for (const auto& w : who)
        if (w.is_string()) out[node].push_back(w.get<std::string>());
  return out;
}

// node → how many robots' `nodes` list it, over the report's robots.
inline std::map<std::string, int> robot_nodes_of(const nlohmann::json& r) {
  std::vector<std::vector<std::string>> lists;
  if (r.is_object() && r.contains("robots") && r["robots"].is_object())
    for (const auto& [id, rob] : r["robots"].items()) {
      std::vector<std::string> l;
      for (const auto& n : rob.value("nodes", nlohmann::json::array()))
        if (n.is_string()) l.push_back(n.get<std::string>());
      lists.push_back(l);
    }
  return count_nodes(lists);
}

inline std::map<std::string, std::vector<std::string>> enders_of(const std::vector<trace_event>& trace) {
  std::map<std::string, std::vector<std::string>> out;
  for (const auto& e : trace)
    if (e.event == "end") out[e.node].push_back(e.robot);
  return out;
}

inline std::string who_text(const std::map<std::string, std::vector<std::string>>& m) {
  std::string s;
  for (const auto& [n, who] : m) {
    s += n + ":";
    for (const auto& w : who) s += " " + w;
    s += "; ";
  }
  return s;
}

// A robot's trace must show no start of a leaf after that robot knew it DONE (its own end, or
// "done" adopted from a teammate): a start of a DONE leaf is refused (§5, "Starting").
inline std::vector<std::string> starts_after_done(const std::vector<trace_event>& trace) {
  std::set<std::pair<std::string, std::string>> done;  // (robot, node)
  std::vector<std::string> bad;
  for (const auto& e : trace) {
    if (e.node.empty()) continue;
    if (e.event == "end" || e.event == "done") done.insert({e.robot, e.node});
    if (e.event == "start" && done.count({e.robot, e.node})) bad.push_back(text_of(e));
  }
  return bad;
}

// Every check that "nothing was done twice" in one launch whose leaves are `leaves` (node id →
// the robot that must complete it, or "" for any): exit 0, done, 0 duplicates, `duplicated`
// empty, each leaf in `completions` with exactly one robot, in exactly one robot's `nodes`, and
// ended exactly once in the merged trace, by that robot.
inline void check_once(const launched& o, const std::map<std::string, std::string>& leaves, size_t robots) {
  INFO("launch took " << o.wall << " s of wall time");
  INFO("launch output:\n" << o.output);
  INFO("trace (leaves and robots):\n" << excerpt_of(o.trace));
  REQUIRE(o.code.has_value());
  REQUIRE(o.report.is_object());
  auto completions = completions_of(o.report);
  auto robot_nodes = robot_nodes_of(o.report);
  auto enders = enders_of(o.trace);
  INFO("report completions: " << who_text(completions));
  INFO("report robots' nodes: " << teamtree::testing::describe(robot_nodes));
  INFO("trace ends: " << who_text(enders));
  INFO("report duplicated: " << o.report.value("duplicated", nlohmann::json()).dump());
  CHECK(*o.code == 0);  // a duplicate is exit 3
  CHECK(o.report.value("outcome", "") == "done");
  CHECK(o.report.value("duplicates", -1) == 0);
  CHECK(o.report.value("duplicated", nlohmann::json()) == nlohmann::json::array());
  CHECK(o.report.value("never", nlohmann::json()) == nlohmann::json::array());
  CHECK(o.report.value("done_lost", nlohmann::json()) == nlohmann::json::array());
  CHECK(o.report.value("reports", -1) == static_cast<int>(robots));
  REQUIRE(o.trace_header);
  for (const auto& [node, who] : leaves) {
    INFO("leaf " << node);
    REQUIRE(completions.count(node) == 1);
    CHECK(completions.at(node).size() == 1);
    CHECK(robot_nodes[node] == 1);
    REQUIRE(enders.count(node) == 1);
    CHECK(enders.at(node).size() == 1);
    CHECK(enders.at(node) == completions.at(node));
    if (!who.empty()) CHECK(completions.at(node) == std::vector<std::string>{who});
  }
  CHECK(completions.size() == leaves.size());
  CHECK(enders.size() == leaves.size());
  auto bad = starts_after_done(o.trace);
  std::string bad_text;
  for (const auto& b : bad) bad_text += "  " + b + "\n";
  INFO("starts of a leaf its robot knew DONE:\n" << bad_text);
  CHECK(bad.empty());
}

std::vector<trace_event> events_of(const std::vector<trace_event>& trace, const std::string& robot,
                                   const std::string& event, const std::string& node_or_detail = "") {
  std::vector<trace_event> out;
  for (const auto& e : trace)
    if (e.robot == robot && e.event == event &&
        (node_or_detail.empty() || e.node == node_or_detail || e.detail == node_or_detail))
      out.push_back(e);
  return out;
}

// The frozen robot completed nothing: no `end` of its own in the trace, nothing in its report's
// `nodes`, and each run it started (after SIGCONT, before it noticed its freeze, on its stale
// view; §8 then lets a teammate that took the work keep it) ended in an abort or in the DONE
// adopted from a teammate, never in a completion. Such starts are told as a warning.
inline void check_completed_nothing(const launched& o, const std::string& robot) {
  INFO("trace (leaves and robots):\n" << excerpt_of(o.trace));
  CHECK(events_of(o.trace, robot, "end").empty());
  if (o.report.is_object() && o.report.contains("robots") && o.report["robots"].contains(robot))
    CHECK(o.report["robots"][robot].value("nodes", nlohmann::json::array()) == nlohmann::json::array());
  std::string starts;
  for (size_t i = 0; i < o.trace.size(); ++i) {
    const auto& s = o.trace[i];
    if (s.robot != robot || s.event != "start") continue;
    starts += "  " + text_of(s) + "\n";
    std::string how;
    for (size_t j = i + 1; j < o.trace.size() && how.empty(); ++j) {
      const auto& e = o.trace[j];
      if (e.robot == robot && e.node == s.node &&
          (e.event == "end" || e.event == "abort" || e.event == "done" || e.event == "fail"))
        how = e.event, starts += "    then " + text_of(e) + "\n";
    }
    INFO(robot << " started " << s.name << " at " << s.t << "; its run ended by: " << how);
    CHECK((how == "abort" || how == "done"));
  }
  if (!starts.empty()) WARN("the frozen robot " << robot << " started work after SIGCONT:\n" << starts);
}

}  // namespace teamtree::testing::answers
