#pragma once
// The Gantt chart written to a file, for `teamtree gantt` and `teamtree run --gantt`.

#include <string>

#include "teamtree/view/trace_file.hpp"

namespace teamtree::cli {

/// Writes the chart of `doc` to `out`: SVG, or PNG through rsvg-convert when `out` ends in
/// .png; "" or "-" is stdout. Returns an exit code (commands.hpp), with the error on stderr.
int write_gantt(const view::trace_doc& doc, const std::string& out, int width = 1000);

/// A trace reader's error "ORIGIN:LINE: why" as the CLI prints errors: "ORIGIN:LINE: error: why".
std::string trace_error_line(const std::string& what, const std::string& origin);

}  // namespace teamtree::cli
