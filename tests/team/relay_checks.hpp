#pragma once
// What relay_paths.test.cpp checks of a run, whatever path its changes took: each heard once,
// exclusive work done once, the same run with and without bystanders (robots that only relay).

#include <algorithm>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "team_support.hpp"
#include "teamtree/actors/relay_tree.hpp"

namespace teamtree::testing::team::relay {

namespace ta = teamtree::actors;

constexpr double deadline_s = 60;

inline std::string robot_id_of(const run_result& r, int robot) {
  return robot >= 0 ? r.report.robots.at(static_cast<size_t>(robot)).id : std::string("world");
}

// ---------------------------------------------------------------------------------------------
// Heard once.

/// Every change reaches each of the R − 1 teammates once (§4): in one process every message
/// between robots is one delivery of one change, so their number is a multiple of R − 1.
/// `complete` (virtual clock: the run ends at a quiescent point, every consequence traced):
/// every leaf completed anywhere is completed or adopted exactly once on every robot — its `end`
/// on the robots engaged in it, a `done` adoption on each other one — and every root is DONE
/// exactly once on every robot; every leaf FAILED anywhere is FAILED exactly once on every robot.
/// Otherwise (real clock): at most once each.
inline void check_heard_once(const run_result& r, bool complete) {
  const auto robots = r.report.robots.size();
  INFO(r.report.messages_remote << " messages between " << robots << " robots");
  if (robots > 1) {
    CHECK(r.report.messages_remote > 0);
    CHECK(r.report.messages_remote % (robots - 1) == 0);
  } else {
    CHECK(r.report.messages_remote == 0);
  }
  // (node, robot) → ends + adoptions.
  std::map<std::pair<int, int>, int> closed;
  std::set<int> completed;
  std::map<std::pair<int, int>, int> root_done;
  // (node, robot) → `failed` events: one on the robot whose last attempt failed ("after N
  // tries"), one adoption ("at a teammate") on each other one.
  std::map<std::pair<int, int>, int> failed;
  std::set<int> failed_nodes;
  for (const auto& e : r.report.trace) {
    if (e.node < 0 || e.robot < 0) continue;
    const auto& n = r.tree.at(e.node);
    if (n.is_leaf() && (e.event == "end" || e.event == "done")) {
      ++closed[{e.node, e.robot}];
      completed.insert(e.node);
    }
    if (n.is_leaf() && e.event == "failed") {
      ++failed[{e.node, e.robot}];
      failed_nodes.insert(e.node);
    }
    if (!n.is_leaf() && n.parent < 0 && e.event == "done") ++root_done[{e.node, e.robot}];
  }
  // Every miscount, described (the first 20 of them).
  std::vector<std::string> wrong;
  size_t wrong_total = 0;
  auto expect = [&](int n, const std::string& what, int rb) {
    if (complete ? n == 1 : n <= 1) return;
    if (++wrong_total <= 20)
      wrong.push_back(what + " " + std::to_string(n) + " time(s) on " + robot_id_of(r, rb) + " (robot #" +
                      std::to_string(rb) + " of " + std::to_string(robots) + ")");
  };
  auto count = [](const std::map<std::pair<int, int>, int>& m, int node, int rb) {
    auto it = m.find({node, rb});
    return it == m.end() ? 0 : it->second;
  };
  auto leaf = [&](int node) { return r.tree.at(node).label() + " (" + r.tree.at(node).id + ")"; };
  for (int rb = 0; rb < static_cast<int>(robots); ++rb) {
    for (int node : completed)
      expect(count(closed, node, rb), "leaf " + leaf(node) + " ended or adopted", rb);
    for (int node : failed_nodes) expect(count(failed, node, rb), "leaf " + leaf(node) + " FAILED", rb);
    if (r.report.result == ts::outcome::done)
      for (auto root : r.tree.roots())
        if (!r.tree.at(root).is_leaf())
          expect(count(root_done, root, rb), "root " + leaf(root) + " DONE", rb);
  }
  std::string listed;
  for (const auto& w : wrong) listed += "\n  " + w;
  INFO(wrong_total << " miscount(s) (" << (complete ? "exactly" : "at most") << " once expected):" << listed);
  CHECK(wrong_total == 0);
}

/// Exclusive leaves end at most once; with outcome done, every leaf that is not under an OR
/// ends exactly once.
inline void check_exclusive_once(const run_result& r) {
  CHECK(r.report.duplicates == 0);
  for (tt::node_index i = 0; i < static_cast<tt::node_index>(r.tree.size()); ++i) {
    const auto& n = r.tree.at(i);
    if (!n.is_leaf() || n.behavior.collab == tt::collaboration::joint) continue;
    size_t ends = 0;
    for (const auto& e : r.report.trace) ends += e.node == i && e.event == "end" ? 1 : 0;
    bool under_or = false;
    for (auto a = n.parent; a >= 0; a = r.tree.at(a).parent)
      under_or = under_or || r.tree.at(a).kind == tt::node_kind::or_node;
    INFO("exclusive leaf " << n.label() << " (" << n.id << ") ends " << ends << " time(s)");
    CHECK(ends <= 1);
    if (!under_or && r.report.result == ts::outcome::done) CHECK(ends == 1);
  }
}

/// The virtual-clock trace and report of `a` and `b` agree (wall-clock figures and message
/// counts aside, §7).
inline void check_same_run(const run_result& a, const run_result& b) {
  REQUIRE(a.jsonl() == b.jsonl());
  REQUIRE(comparable_json(a.report, false).dump() == comparable_json(b.report, false).dump());
}

// ---------------------------------------------------------------------------------------------
// Bystanders.

inline const std::string crew_capability = "relay_paths_crew";

/// The scenario with every behavior requiring a capability that only its own robots have, and
/// robots that have nothing else added until the team has `total` robots. By default they are
/// `zz1`, `zz2`, … and rank after every robot of the scenario (ids compared with numbers as
/// numbers), so those keep their indices (and their failure draws, §6). `between` (a scenario
/// without failures, whose robot ids sort as `a…` < `m…` < `z…`): they are spread between the
/// scenario's robots instead (`b…` after `a…`, `n…` after `m…`, `zz…` at the end), so that the
/// working robots sit far apart in each other's relay trees. Bystanders can take no leaf, hold
/// no place in spreading (§5: places count robots able to run the leaf), and their goals never
/// become active: all they can do is pass changes on.
inline tt::scenario_spec with_bystanders(tt::scenario_spec s, int total, bool between = false) {
  for (auto& [name, b] : s.task.behaviors) b.capabilities.push_back(crew_capability);
  for (auto& rb : s.robots) rb.capabilities.push_back(crew_capability);
  const int extra = std::max(0, total - static_cast<int>(s.robots.size()));
  for (int n = 0; n < extra; ++n) {
    tt::robot_spec b;
    const char* prefix = !between ? "zz" : n % 3 == 0 ? "b" : n % 3 == 1 ? "n" : "zz";
    b.id = prefix + std::to_string(n + 1);
    s.robots.push_back(b);
  }
  return s;
}

/// The trace of the robots in `crew` (and the world's events): time, robot, node, event, detail
/// — what the crew did and saw, leaving out the bystanders' own adoptions and goal statuses —
/// with the report's figures of the crew.
inline std::string crew_trace(const run_result& r, const std::set<std::string>& crew) {
  std::ostringstream s;
  s << "outcome " << ts::to_string(r.report.result) << " makespan " << r.report.makespan << " conflicts "
    << r.report.conflicts << " duplicates " << r.report.duplicates << " wasted " << r.report.wasted << "\n";
  for (const auto& rb : r.report.robots) {
    if (!crew.count(rb.id)) continue;
    s << rb.id << " busy " << rb.busy << " work " << rb.work << " ran";
    for (const auto& b : rb.nodes) s << " " << b;
    s << "\n";
  }
  for (const auto& e : r.report.trace) {
    std::string who = robot_id_of(r, e.robot);
    if (e.robot >= 0 && !crew.count(who)) continue;
    // A goal's passing statuses between two steps are left out: whether a goal traces
    // `inactive` then `active` at one instant depends on the thread count already, without
    // bystanders (the last scenario of this file); its DONE and FAILED stay in.
    if (e.node >= 0 && !r.tree.at(e.node).is_leaf() && (e.event == "active" || e.event == "inactive"))
      continue;
    char t[32];
    std::snprintf(t, sizeof t, "%.9g", e.t);
    s << t << " " << who << " "
      << (e.node >= 0 ? r.tree.at(e.node).id + " " + r.tree.at(e.node).label() : "-") << " " << e.event
      << (e.detail.empty() ? "" : " (" + e.detail + ")") << "\n";
  }
  return s.str();
}

inline std::string first_difference(const std::string& a, const std::string& b) {
  std::istringstream sa(a), sb(b);
  std::string la, lb;
  for (int line = 1;; ++line) {
    bool ga = static_cast<bool>(std::getline(sa, la)), gb = static_cast<bool>(std::getline(sb, lb));
    if (!ga && !gb) return "none";
    if (!ga || !gb || la != lb)
      return "line " + std::to_string(line) + ":\n  expected: " + (ga ? la : "<end>") +
             "\n  got:      " + (gb ? lb : "<end>");
  }
}

/// Bystanders start nothing.
inline void check_bystanders_idle(const run_result& r, const std::set<std::string>& crew) {
  for (const auto& e : r.report.trace) {
    if (e.robot < 0 || e.node < 0 || e.event != "start") continue;
    INFO(robot_id_of(r, e.robot) << " started " << r.tree.at(e.node).label());
    CHECK(crew.count(robot_id_of(r, e.robot)) == 1);
  }
}

inline std::set<std::string> ids(std::initializer_list<const char*> l) {
  return std::set<std::string>(l.begin(), l.end());
}

inline bool subset(const std::set<std::string>& a, const std::set<std::string>& b) {
  return std::includes(b.begin(), b.end(), a.begin(), a.end());
}

/// A leaf completed by more than one robot, with each run and the relay paths between its
/// finishers (who passes a change of one on to the other, §4).
inline std::string duplicated_runs(const run_result& r) {
  std::ostringstream s;
  const int robots = static_cast<int>(r.report.robots.size());
  auto path = [&](int origin, int me) {
    std::string p;
    std::vector<int> up;
    for (long pos = ((me - origin) % robots + robots) % robots; pos > 0; pos = (pos - 1) / ta::relay_fanout)
      up.push_back(static_cast<int>((origin + pos) % robots));
    for (auto it = up.rbegin(); it != up.rend(); ++it) p += " -> " + robot_id_of(r, *it);
    return robot_id_of(r, origin) + p;
  };
  for (tt::node_index i = 0; i < static_cast<tt::node_index>(r.tree.size()); ++i) {
    if (!r.tree.at(i).is_leaf()) continue;
    std::vector<int> finishers;
    for (const auto& e : r.report.trace)
      if (e.node == i && e.event == "end") finishers.push_back(e.robot);
    if (finishers.size() < 2) continue;
    s << r.tree.at(i).label() << " (" << r.tree.at(i).id << ") completed " << finishers.size() << " times:\n";
    for (const auto& lr : leaf_runs(r))
      if (lr.node == i)
        s << "  " << robot_id_of(r, lr.robot) << " from " << lr.from << " to " << lr.to << " closed by "
          << lr.closed_by << (lr.detail.empty() ? "" : " (" + lr.detail + ")") << "\n";
    s << "  relay paths: " << path(finishers[0], finishers[1]) << "; " << path(finishers[1], finishers[0])
      << "\n";
  }
  return s.str();
}

}  // namespace teamtree::testing::team::relay
