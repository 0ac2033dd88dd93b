// `teamtree gantt TRACE -o out.svg|out.png` and `teamtree run --gantt`: the chart of a real run,
// drawn from its trace file or straight after the run, the same either way; bad traces exit 2
// with FILE:LINE on stderr.

#include <unistd.h>

#include <catch2/catch.hpp>
#include <cstdlib>
#include <set>

#include "../cli_runner.hpp"
#include "../test_support.hpp"
#include "svg_reader.hpp"

using namespace teamtree::testing;

namespace {

std::string config(const std::string& name) {
  return (source_dir() / "configs" / name).string();
}

bool on_path(const std::string& program) {
  const char* path = std::getenv("PATH");
  std::string p = path ? path : "";
  for (std::size_t start = 0; start <= p.size();) {
    std::size_t end = p.find(':', start);
    if (end == std::string::npos) end = p.size();
    if (end > start && ::access((p.substr(start, end - start) + "/" + program).c_str(), X_OK) == 0)
      return true;
    start = end + 1;
  }
  return false;
}

}  // namespace

SCENARIO("the Gantt chart of a tea-and-sandwich run, from its trace and from the run itself",
         "[view][gantt][cli]") {
  GIVEN("a run of configs/tea_and_sandwich.yaml with --trace and --gantt") {
    temp_dir dir;
    auto trace = (dir.path() / "t.jsonl").string();
    auto direct = (dir.path() / "g2.svg").string();
    auto r = run_cli({"run", config("tea_and_sandwich.yaml"), "-q", "--trace", trace, "--gantt", direct});
    INFO(r.out << r.err);
    REQUIRE(r.code == 0);
    WHEN("teamtree gantt draws the trace") {
      auto svg_path = (dir.path() / "g.svg").string();
      auto g = run_cli({"gantt", trace, "-o", svg_path});
      INFO(g.out << g.err);
      REQUIRE(g.code == 0);
      std::string svg = read_text(svg_path);
      THEN("it is the chart of the run: a lane a robot and the world's, a bar a behavior, the makespan") {
        CHECK(xml_balance(svg).empty());
        auto all = svg_elements(svg);
        auto lanes = with_class(all, "lane", "g");
        REQUIRE(lanes.size() >= 2);
        CHECK(lanes.back().attr("data-lane") == "world");
        std::set<std::string> nodes;
        for (const auto& b : with_class(all, "bar", "rect")) nodes.insert(b.attr("data-node"));
        CHECK(nodes.size() == 6);  // cup, sugar, tea, left_bread, a filling, right_bread
        CHECK(with_class(all, "makespan", "line").size() == 1);
        CHECK(with_class(all, "lower-bound", "line").size() == 1);
        CHECK_THAT(svg, Catch::Contains("done at"));
      }
      THEN("run --gantt wrote the same bytes") {
        CHECK(read_text(direct) == svg);
      }
      THEN("without -o the SVG goes to stdout") {
        auto out = run_cli({"gantt", trace});
        CHECK(out.code == 0);
        CHECK(out.out == svg);
      }
      THEN("a .png is converted by rsvg-convert, or refused saying it is missing") {
        auto png = (dir.path() / "g.png").string();
        auto p = run_cli({"gantt", trace, "-o", png});
        INFO(p.err);
        if (on_path("rsvg-convert")) {
          REQUIRE(p.code == 0);
          CHECK(read_text(png).substr(0, 8) == "\x89PNG\r\n\x1a\n");
        } else {
          CHECK(p.code == 1);
          CHECK_THAT(p.err, Catch::Contains("'rsvg-convert' not found"));
        }
      }
    }
  }
}

TEST_CASE("docs/images/gantt_tea.svg is what scripts/make_images.sh draws now", "[view][gantt][cli][docs]") {
  temp_dir dir;
  auto svg = (dir.path() / "gantt_tea.svg").string();
  auto r = run_cli({"run", config("tea_and_sandwich_2robots.yaml"), "-q", "--gantt", svg});
  REQUIRE(r.code == 0);
  INFO("run scripts/make_images.sh and commit docs/images/gantt_tea.svg");
  CHECK(read_text(svg) == read_text(source_dir() / "docs" / "images" / "gantt_tea.svg"));
}

TEST_CASE("teamtree gantt refuses a bad trace with FILE:LINE and exit 2", "[view][gantt][cli][errors]") {
  temp_dir dir;
  auto good = dir.path() / "good.jsonl";
  auto r = run_cli({"run", config("tea_and_sandwich_2robots.yaml"), "-q", "--trace", good.string()});
  REQUIRE(r.code == 0);
  std::string text = read_text(good);
  auto bad = dir.write("bad.jsonl", text.substr(0, text.find('\n') + 1) + "{\"t\":1,\"robot\":\"r1\"\n");
  auto g = run_cli({"gantt", bad, "-o", (dir.path() / "x.svg").string()});
  CHECK(g.code == 2);
  CHECK_THAT(g.err, Catch::StartsWith(bad + ":2: error: not JSON (at byte "));
  CHECK_FALSE(fs::exists(dir.path() / "x.svg"));
  auto events_only = dir.write("old.jsonl", text.substr(text.find('\n') + 1));
  auto o = run_cli({"gantt", events_only});
  CHECK(o.code == 2);
  CHECK_THAT(o.err, Catch::StartsWith(events_only + ":1: error: not a teamtree trace"));
  auto missing = (dir.path() / "missing.jsonl").string();
  auto m = run_cli({"gantt", missing});
  CHECK(m.code == 2);
  CHECK_THAT(m.err, Catch::StartsWith(missing + ": error: cannot read"));
  auto w = run_cli({"gantt", good.string(), "--width", "10"});
  CHECK(w.code == 2);  // CLI11's range check
}
