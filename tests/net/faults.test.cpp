// Faults of a team across processes (docs/semantics.md §4, §8): a robot process killed (SIGKILL) or
// hung (SIGSTOP past the loss timeout) while it holds a claim. Its teammates lose it, drop its
// claim and take the work; what it finished stays done; a process that comes back (SIGCONT, or
// a restart with the same id) links again and nothing is completed twice. Robots stopped by
// SIGTERM/SIGINT exit 130 and the one left finishes the task.
//
// The task keeps two robots busy with long1 and long2 while the third does prep and then x: so
// the robot that starts x is the only one free to, it holds x without a conflict, and the fault
// hits it while it runs x.

#include <atomic>
#include <catch2/catch.hpp>
#include <thread>

#include "net_support.hpp"

using namespace teamtree::testing;
using namespace std::chrono_literals;

namespace {

const std::vector<std::string> trio{"r1", "r2", "r3"};

// Node ids: long1 0.0, long2 0.1, prep 0.2.0, x 0.2.1, finish 0.2.2.
const std::vector<std::string> claim_nodes{"0.0", "0.1", "0.2.0", "0.2.1", "0.2.2"};

std::string claim_task(double longs, double prep, double x, double finish) {
  std::ostringstream y;
  y << "task: claim_under_fault\n"
    << "tree: \"long1 AND long2 AND (prep THEN x THEN finish)\"\n"
    << "behaviors:\n"
    << "  long1: {duration: " << longs << "}\n"
    << "  long2: {duration: " << longs << "}\n"
    << "  prep: {duration: " << prep << "}\n"
    << "  x: {duration: " << x << "}\n"
    << "  finish: {duration: " << finish << "}\n";
  return y.str();
}

// The first robot (by tag) that printed "start x", within `timeout`.
std::string wait_for_start_of_x(net_team& t, seconds_d timeout) {
  std::string who;
  wait_until(
      [&] {
        auto s = events_of(t.events(trio), "start", "x");
        if (!s.empty()) who = s.front().robot;
        return !who.empty();
      },
      timeout);
  return who;
}

std::vector<std::string> others(const std::string& victim) {
  std::vector<std::string> o;
  for (const auto& r : trio)
    if (r != victim) o.push_back(r);
  return o;
}

size_t index_of(const std::string& id) {
  return static_cast<size_t>(id[1] - '1');
}

// Events of `tag`'s output of kind `event` about robot `other`, after world time `after`.
bool printed_about(const net_team& t, const std::string& tag, const std::string& event,
                   const std::string& other, double after = -1) {
  for (const auto& e : events_of(t.events({tag}), event, other))
    if (e.t > after) return true;
  return false;
}

void check_each_once(const std::map<std::string, int>& counts) {
  INFO("completions: " << describe(counts));
  for (const auto& n : claim_nodes) {
    INFO("node " << n);
    CHECK(counts.count(n) == 1);
    if (counts.count(n)) CHECK(counts.at(n) == 1);
  }
  CHECK(counts.size() == claim_nodes.size());
}

}  // namespace

SCENARIO("a robot process killed while it holds a claim: the others take its work, nothing is redone",
         "[net][processes][faults][sigkill]") {
  GIVEN("three robot processes on long1 AND long2 AND (prep THEN x THEN finish), speed 2") {
    net_team t;
    t.write("claim.yaml", claim_task(6, 1, 4, 1));
    auto team = t.write_team("team.yaml", "claim_kill", "claim.yaml", trio, 2);
    t.world(team);
    std::vector<process*> rs;
    for (const auto& id : trio) rs.push_back(&t.robot(team, id));

    WHEN("the robot that starts x gets SIGKILL while x runs") {
      std::string victim = wait_for_start_of_x(t, 15s);
      {
        INFO(t.outputs(trio));
        REQUIRE(!victim.empty());
      }
      process& v = *rs[index_of(victim)];
      v.signal(SIGKILL);
      auto vcode = v.wait(5s);
      REQUIRE(vcode.has_value());
      CHECK(*vcode == 128 + SIGKILL);
      auto survivors = others(victim);
      std::vector<process*> sp;
      for (const auto& s : survivors) sp.push_back(rs[index_of(s)]);
      auto victim_ev = t.events({victim});  // all it ever printed
      CHECK(events_of(victim_ev, "end", "x").empty());

      THEN("both survivors finish the task and exit 0") {
        for (size_t i = 0; i < sp.size(); ++i) {
          auto code = sp[i]->wait(30s);
          INFO(t.outputs(trio));
          REQUIRE(code.has_value());
          CHECK(*code == 0);
        }
        INFO("victim " << victim << "\n" << t.outputs(trio));
        std::vector<std::vector<std::string>> done{ended_nodes(victim_ev, victim)};
        std::vector<nlohmann::json> reports;
        for (const auto& s : survivors) {
          auto r = t.report(s);
          REQUIRE(r.is_object());
          CHECK(r.value("outcome", "") == "done");
          CHECK(r.value("duplicates", -1) == 0);
          done.push_back(own_nodes(r));
          reports.push_back(r);
        }
        AND_THEN(
            "x was completed by a survivor, and every node once over the victim's lines and the reports") {
          bool x_by_survivor = false;
          for (const auto& r : reports)
            for (const auto& n : own_nodes(r)) x_by_survivor = x_by_survivor || n == "0.2.1";
          CHECK(x_by_survivor);
          check_each_once(count_nodes(done));
          // What the victim finished before it died was never started again. (A survivor may
          // have started it at the victim's moment, and yielded: a contest, not a redo.)
          for (const auto& e : events_of(victim_ev, "end"))
            for (const auto& s : events_of(t.events(survivors), "start")) {
              INFO(s.robot << " started " << s.label << " at " << s.t << ", " << victim << " ended it at "
                           << e.t);
              CHECK((s.node != e.node || s.t <= e.t));
            }
          AND_THEN("the survivors printed 'lost robot <victim>' and list it in their reports' lost") {
            for (size_t i = 0; i < survivors.size(); ++i) {
              CHECK(printed_about(t, survivors[i], "lost", victim));
              CHECK(lost_in(reports[i]).count(victim) == 1);
            }
          }
        }
      }
      t.finish();
    }
  }
}

SCENARIO("a robot killed and restarted with the same id links again and adopts what is done",
         "[net][processes][faults][sigkill][restart]") {
  GIVEN("three robot processes on long1 AND long2 AND (prep THEN x THEN finish), speed 2") {
    net_team t;
    t.write("claim.yaml", claim_task(6, 1, 4, 1));
    auto team = t.write_team("team.yaml", "claim_restart", "claim.yaml", trio, 2);
    t.world(team);
    std::vector<process*> rs;
    for (const auto& id : trio) rs.push_back(&t.robot(team, id));

    WHEN("the robot running x is killed, lost by both others, and started again") {
      std::string victim = wait_for_start_of_x(t, 15s);
      {
        INFO(t.outputs(trio));
        REQUIRE(!victim.empty());
      }
      rs[index_of(victim)]->signal(SIGKILL);
      REQUIRE(rs[index_of(victim)]->wait(5s));
      auto survivors = others(victim);
      bool lost = wait_until(
          [&] {
            return printed_about(t, survivors[0], "lost", victim) &&
                   printed_about(t, survivors[1], "lost", victim);
          },
          10s);
      {
        INFO(t.outputs(trio));
        REQUIRE(lost);
      }
      auto victim_ev = t.events({victim});
      std::string again = victim + "-again";
      auto& back = t.robot(team, victim, {}, again);

      THEN("it listens on its port again, links with both, and the team completes everything once") {
        std::vector<process*> ps{rs[index_of(survivors[0])], rs[index_of(survivors[1])], &back};
        std::vector<std::string> tags{survivors[0], survivors[1], again};
        for (size_t i = 0; i < ps.size(); ++i) {
          auto code = ps[i]->wait(30s);
          INFO(t.outputs({trio[0], trio[1], trio[2], again}));
          REQUIRE(code.has_value());
          CHECK(*code == 0);
        }
        INFO(t.outputs({trio[0], trio[1], trio[2], again}));
        CHECK(process::find_line(
            back.out(),
            std::regex("^robot '" + victim + "' of team 'claim_restart' listening on 127\\.0\\.0\\.1:" +
                       std::to_string(t.port(static_cast<int>(index_of(victim)))) + "$")));
        for (const auto& s : survivors) {
          CHECK(printed_about(t, again, "joined", s));
          double lost_at = events_of(t.events({s}), "lost", victim).front().t;
          CHECK(printed_about(t, s, "joined", victim, lost_at));
        }
        std::vector<std::vector<std::string>> done{ended_nodes(victim_ev, victim)};
        for (const auto& tag : tags) {
          auto r = t.report(tag);
          REQUIRE(r.is_object());
          CHECK(r.value("outcome", "") == "done");
          CHECK(r.value("robot", "") == (tag == again ? victim : tag));
          done.push_back(own_nodes(r));
        }
        check_each_once(count_nodes(done));
        for (const auto& n : ended_nodes(victim_ev, victim))
          for (const auto& s : events_of(t.events({again}), "start")) CHECK(s.node != n);
      }
      t.finish();
    }
  }
}

SCENARIO("a robot restarted after its team has finished and left does nothing again",
         "[net][processes][faults][sigkill][restart]") {
  // docs/semantics.md §8: the world remembers the team's DONE, this robot's own too. Nobody else
  // can tell a robot that restarts after its teammates have left what its earlier run did.
  GIVEN("three robot processes on long1 AND long2 AND (prep THEN x THEN finish), speed 2") {
    net_team t;
    t.write("claim.yaml", claim_task(4, 1, 4, 1));
    auto team = t.write_team("team.yaml", "claim_late", "claim.yaml", trio, 2);
    t.world(team);
    std::vector<process*> rs;
    for (const auto& id : trio) rs.push_back(&t.robot(team, id));

    WHEN("the robot running x (prep done) is killed, the others finish and exit, and it starts again") {
      std::string victim = wait_for_start_of_x(t, 15s);
      {
        INFO(t.outputs(trio));
        REQUIRE(!victim.empty());
      }
      rs[index_of(victim)]->signal(SIGKILL);
      REQUIRE(rs[index_of(victim)]->wait(5s));
      auto victim_ev = t.events({victim});
      for (const auto& s : others(victim)) {
        auto code = rs[index_of(s)]->wait(30s);
        INFO(t.outputs(trio));
        REQUIRE(code.has_value());
        CHECK(*code == 0);
      }
      std::string again = victim + "-again";
      auto& back = t.robot(team, victim, {"--join-timeout", "0.5"}, again);

      THEN("it ends done, having started nothing, and every behavior is completed once") {
        auto code = back.wait(30s);
        INFO(t.outputs({trio[0], trio[1], trio[2], again}));
        REQUIRE(code.has_value());
        CHECK(*code == 0);
        CHECK(events_of(t.events({again}), "start").empty());
        auto r = t.report(again);
        REQUIRE(r.is_object());
        CHECK(r.value("outcome", "") == "done");
        std::vector<std::vector<std::string>> done{ended_nodes(victim_ev, victim)};
        for (const auto& s : others(victim)) done.push_back(own_nodes(t.report(s)));
        done.push_back(own_nodes(r));
        check_each_once(count_nodes(done));
      }
      t.finish();
    }
  }
}

SCENARIO("a robot process hung past the loss timeout is lost, and joins again when it resumes",
         "[net][processes][faults][sigstop]") {
  GIVEN("three robot processes on long1 AND long2 AND (prep THEN x THEN finish), loss timeout 1 s, speed 2") {
    net_team t;
    t.write("claim.yaml", claim_task(4, 1, 8, 1));
    auto team = t.write_team("team.yaml", "claim_stop", "claim.yaml", trio, 2);
    t.world(team);
    std::vector<process*> rs;
    for (const auto& id : trio) rs.push_back(&t.robot(team, id, {"--loss-timeout", "1"}));

    WHEN("the robot running x gets SIGSTOP, both others lose it and one of them takes x, then SIGCONT") {
      std::string victim = wait_for_start_of_x(t, 15s);
      {
        INFO(t.outputs(trio));
        REQUIRE(!victim.empty());
      }
      process& v = *rs[index_of(victim)];
      v.signal(SIGSTOP);
      auto stopped_at = clock_type::now();
      auto survivors = others(victim);
      bool lost = wait_until(
          [&] {
            return printed_about(t, survivors[0], "lost", victim) &&
                   printed_about(t, survivors[1], "lost", victim);
          },
          10s);
      double lost_wall = seconds_d(clock_type::now() - stopped_at).count();
      {
        INFO(t.outputs(trio));
        REQUIRE(lost);
      }
      bool taken = wait_until([&] { return !events_of(t.events(survivors), "start", "x").empty(); }, 10s);
      v.signal(SIGCONT);

      THEN("the loss came after about the loss timeout, and a survivor took x") {
        CHECK(lost_wall > 0.8);
        CHECK(lost_wall < 4.0);
        CHECK(taken);
        AND_THEN("both survivors print 'joined robot <victim>' again, all exit 0, nothing completed twice") {
          bool rejoined = wait_until(
              [&] {
                for (const auto& s : survivors) {
                  double lost_at = events_of(t.events({s}), "lost", victim).front().t;
                  if (!printed_about(t, s, "joined", victim, lost_at)) return false;
                }
                return true;
              },
              10s);
          INFO(t.outputs(trio));
          CHECK(rejoined);
          for (auto* p : rs) {
            auto code = p->wait(30s);
            REQUIRE(code.has_value());
            CHECK(*code == 0);
          }
          std::vector<std::vector<std::string>> done;
          for (const auto& id : trio) {
            auto r = t.report(id);
            REQUIRE(r.is_object());
            CHECK(r.value("outcome", "") == "done");
            CHECK(r.value("duplicates", -1) == 0);
            done.push_back(own_nodes(r));
            if (id != victim) CHECK(lost_in(r).count(victim) == 1);
          }
          check_each_once(count_nodes(done));
        }
      }
      t.finish();
    }
  }
}

SCENARIO("a hung robot whose behavior ran out while it was stopped does not complete it a second time",
         "[net][processes][faults][sigstop][bug]") {
  // docs/semantics.md §4, §5: a DONE node is never run again; duplicate completions of an exclusive behavior
  // are a bug. Here the victim resumes after a teammate has taken over x and completed it; the
  // victim's own x is overdue on the real clock.
  GIVEN("three robot processes on long1 AND long2 AND (prep THEN x THEN finish), loss timeout 1 s, speed 2") {
    net_team t;
    t.write("claim.yaml", claim_task(4, 1, 8, 4));
    auto team = t.write_team("team.yaml", "claim_overdue", "claim.yaml", trio, 2);
    t.world(team);
    std::vector<process*> rs;
    for (const auto& id : trio) rs.push_back(&t.robot(team, id, {"--loss-timeout", "1"}));

    WHEN("the robot running x is stopped until a teammate has completed x, then continued") {
      std::string victim = wait_for_start_of_x(t, 15s);
      {
        INFO(t.outputs(trio));
        REQUIRE(!victim.empty());
      }
      process& v = *rs[index_of(victim)];
      v.signal(SIGSTOP);
      auto survivors = others(victim);
      bool completed = wait_until([&] { return !events_of(t.events(survivors), "end", "x").empty(); }, 20s);
      {
        INFO(t.outputs(trio));
        REQUIRE(completed);
      }
      v.signal(SIGCONT);

      THEN("all exit 0 and x is completed once over the three reports") {
        for (auto* p : rs) {
          auto code = p->wait(30s);
          REQUIRE(code.has_value());
          CHECK(*code == 0);
        }
        INFO("victim " << victim << "\n" << t.outputs(trio));
        std::vector<std::vector<std::string>> done;
        for (const auto& id : trio) done.push_back(own_nodes(t.report(id)));
        check_each_once(count_nodes(done));
        CHECK(events_of(t.events({victim}), "end", "x").empty());
      }
      t.finish();
    }
  }
}

SCENARIO(
    "a robot stopped while it holds a WHILE's condition, back after its team has finished, does not end "
    "it again",
    "[net][processes][faults][sigstop][bug]") {
  // docs/semantics.md §8: a release ends a maintenance as done, so after a freeze it is held back
  // like any completion until the team's state is known. Here the world's state, which the victim
  // gets on its return, names pour's DONE before steady's: releasing at once would end steady twice.
  GIVEN("three robot processes on pour WHILE steady (both need the hand), loss timeout 1 s, speed 2") {
    net_team t;
    t.write("pour.yaml", R"Y(task: pour_under_fault
tree: "pour WHILE steady"
behaviors:
  pour: {duration: 4, resources: [hand]}
  steady: {kind: maintain, condition: level_steady, duration: 1, resources: [hand]}
)Y");
    auto team = t.write_team("team.yaml", "steady_stop", "pour.yaml", trio, 2, "{level_steady: false}");
    t.world(team);
    std::vector<process*> rs;
    for (const auto& id : trio) rs.push_back(&t.robot(team, id, {"--loss-timeout", "1"}));

    WHEN("the robot holding steady is stopped once pour runs, until its teammates have finished and exited") {
      std::string holder, pourer;
      bool pouring = wait_until(
          [&] {
            auto ev = t.events(trio);
            auto p = events_of(ev, "start", "pour");
            auto h = events_of(ev, "achieved", "steady");  // a start may lose a conflict
            if (p.empty() || h.empty()) return false;
            pourer = p.front().robot;
            holder = h.front().robot;
            return true;
          },
          15s);
      {
        INFO(t.outputs(trio));
        REQUIRE(pouring);
        REQUIRE(holder != pourer);
      }
      process& v = *rs[index_of(holder)];
      v.signal(SIGSTOP);
      auto survivors = others(holder);
      for (const auto& s : survivors) {
        auto code = rs[index_of(s)]->wait(30s);
        INFO(t.outputs(trio));
        REQUIRE(code.has_value());
        CHECK(*code == 0);
      }
      v.signal(SIGCONT);

      THEN("it exits 0 having ended nothing, and pour and steady are each completed once") {
        auto code = v.wait(30s);
        INFO("holder " << holder << "\n" << t.outputs(trio));
        REQUIRE(code.has_value());
        CHECK(*code == 0);
        auto mine = t.events({holder});
        CHECK(events_of(mine, "end", "steady").empty());
        CHECK(events_of(mine, "released", "steady").empty());
        std::vector<std::vector<std::string>> done;
        for (const auto& id : trio) done.push_back(own_nodes(t.report(id)));
        auto counts = count_nodes(done);
        INFO("completions: " << describe(counts));
        CHECK(counts == std::map<std::string, int>{{"0.0", 1}, {"0.1", 1}});
        CHECK(t.report(holder).value("duplicates", -1) == 0);
      }
      t.finish();
    }
  }
}

// Starts world + r1..r3 on tea-and-sandwich (speed 4); once r1 and r2 have each started a
// behavior, SIGTERM to r1 and SIGINT to r2. Returns their exit codes and the wall seconds
// until both had exited.
struct interrupted {
  std::optional<int> c1, c2;
  double took = 0;
};
interrupted interrupt_two(net_team& t, std::vector<process*>& rs) {
  auto team = t.write_tea_team("team.yaml", "tea_quit", 4);
  t.world(team);
  for (const auto& id : trio) rs.push_back(&t.robot(team, id));
  bool linked = wait_until(
      [&] {
        for (const auto& me : trio)
          for (const auto& other : trio)
            if (me != other && !printed_about(t, me, "joined", other)) return false;
        return true;
      },
      10s);
  {
    INFO("the three robots did not all link with each other\n" << t.outputs(trio));
    REQUIRE(linked);
  }
  bool working = wait_until(
      [&] {
        return !events_of(t.events({"r1"}), "start").empty() && !events_of(t.events({"r2"}), "start").empty();
      },
      15s);
  {
    INFO(t.outputs(trio));
    REQUIRE(working);
  }
  auto sent = clock_type::now();
  rs[0]->signal(SIGTERM);
  rs[1]->signal(SIGINT);
  interrupted r;
  r.c1 = rs[0]->wait(5s);
  r.c2 = rs[1]->wait(5s);
  r.took = seconds_d(clock_type::now() - sent).count();
  return r;
}

SCENARIO("robot processes stopped by SIGTERM and SIGINT exit 130 at once",
         "[net][processes][faults][signal]") {
  GIVEN("three robot processes working on tea-and-sandwich, speed 4") {
    net_team t;
    std::vector<process*> rs;
    WHEN("r1 and r2 have started a behavior, then r1 gets SIGTERM and r2 SIGINT") {
      auto r = interrupt_two(t, rs);
      INFO(t.outputs(trio));
      REQUIRE(r.c1.has_value());
      REQUIRE(r.c2.has_value());
      THEN("both exit 130 within a few seconds") {
        CHECK(*r.c1 == 130);
        CHECK(*r.c2 == 130);
        CHECK(r.took < 3);
        CHECK(rs[2]->running());
      }
    }
    t.finish();
  }
}

SCENARIO("the robot left alone after SIGTERM and SIGINT of its teammates finishes the task",
         "[net][processes][faults][signal][bug]") {
  // docs/semantics.md §8: the claims of a robot that is gone are dropped, so its work becomes available; a
  // team that can make no progress says so within a bounded time. Seen (about 1 run in 8 under
  // CPU load, hence attempts with busy threads): right after the signal the interrupted r2
  // starts a behavior again (e.g. "[0.32] r2 abort left_bread: conflict: robot #0 ranks higher",
  // "[0.51] r2 start left_bread", r1 holding it); both exit 130; r3 finishes its own work and
  // then waits forever — it never takes left_bread, prints no "lost", never reports stalled.
  cpu_load load(2);
  for (int attempt = 1; attempt <= 6; ++attempt) {
    net_team t;
    std::vector<process*> rs;
    auto r = interrupt_two(t, rs);
    INFO("attempt " << attempt);
    REQUIRE(r.c1 == std::optional<int>(130));
    REQUIRE(r.c2 == std::optional<int>(130));
    auto c3 = rs[2]->wait(20s);
    INFO(t.outputs(trio));
    CHECK(c3 == std::optional<int>(0));
    if (c3 != std::optional<int>(0)) break;
    auto ev = t.events(trio);
    auto r3 = t.report("r3");
    REQUIRE(r3.is_object());
    CHECK(r3.value("outcome", "") == "done");
    check_tea_once(count_nodes({ended_nodes(ev, "r1"), ended_nodes(ev, "r2"), own_nodes(r3)}));
    check_tea_order(ev);
    t.finish();
  }
}
