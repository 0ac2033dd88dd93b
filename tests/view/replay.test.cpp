// view::replay from the outside (docs/live-view.md, "From the browser"): a trace read back as
// `--trace` writes it, played into a team view on a wall clock the test holds — the clock starts
// when somebody first looks, runs at `speed`, stops at the end; pause, play, seek and speed, and
// bad messages refused with why, the view left as it was.

#include "teamtree/view/replay.hpp"

#include <catch2/catch.hpp>
#include <limits>
#include <sstream>

using teamtree::view::replay;
using teamtree::view::team_view;
using teamtree::view::trace_doc;
using json = nlohmann::json;

namespace {

// job = grab THEN carry (joint) for r1 and r2; done at 5; a world change at 10 is the end.
std::string job_trace() {
  json nodes =
      json::array({{{"id", "0"}, {"label", "job"}, {"kind", "then"}, {"collab", "shared"}, {"parent", -1}},
                   {{"id", "0.0"},
                    {"label", "grab"},
                    {"kind", "behavior"},
                    {"collab", "exclusive"},
                    {"parent", 0},
                    {"duration", 2}},
                   {{"id", "0.1"},
                    {"label", "carry"},
                    {"kind", "behavior"},
                    {"collab", "joint"},
                    {"parent", 0},
                    {"duration", 3}}});
  json header{{"t", 0},     {"robot", "world"}, {"event", "task"},        {"detail", "job"},
              {"trace", 1}, {"nodes", nodes},   {"robots", {"r1", "r2"}}, {"lower_bound", 5}};
  std::string text = header.dump() + "\n";
  auto ev = [&](double t, const char* robot, const char* node, const char* name, const char* event) {
    json j{{"t", t}, {"robot", robot}, {"event", event}};
    if (*node) {
      j["node"] = node;
      j["name"] = name;
    }
    text += j.dump() + "\n";
  };
  ev(0, "r1", "0", "job", "active");
  ev(0, "r1", "0.0", "grab", "start");
  ev(2, "r1", "0.0", "grab", "end");
  ev(2, "r2", "0.0", "grab", "done");
  ev(2, "r1", "0.1", "carry", "start");
  ev(2, "r2", "0.1", "carry", "start");
  ev(5, "r1", "0.1", "carry", "end");
  ev(5, "r2", "0.1", "carry", "done");
  ev(5, "r1", "0", "job", "done");
  ev(5, "r2", "0", "job", "done");
  ev(10, "world", "", "", "world");
  return text;
}

trace_doc job_doc() {
  std::istringstream in(job_trace());
  return teamtree::view::read_trace(in, "job.jsonl");
}

json snap(const team_view& v) {
  team_view::cursor c;
  return v.snapshot(c);
}

std::string status(const team_view& v, int robot, int node) {
  return std::string(teamtree::view::to_string(v.at(robot, node).status));
}

// What a browser could see of the replay's state: everything but the clock's anchor.
struct seen {
  std::uint64_t epoch;
  double t;
  std::size_t events;
  json replay;
  bool operator==(const seen& o) const {
    return epoch == o.epoch && t == o.t && events == o.events && replay == o.replay;
  }
};
seen look(const replay& p, const team_view& v) {
  return {v.epoch(), p.world_time(), v.events_recorded(), snap(v)["replay"]};
}

}  // namespace

TEST_CASE("replay/speed: from 0.1 to 1000 world seconds a wall second, else refused naming --speed",
          "[view][replay]") {
  for (double ok : {0.1, 1.0, 1000.0}) CHECK_NOTHROW(replay(job_doc(), ok, true));
  for (double bad : {0.0, 0.05, -1.0, 1000.5, std::numeric_limits<double>::infinity(),
                     std::numeric_limits<double>::quiet_NaN()}) {
    INFO(bad);
    try {
      replay(job_doc(), bad, true);
      FAIL("taken");
    } catch (const std::invalid_argument& e) {
      CHECK_THAT(e.what(), Catch::Contains("--speed") && Catch::Contains("0.1") && Catch::Contains("1000"));
    }
  }
}

TEST_CASE("replay/view: the trace's task, nodes and robots in replay mode, nothing applied yet",
          "[view][replay]") {
  replay p(job_doc(), 1, true);
  team_view v = p.make_view();
  json s = snap(v);
  CHECK(s["mode"] == "replay");
  CHECK(s["task"] == "job");
  CHECK(s["nodes"].size() == 3);
  CHECK(s["robots"].size() == 2);
  CHECK(s["events"] == json::array());
  CHECK(p.end_time() == 10);
  CHECK(p.world_time() == 0);
  CHECK(p.playing());
  CHECK(p.doc().events.size() == 11);
}

TEST_CASE(
    "replay/clock: starts at the first look, runs at its speed, applies each event once its time has come",
    "[view][replay]") {
  replay p(job_doc(), 2, true);
  team_view v = p.make_view();
  p.advance(v, 1000);  // the first look: world time 0
  CHECK(p.world_time() == 0);
  CHECK(v.events_recorded() == 2);  // the two at t = 0
  CHECK(snap(v)["replay"] == json{{"playing", true}, {"speed", 2}, {"t_end", 10}});
  CHECK(status(v, 0, 1) == "active");
  p.advance(v, 1000.5);  // 0.5 wall s at 2x
  CHECK(p.world_time() == Approx(1));
  CHECK(v.events_recorded() == 2);
  CHECK(v.time() == Approx(1));
  p.advance(v, 1001);
  CHECK(p.world_time() == Approx(2));
  CHECK(v.events_recorded() == 6);  // an event at exactly t is applied at t
  CHECK(status(v, 0, 1) == "done");
  CHECK(v.at(0, 2).holds);
  CHECK(v.at(1, 2).holds);  // joint: both hold carry
  CHECK(v.robot(1).holding == 1);
  p.advance(v, 1003);
  CHECK(p.world_time() == Approx(6));
  CHECK(status(v, 1, 0) == "done");
  CHECK(v.events_recorded() == 10);
  CHECK(p.playing());
}

TEST_CASE("replay/end: it stops at the trace's last event, no longer playing; play there starts it again",
          "[view][replay]") {
  replay p(job_doc(), 1, true);
  team_view v = p.make_view();
  p.advance(v, 0);
  p.advance(v, 50);
  CHECK(p.world_time() == 10);
  CHECK(v.time() == 10);
  CHECK(v.events_recorded() == 11);
  CHECK_FALSE(p.playing());
  CHECK(snap(v)["replay"]["playing"] == false);
  p.advance(v, 60);
  CHECK(p.world_time() == 10);  // stays there
  const auto epoch = v.epoch();
  CHECK(p.control(json{{"type", "play"}}, v, 60) == "");
  CHECK(v.epoch() != epoch);  // from the start: a new snapshot
  CHECK(p.world_time() == 0);
  CHECK(p.playing());
  CHECK(v.events_recorded() == 2);
  CHECK(status(v, 0, 0) == "active");
  p.advance(v, 61);
  CHECK(p.world_time() == Approx(1));
}

TEST_CASE("replay/pause and play: paused, world time stands; played again, it goes on from there",
          "[view][replay]") {
  replay p(job_doc(), 1, true);
  team_view v = p.make_view();
  p.advance(v, 0);
  p.advance(v, 1);
  CHECK(p.control(json{{"type", "pause"}}, v, 1.5) == "");
  CHECK_FALSE(p.playing());
  CHECK(p.world_time() == Approx(1.5));
  CHECK(snap(v)["replay"]["playing"] == false);
  p.advance(v, 30);
  CHECK(p.world_time() == Approx(1.5));
  CHECK(v.events_recorded() == 2);
  CHECK(p.control(json{{"type", "pause"}}, v, 31) == "");  // pause twice: still there
  CHECK(p.world_time() == Approx(1.5));
  CHECK(p.control(json{{"type", "play"}}, v, 40) == "");
  CHECK(p.playing());
  p.advance(v, 41);
  CHECK(p.world_time() == Approx(2.5));                     // the paused wall time does not count
  CHECK(p.control(json{{"type", "play"}}, v, 41.5) == "");  // play while playing: no jump
  p.advance(v, 42);
  CHECK(p.world_time() == Approx(3.5));
}

TEST_CASE("replay/paused at the start: world time 0 until play", "[view][replay]") {
  replay p(job_doc(), 5, false);
  team_view v = p.make_view();
  p.advance(v, 0);
  p.advance(v, 100);
  CHECK(p.world_time() == 0);
  CHECK(snap(v)["replay"] == json{{"playing", false}, {"speed", 5}, {"t_end", 10}});
  CHECK(p.control(json{{"type", "play"}}, v, 200) == "");
  p.advance(v, 201);
  CHECK(p.world_time() == Approx(5));
  CHECK(status(v, 1, 0) == "done");
}

TEST_CASE("replay/seek: a new epoch with every event up to t applied and none after; clamped to [0, end]",
          "[view][replay]") {
  replay p(job_doc(), 1, false);
  team_view v = p.make_view();
  p.advance(v, 0);
  auto epoch = v.epoch();
  CHECK(p.control(json{{"type", "seek"}, {"t", 5}}, v, 1) == "");
  CHECK(v.epoch() != epoch);
  CHECK(p.world_time() == 5);
  CHECK(v.time() == 5);
  CHECK(v.events_recorded() == 10);
  CHECK(status(v, 0, 0) == "done");
  CHECK_FALSE(v.at(0, 2).holds);

  // Back: the state at 3, as if played from the start.
  epoch = v.epoch();
  CHECK(p.control(json{{"type", "seek"}, {"t", 3}}, v, 2) == "");
  CHECK(v.epoch() != epoch);
  CHECK(p.world_time() == 3);
  CHECK(v.events_recorded() == 6);
  CHECK(status(v, 0, 0) == "active");
  CHECK(status(v, 0, 1) == "done");
  CHECK(v.at(0, 2).holds);
  CHECK(v.at(1, 2).holds);
  json s = snap(v);
  CHECK(s["t"] == 3);
  CHECK(s["events_from"] == 0);
  CHECK(s["events"].size() == 6);
  CHECK(s["replay"]["playing"] == false);  // a seek does not start it

  CHECK(p.control(json{{"type", "seek"}, {"t", -4}}, v, 3) == "");
  CHECK(p.world_time() == 0);
  CHECK(v.events_recorded() == 2);
  CHECK(p.control(json{{"type", "seek"}, {"t", 1e300}}, v, 4) == "");
  CHECK(p.world_time() == 10);
  CHECK(v.events_recorded() == 11);
  CHECK(p.control(json{{"type", "seek"}, {"t", 7}}, v, 5) == "");  // an integer and a double alike
  CHECK(p.world_time() == 7);
}

TEST_CASE("replay/seek while playing: it plays on from there", "[view][replay]") {
  replay p(job_doc(), 1, true);
  team_view v = p.make_view();
  p.advance(v, 0);
  p.advance(v, 1);
  CHECK(p.control(json{{"type", "seek"}, {"t", 6}}, v, 1) == "");
  CHECK(p.playing());
  p.advance(v, 2);
  CHECK(p.world_time() == Approx(7));
}

TEST_CASE("replay/speed control: the new speed from now on, no jump; 0.1 to 1000", "[view][replay]") {
  replay p(job_doc(), 1, true);
  team_view v = p.make_view();
  p.advance(v, 0);
  p.advance(v, 1);
  CHECK(p.control(json{{"type", "speed"}, {"x", 4}}, v, 1) == "");
  CHECK(p.world_time() == Approx(1));
  CHECK(snap(v)["replay"]["speed"] == 4);
  p.advance(v, 1.5);
  CHECK(p.world_time() == Approx(3));
  CHECK(p.control(json{{"type", "speed"}, {"x", 0.1}}, v, 1.5) == "");
  CHECK(p.control(json{{"type", "speed"}, {"x", 1000}}, v, 1.5) == "");
  CHECK(p.control(json{{"type", "speed"}, {"x", 1}}, v, 1.5) == "");
  p.advance(v, 2.5);
  CHECK(p.world_time() == Approx(4));
}

TEST_CASE("replay/bad messages: refused with why, the replay and its view as they were", "[view][replay]") {
  replay p(job_doc(), 2, false);
  team_view v = p.make_view();
  p.advance(v, 0);
  REQUIRE(p.control(json{{"type", "seek"}, {"t", 3}}, v, 0) == "");
  const seen before = look(p, v);
  struct bad {
    json message;
    std::vector<std::string> says;
  };
  const std::vector<bad> cases{
      {json{{"type", "rewind"}}, {"rewind", "pause", "play", "seek", "speed"}},
      {json{{"type", ""}}, {"pause", "play", "seek", "speed"}},
      {json::object(), {"pause", "play", "seek", "speed"}},
      {json{{"type", std::string(5000, 'x')}}, {"pause, play, seek, speed"}},
      {json{{"type", "seek"}}, {"seek", "\"t\""}},
      {json{{"type", "seek"}, {"t", "3"}}, {"seek", "number"}},
      {json{{"type", "seek"}, {"t", nullptr}}, {"seek", "number"}},
      {json{{"type", "seek"}, {"t", json::array({1})}}, {"seek", "number"}},
      {json{{"type", "speed"}}, {"speed", "\"x\""}},
      {json{{"type", "speed"}, {"x", "fast"}}, {"speed", "number"}},
      {json{{"type", "speed"}, {"x", 0}}, {"0.1", "1000"}},
      {json{{"type", "speed"}, {"x", 0.01}}, {"0.1", "1000"}},
      {json{{"type", "speed"}, {"x", -3}}, {"0.1", "1000"}},
      {json{{"type", "speed"}, {"x", 1e6}}, {"0.1", "1000"}},
      {json{{"type", "speed"}, {"x", true}}, {"speed", "number"}},
  };
  for (const auto& c : cases) {
    INFO(c.message.dump().substr(0, 200));
    std::string error;
    REQUIRE_NOTHROW(error = p.control(c.message, v, 0));
    CHECK_FALSE(error.empty());
    CHECK(error.size() < 300);  // an echo of the input is cut short
    for (const auto& s : c.says) CHECK_THAT(error, Catch::Contains(s));
    CHECK(look(p, v) == before);
  }
}

TEST_CASE(
    "replay/bad messages: a type that is not a string, or a message that is not an object, is refused "
    "with why, not thrown",
    "[view][replay]") {
  // The header's contract: control() returns "" when taken, else why not.
  replay p(job_doc(), 2, false);
  team_view v = p.make_view();
  p.advance(v, 0);
  const seen before = look(p, v);
  for (const json& m : {json{{"type", 5}}, json{{"type", nullptr}}, json{{"type", json::object()}},
                        json::array({"pause"}), json("pause"), json(3)}) {
    INFO(m.dump());
    std::string error;
    REQUIRE_NOTHROW(error = p.control(m, v, 0));
    CHECK_FALSE(error.empty());
    CHECK(look(p, v) == before);
  }
}

TEST_CASE("replay/a trace of only its header: nothing to play, nothing breaks", "[view][replay]") {
  std::string text = job_trace();
  text = text.substr(0, text.find('\n') + 1);
  std::istringstream in(text);
  replay p(teamtree::view::read_trace(in, "empty.jsonl"), 1, true);
  team_view v = p.make_view();
  p.advance(v, 0);
  p.advance(v, 5);
  CHECK(p.world_time() == 0);
  CHECK(p.end_time() == 0);
  CHECK_FALSE(p.playing());
  CHECK(p.control(json{{"type", "play"}}, v, 6) == "");
  CHECK(p.control(json{{"type", "seek"}, {"t", 3}}, v, 6) == "");
  CHECK(p.world_time() == 0);
  p.advance(v, 7);
  CHECK(v.events_recorded() == 0);
}

TEST_CASE("replay/report: given, it is the view's once the replay reaches the end; a seek back takes it away",
          "[view][replay]") {
  replay p(job_doc(), 10, true);
  const json report{{"outcome", "done"}, {"makespan", 5}};
  p.set_report(report);
  team_view v = p.make_view();
  p.advance(v, 0);
  p.advance(v, 0.5);  // world time 5: done, but the trace goes on to 10
  CHECK_FALSE(v.ended());
  CHECK(snap(v)["report"].is_null());
  p.advance(v, 2);
  CHECK(p.world_time() == 10);
  CHECK(v.ended());
  CHECK(snap(v)["report"] == report);
  CHECK(snap(v)["ended"] == true);
  REQUIRE(p.control(json{{"type", "seek"}, {"t", 4}}, v, 2) == "");
  CHECK_FALSE(v.ended());
  CHECK(snap(v)["report"].is_null());
  REQUIRE(p.control(json{{"type", "seek"}, {"t", 10}}, v, 3) == "");
  p.advance(v, 3);
  CHECK(snap(v)["report"] == report);
  // Without one, a replay never ends with a report.
  replay q(job_doc(), 10, true);
  team_view w = q.make_view();
  q.advance(w, 0);
  q.advance(w, 5);
  CHECK_FALSE(w.ended());
  CHECK(snap(w)["report"].is_null());
}
