#pragma once
// A Gantt chart of a run from its trace, as SVG (docs/user-guide.md, "Gantt chart"): one lane a
// robot (in the header's order) and one for the world's changes; each run of a behavior a bar,
// from its start (or resume) to its end, failed attempt, abort, suspension or adoption of a
// teammate's completion, coloured by the goal it serves; conflicts, aborts, failed attempts and
// robots lost, left or joined marked; the makespan and the lower bound as vertical lines.
//
// A pure function of the trace: the same trace gives the same bytes. Bounded whatever the
// trace: at most max_lanes robot lanes (further robots are left out, a note says how many), at
// most max_bars bars (past that, runs on one lane row that lie closer than a gap are drawn as one
// merged bar, the gap doubling from one pixel until they fit), at most max_marks marks (marks of
// one kind at one pixel of one lane row are one mark; past the cap the later ones are left out,
// a note says how many). Text from the trace is cut (names to 64 characters, details to 160).
// So the SVG (with the default caps) stays under 20,000 pixels high and about 12 MB, the worst case being
// names made of quotes that escape to six bytes each; with plain names a chart at every cap is about 3 MB.

#include <cstddef>
#include <string>

#include "teamtree/view/trace_file.hpp"

namespace teamtree::view {

struct gantt_options {
  int width = 1000;  // pixels, clamped to [400, 20000]
  std::size_t max_lanes = 200;
  std::size_t max_bars = 5000;
  std::size_t max_marks = 5000;
  std::string title;  // "" = the task's name
};

std::string gantt_svg(const trace_doc& doc, const gantt_options& opt = {});

}  // namespace teamtree::view
