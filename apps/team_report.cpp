#include "team_report.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <tuple>

#include "teamtree/task/activation.hpp"
#include "teamtree/task/bounds.hpp"

namespace teamtree::cli {

namespace {

using node_set = std::set<task::node_index>;

// The goals that `leaves` make DONE by the status rules (§2), with the leaves themselves.
node_set with_goals(const task::task_tree& tree, node_set done) {
  // Pre-order: a goal's children come after it, so walk backwards.
  for (auto i = static_cast<task::node_index>(tree.size()) - 1; i >= 0; --i) {
    const auto& n = tree.at(i);
    if (n.is_leaf() || done.count(i)) continue;
    std::vector<task::child_view> cv;
    for (auto c : n.children) {
      task::child_view v;
      v.status = done.count(c) ? task::node_status::done : task::node_status::inactive;
      cv.push_back(v);
    }
    if (task::goal_status(n.kind, cv) == task::node_status::done) done.insert(i);
  }
  return done;
}

bool has_completion_below(const task::task_tree& tree, task::node_index i,
                          const std::map<task::node_index, int>& c) {
  const auto& n = tree.at(i);
  if (n.is_leaf()) return c.count(i) > 0;
  for (auto ch : n.children)
    if (has_completion_below(tree, ch, c)) return true;
  return false;
}

// The leaves the team needed, given its final state (see the header).
void needed_leaves(const task::task_tree& tree, task::node_index i, const node_set& final_done,
                   const std::map<task::node_index, int>& completions, std::vector<task::node_index>& out) {
  const auto& n = tree.at(i);
  if (n.is_leaf()) {
    out.push_back(i);
    return;
  }
  if (n.kind == task::node_kind::while_node) {
    needed_leaves(tree, n.children.front(), final_done, completions, out);  // c is released, not needed
    return;
  }
  if (n.kind == task::node_kind::or_node) {
    task::node_index pick = -1;
    for (auto c : n.children)
      if (pick < 0 && final_done.count(c)) pick = c;
    for (auto c : n.children)
      if (pick < 0 && has_completion_below(tree, c, completions)) pick = c;
    if (pick < 0) pick = n.children.front();
    needed_leaves(tree, pick, final_done, completions, out);
    return;
  }
  for (auto c : n.children) needed_leaves(tree, c, final_done, completions, out);
}

nlohmann::json node_ref(const task::task_tree& tree, task::node_index i) {
  return {{"node", tree.at(i).id}, {"name", tree.at(i).label()}};
}

}  // namespace

nlohmann::json done_state(const sim::run_report& r, const task::task_tree& tree) {
  std::map<task::node_index, double> done_at;  // DONE now, since
  std::set<task::node_index> ever;
  for (const auto& e : r.trace) {
    if (e.node < 0 || static_cast<size_t>(e.node) >= tree.size()) continue;
    bool leaf = tree.at(e.node).is_leaf();
    bool becomes_done = e.event == "done" || (leaf && e.event == "end");
    bool leaves_done = leaf ? (e.event == "start" || e.event == "failed")
                            : (e.event == "inactive" || e.event == "active" || e.event == "failed");
    if (becomes_done && !done_at.count(e.node)) {
      done_at[e.node] = e.t;
      ever.insert(e.node);
    } else if (leaves_done) {
      done_at.erase(e.node);
    }
  }
  nlohmann::json j{{"done", nlohmann::json::object()}, {"undone", nlohmann::json::array()}};
  for (const auto& [i, t] : done_at) j["done"][tree.at(i).id] = t;
  for (auto i : ever)
    if (!done_at.count(i)) j["undone"].push_back(tree.at(i).id);
  return j;
}

std::vector<std::string> tags_of(const std::vector<robot_process>& ps) {
  std::vector<std::string> out;
  for (const auto& p : ps) out.push_back(p.tag);
  return out;
}

// The team's trace from every process's own: world-time order, and within an instant the
// canonical order of an in-process run (round, robot rank with the world first, node index).
bool write_merged_trace(const std::string& path, const std::filesystem::path& dir,
                        const std::vector<std::string>& tags, const std::vector<task::robot_spec>& robots,
                        const task::task_tree& tree) {
  struct line {
    double t;
    int robot;
    int node;
    size_t seq;
    std::string text;
  };
  std::map<std::string, int> rank{{"world", -1}};
  for (size_t i = 0; i < robots.size(); ++i) rank[robots[i].id] = static_cast<int>(i);
  std::vector<line> lines;
  std::vector<std::string> files{"world"};
  files.insert(files.end(), tags.begin(), tags.end());
  std::string header;  // every process's trace opens with the task: the team's says it once
  // A robot's header lists the team and its lower bound; the world's knows neither.
  bool header_lists_robots = false;
  for (const auto& who : files) {
    std::ifstream f(dir / (who + ".trace.jsonl"));
    std::string text;
    while (std::getline(f, text)) {
      nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
      if (j.is_discarded() || !j.is_object()) continue;
      if (j.contains("trace")) {
        bool lists = j.contains("robots") && j["robots"].is_array() && !j["robots"].empty();
        if (header.empty() || (lists && !header_lists_robots)) {
          header = text;
          header_lists_robots = lists;
        }
        continue;
      }
      auto r = rank.find(j.value("robot", "world"));
      int node = j.contains("node") ? tree.find(j.value("node", "")) : -1;
      lines.push_back({j.value("t", 0.0), r == rank.end() ? -1 : r->second, node, lines.size(), text});
    }
  }
  std::stable_sort(lines.begin(), lines.end(), [](const line& a, const line& b) {
    return std::tie(a.t, a.robot, a.node) < std::tie(b.t, b.robot, b.node);
  });
  std::ofstream out(path);
  if (!header.empty()) out << header << "\n";
  for (const auto& l : lines) out << l.text << "\n";
  return static_cast<bool>(out);
}

void print_team_summary(std::ostream& out, const std::string& team, const nlohmann::json& t) {
  out << "team '" << team << "': outcome " << t["outcome"].get<std::string>();
  if (!t["reason"].get<std::string>().empty()) out << " (" << t["reason"].get<std::string>() << ")";
  out << ", makespan " << t["makespan"].get<double>() << " s, duplicates " << t["duplicates"].get<int>()
      << ", conflicts " << t["conflicts"].get<int>() << ", messages "
      << t["messages"]["local"].get<std::uint64_t>() << " local / "
      << t["messages"]["remote"].get<std::uint64_t>() << " between robots\n";
  for (auto& [id, r] : t["robots"].items()) {
    out << "  " << id << ":";
    for (const auto& b : r["behaviors"]) out << " " << b.get<std::string>();
    if (r.value("report", "") == "none") out << " (no report: its printed completions)";
    out << "\n";
  }
  for (const auto& d : t["duplicated"]) {
    out << "  duplicated " << d["name"].get<std::string>() << " (" << d["node"].get<std::string>() << ") by";
    for (const auto& w : d["by"]) out << " " << w.get<std::string>();
    out << "\n";
  }
  for (const auto& l : t["lost"])
    out << "  lost " << l["robot"].get<std::string>() << " at " << l["t"].get<double>() << " s\n";
  for (const auto& d : t["done_lost"])
    out << "  DONE lost: " << d["name"].get<std::string>() << " (" << d["node"].get<std::string>() << ")\n";
  out << std::flush;
}

nlohmann::json read_report(const std::string& path) {
  std::ifstream f(path);
  if (!f) return nullptr;
  try {
    return nlohmann::json::parse(f);
  } catch (const std::exception&) {
    return nullptr;
  }
}

nlohmann::json merge_reports(const std::vector<robot_process>& ps,
                             const std::vector<task::robot_spec>& robots, const task::task_tree& tree,
                             double wall_s) {
  nlohmann::json t;
  bool any_done = false, any_failed = false, failed_reason = false;
  std::string reason;
  double last_seen = 0;                  // a failed or stalled team: the latest world time seen
  std::vector<task::leaf_block> blocks;  // a stall: what blocked what, on every robot
  double makespan = 0;
  std::uint64_t local = 0, remote = 0;
  int conflicts = 0, reports = 0;
  double wasted = 0, lat_max = 0;
  std::vector<double> medians;
  std::map<task::node_index, std::vector<std::string>> by;  // leaf → who completed it, once a completion
  node_set final_done, ever_done;
  bool without_report = false;
  std::set<std::string> reportless;
  t["robots"] = nlohmann::json::object();
  t["lost"] = nlohmann::json::array();
  std::set<std::pair<std::string, double>> lost;
  auto ids_of = [&](const nlohmann::json& list, node_set& into) {
    if (list.is_object())
      for (auto& [id, v] : list.items())
        if (auto i = tree.find(id); i >= 0) into.insert(i);
    if (list.is_array())
      for (const auto& id : list)
        if (auto i = tree.find(id.get<std::string>()); i >= 0) into.insert(i);
  };
  for (const auto& p : ps) {
    auto& rr = t["robots"][p.robot];
    if (!rr.contains("behaviors"))
      rr = {{"behaviors", nlohmann::json::array()}, {"nodes", nlohmann::json::array()}, {"busy", 0}};
    rr["processes"] = rr.value("processes", 0) + 1;
    std::vector<std::string> completed = p.ended;  // no report: what it printed
    if (!p.report.is_object()) {
      without_report = true;
      reportless.insert(p.robot);
    } else {
      const auto& r = p.report;
      ++reports;
      std::string outcome = r.value("outcome", "");
      any_done = any_done || outcome == "done";
      if (outcome == "failed") any_failed = true;
      // The first failure's reason wins over a stall's (a stall names what each node waits for).
      if (outcome == "failed" && (reason.empty() || !failed_reason)) {
        reason = r.value("reason", "");
        failed_reason = true;
      } else if (outcome == "stalled" && reason.empty()) {
        reason = r.value("reason", "");
      }
      if (outcome == "done")
        makespan = std::max(makespan, r.value("makespan", 0.0));
      else
        last_seen = std::max(last_seen, r.value("makespan", 0.0));
      auto bs = sim::blocks_from_json(r.value("stall_blocks", nlohmann::json::array()), tree, robots);
      blocks.insert(blocks.end(), bs.begin(), bs.end());
      local += r["messages"].value("local", 0ull);
      remote += r["messages"].value("remote", 0ull);
      conflicts += r.value("conflicts", 0);
      wasted += r.value("wasted", 0.0);
      medians.push_back(r["decision_latency_us"].value("median", 0.0));
      lat_max = std::max(lat_max, r["decision_latency_us"].value("max", 0.0));
      completed.clear();
      if (r["robots"].contains(p.robot)) {
        const auto& mine = r["robots"][p.robot];
        for (const auto& k : {"busy", "work"}) rr[k] = rr.value(k, 0.0) + mine.value(k, 0.0);
        for (const auto& b : mine.value("behaviors", nlohmann::json::array())) rr["behaviors"].push_back(b);
        for (const auto& n : mine.value("nodes", nlohmann::json::array()))
          completed.push_back(n.get<std::string>());
      }
      rr["peak_rss_kib"] = std::max(rr.value("peak_rss_kib", 0), r.value("peak_rss_kib", 0));
      rr["cpu_s"] = std::max(rr.value("cpu_s", 0.0), r.value("cpu_s", 0.0));  // its process's
      rr["messages"] = r["messages"];
      for (const auto& l : r["lost"]) lost.insert({l.value("robot", ""), l.value("t", 0.0)});
      ids_of(r.value("done", nlohmann::json::object()), final_done);
      ids_of(r.value("undone", nlohmann::json::array()), ever_done);
    }
    if (!p.report.is_object()) {
      for (const auto& n : completed)
        if (auto i = tree.find(n); i >= 0) rr["behaviors"].push_back(tree.at(i).name);
    }
    for (const auto& n : completed) {
      rr["nodes"].push_back(n);
      if (auto i = tree.find(n); i >= 0) by[i].push_back(p.robot);
    }
  }
  for (const auto& r : robots) {
    if (!t["robots"].contains(r.id))
      t["robots"][r.id] = {{"behaviors", nlohmann::json::array()}, {"busy", 0}, {"report", "none"}};
    else if (reportless.count(r.id) && t["robots"][r.id].value("processes", 0) == 1)
      t["robots"][r.id]["report"] = "none";
  }
  final_done = with_goals(tree, final_done);
  // A leaf DONE at the end that nobody completed: adopted from a process whose report is
  // missing — its completion, in its teammates' view.
  auto inferred = nlohmann::json::array();
  for (auto i : final_done) {
    if (!tree.at(i).is_leaf() || by.count(i) || !without_report) continue;
    std::string who = reportless.size() == 1 ? *reportless.begin() : std::string("?");
    by[i].push_back(who);
    inferred.push_back({{"node", tree.at(i).id}, {"name", tree.at(i).label()}, {"robot", who}});
  }
  std::map<task::node_index, int> counts;
  for (const auto& [i, who] : by) counts[i] = static_cast<int>(who.size());
  node_set completed_leaves;
  for (const auto& [i, n] : counts) completed_leaves.insert(i);
  ever_done.insert(final_done.begin(), final_done.end());
  ever_done.insert(completed_leaves.begin(), completed_leaves.end());
  ever_done = with_goals(tree, ever_done);

  int duplicates = 0;
  t["duplicated"] = nlohmann::json::array();
  t["completions"] = nlohmann::json::object();
  for (const auto& [i, who] : by) {
    t["completions"][tree.at(i).id] = who;
    if (tree.at(i).collab != task::collaboration::exclusive || who.size() < 2) continue;
    duplicates += static_cast<int>(who.size()) - 1;
    auto d = node_ref(tree, i);
    d["by"] = who;
    t["duplicated"].push_back(d);
  }
  t["done"] = nlohmann::json::array();
  for (auto i : final_done) t["done"].push_back(tree.at(i).id);
  t["done_lost"] = nlohmann::json::array();
  for (auto i : ever_done)
    if (!final_done.count(i)) t["done_lost"].push_back(node_ref(tree, i));
  std::vector<task::node_index> needed;
  for (auto root : tree.roots()) needed_leaves(tree, root, final_done, counts, needed);
  t["never"] = nlohmann::json::array();
  for (auto i : needed)
    if (!counts.count(i)) t["never"].push_back(node_ref(tree, i));
  t["inferred"] = inferred;

  // First notice of each lost robot.
  std::map<std::string, double> first_lost;
  for (const auto& [who, at] : lost)
    if (!first_lost.count(who) || at < first_lost[who]) first_lost[who] = at;
  for (const auto& [who, at] : first_lost) t["lost"].push_back({{"robot", who}, {"t", at}});
  t["outcome"] = any_done ? "done" : any_failed ? "failed" : "stalled";
  // A stall's reason is the team's: merged from every robot's blocks, as in one process.
  if (!any_done && !any_failed && !blocks.empty()) reason = sim::stall_reason(blocks, tree, robots);
  t["reason"] = any_done ? "" : reason;
  t["makespan"] = any_done ? makespan : last_seen;
  double fastest = 0;
  for (const auto& r : robots) fastest = std::max(fastest, r.speed);
  double bound = task::lower_bound(tree, static_cast<int>(robots.size()), fastest > 0 ? fastest : 1);
  t["lower_bound"] = std::isinf(bound) ? nlohmann::json(nullptr) : nlohmann::json(bound);
  t["efficiency"] = any_done && makespan > 0 && !std::isinf(bound) ? bound / makespan : 0.0;
  t["conflicts"] = conflicts;
  t["duplicates"] = duplicates;
  t["wasted"] = wasted;
  t["messages"] = {{"local", local}, {"remote", remote}};
  std::sort(medians.begin(), medians.end());
  t["decision_latency_us"] = {{"median", medians.empty() ? 0.0 : medians[medians.size() / 2]},
                              {"max", lat_max}};
  t["wall_s"] = wall_s;
  t["reports"] = reports;
  return t;
}

}  // namespace teamtree::cli
