// view::gantt_svg on hand-made traces: the chart's structure, not its pixels — lanes, one bar a
// run at the right x, goal colours and the legend, marks, the makespan and lower-bound lines,
// escaping, identical bytes for the same trace, and a bounded size for a huge trace.

#include "teamtree/view/gantt.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <set>

#include "svg_reader.hpp"
#include "trace_text.hpp"

using namespace teamtree::testing;
using teamtree::view::gantt_options;
using teamtree::view::gantt_svg;

namespace {

// r1 and r2 on job (trace_text.hpp): a conflict, a failed attempt, an abort, a suspension, a
// run still open when the task is done at 7.5 s, robots joined and lost, world changes.
std::string job_trace(const std::string& wipe = "wipe") {
  return job_header(wipe) + event_line(0, "r2", "", "", "joined", "r1") +
         event_line(0, "r1", "0.0.0", "grab", "start") + event_line(0, "r2", "0.0.0", "grab", "start") +
         event_line(0.5, "r2", "0.0.0", "grab", "abort", "conflict: robot #0 ranks higher and keeps it") +
         event_line(0.5, "r2", "0.1.0", wipe, "start") + event_line(2, "r1", "0.0.0", "grab", "end") +
         event_line(2, "world", "", "", "world", "grabbed=true") +
         event_line(2, "r1", "0.0.1", "carry", "start") +
         event_line(3, "r2", "0.1.0", wipe, "fail", "slipped") + event_line(3, "r2", "0.1.0", wipe, "start") +
         event_line(4, "r2", "0.1.0", wipe, "end") + event_line(4, "r2", "0.1.1", "polish", "start") +
         event_line(4.5, "r2", "0.1.1", "polish", "abort", "activation withdrawn") +
         event_line(5, "r1", "0.0.1", "carry", "end") + event_line(5, "r2", "0.1.1", "polish", "start") +
         event_line(6, "r2", "0.1.1", "polish", "suspend") +
         event_line(6.5, "r2", "0.1.1", "polish", "resume") +
         event_line(7, "r1", "0.1.1", "polish", "start") + event_line(7.5, "r2", "0.1.1", "polish", "end") +
         event_line(7.5, "r1", "0", "job", "done") + event_line(7.5, "r1", "", "", "lost", "r2") +
         event_line(8, "world", "", "", "world", "x=1");
}

struct chart {
  std::string svg;
  std::vector<svg_element> all;
  double left = 0, pps = 0;
  explicit chart(const std::string& trace, const gantt_options& opt = {})
      : svg(gantt_svg(read_text_trace(trace), opt)), all(svg_elements(svg)) {
    auto plot = with_class(all, "plot", "g");
    REQUIRE(plot.size() == 1);
    left = plot[0].num("data-left");
    pps = plot[0].num("data-px-per-s");
  }
  std::vector<svg_element> of(const std::string& cls, const std::string& tag = "") const {
    return with_class(all, cls, tag);
  }
  double x(double t) const { return left + t * pps; }
};

struct bar {
  std::string robot, node;
  double t0, t1;
  std::string end;
};

}  // namespace

SCENARIO("a Gantt chart draws a lane a robot, a bar a run, at the run's times", "[view][gantt]") {
  GIVEN("the hand-made trace of two robots on job") {
    chart c(job_trace());
    THEN("the SVG is well formed, with a lane for each robot in the header's order and one for the world") {
      CHECK(xml_balance(c.svg).empty());
      CHECK_THAT(c.svg, Catch::StartsWith("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg "));
      auto lanes = c.of("lane", "g");
      REQUIRE(lanes.size() == 3);
      CHECK(lanes[0].attr("data-robot") == "r1");
      CHECK(lanes[1].attr("data-robot") == "r2");
      CHECK(lanes[2].attr("data-lane") == "world");
    }
    THEN("each run is one bar from its start or resume to what closed it, the open one to the makespan") {
      std::vector<bar> want = {{"r1", "0.0.0", 0, 2, "end"},     {"r1", "0.0.1", 2, 5, "end"},
                               {"r1", "0.1.1", 7, 7.5, "open"},  {"r2", "0.0.0", 0, 0.5, "abort"},
                               {"r2", "0.1.0", 0.5, 3, "fail"},  {"r2", "0.1.0", 3, 4, "end"},
                               {"r2", "0.1.1", 4, 4.5, "abort"}, {"r2", "0.1.1", 5, 6, "suspend"},
                               {"r2", "0.1.1", 6.5, 7.5, "end"}};
      auto bars = c.of("bar", "rect");
      REQUIRE(bars.size() == want.size());
      for (std::size_t i = 0; i < want.size(); ++i) {
        INFO("bar " << i << ": " << want[i].robot << " " << want[i].node << " " << want[i].t0);
        CHECK(bars[i].attr("data-robot") == want[i].robot);
        CHECK(bars[i].attr("data-node") == want[i].node);
        CHECK(bars[i].attr("data-end") == want[i].end);
        CHECK(bars[i].num("x") == Approx(c.x(want[i].t0)).margin(0.01));
        CHECK(bars[i].num("x") + bars[i].num("width") == Approx(c.x(want[i].t1)).margin(0.02));
      }
      AND_THEN("a bar sits in its robot's lane") {
        auto lanes = c.of("lane-bg", "rect");
        for (const auto& b : bars) {
          const auto& lane = lanes[b.attr("data-robot") == "r1" ? 0 : 1];
          CHECK(b.num("y") >= lane.num("y"));
          CHECK(b.num("y") + b.num("height") <= lane.num("y") + lane.num("height"));
        }
      }
      AND_THEN("the axis' ticks agree with the scale the bars use") {
        auto ticks = c.of("tick", "g");
        REQUIRE(ticks.size() >= 3);
        CHECK(ticks[0].attr("data-t") == "0");
        for (std::size_t i = 0; i < c.all.size(); ++i)
          if (c.all[i].has_class("tick")) {
            double t = std::stod(c.all[i].attr("data-t"));
            CHECK(c.all[i + 1].num("x1") == Approx(c.x(t)).margin(0.01));
          }
      }
    }
    THEN("bars are coloured by the goal they serve, and the legend names each goal once") {
      for (const auto& b : c.of("bar", "rect")) {
        std::string node = b.attr("data-node");
        CHECK(b.attr("data-goal") == (node.rfind("0.0", 0) == 0 ? "fetch" : "THEN@0.1"));
      }
      std::set<std::string> fills_fetch, fills_other;
      for (const auto& b : c.of("bar", "rect"))
        (b.attr("data-goal") == "fetch" ? fills_fetch : fills_other).insert(b.attr("fill"));
      CHECK(fills_fetch.size() == 1);
      CHECK(fills_other.size() == 1);
      CHECK(*fills_fetch.begin() != *fills_other.begin());
      std::vector<std::string> goals;
      for (const auto& e : c.of("legend-entry", "g"))
        if (e.attrs.count("data-goal")) goals.push_back(e.attr("data-goal"));
      CHECK(goals == std::vector<std::string>{"fetch", "THEN@0.1"});
    }
    THEN(
        "the conflict, the abort and the failed attempt are marked, each its own kind, where they happened") {
      auto conflicts = c.of("conflict", "path");
      REQUIRE(conflicts.size() == 1);
      CHECK(conflicts[0].attr("data-robot") == "r2");
      CHECK(conflicts[0].attr("data-t") == "0.500");
      auto aborts = c.of("abort", "path");
      REQUIRE(aborts.size() == 1);
      CHECK(aborts[0].attr("data-t") == "4.500");
      auto fails = c.of("fail", "path");
      REQUIRE(fails.size() == 1);
      CHECK(fails[0].attr("data-t") == "3.000");
      AND_THEN("robots joined and lost are marked on the lane of the robot they are about") {
        auto joined = c.of("joined", "path");
        REQUIRE(joined.size() == 1);
        CHECK(joined[0].attr("data-robot") == "r1");
        auto lost = c.of("lost", "path");
        REQUIRE(lost.size() == 1);
        CHECK(lost[0].attr("data-robot") == "r2");
        CHECK(lost[0].attr("data-t") == "7.500");
      }
      AND_THEN("the world's changes are on the world's lane, and the legend explains every mark drawn") {
        auto world = c.of("world", "path");
        REQUIRE(world.size() == 2);
        CHECK(world[0].attr("data-robot") == "world");
        std::set<std::string> marks;
        for (const auto& e : c.of("legend-entry", "g"))
          if (e.attrs.count("data-mark")) marks.insert(e.attr("data-mark"));
        CHECK(marks == std::set<std::string>{"conflict", "abort", "fail", "lost", "joined", "world"});
      }
    }
    THEN("the makespan (the root's done) and the lower bound are vertical lines at their x, with labels") {
      auto makespan = c.of("makespan", "line");
      REQUIRE(makespan.size() == 1);
      CHECK(makespan[0].num("x1") == Approx(c.x(7.5)).margin(0.01));
      CHECK(makespan[0].num("x2") == makespan[0].num("x1"));
      auto bound = c.of("lower-bound", "line");
      REQUIRE(bound.size() == 1);
      CHECK(bound[0].num("x1") == Approx(c.x(6)).margin(0.01));
      auto labels = c.of("makespan-label", "text");
      REQUIRE(labels.size() == 1);
      CHECK(labels[0].text == "makespan 7.50 s");
      REQUIRE(c.of("lower-bound-label", "text").size() == 1);
      CHECK(c.of("lower-bound-label", "text")[0].text == "lower bound 6.00 s");
      CHECK_THAT(c.svg, Catch::Contains("job: 2 robots, done at 7.50 s (lower bound 6.00 s)"));
    }
  }
}

TEST_CASE("the same trace gives the same bytes", "[view][gantt]") {
  std::string a = gantt_svg(read_text_trace(job_trace()));
  std::string b = gantt_svg(read_text_trace(job_trace()));
  CHECK(a == b);
  gantt_options narrow;
  narrow.width = 600;
  std::string c = gantt_svg(read_text_trace(job_trace()), narrow);
  CHECK(c != a);
  CHECK_THAT(c, Catch::Contains("width=\"600.00\""));
}

TEST_CASE("names are escaped for XML", "[view][gantt]") {
  chart c(job_trace("wipe<&>\"'"));
  CHECK(xml_balance(c.svg).empty());
  CHECK(c.svg.find("wipe<") == std::string::npos);
  CHECK_THAT(c.svg, Catch::Contains("wipe&lt;&amp;&gt;&quot;&apos;"));
  // Control characters cannot be in XML even escaped.
  std::string text = job_header() + event_line(0, "world", "", "", "world", "bell\x07");
  std::string svg = gantt_svg(read_text_trace(text));
  CHECK(svg.find('\x07') == std::string::npos);
  CHECK(xml_balance(svg).empty());
}

TEST_CASE("without the root's done the chart ends at the last event, and without a bound draws none",
          "[view][gantt]") {
  std::string text =
      header_line("t",
                  {{"0", "t", "THEN", -1}, {"0.0", "a", "BEHAVIOR", 0, 1}, {"0.1", "b", "BEHAVIOR", 0, 1}},
                  {"r1"}, std::nullopt) +
      event_line(0, "r1", "0.0", "a", "start") + event_line(1, "r1", "0.0", "a", "end") +
      event_line(1, "r1", "0.1", "b", "start") + event_line(4, "world", "", "", "world", "w=1");
  chart c(text);
  CHECK(c.of("lower-bound", "line").empty());
  auto makespan = c.of("makespan", "line");
  REQUIRE(makespan.size() == 1);
  CHECK(makespan[0].num("x1") == Approx(c.x(4)).margin(0.01));
  CHECK(c.of("makespan-label", "text").at(0).text == "trace ends 4.00 s");
  auto bars = c.of("bar", "rect");
  REQUIRE(bars.size() == 2);
  CHECK(bars[1].attr("data-end") == "open");
  CHECK(bars[1].num("x") + bars[1].num("width") == Approx(c.x(4)).margin(0.02));
  THEN("a leaf right under the root is its own goal") {
    CHECK(bars[0].attr("data-goal") == "a");
    CHECK(bars[1].attr("data-goal") == "b");
  }
}

TEST_CASE("a leaf's goal is its nearest named ancestor below the root", "[view][gantt]") {
  // root AND ( x: THEN ( OR@0.0.0 unnamed ( a ) ) , AND@0.1 unnamed ( AND@0.1.0 unnamed ( b ) ) )
  std::string text =
      header_line("t",
                  {{"0", "t", "AND", -1},
                   {"0.0", "x", "THEN", 0},
                   {"0.0.0", "OR@0.0.0", "OR", 1},
                   {"0.0.0.0", "a", "BEHAVIOR", 2, 1},
                   {"0.1", "AND@0.1", "AND", 0},
                   {"0.1.0", "AND@0.1.0", "AND", 4},
                   {"0.1.0.0", "b", "BEHAVIOR", 5, 1}},
                  {"r1"}, 2.0) +
      event_line(0, "r1", "0.0.0.0", "a", "start") + event_line(1, "r1", "0.0.0.0", "a", "end") +
      event_line(1, "r1", "0.1.0.0", "b", "start") + event_line(2, "r1", "0.1.0.0", "b", "end");
  chart c(text);
  auto bars = c.of("bar", "rect");
  REQUIRE(bars.size() == 2);
  CHECK(bars[0].attr("data-goal") == "x");        // named, above an unnamed OR
  CHECK(bars[1].attr("data-goal") == "AND@0.1");  // nothing named: the root's child
}

TEST_CASE("runs of one robot that overlap are drawn in rows of its lane", "[view][gantt]") {
  std::string text = job_header() + event_line(0, "r1", "0.0.0", "grab", "start") +
                     event_line(0, "r1", "0.1.0", "wipe", "start") +
                     event_line(1, "r1", "0.1.0", "wipe", "end") +
                     event_line(2, "r1", "0.0.0", "grab", "end");
  chart c(text);
  auto bars = c.of("bar", "rect");
  REQUIRE(bars.size() == 2);
  CHECK(bars[0].num("y") != bars[1].num("y"));
  auto lanes = c.of("lane-bg", "rect");
  CHECK(lanes[0].num("height") > lanes[1].num("height"));  // r1 has two rows, r2 one
}

TEST_CASE("a huge trace gives a bounded chart: runs merged, lanes and marks capped, each said in a note",
          "[view][gantt][limits]") {
  GIVEN("20,000 runs on each of two robots, each with a conflict") {
    std::string text = job_header();
    for (int i = 0; i < 20000; ++i) {
      double t = i * 0.01;
      for (const char* r : {"r1", "r2"}) text += event_line(t, r, "0.0.0", "grab", "start");
      for (const char* r : {"r1", "r2"})
        text += event_line(t + 0.005, r, "0.0.0", "grab", "abort", "conflict: test");
    }
    text += event_line(200, "r1", "0", "job", "done");
    chart c(text);
    THEN("at most max_bars bars, some merged, and the SVG stays small") {
      auto bars = c.of("bar", "rect");
      CHECK(bars.size() <= 5000);
      CHECK_FALSE(c.of("merged", "rect").empty());
      CHECK(c.svg.size() < 3'000'000);
      CHECK(xml_balance(c.svg).empty());
      CHECK_THAT(c.svg, Catch::Contains("40000 runs drawn as"));
      AND_THEN("the marks are merged by pixel and capped") {
        CHECK(c.of("conflict", "path").size() <= 5000);
      }
    }
    THEN("with a smaller cap the same holds") {
      gantt_options opt;
      opt.max_bars = 10;
      opt.max_marks = 7;
      chart small(text, opt);
      CHECK(small.of("bar", "rect").size() <= 10);
      CHECK(small.of("mark", "path").size() == 7);
      CHECK_THAT(small.svg, Catch::Contains("later marks not drawn (at most 7)"));
    }
  }
  GIVEN("a header of 300 robots") {
    std::vector<std::string> robots;
    for (int i = 0; i < 300; ++i) robots.push_back("r" + std::to_string(i));
    std::string text = header_line("t", {{"0", "a", "BEHAVIOR", -1, 1}}, robots, 1.0) +
                       event_line(0, "r299", "0", "a", "start") + event_line(1, "r299", "0", "a", "end");
    chart c(text);
    THEN("200 robot lanes and the world's are drawn, and a note says how many robots were left out") {
      CHECK(c.of("lane", "g").size() == 201);
      CHECK(c.of("bar", "rect").empty());
      CHECK_THAT(c.svg, Catch::Contains("100 more robots not drawn (at most 200 lanes)"));
    }
  }
}

TEST_CASE("at every cap, with names that escape to six bytes a character, the SVG stays under 12 MB",
          "[view][gantt][limits]") {
  std::vector<std::string> robots;
  for (int i = 0; i < 200; ++i) robots.push_back("r" + std::string(62, '"') + std::to_string(i));
  std::vector<node_row> nodes{{"0", "root", "AND", -1}};
  std::vector<std::string> leaves;
  for (int g = 0; g < 40; ++g) {
    int goal = static_cast<int>(nodes.size());
    nodes.push_back({"0." + std::to_string(g), std::string(200, '\'') + std::to_string(g), "THEN", 0});
    for (int k = 0; k < 3; ++k) {
      leaves.push_back(nodes[static_cast<std::size_t>(goal)].id + "." + std::to_string(k));
      nodes.push_back({leaves.back(), std::string(240, '"') + std::to_string(k), "BEHAVIOR", goal, 1});
    }
  }
  std::string text = header_line("big", nodes, robots, 1.0);
  const std::string why = "conflict: " + std::string(1000, '"');
  double t = 0;
  for (std::size_t step = 0; step < 40; ++step, t += 1.5) {
    for (std::size_t r = 0; r < robots.size(); ++r)
      text += event_line(t, robots[r], leaves[(step * 7 + r) % leaves.size()], "", "start");
    for (std::size_t r = 0; r < robots.size(); ++r)
      text += event_line(t + 1, robots[r], leaves[(step * 7 + r) % leaves.size()], "", "abort", why);
  }
  chart c(text);
  CHECK(c.of("mark", "path").size() == 5000);
  CHECK(c.svg.size() < 12'000'000);
  CHECK(c.of("background", "rect").size() == 1);
  auto svg = with_class(c.all, "lane", "g");
  CHECK(svg.size() == 201);
  CHECK(xml_balance(c.svg).empty());
}

TEST_CASE("the longest and the shortest traces get a finite axis with a few ticks", "[view][gantt][limits]") {
  for (double end : {1e9, 1e-7, 0.0}) {
    INFO("the trace ends at " << end);
    std::string text = job_header() + event_line(0, "r1", "0.0.0", "grab", "start") +
                       event_line(end, "r1", "0.0.0", "grab", "end");
    chart c(text);
    CHECK(std::isfinite(c.pps));
    CHECK(c.pps > 0);
    auto ticks = c.of("tick", "g");
    CHECK(ticks.size() >= 2);
    CHECK(ticks.size() <= 20);
    CHECK(xml_balance(c.svg).empty());
  }
}

TEST_CASE("robots that only the events name get lanes after the header's", "[view][gantt]") {
  std::string text = header_line("t", {{"0", "a", "BEHAVIOR", -1, 1}}, {}, std::nullopt) +
                     event_line(0, "r2", "0", "a", "start") + event_line(1, "r2", "0", "a", "end");
  chart c(text);
  auto lanes = c.of("lane", "g");
  REQUIRE(lanes.size() == 2);
  CHECK(lanes[0].attr("data-robot") == "r2");
  CHECK(c.of("bar", "rect").size() == 1);
}
