// The Gantt chart as SVG, drawn from its model (gantt_model.cpp): from the top, the title, the
// labels of the makespan and lower-bound lines, the lanes with their bars and marks, the time
// axis, the legend and notes. Every element that a test or a script may look for has a class
// (lane, bar, mark KIND, makespan, lower-bound, legend-entry, tick, note) and data- attributes.

#include "teamtree/view/gantt.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <sstream>

#include "gantt_model.hpp"
#include "gantt_svg.hpp"

namespace teamtree::view {

namespace {

using namespace detail;

constexpr double title_y = 22, makespan_label_y = 42, lower_bound_label_y = 56, lanes_top = 64;
constexpr double row_height = 22, bar_height = 16, lane_pad = 4;
constexpr const char* merged_colour = "#8c8c8c";

// Tableau 10, blues and greens first, red last (red is for conflicts and failures).
constexpr const char* palette[] = {"#4e79a7", "#f28e2b", "#59a14f", "#b07aa1", "#76b7b2",
                                   "#edc948", "#9c755f", "#ff9da7", "#bab0ac", "#e15759"};
constexpr std::size_t palette_size = sizeof palette / sizeof palette[0];
constexpr std::size_t max_legend_goals = 40;

// Dark text on light colours, white on dark ones.
const char* text_on(const std::string& hex) {
  auto channel = [&](int i) {
    return std::stoi(hex.substr(1 + 2 * static_cast<std::size_t>(i), 2), nullptr, 16);
  };
  double lum = 0.299 * channel(0) + 0.587 * channel(1) + 0.114 * channel(2);
  return lum > 150 ? "#1a1a1a" : "#ffffff";
}

std::string seconds(double t) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.2f s", t);
  return buf;
}

std::string time_attr(double t) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.3f", t);
  return buf;
}

struct drawing {
  const trace_doc& doc;
  const gantt_model& m;
  const gantt_options& opt;
  double width = 0;
  std::vector<double> lane_y;            // top of each lane, and the bottom of the last one at the end
  std::vector<std::string> goal_colour;  // by node index
  std::ostringstream out;

  double bar_y(int lane, int row) const {
    return lane_y[static_cast<std::size_t>(lane)] + lane_pad + row * row_height +
           (row_height - bar_height) / 2;
  }

  std::string colour(int goal) const {
    return goal < 0 ? merged_colour : goal_colour[static_cast<std::size_t>(goal)];
  }

  // A label over x, inside the chart's width.
  void label_at(double x, double y, const std::string& cls, const std::string& text) {
    double w = text_width(text, 11);
    const char* anchor = "middle";
    if (x - w / 2 < 4) {
      anchor = "start";
      x = std::max(x, 4.0);
    } else if (x + w / 2 > width - 4) {
      anchor = "end";
    }
    out << "<text class=\"" << cls << "\" x=\"" << num(x) << "\" y=\"" << num(y) << "\" text-anchor=\""
        << anchor << "\" font-size=\"11\">" << xml(text) << "</text>\n";
  }

  void header() {
    std::string title = opt.title.empty() ? (doc.task.empty() ? "trace" : doc.task) : opt.title;
    std::size_t robots = m.lanes.size() - 1;
    title += ": " + std::to_string(robots) + (robots == 1 ? " robot, " : " robots, ");
    title += m.done ? "done at " + seconds(m.makespan) : "not done, the trace ends at " + seconds(m.makespan);
    if (doc.lower_bound) title += " (lower bound " + seconds(*doc.lower_bound) + ")";
    out << "<title>" << xml(title) << "</title>\n";
    out << "<rect class=\"background\" x=\"0\" y=\"0\" width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>\n";
    out << "<text class=\"title\" x=\"8\" y=\"" << num(title_y) << "\" font-size=\"15\" font-weight=\"bold\">"
        << xml(shorten(title, 160)) << "</text>\n";
  }

  void axis() {
    double bottom = lane_y.back(), step = m.step;
    int decimals = step >= 1 ? 0 : static_cast<int>(std::ceil(-std::log10(step) - 1e-9));
    out << "<g class=\"axis\">\n<line x1=\"" << num(m.left) << "\" y1=\"" << num(bottom) << "\" x2=\""
        << num(m.left + m.plot_width) << "\" y2=\"" << num(bottom) << "\" stroke=\"#333\"/>\n";
    for (long k = 0; k * step <= m.t_end * (1 + 1e-9) && k <= 1000; ++k) {
      double t = static_cast<double>(k) * step, x = m.x(t);
      char text[40];
      std::snprintf(text, sizeof text, "%.*f", decimals, t);
      out << "<g class=\"tick\" data-t=\"" << text << "\"><line x1=\"" << num(x) << "\" y1=\""
          << num(lanes_top) << "\" x2=\"" << num(x) << "\" y2=\"" << num(bottom)
          << "\" stroke=\"#000\" stroke-opacity=\"0.08\"/>"
          << "<line x1=\"" << num(x) << "\" y1=\"" << num(bottom) << "\" x2=\"" << num(x) << "\" y2=\""
          << num(bottom + 5) << "\" stroke=\"#333\"/><text x=\"" << num(x) << "\" y=\"" << num(bottom + 18)
          << "\" text-anchor=\"middle\" font-size=\"11\">" << text << "</text></g>\n";
    }
    out << "<text class=\"axis-title\" x=\"" << num(m.left + m.plot_width / 2) << "\" y=\""
        << num(bottom + 34)
        << "\" text-anchor=\"middle\" font-size=\"11\" fill=\"#555\">world time (s)</text>\n</g>\n";
  }

  void lanes() {
    out << "<g class=\"lanes\">\n";
    for (std::size_t l = 0; l < m.lanes.size(); ++l) {
      bool world = l + 1 == m.lanes.size();
      double y = lane_y[l], h = lane_y[l + 1] - y;
      out << "<g class=\"lane\" data-lane=\"" << (world ? "world" : "robot") << "\" data-robot=\""
          << xml(shorten(m.lanes[l], max_name)) << "\"><rect class=\"lane-bg\" x=\"0\" y=\"" << num(y)
          << "\" width=\"" << num(width) << "\" height=\"" << num(h) << "\" fill=\""
          << (l % 2 ? "#ffffff" : "#f3f4f6") << "\"/><text x=\"8\" y=\"" << num(y + h / 2 + 4) << "\""
          << (world ? " font-style=\"italic\" fill=\"#555\"" : "") << ">" << xml(shorten(m.lanes[l], 28))
          << "</text></g>\n";
    }
    out << "</g>\n";
  }

  void bars() {
    out << "<g class=\"plot\" data-left=\"" << num(m.left) << "\" data-px-per-s=\"";
    char pps[40];
    std::snprintf(pps, sizeof pps, "%.6f", m.plot_width / m.t_end);
    out << pps << "\">\n";
    for (const auto& r : m.runs) {
      double x0 = m.x(r.t0), w = std::max(1.0, m.x(r.t1) - x0), y = bar_y(r.lane, r.row);
      std::string fill = colour(r.goal);
      const std::string robot = m.lanes[static_cast<std::size_t>(r.lane)];
      std::string name =
          r.node >= 0 ? shorten(doc.nodes[static_cast<std::size_t>(r.node)].label, max_name) : "";
      std::string tip = shorten(robot, max_name) + ": ";
      if (r.count > 1)
        tip += std::to_string(r.count) + " runs" + (name.empty() ? "" : " of " + name);
      else
        tip += name + " (" + shorten(doc.nodes[static_cast<std::size_t>(r.node)].id, max_name) + ")";
      tip += ", " + num(r.t0) + "–" + seconds(r.t1) + ", " + (r.end == "open" ? "still running" : r.end);
      if (r.goal >= 0)
        tip += "; goal " + shorten(doc.nodes[static_cast<std::size_t>(r.goal)].label, max_name);
      out << "<rect class=\"bar" << (r.count > 1 ? " merged" : "") << "\" x=\"" << num(x0) << "\" y=\""
          << num(y) << "\" width=\"" << num(w) << "\" height=\"" << num(bar_height) << "\" rx=\"2\" fill=\""
          << fill << "\" data-robot=\"" << xml(shorten(robot, max_name)) << "\" data-node=\""
          << (r.node >= 0 ? xml(shorten(doc.nodes[static_cast<std::size_t>(r.node)].id, max_name)) : "")
          << "\" data-goal=\""
          << (r.goal >= 0 ? xml(shorten(doc.nodes[static_cast<std::size_t>(r.goal)].label, max_name)) : "")
          << "\" data-t0=\"" << time_attr(r.t0) << "\" data-t1=\"" << time_attr(r.t1) << "\" data-end=\""
          << r.end << "\"><title>" << xml(tip) << "</title></rect>\n";
      std::string text = r.count > 1 ? "×" + std::to_string(r.count) : name;
      if (!text.empty() && text_width(text, 11) + 6 <= w)
        out << "<text class=\"bar-label\" x=\"" << num(x0 + 3) << "\" y=\"" << num(y + bar_height - 4)
            << "\" font-size=\"11\" fill=\"" << text_on(fill) << "\" pointer-events=\"none\">" << xml(text)
            << "</text>\n";
    }
  }

  // Conflicts, aborts and failed attempts on their run's row; a robot lost or left at the top of
  // its lane, joined at the bottom; world changes in the middle of the world's lane.
  void marks() {
    for (const auto& k : m.marks) {
      double top = lane_y[static_cast<std::size_t>(k.lane)],
             bottom = lane_y[static_cast<std::size_t>(k.lane) + 1];
      double cy = bar_y(k.lane, k.row) + bar_height / 2;
      if (k.kind == "lost" || k.kind == "left") cy = top + 5;
      if (k.kind == "joined") cy = bottom - 5;
      if (k.kind == "world") cy = (top + bottom) / 2;
      sign g = sign_of(k.kind, m.x(k.t), cy);
      out << "<path class=\"mark " << k.kind << "\" data-robot=\""
          << xml(shorten(m.lanes[static_cast<std::size_t>(k.lane)], max_name)) << "\" data-t=\""
          << time_attr(k.t) << "\" data-count=\"" << k.count << "\" d=\"" << g.d << "\" " << g.style
          << "><title>" << xml(k.title) << "</title></path>\n";
    }
  }

  void vertical(double t, const std::string& cls, double label_y, const std::string& text, const char* dash,
                const char* colour) {
    double x = m.x(t);
    out << "<line class=\"" << cls << "\" data-t=\"" << time_attr(t) << "\" x1=\"" << num(x) << "\" y1=\""
        << num(lower_bound_label_y + 3) << "\" x2=\"" << num(x) << "\" y2=\"" << num(lane_y.back())
        << "\" stroke=\"" << colour << "\" stroke-width=\"1.5\" stroke-dasharray=\"" << dash << "\"/>\n";
    label_at(x, label_y, cls + "-label", text);
  }

  // A mark's sign, centred at (cx, cy): on the chart and in the legend.
  struct sign {
    std::string d, style;
  };
  static sign sign_of(const std::string& kind, double cx, double cy) {
    std::string d;
    const char* style = "";
    if (kind == "conflict") {
      d = "M" + num(cx) + "," + num(cy - 6) + " L" + num(cx + 6) + "," + num(cy) + " L" + num(cx) + "," +
          num(cy + 6) + " L" + num(cx - 6) + "," + num(cy) + " Z";
      style = "fill=\"#d62728\" stroke=\"#000\"";
    } else if (kind == "abort") {
      d = "M" + num(cx) + "," + num(cy - 7) + " V" + num(cy + 7) + " M" + num(cx - 3) + "," + num(cy - 7) +
          " H" + num(cx + 3) + " M" + num(cx - 3) + "," + num(cy + 7) + " H" + num(cx + 3);
      style = "fill=\"none\" stroke=\"#222\" stroke-width=\"2\"";
    } else if (kind == "fail") {
      d = "M" + num(cx - 4) + "," + num(cy - 4) + " L" + num(cx + 4) + "," + num(cy + 4) + " M" +
          num(cx - 4) + "," + num(cy + 4) + " L" + num(cx + 4) + "," + num(cy - 4);
      style = "fill=\"none\" stroke=\"#b00020\" stroke-width=\"2.5\"";
    } else if (kind == "joined") {
      d = "M" + num(cx - 5) + "," + num(cy + 5) + " H" + num(cx + 5) + " L" + num(cx) + "," + num(cy - 4) +
          " Z";
      style = "fill=\"#2ca02c\"";
    } else if (kind == "world") {
      d = "M" + num(cx - 4) + "," + num(cy) + " L" + num(cx) + "," + num(cy - 5) + " L" + num(cx + 4) + "," +
          num(cy) + " L" + num(cx) + "," + num(cy + 5) + " Z";
      style = "fill=\"#555\"";
    } else {  // lost, left
      d = "M" + num(cx - 5) + "," + num(cy - 4) + " H" + num(cx + 5) + " L" + num(cx) + "," + num(cy + 5) +
          " Z";
      style = kind == "lost" ? "fill=\"#000\"" : "fill=\"#888\"";
    }
    return {d, style};
  }

  // Entries flow left to right and wrap; returns the y below the last row.
  double legend(double y) {
    double x = 8;
    out << "<g class=\"legend\">\n";
    // `swatch` draws the entry's sign with its top left corner at (x, y).
    auto entry = [&](const std::string& attr, const std::function<std::string(double, double)>& swatch,
                     const std::string& text) {
      double w = 22 + text_width(text, 12) + 16;
      if (x + w > width - 8 && x > 8) {
        x = 8;
        y += 18;
      }
      out << "<g class=\"legend-entry\" " << attr << ">" << (swatch ? swatch(x, y) : "") << "<text x=\""
          << num(x + 20) << "\" y=\"" << num(y + 10) << "\">" << xml(text) << "</text></g>\n";
      x += w;
    };
    auto box = [](const std::string& fill) {
      return [fill](double x, double y) {
        return "<rect x=\"" + num(x) + "\" y=\"" + num(y) + "\" width=\"14\" height=\"12\" rx=\"2\" fill=\"" +
               fill + "\"/>";
      };
    };
    std::size_t shown = 0;
    for (int g : m.goals) {
      if (shown++ == max_legend_goals) break;
      const std::string& name = doc.nodes[static_cast<std::size_t>(g)].label;
      entry("data-goal=\"" + xml(shorten(name, max_name)) + "\"", box(colour(g)), shorten(name, 48));
    }
    if (m.goals.size() > max_legend_goals)
      entry("data-goal=\"\"", {},
            "… and " + std::to_string(m.goals.size() - max_legend_goals) + " more goals");
    if (std::any_of(m.runs.begin(), m.runs.end(), [](const gantt_run& r) { return r.goal < 0; }))
      entry("data-goal=\"\"", box(merged_colour), "merged runs of several goals");
    x = 8;
    y += 22;
    const std::pair<const char*, const char*> kinds[] = {
        {"conflict", "conflict (aborted: a teammate keeps it)"},
        {"abort", "abort"},
        {"fail", "failed attempt"},
        {"lost", "robot lost"},
        {"left", "robot left"},
        {"joined", "robot joined"},
        {"world", "world change"}};
    for (const auto& [kind, text] : kinds) {
      std::string k = kind;
      if (std::none_of(m.marks.begin(), m.marks.end(), [&](const gantt_mark& mk) { return mk.kind == k; }))
        continue;
      entry(
          "data-mark=\"" + k + "\"",
          [k](double x, double y) {
            sign g = sign_of(k, x + 7, y + 6);
            return "<path d=\"" + g.d + "\" " + g.style + "/>";
          },
          text);
    }
    out << "</g>\n";
    return y + 20;
  }

  double notes(double y) {
    std::vector<std::string> lines;
    if (m.robots_left_out)
      lines.push_back(std::to_string(m.robots_left_out) + " more robots not drawn (at most " +
                      std::to_string(opt.max_lanes) + " lanes)");
    if (m.merge_gap > 0)
      lines.push_back(std::to_string(m.runs_total) + " runs drawn as " + std::to_string(m.runs.size()) +
                      " bars: runs of one lane row less than " + seconds(m.merge_gap) +
                      " apart are merged (at most " + std::to_string(opt.max_bars) + " bars)");
    if (m.marks_left_out)
      lines.push_back(std::to_string(m.marks_left_out) + " later marks not drawn (at most " +
                      std::to_string(opt.max_marks) + ")");
    for (const auto& l : lines) {
      out << "<text class=\"note\" x=\"8\" y=\"" << num(y + 10) << "\" font-size=\"11\" fill=\"#a33\">"
          << xml(l) << "</text>\n";
      y += 16;
    }
    return y;
  }

  std::string draw() {
    width = std::clamp(opt.width, 400, 20000);
    goal_colour.assign(doc.nodes.size(), merged_colour);
    for (std::size_t i = 0; i < m.goals.size(); ++i)
      goal_colour[static_cast<std::size_t>(m.goals[i])] = palette[i % palette_size];
    double y = lanes_top;
    for (int rows : m.rows) {
      lane_y.push_back(y);
      y += rows * row_height + 2 * lane_pad;
    }
    lane_y.push_back(y);
    header();
    lanes();
    axis();
    bars();
    marks();
    out << "</g>\n";  // the plot
    if (doc.lower_bound)
      vertical(*doc.lower_bound, "lower-bound", lower_bound_label_y,
               "lower bound " + seconds(*doc.lower_bound), "2 3", "#1b7f3b");
    vertical(m.makespan, "makespan", makespan_label_y,
             (m.done ? "makespan " : "trace ends ") + seconds(m.makespan), "6 3", "#000");
    double bottom = notes(legend(lane_y.back() + 50));
    std::string body = out.str();
    std::ostringstream svg;
    svg << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" width=\""
        << num(width) << "\" height=\"" << num(bottom + 8) << "\" viewBox=\"0 0 " << num(width) << " "
        << num(bottom + 8)
        << "\" font-family=\"DejaVu Sans, Helvetica, Arial, sans-serif\" font-size=\"12\">\n"
        << body << "</svg>\n";
    return svg.str();
  }
};

}  // namespace

std::string gantt_svg(const trace_doc& doc, const gantt_options& opt) {
  gantt_model m = build_gantt_model(doc, opt);
  drawing d{doc, m, opt, 0, {}, {}, {}};
  return d.draw();
}

}  // namespace teamtree::view
