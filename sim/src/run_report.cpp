#include "teamtree/sim/run_report.hpp"

#include <sys/resource.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <set>

#include "teamtree/sim/trace_settle.hpp"
#include "teamtree/task/bounds.hpp"
#include "teamtree/task/choice.hpp"

namespace teamtree::sim {

void summarize_trace(run_report& r, const task::task_tree& tree) {
  std::map<std::pair<int, int>, double> since;  // (robot, node) → when work (re)started
  std::map<int, int> ends;                      // exclusive leaf → completions
  // Busy time is time with at least one behavior running (behaviors on different resources
  // overlap); work is the sum of the behaviors' run times.
  std::vector<int> running(r.robots.size(), 0);
  std::vector<double> busy_from(r.robots.size(), 0);
  for (auto& rb : r.robots) rb.busy = rb.work = 0;
  auto until = [&](double t) { return r.result == outcome::done ? std::min(t, r.makespan) : t; };
  for (const auto& e : r.trace) {
    if (e.robot < 0 || e.node < 0 || static_cast<size_t>(e.robot) >= r.robots.size()) continue;
    const auto& n = tree.at(e.node);
    if (!n.is_leaf()) continue;
    auto& rb = r.robots[static_cast<size_t>(e.robot)];
    auto key = std::make_pair(e.robot, e.node);
    if (e.event == "start" || e.event == "resume") {
      if (since.count(key)) continue;
      since[key] = e.t;
      if (running[static_cast<size_t>(e.robot)]++ == 0) busy_from[static_cast<size_t>(e.robot)] = e.t;
    } else if (e.event == "end" || e.event == "fail" || e.event == "abort" || e.event == "suspend" ||
               e.event == "done") {
      auto it = since.find(key);
      bool was_running = it != since.end();
      if (was_running) {
        rb.work += std::max(0.0, until(e.t) - until(it->second));
        since.erase(it);
        if (--running[static_cast<size_t>(e.robot)] == 0)
          rb.busy += std::max(0.0, until(e.t) - until(busy_from[static_cast<size_t>(e.robot)]));
      }
      // A joint behavior's helpers took part: it is theirs too.
      if (e.event == "end" ||
          (e.event == "done" && was_running && n.collab != task::collaboration::exclusive)) {
        rb.behaviors.push_back(n.name);
        rb.nodes.push_back(n.id);
        if (n.collab == task::collaboration::exclusive) ++ends[e.node];
      }
    }
  }
  r.duplicates = 0;
  for (const auto& [node, count] : ends) r.duplicates += count > 1 ? count - 1 : 0;
}

run_report make_report(actors::run_env& env, const task::task_tree& tree,
                       const std::vector<task::robot_spec>& robots, outcome result, std::string reason) {
  run_report report;
  report.result = result;
  report.reason = std::move(reason);
  report.trace = env.log().sorted();
  if (env.virtual_clock()) settle_goal_statuses(report.trace, tree);
  // The task ends when its last root is done (or the first fails).
  report.makespan = env.now();
  std::map<int, double> root_done;
  double failed_at = -1;
  for (const auto& e : report.trace) {
    if (e.node < 0 || tree.at(e.node).parent >= 0) continue;
    if (e.event == "done" && !root_done.count(e.node)) root_done[e.node] = e.t;
    if (e.event == "failed" && failed_at < 0) failed_at = e.t;
  }
  if (failed_at >= 0)
    report.makespan = failed_at;
  else if (root_done.size() == tree.roots().size()) {
    report.makespan = 0;
    for (const auto& [root, t] : root_done) report.makespan = std::max(report.makespan, t);
  }
  for (const auto& e : report.trace)
    if (e.node < 0 && e.robot >= 0 && e.event == "lost") report.lost.push_back({e.detail, e.t});
  report.messages_local = env.messages_local();
  report.messages_remote = env.messages_remote();
  report.rounds = env.round();
  report.conflicts = env.log().conflicts();
  report.wasted = env.log().wasted();
  auto lat = env.log().latencies();
  if (!lat.empty()) {
    std::sort(lat.begin(), lat.end());
    report.latency_median_us = lat[lat.size() / 2];
    report.latency_max_us = lat.back();
  }
  for (const auto& r : robots) {
    robot_report rr;
    rr.id = r.id;
    report.robots.push_back(rr);
  }
  summarize_trace(report, tree);
  double fastest = 0;
  for (const auto& r : robots) fastest = std::max(fastest, r.speed);
  report.lower_bound = task::lower_bound(tree, static_cast<int>(robots.size()), fastest > 0 ? fastest : 1);
  report.efficiency = report.result == outcome::done && report.makespan > 0 && !std::isinf(report.lower_bound)
                          ? report.lower_bound / report.makespan
                          : (report.result == outcome::done ? 1.0 : 0.0);
  read_usage(report);
  return report;
}

void read_usage(run_report& report) {
  struct rusage ru {};
  getrusage(RUSAGE_SELF, &ru);
  report.peak_rss_kib = ru.ru_maxrss;
  report.cpu_s = static_cast<double>(ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) +
                 static_cast<double>(ru.ru_utime.tv_usec + ru.ru_stime.tv_usec) * 1e-6;
}

std::string stall_reason(const std::vector<task::leaf_block>& blocks, const task::task_tree& tree,
                         const std::vector<task::robot_spec>& robots) {
  std::vector<std::string> ids;
  for (const auto& r : robots) ids.push_back(r.id);
  auto reasons = task::stall_reasons(blocks, tree, ids);
  if (reasons.empty()) return "nothing is eligible and nothing runs";
  std::string out;
  for (size_t i = 0; i < reasons.size(); ++i) out += (i ? "; " : "") + reasons[i];
  return out;
}

nlohmann::json blocks_to_json(const std::vector<task::leaf_block>& blocks, const task::task_tree& tree,
                              const std::vector<task::robot_spec>& robots) {
  auto j = nlohmann::json::array();
  for (const auto& b : blocks) {
    if (b.node < 0 || static_cast<size_t>(b.node) >= tree.size() || b.robot < 0 ||
        static_cast<size_t>(b.robot) >= robots.size())
      continue;
    j.push_back({{"node", tree.at(b.node).id},
                 {"robot", robots[static_cast<size_t>(b.robot)].id},
                 {"kind", task::to_string(b.kind)},
                 {"detail", b.detail}});
  }
  return j;
}

std::vector<task::leaf_block> blocks_from_json(const nlohmann::json& j, const task::task_tree& tree,
                                               const std::vector<task::robot_spec>& robots) {
  std::vector<task::leaf_block> out;
  if (!j.is_array()) return out;
  for (const auto& b : j) {
    if (!b.is_object()) continue;
    task::leaf_block lb;
    lb.node = tree.find(b.value("node", ""));
    lb.robot = -1;
    for (size_t i = 0; i < robots.size(); ++i)
      if (robots[i].id == b.value("robot", "")) lb.robot = static_cast<int>(i);
    bool known = false;
    for (auto k : {task::block_kind::precondition, task::block_kind::capability, task::block_kind::resources,
                   task::block_kind::team_too_small, task::block_kind::short_engaged,
                   task::block_kind::not_enabled, task::block_kind::stuck})
      if (task::to_string(k) == b.value("kind", "")) {
        lb.kind = k;
        known = true;
      }
    lb.detail = b.value("detail", "");
    if (lb.node >= 0 && lb.robot >= 0 && known) out.push_back(lb);
  }
  return out;
}

nlohmann::json to_json(const run_report& r) {
  nlohmann::json j;
  j["outcome"] = std::string(to_string(r.result));
  j["reason"] = r.reason;
  j["makespan"] = r.makespan;
  j["lower_bound"] = std::isinf(r.lower_bound) ? nlohmann::json(nullptr) : nlohmann::json(r.lower_bound);
  j["efficiency"] = r.efficiency;
  j["robots"] = nlohmann::json::object();
  for (const auto& rb : r.robots)
    j["robots"][rb.id] = {
        {"behaviors", rb.behaviors}, {"nodes", rb.nodes}, {"busy", rb.busy}, {"work", rb.work}};
  j["conflicts"] = r.conflicts;
  j["duplicates"] = r.duplicates;
  j["wasted"] = r.wasted;
  j["messages"] = {{"local", r.messages_local}, {"remote", r.messages_remote}};
  j["decision_rounds"] = r.rounds;
  j["decision_latency_us"] = {{"median", r.latency_median_us}, {"max", r.latency_max_us}};
  j["wall_s"] = r.wall_s;
  j["lost"] = nlohmann::json::array();
  for (const auto& l : r.lost) j["lost"].push_back({{"robot", l.robot}, {"t", l.t}});
  j["peak_rss_kib"] = r.peak_rss_kib;
  j["cpu_s"] = r.cpu_s;
  return j;
}

nlohmann::json trace_header(const run_report& r, const task::task_tree& tree) {
  nlohmann::json nodes = nlohmann::json::array();
  for (const auto& n : tree.nodes()) {
    nlohmann::json j{{"id", n.id},
                     {"label", n.label()},
                     {"kind", std::string(task::json_name(n.kind))},
                     {"collab", std::string(task::to_string(n.collab))},
                     {"parent", n.parent}};
    if (n.is_leaf()) j["duration"] = n.behavior.duration;
    nodes.push_back(std::move(j));
  }
  nlohmann::json robots = nlohmann::json::array();
  for (const auto& rb : r.robots) robots.push_back(rb.id);
  return {
      {"t", 0},
      {"robot", "world"},
      {"event", "task"},
      {"detail", tree.name()},
      {"trace", trace_format_version},
      {"nodes", std::move(nodes)},
      {"robots", std::move(robots)},
      {"lower_bound", std::isinf(r.lower_bound) ? nlohmann::json(nullptr) : nlohmann::json(r.lower_bound)}};
}

std::string trace_jsonl(const run_report& r, const task::task_tree& tree) {
  std::string out = trace_header(r, tree).dump() + "\n";
  for (const auto& e : r.trace) {
    nlohmann::json j;
    j["t"] = e.t;
    j["robot"] = e.robot >= 0 && static_cast<size_t>(e.robot) < r.robots.size()
                     ? r.robots[static_cast<size_t>(e.robot)].id
                     : std::string("world");
    if (e.node >= 0) {
      j["node"] = tree.at(e.node).id;
      j["name"] = tree.at(e.node).label();
    }
    j["event"] = e.event;
    if (!e.detail.empty()) j["detail"] = e.detail;
    out += j.dump() + "\n";
  }
  return out;
}

void print_summary(std::ostream& out, const run_report& r) {
  out << "outcome: " << to_string(r.result);
  if (!r.reason.empty()) out << " (" << r.reason << ")";
  out << "\n";
  out << std::fixed << std::setprecision(2);
  out << "makespan: " << r.makespan << " s";
  if (!std::isinf(r.lower_bound))
    out << "  (lower bound " << r.lower_bound << " s, efficiency " << r.efficiency << ")";
  out << "\n";
  for (const auto& rb : r.robots) {
    out << "robot " << rb.id << ": busy " << rb.busy << " s, ran";
    if (rb.behaviors.empty()) out << " nothing";
    for (const auto& b : rb.behaviors) out << " " << b;
    out << "\n";
  }
  out << "conflicts: " << r.conflicts << "  duplicates: " << r.duplicates << "  wasted: " << r.wasted
      << " s\n";
  out << "messages: " << r.messages_local << " local, " << r.messages_remote << " between robots\n";
  out << std::setprecision(1) << "decision latency: median " << r.latency_median_us << " us, max "
      << r.latency_max_us << " us\n";
  out << std::setprecision(3) << "wall time: " << r.wall_s << " s, peak RSS " << r.peak_rss_kib << " KiB\n";
  out.unsetf(std::ios::fixed);
}

}  // namespace teamtree::sim
