// Messages are sent on change only (docs/semantics.md §3): with no behavior ending and no world
// change, nothing is sent. So the message count of a run does not depend on how long its
// behaviors take, on the virtual clock or the real one: nothing polls.

#include <catch2/catch.hpp>
#include <cstdlib>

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
         "    a: {duration: " +
         d(1) +
         "}\n"
         "    x: {duration: " +
         d(3) +
         ", resources: [hand]}\n"
         "    c: {kind: maintain, condition: held, duration: " +
         d(0.5) +
         ", resources: [base]}\n"
         "    b: {duration: " +
         d(1) +
         ", preconditions: [never]}\n"
         "    e: {duration: " +
         d(2) +
         "}\n"
         "    z: {duration: " +
         d(1) +
         "}\n"
         "robots: [{id: r1}]\n"
         "world: {predicates: {held: false, never: false}}\n"
         "events: [{at: " +
         d(3) + ", set: {held: false}}]\n";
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
      return run(scenario_from(
          dir,
          "scenario: one\ntask: {task: one, tree: \"a THEN b\", behaviors: {a: {duration: " + dur +
              "}}}\nrobots: [{id: r1}]\n",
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

namespace {

struct real_pair {
  run_result fast, slow;
  std::vector<run_result> more_slow;  // repeats of the slow run, for the [bug] case
};

/// The quiet task on the real clock at speed 27 (~0.3 s wall) and 8 (~1 s wall), run once for
/// the test cases below.
const real_pair& real_runs() {
  static const real_pair runs = [] {
    temp_dir dir;
    auto spec = scenario_from(dir, quiet_task(1));
    ts::run_options fast, slow;
    fast.clock = slow.clock = tt::clock_kind::real_clock;
    fast.speed = 27;
    slow.speed = 8;
    real_pair p{run(spec, fast), run(spec, slow), {}};
    for (int i = 0; i < 2; ++i) p.more_slow.push_back(run(spec, slow));
    return p;
  }();
  return runs;
}

}  // namespace

SCENARIO("on the real clock, a run that takes three times as long sends no more messages: nothing polls",
         "[run][quiet][real]") {
  GIVEN("the task of total work 8 world seconds, on the real clock at speed 27 (~0.3 s) and 8 (~1 s)") {
    const auto& rf = real_runs().fast;
    const auto& rs = real_runs().slow;
    INFO("fast:\n" << rf.dump() << "\nslow:\n" << rs.dump());
    THEN("both are done with the same events, and the message counts agree within the one last notice") {
      REQUIRE(rf.report.result == ts::outcome::done);
      REQUIRE(rs.report.result == ts::outcome::done);
      CHECK(rs.report.wall_s > 2 * rf.report.wall_s);
      CHECK(rf.report.trace.size() == rs.report.trace.size());
      CHECK(rf.report.messages_local > 0);
      // A 20 Hz loop in any one node would add ~14 messages over the extra 0.7 s. The one
      // message of slack is the last leaf's notice after the root's DONE, which the real clock
      // may or may not count (see the [bug] case below).
      auto diff = static_cast<long>(rs.report.messages_local) - static_cast<long>(rf.report.messages_local);
      CHECK(std::abs(diff) <= 1);
    }
  }
}

SCENARIO("on the real clock, the report counts every message of the run, however long it took",
         "[run][quiet][real][bug]") {
  // §8: the report gives the messages sent. The real-clock run is read as soon as the root
  // reports DONE, before the leaves have handled the root's last activation (level 0), so the
  // last notice is counted or not depending on thread wake-up times; after a long idle stretch
  // (speed 8) it is missed.
  const auto& runs = real_runs();
  std::string counts = "fast " + std::to_string(runs.fast.report.messages_local) + ", slow " +
                       std::to_string(runs.slow.report.messages_local);
  bool all_equal = runs.slow.report.messages_local == runs.fast.report.messages_local;
  for (const auto& r : runs.more_slow) {
    counts += ", slow " + std::to_string(r.report.messages_local);
    all_equal = all_equal && r.report.messages_local == runs.fast.report.messages_local;
    REQUIRE(r.report.result == ts::outcome::done);
  }
  INFO("messages_local: " << counts);
  CHECK(all_equal);
}
