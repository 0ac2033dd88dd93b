// view::read_trace: a trace as `--trace` writes it is read back whole (header, events, indices);
// every kind of bad input is refused with ORIGIN:LINE and why; the limits hold.

#include "teamtree/view/trace_file.hpp"

#include <catch2/catch.hpp>
#include <sstream>

#include "../test_support.hpp"
#include "trace_text.hpp"

using namespace teamtree::testing;
using teamtree::view::read_trace;
using teamtree::view::trace_doc;
using teamtree::view::trace_limits;

namespace {

// The message of the error that reading `text` throws ("" when it reads).
std::string error_of(const std::string& text, const trace_limits& limits = {}) {
  std::istringstream in(text);
  try {
    read_trace(in, "t.jsonl", limits);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

std::string two_events() {
  return job_header() + event_line(0, "r1", "0.0.0", "grab", "start") +
         event_line(2, "r1", "0.0.0", "grab", "end");
}

}  // namespace

TEST_CASE("a trace reads back with its header, its events and their node indices", "[view][trace]") {
  std::string text = job_header() + event_line(0, "r1", "0", "job", "active") +
                     event_line(0, "r1", "0.0.0", "grab", "start") + "\n" +  // a blank line is skipped
                     event_line(1.5, "world", "", "", "world", "grabbed=true") +
                     event_line(2, "r2", "", "", "joined", "r1") +
                     event_line(2, "r1", "0.0.0", "grab", "end");
  trace_doc d = read_text_trace(text);
  CHECK(d.task == "job");
  REQUIRE(d.nodes.size() == 7);
  CHECK(d.nodes[0].kind == "and");  // the writer's AND, as the header's comment spells kinds
  CHECK(d.nodes[2].kind == "behavior");
  CHECK(d.nodes[2].collab == "exclusive");
  CHECK(d.nodes[2].parent == 1);
  CHECK(d.nodes[2].duration == 2);
  CHECK(d.nodes[4].label == "THEN@0.1");
  CHECK(d.robots == std::vector<std::string>{"r1", "r2"});
  REQUIRE(d.lower_bound);
  CHECK(*d.lower_bound == 6);
  REQUIRE(d.events.size() == 5);
  CHECK(d.events[1].node == "0.0.0");
  CHECK(d.events[1].node_index == 2);
  CHECK(d.events[1].name == "grab");
  CHECK(d.events[2].robot == "world");
  CHECK(d.events[2].node_index == -1);
  CHECK(d.events[2].detail == "grabbed=true");
  CHECK(d.events[3].event == "joined");
  CHECK(d.events[4].t == 2);
  CHECK(d.find("0.1.1") == 6);
  CHECK(d.find("9") == -1);
}

TEST_CASE("a trace without a lower bound, names or a final newline reads", "[view][trace]") {
  std::string h = header_line("solo", {{"0", "a", "BEHAVIOR", -1, 1}}, {"r1"}, std::nullopt);
  std::string text = h + R"({"t":0,"robot":"r1","node":"0","event":"start"})" + "\r\n" +
                     R"({"t":1,"robot":"r1","node":"0","event":"end"})";
  trace_doc d = read_text_trace(text);
  CHECK_FALSE(d.lower_bound);
  REQUIRE(d.events.size() == 2);
  CHECK(d.events[0].name == "a");  // from the header's label
  CHECK(d.events[1].event == "end");
}

TEST_CASE("events may name robots the header does not list", "[view][trace]") {
  std::string text = header_line("solo", {{"0", "a", "BEHAVIOR", -1, 1}}, {}, std::nullopt) +
                     event_line(0, "r7", "0", "a", "start");
  CHECK(read_text_trace(text).events.at(0).robot == "r7");
}

TEST_CASE("the trace of a real run reads back", "[view][trace]") {
  // Written by the writer itself (sim::trace_jsonl) through `teamtree run`: in cli.test.cpp;
  // here the header's shape as docs/semantics.md gives it, with every key.
  std::string text =
      R"({"detail":"t","event":"task","lower_bound":2.0,"nodes":[{"collab":"shared","id":"0","kind":"THEN",)"
      R"("label":"t","parent":-1},{"collab":"exclusive","duration":1.0,"id":"0.0","kind":"BEHAVIOR","label":"a",)"
      R"("parent":0},{"collab":"joint","duration":1.0,"id":"0.1","kind":"BEHAVIOR","label":"b","parent":0}],)"
      R"("robot":"world","robots":["r1"],"t":0,"trace":1})"
      "\n"
      R"({"event":"start","name":"a","node":"0.0","robot":"r1","t":0.0})"
      "\n";
  trace_doc d = read_text_trace(text);
  CHECK(d.nodes.at(2).collab == "joint");
  CHECK(d.events.size() == 1);
}

TEST_CASE("bad traces are refused with the file, the line and why", "[view][trace][errors]") {
  const std::string h = job_header();
  const std::string start = event_line(0, "r1", "0.0.0", "grab", "start");
  struct bad {
    std::string text, message;
  };
  std::vector<bad> cases = {
      {"", "t.jsonl:1: empty: not a teamtree trace"},
      {"\n\n", "t.jsonl:1: empty"},
      {start, "t.jsonl:1: not a teamtree trace: its first line is not the task header"},
      {R"({"event":"task","trace":2,"nodes":[],"robots":[]})",
       "t.jsonl:1: trace format 2: this teamtree reads format 1"},
      {R"({"event":"task","trace":1,"robots":[]})", "t.jsonl:1: the header has no \"nodes\" array"},
      {R"({"event":"task","trace":1,"nodes":[]})", "t.jsonl:1: the header has no \"robots\" array"},
      {R"({"event":"task","trace":1,"nodes":[],"robots":[7]})",
       "t.jsonl:1: robot #0 of the header is not a string"},
      {R"({"event":"task","trace":1,"nodes":[],"robots":[],"lower_bound":"x"})",
       "t.jsonl:1: the header's \"lower_bound\" is not a number"},
      {R"({"event":"task","trace":1,"nodes":[{"id":"0","label":"a","kind":"BEHAVIOR","parent":1}],"robots":[]})",
       "t.jsonl:1: node #0 of the header's parent 1 is not an earlier node (or -1)"},
      {R"({"event":"task","trace":1,"nodes":[{"id":"0","label":"a","kind":"BEHAVIOR","parent":-1},)"
       R"({"id":"0.0","label":"b","kind":"BEHAVIOR","parent":0}],"robots":[]})",
       "t.jsonl:1: node #1 of the header's parent 0 is a behavior"},
      {R"({"event":"task","trace":1,"nodes":[{"id":"0","label":"a","kind":"AND","parent":-1},)"
       R"({"id":"0","label":"b","kind":"BEHAVIOR","parent":0}],"robots":[]})",
       "t.jsonl:1: node #1 of the header has the id \"0\" of an earlier node"},
      {R"({"event":"task","trace":1,"nodes":[{"id":"0","label":"a","kind":"XOR","parent":-1}],"robots":[]})",
       "t.jsonl:1: node #0 of the header has kind \"xor\": not then, or, and, while or behavior"},
      {R"({"event":"task","trace":1,"nodes":[{"label":"a","kind":"AND","parent":-1}],"robots":[]})",
       "t.jsonl:1: node #0 of the header has no \"id\""},
      {R"({"event":"task","trace":1,"nodes":[3],"robots":[]})",
       "t.jsonl:1: node #0 of the header is not an object"},
      {h + start + "{\"t\":1,\n", "t.jsonl:3: not JSON (at byte"},
      {h + start + "[1,2]\n", "t.jsonl:3: not a JSON object"},
      {h + "\n" + start + R"({"robot":"r1","event":"end"})", "t.jsonl:4: the event has no \"t\""},
      {h + R"({"t":"0","robot":"r1","event":"end"})", "t.jsonl:2: the event's \"t\" is not a number"},
      {h + R"({"t":-1,"robot":"r1","event":"end"})", "t.jsonl:2: the event's \"t\" is not a time ≥ 0"},
      {h + R"({"t":0,"event":"end"})", "t.jsonl:2: the event has no \"robot\""},
      {h + R"({"t":2e9,"robot":"r1","event":"end"})",
       "t.jsonl:2: the event's \"t\" is past 1e+09 s (the limit)"},
      {h + R"({"t":0,"robot":"r1","event":5})", "t.jsonl:2: the event's \"event\" is not a string"},
      {h + R"({"t":0,"robot":"r1","event":"end","detail":[]})",
       "t.jsonl:2: the event's \"detail\" is not a string"},
      {h + start + event_line(1, "r1", "9.9", "x", "start"),
       "t.jsonl:3: node \"9.9\" is not a node of the header's task"},
      {h + event_line(2, "r1", "0.0.0", "grab", "start") + event_line(1, "r1", "0.0.0", "grab", "end"),
       "t.jsonl:3: time goes back (1 s after 2 s)"},
      {h + start + h, "t.jsonl:3: a second task header: one trace a file"},
      {h + std::string(40, '[') + std::string(40, ']'),
       "t.jsonl:2: JSON nested deeper than 32 levels (the limit)"},
      {h + "{\"t\":0,\"robot\":\"r\xff\",\"event\":\"end\"}", "t.jsonl:2: not JSON"},
  };
  for (const auto& c : cases) {
    INFO("input:\n" << c.text);
    std::string e = error_of(c.text);
    CHECK_THAT(e, Catch::StartsWith(c.message));
  }
}

TEST_CASE("a line longer than its limit is refused by its number without reading it whole",
          "[view][trace][limits]") {
  using teamtree::view::max_trace_line_bytes;
  std::string long_detail(max_trace_line_bytes, 'x');
  std::string text = two_events() + event_line(3, "r1", "", "", "lost", long_detail);
  CHECK_THAT(error_of(text), Catch::StartsWith("t.jsonl:4: an event line longer than 1 MiB (the limit)"));
  // Just under the limit reads: a world value of 64 KiB escaped is far below it.
  std::string fits = two_events() + event_line(3, "world", "", "", "world", std::string(200 * 1024, '"'));
  CHECK(error_of(fits).empty());
  trace_limits small;
  small.header_bytes = 100;
  CHECK_THAT(error_of(two_events(), small),
             Catch::StartsWith("t.jsonl:1: the header line longer than 100 bytes"));
}

TEST_CASE("more events than the limit are refused at the first one too many", "[view][trace][limits]") {
  trace_limits small;
  small.events = 2;
  CHECK(error_of(two_events(), small).empty());
  std::string three = two_events() + event_line(3, "r1", "0.0.1", "carry", "start");
  CHECK_THAT(error_of(three, small), Catch::StartsWith("t.jsonl:4: more than 2 events (the limit)"));
  CHECK(teamtree::view::max_trace_events == 10'000'000);
}

TEST_CASE("a header of more nodes or robots than a task may have is refused", "[view][trace][limits]") {
  std::string nodes =
      R"({"event":"task","trace":1,"robots":[],"nodes":[{"id":"0","label":"r","kind":"AND","parent":-1})";
  for (int i = 0; i < 100000; ++i)
    nodes += R"(,{"id":"0.)" + std::to_string(i) + R"(","label":"a","kind":"BEHAVIOR","parent":0})";
  nodes += "]}";
  CHECK_THAT(error_of(nodes),
             Catch::StartsWith("t.jsonl:1: the header lists 100,001 nodes: more than 100,000 (the limit)"));
  std::string robots = R"({"event":"task","trace":1,"nodes":[],"robots":[)";
  for (int i = 0; i <= 10000; ++i) robots += (i ? ",\"r" : "\"r") + std::to_string(i) + "\"";
  robots += "]}";
  CHECK_THAT(error_of(robots),
             Catch::StartsWith("t.jsonl:1: the header lists 10,001 robots: more than 10,000"));
}

TEST_CASE("read_trace_file reads regular files only and names the file", "[view][trace][errors]") {
  temp_dir dir;
  auto good = dir.write("good.jsonl", two_events());
  CHECK(teamtree::view::read_trace_file(good).events.size() == 2);
  auto bad = dir.write("bad.jsonl", two_events() + "nope\n");
  CHECK_THROWS_WITH(teamtree::view::read_trace_file(bad), Catch::StartsWith(bad + ":4: not JSON"));
  CHECK_THROWS_WITH(teamtree::view::read_trace_file(dir.path().string()),
                    Catch::StartsWith(dir.path().string() + ": not a regular file"));
  CHECK_THROWS_WITH(teamtree::view::read_trace_file("/dev/zero"),
                    Catch::StartsWith("/dev/zero: not a regular file"));
  auto missing = (dir.path() / "missing.jsonl").string();
  CHECK_THROWS_WITH(teamtree::view::read_trace_file(missing),
                    Catch::StartsWith(missing + ": cannot read (No such file"));
}
