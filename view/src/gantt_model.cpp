// The Gantt chart's content from a trace: which robot ran which leaf when, in which row of its
// lane, what closed each run, and the marks. Runs open and close as the report's busy time
// counts them (sim::summarize_trace): start or resume opens, end, fail, abort, suspend, done or
// failed closes.

#include "gantt_model.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <tuple>

#include "gantt_svg.hpp"

namespace teamtree::view::detail {

namespace {

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// A goal without a name is labelled KIND@id (task::tree_node::label).
bool unnamed(const trace_node& n) {
  std::string want = "@" + n.id;
  if (!ends_with(n.label, want)) return false;
  std::string kind = n.label.substr(0, n.label.size() - want.size());
  for (auto& c : kind)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  return kind == n.kind;
}

bool closes(const std::string& event) {
  return event == "end" || event == "fail" || event == "abort" || event == "suspend" || event == "done" ||
         event == "failed";
}

std::string seconds(double t) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f s", t);
  return buf;
}

struct builder {
  const trace_doc& doc;
  const gantt_options& opt;
  gantt_model m;
  std::map<std::string, int> lane_of;
  std::vector<std::vector<double>> row_free_at;     // per lane, per row: when it is free (inf: open)
  std::map<std::pair<int, int>, std::size_t> open;  // (lane, node) → index into m.runs
  std::vector<int> goal_cache;

  int lane(const std::string& robot, bool add) {
    auto it = lane_of.find(robot);
    if (it != lane_of.end()) return it->second;
    if (!add) return -1;
    if (m.lanes.size() >= opt.max_lanes) {
      ++m.robots_left_out;
      lane_of[robot] = -1;  // counted once
      return -1;
    }
    int i = static_cast<int>(m.lanes.size());
    m.lanes.push_back(robot);
    lane_of[robot] = i;
    return i;
  }

  int goal(int leaf) {
    auto i = static_cast<std::size_t>(leaf);
    if (goal_cache[i] == -2) goal_cache[i] = goal_of(doc, leaf);
    return goal_cache[i];
  }

  int take_row(int l, double t) {
    auto& rows = row_free_at[static_cast<std::size_t>(l)];
    for (std::size_t r = 0; r < rows.size(); ++r)
      if (rows[r] <= t) return static_cast<int>(r);
    if (rows.size() < static_cast<std::size_t>(max_rows_per_lane)) {
      rows.push_back(0);
      return static_cast<int>(rows.size() - 1);
    }
    // Every row busy: the one free soonest takes the overlap (drawn over it).
    return static_cast<int>(std::min_element(rows.begin(), rows.end()) - rows.begin());
  }

  void close(std::size_t run, double t, const std::string& why) {
    auto& r = m.runs[run];
    r.t1 = std::max(r.t0, t);
    r.end = why;
    auto& free_at = row_free_at[static_cast<std::size_t>(r.lane)][static_cast<std::size_t>(r.row)];
    free_at = r.t1;
  }

  void mark(int l, int row, const std::string& kind, double t, std::string title) {
    m.marks.push_back({l, row, kind, t, std::move(title), 1});
  }

  void leaf_event(const trace_line& e) {
    int l = lane(e.robot, true);
    if (l < 0) return;
    row_free_at.resize(m.lanes.size());
    auto key = std::make_pair(l, e.node_index);
    auto it = open.find(key);
    if (e.event == "start" || e.event == "resume") {
      if (it != open.end()) return;
      gantt_run r;
      r.lane = l;
      r.row = take_row(l, e.t);
      r.node = e.node_index;
      r.goal = goal(e.node_index);
      r.t0 = r.t1 = e.t;
      r.end = "open";
      row_free_at[static_cast<std::size_t>(l)][static_cast<std::size_t>(r.row)] = HUGE_VAL;
      open[key] = m.runs.size();
      m.runs.push_back(r);
      return;
    }
    if (!closes(e.event)) return;
    int row = 0;
    if (it != open.end()) {
      row = m.runs[it->second].row;
      close(it->second, e.t, e.event);
      open.erase(it);
    }
    std::string what = shorten(e.robot, max_name) + ": " + shorten(e.name, max_name) + " (" +
                       shorten(e.node, max_name) + ") at " + seconds(e.t);
    if (!e.detail.empty()) what += ": " + shorten(e.detail, max_detail);
    if (e.event == "abort")
      mark(l, row, e.detail.rfind("conflict", 0) == 0 ? "conflict" : "abort", e.t, "abort " + what);
    else if (e.event == "fail")
      mark(l, row, "fail", e.t, "failed attempt " + what);
  }

  void robot_event(const trace_line& e) {
    if (e.event != "lost" && e.event != "left" && e.event != "joined") return;
    // The mark goes on the lane of the robot it is about (the detail), seen by e.robot.
    if (lane_of.count(e.detail) && lane_of[e.detail] < 0) return;  // a robot left out
    int l = lane(e.detail, false);
    if (l < 0) l = lane(e.robot, true);
    if (l < 0) return;
    mark(l, 0, e.event, e.t,
         shorten(e.detail, max_name) + " " + e.event + " at " + seconds(e.t) + " (seen by " +
             shorten(e.robot, max_name) + ")");
  }

  void build() {
    for (const auto& r : doc.robots) lane(r, true);
    goal_cache.assign(doc.nodes.size(), -2);
    std::vector<int> world_events;
    for (const auto& e : doc.events) {
      if (e.robot == "world") continue;  // drawn on the world's lane, the last one
      if (e.node_index >= 0) {
        if (doc.nodes[static_cast<std::size_t>(e.node_index)].kind == "behavior") leaf_event(e);
      } else {
        robot_event(e);
      }
    }
    m.lanes.push_back("world");
    int world = static_cast<int>(m.lanes.size()) - 1;
    for (const auto& e : doc.events)
      if (e.robot == "world" && e.event == "world")
        mark(world, 0, "world", e.t, seconds(e.t) + ": " + shorten(e.detail, max_detail));
    std::stable_sort(m.marks.begin(), m.marks.end(),
                     [](const gantt_mark& a, const gantt_mark& b) { return a.t < b.t; });

    makespan();
    for (auto& [key, run] : open) close(run, std::max(m.makespan, m.runs[run].t0), "open");
    m.rows.assign(m.lanes.size(), 1);
    row_free_at.resize(m.lanes.size());
    for (std::size_t l = 0; l < m.lanes.size(); ++l)
      m.rows[l] = std::max<int>(1, static_cast<int>(row_free_at[l].size()));
    m.t_end = std::max(m.makespan, doc.lower_bound.value_or(0));
    if (!doc.events.empty()) m.t_end = std::max(m.t_end, doc.events.back().t);
    for (const auto& r : m.runs) m.t_end = std::max(m.t_end, r.t1);
    // A trace all at 0 gets a second; a very short one a millisecond (ticks need decimals).
    m.t_end = m.t_end > 0 ? std::max(m.t_end, 1e-3) : 1;
    layout();
    // The axis ends at the first tick at or after the last time: 1, 2 or 5 times a power of ten,
    // about 90 pixels apart.
    double raw = m.t_end / std::max(2.0, m.plot_width / 90);
    double mag = std::pow(10, std::floor(std::log10(raw)));
    m.step = 10 * mag;
    for (double k : {1.0, 2.0, 5.0})
      if (k * mag >= raw * (1 - 1e-9)) {
        m.step = k * mag;
        break;
      }
    m.t_end = std::ceil(m.t_end / m.step * (1 - 1e-9)) * m.step;
    m.runs_total = m.runs.size();
    std::stable_sort(m.runs.begin(), m.runs.end(), [](const gantt_run& a, const gantt_run& b) {
      return std::tie(a.lane, a.row, a.t0) < std::tie(b.lane, b.row, b.t0);
    });
    merge_runs();
    merge_marks();
    std::set<int> used;
    for (const auto& r : m.runs)
      if (r.goal >= 0) used.insert(r.goal);
    m.goals.assign(used.begin(), used.end());
  }

  void makespan() {
    std::map<int, double> root_done;
    std::size_t roots = 0;
    for (const auto& n : doc.nodes) roots += n.parent < 0;
    for (const auto& e : doc.events)
      if (e.node_index >= 0 && doc.nodes[static_cast<std::size_t>(e.node_index)].parent < 0 &&
          e.event == "done")
        root_done.emplace(e.node_index, e.t);
    m.done = roots > 0 && root_done.size() == roots;
    m.makespan = doc.events.empty() ? 0 : doc.events.back().t;
    if (m.done) {
      m.makespan = 0;
      for (const auto& [root, t] : root_done) m.makespan = std::max(m.makespan, t);
    }
  }

  void layout() {
    int width = std::clamp(opt.width, 400, 20000);
    std::size_t chars = 0;
    for (const auto& l : m.lanes) chars = std::max(chars, std::min<std::size_t>(code_points(l), 28));
    m.left = std::clamp(static_cast<double>(chars) * 7 + 24, 64.0, 220.0);
    m.plot_width = width - m.left - 40;
  }

  // Runs of one lane row closer than `gap` seconds are one cluster: how many bars that makes.
  std::size_t bars_with_gap(double gap) const {
    std::size_t n = 0;
    double reach = 0;  // the end of the current cluster
    for (std::size_t i = 0; i < m.runs.size(); ++i) {
      const auto& r = m.runs[i];
      bool same_row = i > 0 && r.lane == m.runs[i - 1].lane && r.row == m.runs[i - 1].row;
      if (!same_row || r.t0 - reach >= gap) {
        ++n;
        reach = r.t1;
      } else {
        reach = std::max(reach, r.t1);
      }
    }
    return n;
  }

  void merge_runs() {
    if (m.runs.size() <= opt.max_bars) return;
    double gap = m.t_end / m.plot_width;  // a pixel
    while (bars_with_gap(gap) > opt.max_bars && gap < 2 * m.t_end) gap *= 2;
    m.merge_gap = gap;
    std::vector<gantt_run> out;
    for (const auto& r : m.runs) {
      if (!out.empty()) {
        auto& last = out.back();
        if (last.lane == r.lane && last.row == r.row && r.t0 - last.t1 < gap) {
          last.t1 = std::max(last.t1, r.t1);
          if (last.node != r.node) last.node = -1;
          if (last.goal != r.goal) last.goal = -1;
          if (last.end != r.end) last.end = "merged";
          last.count += r.count;
          continue;
        }
      }
      out.push_back(r);
    }
    m.runs = std::move(out);
  }

  // One mark for a kind at a pixel of a lane row; then the cap.
  void merge_marks() {
    std::map<std::tuple<int, int, std::string, long>, std::size_t> at;
    std::vector<gantt_mark> out;
    for (auto& k : m.marks) {
      auto key = std::make_tuple(k.lane, k.row, k.kind, std::lround(m.x(k.t)));
      auto it = at.find(key);
      if (it == at.end()) {
        at[key] = out.size();
        out.push_back(std::move(k));
        continue;
      }
      auto& first = out[it->second];
      if (++first.count <= max_titles_merged) first.title += "\n" + k.title;
    }
    for (auto& k : out)
      if (k.count > max_titles_merged) k.title += "\n… " + std::to_string(k.count) + " in all";
    if (out.size() > opt.max_marks) {
      m.marks_left_out = out.size() - opt.max_marks;
      out.resize(opt.max_marks);
    }
    m.marks = std::move(out);
  }
};

}  // namespace

int goal_of(const trace_doc& doc, int leaf) {
  int child_of_root = leaf;
  for (int p = doc.nodes[static_cast<std::size_t>(leaf)].parent; p >= 0;
       p = doc.nodes[static_cast<std::size_t>(p)].parent) {
    const auto& n = doc.nodes[static_cast<std::size_t>(p)];
    if (n.parent < 0) break;  // the root is the whole task: colouring by it would say nothing
    if (!unnamed(n)) return p;
    child_of_root = p;
  }
  return child_of_root;
}

gantt_model build_gantt_model(const trace_doc& doc, const gantt_options& opt) {
  builder b{doc, opt, {}, {}, {}, {}, {}};
  b.build();
  return std::move(b.m);
}

}  // namespace teamtree::view::detail
