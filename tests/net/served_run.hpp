#pragma once
// What tests/net/controllers*.test.cpp's cases share: scenario text and `teamtree run --serve` as
// a real process with its port, report and trace (served_run), and a controller's hello.

#include <catch2/catch.hpp>
#include <chrono>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "controller_client.hpp"
#include "net_support.hpp"

namespace teamtree::testing {

/// A scenario with the task inline: `behaviors` are YAML lines (indented four spaces) of the
/// task's behaviors map; `robots` YAML flow maps or plain ids.
inline std::string scenario_yaml(const std::string& name, const std::string& tree,
                                 const std::string& behaviors, const std::vector<std::string>& robots,
                                 const std::string& clock = "{kind: real, speed: 1}",
                                 const std::string& task_extra = "") {
  std::ostringstream y;
  y << "scenario: " << name << "\n"
    << "task:\n"
    << "  task: " << name << "_task\n"
    << "  tree: \"" << tree << "\"\n"
    << task_extra << "  behaviors:\n"
    << behaviors << "robots:\n";
  for (const auto& r : robots) y << "  - " << (r.rfind('{', 0) == 0 ? r : "{id: " + r + "}") << "\n";
  y << "clock: " << clock << "\n"
    << "seed: 1\n";
  return y.str();
}

inline const std::string goto_behavior = "    goto: {kind: external, duration: 1, params: {to: null}}\n";

/// `teamtree run SCENARIO --serve 127.0.0.1:PORT --json --trace ...` in a directory of its own.
class served_run {
 public:
  served_run() : port_(free_port_base(1)) {}

  int port() const { return port_; }
  const fs::path& dir() const { return dir_.path(); }
  std::string json_path() const { return (dir() / "report.json").string(); }
  std::string trace_path() const { return (dir() / "trace.jsonl").string(); }

  /// Starts the run; returns once it says it serves (REQUIREs it within 10 s).
  process& start(const std::string& scenario_text, const std::vector<std::string>& extra) {
    const std::string scenario = dir_.write("scenario.yaml", scenario_text);
    std::vector<std::string> argv{
        TEAMTREE_BINARY, "run",       scenario,  "--serve",   "127.0.0.1:" + std::to_string(port_),
        "--json",        json_path(), "--trace", trace_path()};
    argv.insert(argv.end(), extra.begin(), extra.end());
    p_ = std::make_unique<process>(argv, dir() / "run.out", dir() / "run.err");
    auto line = p_->wait_for_line(
        std::regex("^serving controllers on 127\\.0\\.0\\.1:" + std::to_string(port_)), seconds_d(10));
    INFO(output());
    REQUIRE(line);
    return *p_;
  }
  process& proc() { return *p_; }

  std::string output() const {
    if (!p_) return "(not started)";
    return "--- teamtree run stdout:\n" + p_->out() + "--- stderr:\n" + p_->err();
  }
  json report() const { return read_json(json_path()); }
  std::vector<json> trace() const {
    std::vector<json> out;
    std::istringstream in(slurp(trace_path()));
    for (std::string l; std::getline(in, l);) {
      auto j = json::parse(l, nullptr, false);
      if (!j.is_discarded()) out.push_back(j);
    }
    return out;
  }

 private:
  temp_dir dir_;
  int port_;
  std::unique_ptr<process> p_;
};

/// behavior name → the robots the report credits it to (several: a duplicate).
inline std::map<std::string, std::vector<std::string>> credits(const json& report) {
  std::map<std::string, std::vector<std::string>> out;
  if (!report.is_object() || !report.contains("robots")) return out;
  for (const auto& [id, r] : report["robots"].items())
    for (const auto& b : r.value("behaviors", json::array())) out[b.get<std::string>()].push_back(id);
  return out;
}
inline std::map<std::string, std::vector<std::string>> node_credits(const json& report) {
  std::map<std::string, std::vector<std::string>> out;
  if (!report.is_object() || !report.contains("robots")) return out;
  for (const auto& [id, r] : report["robots"].items())
    for (const auto& n : r.value("nodes", json::array())) out[n.get<std::string>()].push_back(id);
  return out;
}

inline std::vector<json> trace_events(const std::vector<json>& trace, const std::string& event) {
  std::vector<json> out;
  for (const auto& e : trace)
    if (e.value("event", "") == event) out.push_back(e);
  return out;
}

inline std::string dump_all(const std::vector<json>& v) {
  std::string s;
  for (const auto& j : v) s += "  " + j.dump() + "\n";
  return s;
}

inline std::string transcripts(const std::vector<bot*>& bots) {
  std::string s;
  for (auto* b : bots) s += b->transcript();
  return s;
}

/// Waits for the run to exit within `timeout`; REQUIREs it.
inline int exit_of(served_run& r, seconds_d timeout, const std::string& more = "") {
  auto code = r.proc().wait(timeout);
  INFO(r.output() << more);
  REQUIRE(code.has_value());
  return *code;
}

/// Every completion credited to one robot, none twice, report done and duplicates 0.
inline void check_done(const json& report) {
  INFO("report: " << report.dump());
  REQUIRE(report.is_object());
  CHECK(report.value("outcome", "") == "done");
  CHECK(report.value("duplicates", -1) == 0);
  for (const auto& [node, who] : node_credits(report)) {
    INFO("node " << node);
    CHECK(who.size() == 1);
  }
}

/// The first message on `c` within `timeout`, or {"type": "<nothing>"} / {"type": "<closed>"}.
inline json first_reply(conn& c, seconds_d timeout = std::chrono::seconds(5)) {
  auto m = c.recv(timeout);
  if (m) return *m;
  return json{{"type", c.eof() ? "<closed>" : "<nothing>"}};
}

inline json hello(const std::string& robot, json kinds, int protocol = 1) {
  return {{"type", "hello"},
          {"protocol", protocol},
          {"robot", robot},
          {"kinds", std::move(kinds)},
          {"name", "probe"}};
}

}  // namespace teamtree::testing
