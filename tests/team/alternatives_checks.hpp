#pragma once
// What alternatives_load.test.cpp checks of a run, read from its JSON-lines trace alone (the
// format of docs/semantics.md §9: a header with the nodes, then start/end/abort/done/… events),
// so that a run in this process (run_result::jsonl) and a `teamtree run --trace` child process
// are judged by the same code:
// - an OR completes one alternative, never two (an alternative is complete when the goal rule of
//   §2 makes it DONE from the leaves that ended anywhere in the team);
// - an OR keeps to an alternative it has begun (user guide: "once part of one is done, that
//   one"): at most one of its alternatives that did not FAIL has a leaf that ended under it —
//   maintenance leaves left out, which end DONE when released (§6: an OR above turned away);
// - an exclusive behavior is completed (`end`) at most once;
// - nothing under a THEN starts before its earlier siblings are DONE somewhere in the team;
// - every leaf run is closed when the task is done.

#include <algorithm>
#include <catch2/catch.hpp>
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace teamtree::testing::team::alternatives {

struct lnode {
  std::string id, kind, label, collab;  // kind: then, or, and, while, behavior
  int parent = -1;
  std::vector<int> children;
  bool leaf() const { return kind == "behavior"; }
};

struct levent {
  double t = 0;
  std::string robot;  // an id, or "world"
  int node = -1;
  std::string event, detail;
};

struct ltrace {
  std::vector<lnode> nodes;
  std::vector<std::string> robots;
  std::vector<levent> events;
  std::map<std::string, int> by_id;
};

inline ltrace parse_trace(const std::string& jsonl) {
  ltrace tr;
  std::istringstream in(jsonl);
  std::string line;
  bool header = false;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    auto j = nlohmann::json::parse(line);
    if (!header) {
      REQUIRE(j.value("event", "") == "task");
      REQUIRE(j.value("trace", 0) == 1);
      for (const auto& n : j.at("nodes")) {
        lnode x;
        x.id = n.at("id").get<std::string>();
        x.kind = n.at("kind").get<std::string>();
        x.label = n.at("label").get<std::string>();
        x.collab = n.value("collab", "");
        x.parent = n.at("parent").get<int>();
        tr.by_id[x.id] = static_cast<int>(tr.nodes.size());
        tr.nodes.push_back(x);
      }
      for (size_t i = 0; i < tr.nodes.size(); ++i)
        if (tr.nodes[i].parent >= 0)
          tr.nodes.at(static_cast<size_t>(tr.nodes[i].parent)).children.push_back(static_cast<int>(i));
      for (const auto& r : j.at("robots")) tr.robots.push_back(r.get<std::string>());
      header = true;
      continue;
    }
    levent e;
    e.t = j.value("t", 0.0);
    e.robot = j.value("robot", "");
    e.event = j.value("event", "");
    e.detail = j.value("detail", "");
    if (j.contains("node")) {
      auto it = tr.by_id.find(j.at("node").get<std::string>());
      REQUIRE(it != tr.by_id.end());
      e.node = it->second;
    }
    tr.events.push_back(e);
  }
  REQUIRE(header);
  return tr;
}

inline std::string describe(const ltrace& tr, int i) {
  return tr.nodes.at(static_cast<size_t>(i)).label + " (" + tr.nodes.at(static_cast<size_t>(i)).id + ")";
}

/// The events of leaves (starts, ends, aborts, failures; no adoptions), for INFO on failure:
/// at most `limit` lines, those of nodes under `under` (-1: all); with `under`, also the goal
/// statuses under it (and its own) of the robots that ran a leaf there.
inline std::string leaf_log(const ltrace& tr, int under = -1, size_t limit = 400) {
  std::ostringstream s;
  size_t n = 0;
  auto inside = [&](int node) {
    for (int a = node; a >= 0; a = tr.nodes[static_cast<size_t>(a)].parent)
      if (a == under) return true;
    return false;
  };
  std::set<std::string> workers;
  if (under >= 0)
    for (const auto& e : tr.events)
      if (e.node >= 0 && tr.nodes[static_cast<size_t>(e.node)].leaf() && e.event == "start" && inside(e.node))
        workers.insert(e.robot);
  for (const auto& e : tr.events) {
    if (e.node < 0) continue;
    const bool leaf = tr.nodes[static_cast<size_t>(e.node)].leaf();
    if (leaf && e.event == "done") continue;
    if (!leaf && (under < 0 || !workers.count(e.robot))) continue;
    if (under >= 0 && !inside(e.node)) continue;
    if (++n > limit) {
      s << "...\n";
      break;
    }
    char t[32];
    std::snprintf(t, sizeof t, "%.6f", e.t);
    s << "t=" << t << " " << e.robot << " " << describe(tr, e.node) << " " << e.event
      << (e.detail.empty() ? "" : " (" + e.detail + ")") << "\n";
  }
  return s.str();
}

/// The team's knowledge at one point of the trace: which leaves ended (anywhere) and which
/// FAILED; goal statuses from them by the rules of §2.
struct team_state {
  const ltrace* tr;
  std::vector<char> leaf_done, leaf_failed;
  explicit team_state(const ltrace& t)
      : tr(&t), leaf_done(t.nodes.size(), 0), leaf_failed(t.nodes.size(), 0) {}
  void apply(const levent& e) {
    if (e.node < 0 || !tr->nodes[static_cast<size_t>(e.node)].leaf()) return;
    if (e.event == "end" || e.event == "done") leaf_done[static_cast<size_t>(e.node)] = 1;
    if (e.event == "failed") leaf_failed[static_cast<size_t>(e.node)] = 1;
  }
  // 'd' done, 'f' failed, '-' neither.
  char status(int i) const {
    const auto& n = tr->nodes[static_cast<size_t>(i)];
    if (n.leaf())
      return leaf_done[static_cast<size_t>(i)] ? 'd' : leaf_failed[static_cast<size_t>(i)] ? 'f' : '-';
    std::vector<char> c;
    for (int k : n.children) c.push_back(status(k));
    auto any = [&](char x) { return std::find(c.begin(), c.end(), x) != c.end(); };
    auto all = [&](char x) { return std::all_of(c.begin(), c.end(), [&](char y) { return y == x; }); };
    if (n.kind == "then" || n.kind == "and") return any('f') ? 'f' : all('d') ? 'd' : '-';
    if (n.kind == "or") return any('d') ? 'd' : all('f') ? 'f' : '-';
    if (n.kind == "while") return any('f') ? 'f' : c.at(0) == 'd' ? 'd' : '-';
    FAIL("unknown node kind " << n.kind);
    return '-';
  }
};

struct check_options {
  bool done = true;                   // the run's outcome is done
  std::set<std::string> maintenance;  // labels of maintenance behaviors
  bool one_start_per_or = false;      // virtual clock: one alternative of an OR (of those that did
                                      // not FAIL) ever starts
};

/// Every check of the header comment; returns the number of ORs checked.
inline size_t check_alternatives(const ltrace& tr, const check_options& o) {
  team_state final_state(tr);
  for (const auto& e : tr.events) final_state.apply(e);
  const auto n = tr.nodes.size();
  auto under = [&](int i, int a) {
    for (; i >= 0; i = tr.nodes[static_cast<size_t>(i)].parent)
      if (i == a) return true;
    return false;
  };

  // Exclusive behaviors: one `end` at most.
  std::map<int, std::vector<std::string>> enders;
  for (const auto& e : tr.events)
    if (e.node >= 0 && e.event == "end" && tr.nodes[static_cast<size_t>(e.node)].leaf())
      enders[e.node].push_back(e.robot);
  for (const auto& [leaf, who] : enders) {
    if (tr.nodes[static_cast<size_t>(leaf)].collab == "joint") continue;
    std::string list;
    for (const auto& w : who) list += " " + w;
    INFO("exclusive leaf " << describe(tr, leaf) << " ended on" << list << "\n" << leaf_log(tr, leaf));
    CHECK(who.size() <= 1);
  }

  // Needed nodes: a root; a child of a needed THEN or AND; x of a needed WHILE; the one DONE
  // alternative of a needed OR. With the task done, every needed node is DONE.
  std::vector<char> needed(n, 0);
  for (size_t i = 0; i < n; ++i) {
    const auto& x = tr.nodes[i];
    if (x.parent < 0) {
      needed[i] = 1;
      continue;
    }
    const auto& p = tr.nodes[static_cast<size_t>(x.parent)];
    if (!needed[static_cast<size_t>(x.parent)]) continue;  // pre-order: the parent is decided
    if (p.kind == "then" || p.kind == "and") needed[i] = 1;
    if (p.kind == "while") needed[i] = p.children.at(0) == static_cast<int>(i);
    if (p.kind == "or") needed[i] = final_state.status(static_cast<int>(i)) == 'd';
  }
  if (o.done)
    for (size_t i = 0; i < n; ++i)
      if (needed[i]) {
        INFO("needed node " << describe(tr, static_cast<int>(i)) << " is not DONE in the team");
        CHECK(final_state.status(static_cast<int>(i)) == 'd');
      }

  size_t ors = 0;
  for (size_t i = 0; i < n; ++i) {
    const auto& x = tr.nodes[i];
    if (x.kind != "or") continue;
    ++ors;
    std::vector<int> complete, begun, started;
    for (int c : x.children) {
      if (final_state.status(c) == 'd') complete.push_back(c);
      bool any_end = false, any_start = false;
      for (const auto& e : tr.events) {
        if (e.node < 0 || !under(e.node, c) || !tr.nodes[static_cast<size_t>(e.node)].leaf()) continue;
        if (e.event == "start") any_start = true;
        if (e.event == "end" && !o.maintenance.count(tr.nodes[static_cast<size_t>(e.node)].label))
          any_end = true;
      }
      if (any_end && final_state.status(c) != 'f') begun.push_back(c);
      if (any_start && final_state.status(c) != 'f') started.push_back(c);
    }
    auto names = [&](const std::vector<int>& v) {
      std::string s;
      for (int c : v) s += " " + describe(tr, c);
      return s;
    };
    INFO("OR " << describe(tr, static_cast<int>(i)) << ": complete:" << names(complete)
               << "; begun (not FAILED):" << names(begun) << "; started:" << names(started) << "\n"
               << leaf_log(tr, static_cast<int>(i)));
    CHECK(complete.size() <= 1);
    CHECK(begun.size() <= 1);
    if (o.done && needed[i]) CHECK(complete.size() == 1);
    if (o.one_start_per_or) CHECK(started.size() <= 1);  // of those that did not FAIL
  }

  // THEN order: at each start, every earlier sibling of the start's path under a THEN is DONE
  // in the team already (earlier in the trace, not later in time).
  team_state now(tr);
  std::vector<double> done_at(n, -1);
  for (const auto& e : tr.events) {
    if (e.node >= 0 && e.event == "start" && tr.nodes[static_cast<size_t>(e.node)].leaf()) {
      for (int child = e.node, a = tr.nodes[static_cast<size_t>(e.node)].parent; a >= 0;
           child = a, a = tr.nodes[static_cast<size_t>(a)].parent) {
        if (tr.nodes[static_cast<size_t>(a)].kind != "then") continue;
        for (int prev : tr.nodes[static_cast<size_t>(a)].children) {
          if (prev == child) break;
          INFO(e.robot << " starts " << describe(tr, e.node) << " at t=" << e.t << " under THEN "
                       << describe(tr, a) << " before its earlier step " << describe(tr, prev)
                       << " is DONE in the team\n"
                       << leaf_log(tr, a));
          CHECK(now.status(prev) == 'd');
        }
      }
    }
    now.apply(e);
  }

  // Every leaf run closed by the end of a done task.
  if (o.done) {
    std::map<std::pair<std::string, int>, double> open;
    for (const auto& e : tr.events) {
      if (e.node < 0 || !tr.nodes[static_cast<size_t>(e.node)].leaf()) continue;
      auto key = std::make_pair(e.robot, e.node);
      if (e.event == "start")
        open[key] = e.t;
      else if (e.event == "end" || e.event == "abort" || e.event == "done" || e.event == "fail" ||
               e.event == "failed")
        open.erase(key);
    }
    for (const auto& [key, t] : open) {
      int top = key.second;  // the root of its tree, for the log
      while (tr.nodes[static_cast<size_t>(top)].parent >= 0) top = tr.nodes[static_cast<size_t>(top)].parent;
      INFO(key.first << " started " << describe(tr, key.second) << " at t=" << t << " and never closed it\n"
                     << leaf_log(tr, top));
      CHECK(false);
    }
  }
  return ors;
}

}  // namespace teamtree::testing::team::alternatives
