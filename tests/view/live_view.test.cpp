// view::team_view from the outside (docs/live-view.md): what a browser is shown — every robot's
// copy of every node, the robots, the events — as trace events (docs/semantics.md, "The
// trace") and level samples come in; snapshots, and frames of only what changed since a
// browser's cursor; reset (a replay's seek) as a new epoch; the caps on events.

#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <set>

#include "teamtree/view/team_view.hpp"

using teamtree::view::cell_status;
using teamtree::view::team_view;
using teamtree::view::trace_line;
using teamtree::view::trace_node;
using teamtree::view::view_mode;
using json = nlohmann::json;

namespace {

// The task "job": a THEN of grab, a WHILE (pour WHILE hold) and a joint carry.
//   0 job THEN · 1 grab · 2 keep WHILE · 3 pour · 4 hold (maintenance) · 5 carry (joint)
enum : int { job = 0, grab = 1, keep = 2, pour = 3, hold = 4, carry = 5 };
enum : int { r1 = 0, r2 = 1, r3 = 2 };

std::vector<trace_node> job_nodes() {
  return {{"0", "job", "then", "shared", -1, 0},
          {"0.0", "grab", "behavior", "exclusive", 0, 2},
          {"0.1", "keep", "while", "shared", 0, 0},
          {"0.1.0", "pour", "behavior", "exclusive", 2, 3},
          {"0.1.1", "hold", "behavior", "exclusive", 2, 1},
          {"0.2", "carry", "behavior", "joint", 0, 6}};
}

team_view job_view(view_mode mode = view_mode::live) {
  return team_view("job", job_nodes(), {"r1", "r2", "r3"}, mode);
}

json snap(const team_view& v) {
  team_view::cursor c;
  return v.snapshot(c);
}

// A cell of a snapshot: [status, level, holds, achieved].
json cell_of(const team_view& v, int robot, int node) {
  return snap(v)["cells"][static_cast<size_t>(robot)][static_cast<size_t>(node)];
}

json cell_json(const std::string& status, json level, int holds, int achieved) {
  return json::array({status, level, holds, achieved});
}

// The frame's cells as a set (order is not part of the protocol; 2 and 2.0 are one number).
std::set<json> cells_of(const json& frame) {
  std::set<json> out;
  for (const auto& c : frame["cells"]) out.insert(c);
  return out;
}

json frame_cell(int robot, int node, const std::string& status, json level, int holds, int achieved) {
  return json::array({robot, node, status, level, holds, achieved});
}

void some_events(team_view& v, std::size_t n, double t0 = 0) {
  for (std::size_t i = 0; i < n; ++i)
    v.apply(t0 + static_cast<double>(i) * 1e-3, r1, grab, "progress", std::to_string(i));
}

}  // namespace

TEST_CASE("live_view/snapshot: a new view is the tree, every robot present and idle, every cell inactive",
          "[view][live]") {
  team_view v = job_view();
  team_view::cursor c;
  json s = v.snapshot(c);
  INFO(s.dump(1));
  CHECK(s["type"] == "snapshot");
  CHECK(s["view"] == 1);
  CHECK(s["mode"] == "live");
  CHECK(s["task"] == "job");
  CHECK(s["t"] == 0);
  CHECK(s["ended"] == false);
  REQUIRE(s["nodes"].size() == 6);
  CHECK(s["nodes"][0] == json{{"id", "0"},
                              {"label", "job"},
                              {"kind", "then"},
                              {"collab", "shared"},
                              {"parent", -1},
                              {"children", {1, 2, 5}},
                              {"duration", 0}});
  CHECK(s["nodes"][2]["children"] == json::array({3, 4}));
  CHECK(s["nodes"][3]["children"] == json::array());
  CHECK(s["nodes"][5]["collab"] == "joint");
  CHECK(s["nodes"][5]["duration"] == 6);
  CHECK(s["nodes"][4]["parent"] == 2);
  REQUIRE(s["robots"].size() == 3);
  CHECK(s["robots"][1] == json{{"id", "r2"}, {"present", true}, {"busy", false}});
  REQUIRE(s["cells"].size() == 3);
  for (const auto& row : s["cells"]) {
    REQUIRE(row.size() == 6);
    for (const auto& cell : row) CHECK(cell == cell_json("inactive", nullptr, 0, 0));
  }
  CHECK(s["events"] == json::array());
  CHECK(s["events_from"] == 0);
  CHECK(s["report"].is_null());
  CHECK(s["replay"].is_null());
  CHECK(c.events == 0);
  CHECK(c.epoch == v.epoch());
  CHECK(snap(job_view(view_mode::replay))["mode"] == "replay");
}

TEST_CASE("live_view/goals: a goal takes each status its events give it, on that robot only",
          "[view][live]") {
  team_view v = job_view();
  for (const char* st : {"active", "done", "inactive", "failed", "active"}) {
    v.apply(1, r2, job, st, "");
    INFO(st);
    CHECK(cell_of(v, r2, job) == cell_json(st, nullptr, 0, 0));
    CHECK(cell_of(v, r1, job) == cell_json("inactive", nullptr, 0, 0));
    CHECK(v.at(r2, job).status == (std::string(st) == "active"   ? cell_status::active
                                   : std::string(st) == "done"   ? cell_status::done
                                   : std::string(st) == "failed" ? cell_status::failed
                                                                 : cell_status::inactive));
  }
  // A goal is never held, whatever comes.
  v.apply(2, r2, keep, "start", "");
  CHECK(cell_of(v, r2, keep)[2] == 0);
  CHECK(snap(v)["robots"][1]["busy"] == false);
}

TEST_CASE("live_view/leaves: start, end, fail, failed, abort, suspend, resume, done by a teammate, released",
          "[view][live]") {
  team_view v = job_view();
  v.apply(0, r1, grab, "start", "");
  CHECK(cell_of(v, r1, grab) == cell_json("active", nullptr, 1, 0));
  CHECK(snap(v)["robots"][0]["busy"] == true);
  v.apply(0.5, r1, grab, "progress", "0.25");  // news, no change of state
  v.apply(0.6, r1, grab, "wait", "");
  CHECK(cell_of(v, r1, grab) == cell_json("active", nullptr, 1, 0));
  v.apply(1, r1, grab, "suspend", "");
  CHECK(cell_of(v, r1, grab)[0] == "inactive");  // paused: not active
  v.apply(1.5, r1, grab, "resume", "");
  CHECK(cell_of(v, r1, grab) == cell_json("active", nullptr, 1, 0));
  v.apply(2, r1, grab, "end", "");
  CHECK(cell_of(v, r1, grab) == cell_json("done", nullptr, 0, 0));
  CHECK(snap(v)["robots"][0]["busy"] == false);
  // The teammate adopts the completion.
  v.apply(2, r2, grab, "done", "by a teammate");
  CHECK(cell_of(v, r2, grab) == cell_json("done", nullptr, 0, 0));

  // An attempt that fails leaves it to be tried again; failing for good is failed.
  v.apply(3, r2, pour, "start", "");
  v.apply(4, r2, pour, "fail", "spilled");
  CHECK(cell_of(v, r2, pour) == cell_json("inactive", nullptr, 0, 0));
  v.apply(4, r2, pour, "start", "");
  v.apply(5, r2, pour, "failed", "spilled twice");
  CHECK(cell_of(v, r2, pour) == cell_json("failed", nullptr, 0, 0));
  CHECK(snap(v)["robots"][1]["busy"] == false);

  // A conflict lost: abort; a maintenance behavior let go: released.
  v.apply(6, r3, carry, "start", "");
  v.apply(6, r3, carry, "abort", "conflict");
  CHECK(cell_of(v, r3, carry) == cell_json("inactive", nullptr, 0, 0));
  v.apply(7, r3, hold, "start", "");
  v.apply(8, r3, hold, "released", "");
  CHECK(cell_of(v, r3, hold) == cell_json("inactive", nullptr, 0, 0));
  CHECK(snap(v)["robots"][2]["busy"] == false);
  CHECK(v.robot(r3).holding == 0);
  // An end nobody started does not make the holding count go below nothing.
  v.apply(9, r3, grab, "end", "");
  CHECK(v.robot(r3).holding == 0);
  v.apply(9, r3, pour, "start", "");
  CHECK(v.robot(r3).holding == 1);
  CHECK(snap(v)["robots"][2]["busy"] == true);
}

TEST_CASE("live_view/joint: two robots hold one leaf; each lets go on its own event", "[view][live]") {
  team_view v = job_view();
  v.apply(0, r1, carry, "start", "");
  v.apply(0, r1, carry, "wait", "1 of 2 agents engaged");
  v.apply(0, r2, carry, "start", "");
  v.apply(0, r1, carry, "join", "2 of 2 agents engaged");
  json s = snap(v);
  int holders = 0;
  for (int r = 0; r < 3; ++r) holders += s["cells"][static_cast<size_t>(r)][carry][2].get<int>();
  CHECK(holders == 2);
  CHECK(s["robots"][0]["busy"] == true);
  CHECK(s["robots"][1]["busy"] == true);
  CHECK(s["robots"][2]["busy"] == false);
  v.apply(6, r1, carry, "end", "");
  CHECK(cell_of(v, r1, carry) == cell_json("done", nullptr, 0, 0));
  CHECK(cell_of(v, r2, carry) == cell_json("active", nullptr, 1, 0));  // until r2 hears of it
  v.apply(6, r2, carry, "done", "by a teammate");
  CHECK(cell_of(v, r2, carry) == cell_json("done", nullptr, 0, 0));
  CHECK(snap(v)["robots"][1]["busy"] == false);
}

TEST_CASE("live_view/while: a maintenance behavior's condition achieved, lost, achieved, then done",
          "[view][live]") {
  team_view v = job_view();
  v.apply(1, r1, hold, "start", "");
  CHECK(cell_of(v, r1, hold) == cell_json("active", nullptr, 1, 0));
  v.apply(2, r1, hold, "achieved", "");
  CHECK(cell_of(v, r1, hold) == cell_json("active", nullptr, 1, 1));
  CHECK(cell_of(v, r2, hold)[3] == 0);  // r1's copy only
  v.apply(3, r1, hold, "lost", "");
  CHECK(cell_of(v, r1, hold) == cell_json("active", nullptr, 1, 0));
  v.apply(4, r1, hold, "achieved", "");
  CHECK(cell_of(v, r1, hold)[3] == 1);
  v.apply(5, r1, hold, "end", "");
  CHECK(cell_of(v, r1, hold) == cell_json("done", nullptr, 0, 0));
}

TEST_CASE(
    "live_view/robots: lost and joined (the teammate in detail) move present; left (finished) is no "
    "loss; unknown ids are ignored",
    "[view][live]") {
  team_view v = job_view();
  v.apply(1, r1, -1, "lost", "r2");
  json s = snap(v);
  CHECK(s["robots"][1]["present"] == false);
  CHECK(s["robots"][0]["present"] == true);
  CHECK(s["robots"][2]["present"] == true);
  v.apply(2, r1, -1, "joined", "r2");
  CHECK(snap(v)["robots"][1]["present"] == true);
  v.apply(3, r3, -1, "lost", "r1");
  v.apply(3, r3, -1, "left", "r2");  // r2 finished and went
  CHECK(snap(v)["robots"][0]["present"] == false);
  CHECK(snap(v)["robots"][1]["present"] == true);
  v.apply(4, r3, -1, "lost", "nobody");  // not a robot of the view: only an event
  v.apply(4, r3, -1, "frozen", "for 1 s");
  v.apply(4, r3, -1, "resynced", "");
  s = snap(v);
  CHECK(s["robots"][0]["present"] == false);
  CHECK(s["robots"][1]["present"] == true);
  CHECK(s["robots"][2]["present"] == true);
  CHECK(s["events"].size() == 7);
  CHECK(v.events_recorded() == 7);

  // By ids, as a trace or a robot process gives them.
  CHECK(v.apply(trace_line{5, "r2", "", "", "lost", "r3", -1}));
  CHECK(snap(v)["robots"][2]["present"] == false);
  CHECK(v.apply(trace_line{6, "r2", "0.0", "grab", "start", "", 1}));
  CHECK(cell_of(v, r2, grab)[2] == 1);
  CHECK(v.apply(trace_line{6, "world", "", "", "world", "cup=true", -1}));
  CHECK_FALSE(v.apply(trace_line{7, "r9", "0.0", "grab", "end", "", 1}));
  CHECK_FALSE(v.apply(trace_line{7, "r2", "0.7", "nope", "end", "", -1}));
  CHECK(cell_of(v, r2, grab)[2] == 1);  // neither unknown event touched it
  CHECK(v.events_recorded() == 10);     // nor was recorded
  CHECK(v.time() == 6);
}

TEST_CASE("live_view/events: as the protocol spells them, in order, world and robot-level ones too",
          "[view][live]") {
  team_view v = job_view();
  v.apply(4, r1, grab, "start", "");
  v.apply(4.5, -1, -1, "world", "cup_on_table=true");
  v.apply(5, r2, -1, "joined", "r1");
  json ev = snap(v)["events"];
  REQUIRE(ev.size() == 3);
  CHECK(ev[0]["t"] == 4);
  CHECK(ev[0]["robot"] == "r1");
  CHECK(ev[0]["node"] == "0.0");
  CHECK(ev[0]["name"] == "grab");
  CHECK(ev[0]["event"] == "start");
  CHECK(ev[0].value("detail", "") == "");
  CHECK(ev[1]["robot"] == "world");
  CHECK(ev[1]["event"] == "world");
  CHECK(ev[1]["detail"] == "cup_on_table=true");
  CHECK(ev[1].value("node", "") == "");
  CHECK(ev[2]["robot"] == "r2");
  CHECK(ev[2]["detail"] == "r1");
}

TEST_CASE("live_view/time: moves with later events and set_time; an earlier event does not take it back",
          "[view][live]") {
  team_view v = job_view();
  v.apply(3, r1, grab, "start", "");
  CHECK(v.time() == 3);
  v.apply(2, r2, grab, "start", "");  // another process's event, a little late
  CHECK(v.time() == 3);
  v.set_time(3.5);
  CHECK(snap(v)["t"] == 3.5);
}

TEST_CASE("live_view/levels: a number >= 0 to 3 digits, null when unknown; a change below 0.001 is no news",
          "[view][live]") {
  team_view v = job_view();
  v.set_level(r1, grab, 0.5);
  CHECK(cell_of(v, r1, grab)[1] == 0.5);
  v.set_level(r1, grab, 1.23456);
  CHECK(cell_of(v, r1, grab)[1] == 1.235);
  v.set_level(r2, job, -1);
  CHECK(cell_of(v, r2, job)[1].is_null());
  v.set_level(r2, job, std::numeric_limits<double>::quiet_NaN());
  CHECK(cell_of(v, r2, job)[1].is_null());
  v.set_level(r2, job, std::numeric_limits<double>::infinity());
  CHECK(cell_of(v, r2, job)[1].is_null());
  v.set_level(7, job, 1);  // out of range: ignored, no throw
  v.set_level(r1, 99, 1);
  v.set_level(-1, -1, 1);

  team_view::cursor c;
  v.snapshot(c);
  v.set_level(r1, grab, 1.2346);  // below the shown precision
  CHECK_FALSE(v.frame(c));
  v.set_level(r1, grab, 2);
  auto f = v.frame(c);
  REQUIRE(f);
  CHECK(cells_of(*f) == std::set<json>{frame_cell(r1, grab, "inactive", 2, 0, 0)});
}

TEST_CASE("live_view/frames: only what changed since the cursor, which moves on; nothing changed, no frame",
          "[view][live]") {
  team_view v = job_view();
  v.apply(0, r1, job, "active", "");
  team_view::cursor c;
  json s = v.snapshot(c);
  CHECK(c.events == 1);
  CHECK_FALSE(v.frame(c));  // nothing since

  v.apply(1, r1, grab, "start", "");
  v.apply(1, r2, carry, "start", "");
  auto f = v.frame(c);
  REQUIRE(f);
  INFO(f->dump());
  CHECK((*f)["type"] == "frame");
  CHECK((*f)["t"] == 1);
  CHECK((*f)["ended"] == false);
  CHECK(cells_of(*f) == std::set<json>{frame_cell(r1, grab, "active", nullptr, 1, 0),
                                       frame_cell(r2, carry, "active", nullptr, 1, 0)});
  std::set<json> robots((*f)["robots"].begin(), (*f)["robots"].end());
  CHECK(robots == std::set<json>{json::array({0, true, true}), json::array({1, true, true})});
  CHECK((*f)["events_from"] == 1);
  REQUIRE((*f)["events"].size() == 2);
  CHECK((*f)["events"][1]["node"] == "0.2");
  CHECK(c.events == 3);
  CHECK_FALSE(v.frame(c));

  // An event that changes no cell still comes, alone.
  v.apply(1.5, r1, grab, "progress", "0.5");
  f = v.frame(c);
  REQUIRE(f);
  CHECK((*f)["cells"] == json::array());
  CHECK((*f)["robots"] == json::array());
  CHECK((*f)["events_from"] == 3);
  CHECK((*f)["events"].size() == 1);
  CHECK((*f)["t"] == 1.5);

  // Time alone.
  v.set_time(2);
  f = v.frame(c);
  REQUIRE(f);
  CHECK((*f)["t"] == 2);
  CHECK((*f)["cells"] == json::array());
  CHECK((*f)["events"] == json::array());
  CHECK_FALSE(v.frame(c));

  // A robot lost: its row, not its cells.
  v.apply(3, r3, -1, "lost", "r1");
  f = v.frame(c);
  REQUIRE(f);
  CHECK((*f)["robots"] == json::array({json::array({0, false, true})}));
  CHECK((*f)["cells"] == json::array());

  // A cell that changes and changes back within one frame is still sent, as it is now.
  v.apply(4, r2, job, "active", "");
  v.apply(4, r2, job, "inactive", "");
  f = v.frame(c);
  REQUIRE(f);
  for (const auto& cell : (*f)["cells"]) CHECK(cell == json::array({r2, job, "inactive", nullptr, 0, 0}));
}

TEST_CASE(
    "live_view/frames: a cursor that looks seldom gets all the changes in one frame, and ends where "
    "one that looked at every step ends",
    "[view][live]") {
  team_view v = job_view();
  team_view::cursor often, seldom;
  json a = v.snapshot(often), b = v.snapshot(seldom);
  auto apply_frame = [](json& s, const json& f) {
    for (const auto& c : f["cells"])
      s["cells"][c[0].get<size_t>()][c[1].get<size_t>()] = json::array({c[2], c[3], c[4], c[5]});
    for (const auto& r : f["robots"]) {
      s["robots"][r[0].get<size_t>()]["present"] = r[1];
      s["robots"][r[0].get<size_t>()]["busy"] = r[2];
    }
    for (const auto& e : f["events"]) s["events"].push_back(e);
    s["t"] = f["t"];
    s["ended"] = f["ended"];
    if (f.contains("report")) s["report"] = f["report"];
  };
  int frames_often = 0;
  auto step = [&](auto&& change) {
    change();
    if (auto f = v.frame(often)) {
      apply_frame(a, *f);
      ++frames_often;
    }
  };
  step([&] { v.apply(0, r1, grab, "start", ""); });
  step([&] { v.set_level(r1, grab, 1.5); });
  step([&] { v.apply(1, r2, carry, "start", ""); });
  step([&] { v.apply(1, r3, carry, "start", ""); });
  step([&] { v.apply(2, r1, grab, "end", ""); });
  step([&] { v.apply(2, r2, grab, "done", "by a teammate"); });
  step([&] { v.apply(3, r1, -1, "lost", "r3"); });
  step([&] { v.apply(4, r1, -1, "joined", "r3"); });
  step([&] { v.apply(5, r3, hold, "achieved", ""); });
  step([&] { v.set_report(json{{"outcome", "done"}}); });
  CHECK(frames_often == 10);
  auto f = v.frame(seldom);
  REQUIRE(f);
  apply_frame(b, *f);
  CHECK_FALSE(v.frame(seldom));
  CHECK(b["events"].size() == 8);
  CHECK(a == b);
  team_view::cursor fresh;
  json now = v.snapshot(fresh);
  CHECK(now["cells"] == a["cells"]);
  CHECK(now["robots"] == a["robots"]);
  CHECK(now["events"] == a["events"]);
  CHECK(now["report"] == a["report"]);
  CHECK(now["ended"] == true);
}

TEST_CASE("live_view/report: set once the run ended; the snapshot and the next frame carry it",
          "[view][live]") {
  team_view v = job_view();
  team_view::cursor c;
  v.snapshot(c);
  CHECK_FALSE(v.ended());
  v.set_report(json{{"outcome", "done"}, {"makespan", 9}});
  CHECK(v.ended());
  auto f = v.frame(c);
  REQUIRE(f);
  CHECK((*f)["ended"] == true);
  CHECK((*f)["report"] == json{{"outcome", "done"}, {"makespan", 9}});
  json s = snap(v);
  CHECK(s["ended"] == true);
  CHECK(s["report"]["makespan"] == 9);
  v.set_replay(json{{"playing", false}, {"speed", 2}, {"t_end", 9}});
  f = v.frame(c);
  REQUIRE(f);
  CHECK((*f)["replay"]["speed"] == 2);
}

TEST_CASE("live_view/reset: a new epoch; every cell inactive, robots present and idle, no event, no report",
          "[view][live]") {
  team_view v = job_view(view_mode::replay);
  v.apply(1, r1, grab, "start", "");
  v.set_level(r1, grab, 2);
  v.apply(2, r1, -1, "lost", "r2");
  v.apply(3, r1, hold, "achieved", "");
  v.set_report(json{{"outcome", "done"}});
  team_view::cursor old;
  v.snapshot(old);
  const auto before = v.epoch();
  v.reset();
  CHECK(v.epoch() != before);
  CHECK(old.epoch != v.epoch());  // the browser needs a new snapshot
  CHECK(v.time() == 0);
  CHECK_FALSE(v.ended());
  CHECK(v.events_recorded() == 0);
  team_view::cursor c;
  json s = v.snapshot(c);
  CHECK(c.epoch == v.epoch());
  CHECK(s["t"] == 0);
  CHECK(s["ended"] == false);
  CHECK(s["report"].is_null());
  CHECK(s["events"] == json::array());
  CHECK(s["events_from"] == 0);
  for (const auto& r : s["robots"]) {
    CHECK(r["present"] == true);
    CHECK(r["busy"] == false);
  }
  for (const auto& row : s["cells"])
    for (const auto& cell : row) CHECK(cell == cell_json("inactive", nullptr, 0, 0));
  CHECK(v.robot(r1).holding == 0);
  // After it, events count from 0 again, and frames go on from the new snapshot.
  v.apply(1, r2, grab, "start", "");
  auto f = v.frame(c);
  REQUIRE(f);
  CHECK((*f)["events_from"] == 0);
  CHECK(cells_of(*f) == std::set<json>{frame_cell(r2, grab, "active", nullptr, 1, 0)});
}

TEST_CASE("live_view/caps: a frame carries at most max_frame_events; the rest come in the next ones",
          "[view][live][limits]") {
  STATIC_REQUIRE(team_view::max_frame_events == 500);
  team_view v = job_view();
  team_view::cursor c;
  v.snapshot(c);
  some_events(v, 1200);
  std::vector<std::size_t> sizes, froms;
  std::vector<std::string> details;
  while (auto f = v.frame(c)) {
    sizes.push_back((*f)["events"].size());
    froms.push_back((*f)["events_from"].get<std::size_t>());
    for (const auto& e : (*f)["events"]) details.push_back(e["detail"].get<std::string>());
    REQUIRE(sizes.size() < 10);
  }
  CHECK(sizes == std::vector<std::size_t>{500, 500, 200});
  CHECK(froms == std::vector<std::size_t>{0, 500, 1000});
  REQUIRE(details.size() == 1200);
  for (std::size_t i = 0; i < details.size(); ++i) REQUIRE(details[i] == std::to_string(i));
  CHECK(c.events == 1200);
}

TEST_CASE("live_view/caps: a snapshot carries the last max_snapshot_events, events_from the first of them",
          "[view][live][limits]") {
  STATIC_REQUIRE(team_view::max_snapshot_events == 2000);
  team_view v = job_view();
  some_events(v, 2500);
  team_view::cursor c;
  json s = v.snapshot(c);
  REQUIRE(s["events"].size() == 2000);
  CHECK(s["events_from"] == 500);
  CHECK(s["events"][0]["detail"] == "500");
  CHECK(s["events"][1999]["detail"] == "2499");
  CHECK(c.events == 2500);  // the browser is not sent the ones left out later either
  CHECK_FALSE(v.frame(c));
}

TEST_CASE(
    "live_view/caps: beyond max_events_kept the oldest go; a cursor behind them skips to the first kept",
    "[view][live][limits]") {
  STATIC_REQUIRE(team_view::max_events_kept == 100'000);
  team_view v = job_view();
  team_view::cursor behind;
  v.snapshot(behind);
  some_events(v, team_view::max_events_kept + 25);
  CHECK(v.events_recorded() == team_view::max_events_kept + 25);
  auto f = v.frame(behind);
  REQUIRE(f);
  CHECK((*f)["events_from"] == 25);  // a gap: 0..24 are gone
  REQUIRE((*f)["events"].size() == team_view::max_frame_events);
  CHECK((*f)["events"][0]["detail"] == "25");
  team_view::cursor c;
  json s = v.snapshot(c);
  CHECK(s["events_from"] == team_view::max_events_kept + 25 - team_view::max_snapshot_events);
  CHECK(s["events"].back()["detail"] == std::to_string(team_view::max_events_kept + 24));
}
