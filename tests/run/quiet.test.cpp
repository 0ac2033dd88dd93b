// Messages are sent on change only (DESIGN.md §3): with no behavior ending and no world
// change, nothing is sent. So the message count of a run does not depend on how long its
// behaviors take, on the virtual clock or the real one: nothing polls.

#include <catch2/catch.hpp>

#include "run_support.hpp"

using namespace teamtree::testing::run;
using teamtree::testing::temp_dir;

namespace {

/// The same task with every duration scaled by `scale`; the THEN keeps the order of events
/// fixed, the WHILE keeps a maintenance behavior running during the long step, and a world
/// event takes the maintained condition away once mid-step.
std::string quiet_task(double scale) {
  auto d = [&](double x) { return std::to_string(x * scale); };
  return "scenario: quiet\n"
         "task:\n"
         "  task: quiet\n"
         "  tree: \"a THEN (x WHILE c) THEN (b OR e) THEN z\"\n"
         "  behaviors:\n"
         "    a: {duration: " + d(1) + "}\n"
         "    x: {duration: " + d(3) + ", resources: [hand]}\n"
         "    c: {kind: maintain, condition: held, duration: " + d(0.5) + ", resources: [base]}\n"
         "    b: {duration: " + d(1) + ", preconditions: [never]}\n"
         "    e: {duration: " + d(2) + "}\n"
         "    z: {duration: " + d(1) + "}\n"
         "robots: [{id: r1}]\n"
         "world: {predicates: {held: false, never: false}}\n"
         "events: [{at: " + d(3) + ", set: {held: false}}]\n";
}

}  // namespace

SCENARIO("on the virtual clock, the message count does not grow with the durations of behaviors",
         "[run][quiet]") {
  temp_dir dir;
  GIVEN("the same task with durations scaled by 10 and by 10000") {
    auto short_run = run(scenario_from(dir, quiet_task(10), "short.yaml"));
    auto long_run = run(scenario_from(dir, quiet_task(10000), "long.yaml"));
    INFO("short:\n" << short_run.dump() << "\nlong:\n" << long_run.dump());
    THEN("both are done with the same events, the long one 1000 times later, and the same message count") {
      REQUIRE(short_run.report.result == ts::outcome::done);
      REQUIRE(long_run.report.result == ts::outcome::done);
      CHECK(long_run.report.makespan == Approx(1000 * short_run.report.makespan));
      CHECK(short_run.count("x", "suspend") == 1);
      CHECK(long_run.count("x", "suspend") == 1);
      CHECK(short_run.report.trace.size() == long_run.report.trace.size());
      CHECK(short_run.report.messages_local > 0);
      CHECK(long_run.report.messages_local == short_run.report.messages_local);
    }
  }
  GIVEN("a task with a single behavior of duration 10 and of duration 10000") {
    auto one = [&](const std::string& dur) {
      return run(scenario_from(dir, "scenario: one\ntask: {task: one, tree: \"a THEN b\", behaviors: {a: {duration: " +
                                        dur + "}}}\nrobots: [{id: r1}]\n",
                               "one_" + dur + ".yaml"));
    };
    auto r10 = one("10"), r10000 = one("10000");
    THEN("the message counts are equal") {
      CHECK(r10.report.makespan == Approx(11));
      CHECK(r10000.report.makespan == Approx(10001));
      CHECK(r10.report.messages_local == r10000.report.messages_local);
    }
  }
}

SCENARIO("on the real clock, a run that takes three times as long sends the same number of messages",
         "[run][quiet][real]") {
  temp_dir dir;
  GIVEN("the task of total work 8 world seconds, on the real clock at speed 27 (~0.3 s) and 8 (~1 s)") {
    auto spec = scenario_from(dir, quiet_task(1));
    ts::run_options fast, slow;
    fast.clock = slow.clock = tt::clock_kind::real_clock;
    fast.speed = 27;
    slow.speed = 8;
    auto rf = run(spec, fast);
    auto rs = run(spec, slow);
    INFO("fast:\n" << rf.dump() << "\nslow:\n" << rs.dump());
    THEN("both are done and the message counts are equal: nothing is sent while behaviors just run") {
      REQUIRE(rf.report.result == ts::outcome::done);
      REQUIRE(rs.report.result == ts::outcome::done);
      CHECK(rs.report.wall_s > rf.report.wall_s);
      CHECK(rf.report.messages_local > 0);
      CHECK(rs.report.messages_local == rf.report.messages_local);
    }
  }
}
