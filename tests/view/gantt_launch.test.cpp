// A team of processes' trace (`teamtree launch --trace`, merged from every process's own) is
// drawable: `teamtree gantt` reads its one header and draws a lane for each of the three robots.

#include <catch2/catch.hpp>
#include <set>

#include "../net/net_support.hpp"
#include "svg_reader.hpp"
#include "teamtree/view/trace_file.hpp"

using namespace teamtree::testing;
using namespace std::chrono_literals;

SCENARIO("the Gantt chart of a launched team of three robot processes", "[view][gantt][processes]") {
  GIVEN("the tea team of three robot processes at speed 10, launched with --trace") {
    net_team t;
    auto team = t.write_tea_team("team.yaml", "tea_gantt", 10);
    auto trace = (t.dir() / "team-trace.jsonl").string();
    auto& l = t.start("launch", {"launch", team, "--trace", trace, "-q"});
    auto code = l.wait(40s);
    INFO(t.output("launch"));
    REQUIRE(code == std::optional<int>(0));
    WHEN("its trace is read and drawn") {
      auto doc = teamtree::view::read_trace_file(trace);
      auto svg_path = (t.dir() / "team.svg").string();
      auto& g = t.start("gantt", {"gantt", trace, "-o", svg_path});
      auto gcode = g.wait(30s);
      INFO(t.output("gantt"));
      REQUIRE(gcode == std::optional<int>(0));
      std::string svg = slurp(svg_path);
      auto all = svg_elements(svg);
      THEN("every robot that ran has its lane and its bars, and the world has its lane") {
        CHECK(xml_balance(svg).empty());
        std::set<std::string> robot_lanes;
        for (const auto& lane : with_class(all, "lane", "g"))
          if (lane.attr("data-lane") == "robot") robot_lanes.insert(lane.attr("data-robot"));
        CHECK(robot_lanes == std::set<std::string>{"r1", "r2", "r3"});
        CHECK(with_class(all, "lane", "g").back().attr("data-lane") == "world");
        std::set<std::string> nodes;
        for (const auto& b : with_class(all, "bar", "rect")) nodes.insert(b.attr("data-node"));
        CHECK(nodes.size() >= 6);
        CHECK(with_class(all, "makespan", "line").size() == 1);
        CHECK_THAT(svg, Catch::Contains("done at"));
        CHECK(doc.nodes.size() == 12);
        CHECK(doc.robots == std::vector<std::string>{"r1", "r2", "r3"});
        CHECK(doc.lower_bound.has_value());
      }
    }
    t.check_clean();
  }
}
