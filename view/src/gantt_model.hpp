#pragma once
// What the Gantt chart draws, made from a trace: lanes, runs (bars) and marks, with the time
// scale, before any SVG is written (gantt.cpp). Internal to teamtree::view.

#include <cstddef>
#include <string>
#include <vector>

#include "teamtree/view/gantt.hpp"

namespace teamtree::view::detail {

struct gantt_run {
  int lane = 0, row = 0;
  int node = -1;  // -1: a merged bar of several leaves
  int goal = -1;  // the goal it serves (a node index), -1: merged bars of several goals
  double t0 = 0, t1 = 0;
  std::string end;        // the event that closed it: end, fail, abort, suspend, done, failed; "open"
  std::size_t count = 1;  // runs drawn as this bar (> 1: merged)
};

// Kinds: conflict, abort, fail (an attempt), lost, left, joined (robot lanes), world.
struct gantt_mark {
  int lane = 0, row = 0;
  std::string kind;
  double t = 0;
  std::string title;
  std::size_t count = 1;
};

struct gantt_model {
  std::vector<std::string> lanes;   // robot ids, then "world" (always the last lane)
  std::vector<int> rows;            // rows of each lane (overlapping runs of one robot)
  std::vector<gantt_run> runs;      // by lane, row, start
  std::vector<gantt_mark> marks;    // in time order
  std::vector<int> goals;           // goals with at least one bar, in tree order
  bool done = false;                // every root traced done
  double makespan = 0;              // the roots' first done, else the last event
  double t_end = 1;                 // the axis' end (> 0), a multiple of `step`
  double step = 1;                  // seconds between the axis' ticks
  double left = 0, plot_width = 0;  // pixels: the plot starts at `left`
  std::size_t robots_left_out = 0, marks_left_out = 0, runs_total = 0;
  double merge_gap = 0;  // seconds; > 0 when runs were merged

  double x(double t) const { return left + t / t_end * plot_width; }
};

inline constexpr int max_rows_per_lane = 4;

/// The goal a leaf serves: its nearest named ancestor below the root (a label not of the form
/// KIND@id), else the root's child it lies under (the leaf itself when the root's child).
int goal_of(const trace_doc& doc, int leaf);

gantt_model build_gantt_model(const trace_doc& doc, const gantt_options& opt);

}  // namespace teamtree::view::detail
