// "Nobody redoes what is done" across processes, for the rules of docs/semantics.md §5, "What a
// success waits for": a run of an exclusive behavior completes only once every teammate linked
// when it started has answered its claim (peer_ack_msg), or is lost; a contested claim must be
// gone first. All through `teamtree launch` (real processes on loopback, TLS), judged from the
// merged JSON report and the merged trace (answers_support.hpp).
//
// A teammate frozen (SIGSTOP, §8) before another robot starts an exclusive behavior cannot
// answer that robot's claim: the run's success must wait — until the teammate is continued
// (SIGCONT before the loss timeout), or until it is lost — and the frozen robot, back later,
// must not complete that behavior as well. The freeze begins while a third robot does the first
// step, so the teammate is linked when the run starts and has surely not answered. Against the
// binary of commit 02f9049 (before the two rules) every scenario here fails.

#include "answers_support.hpp"

using namespace teamtree::testing;
using namespace teamtree::testing::answers;
using namespace std::chrono_literals;

namespace {

// r3 alone does prep and fin; r1 and r2 can both do x, r1 (lower index) takes it. At speed 2:
// prep 2 s of wall time (the freeze begins at its start), x 0.5 s, fin 1 s. prep is joint (one
// agent): a joint behavior's success waits for no answer, so prep ends on time whether or not
// r2 had answered its claim before the freeze, and r1 starts x with r2 frozen but linked.
constexpr double freeze_speed = 2;
constexpr double x_duration = 1;  // world s
const char* freeze_task = R"Y(task: answer_freeze
tree: "prep THEN x THEN fin"
behaviors:
  prep: {duration: 4, capabilities: [P], collaboration: joint, min_agents: 1, max_agents: 1}
  x: {duration: 1, capabilities: [X]}
  fin: {duration: 2, capabilities: [P]}
)Y";
const std::vector<std::string> freeze_robots{"{id: r1, capabilities: [X]}", "{id: r2, capabilities: [X]}",
                                             "{id: r3, capabilities: [P]}"};
const std::map<std::string, std::string> freeze_leaves{{"0.0", "r3"}, {"0.1", "r1"}, {"0.2", "r3"}};

// The launch of the freeze team, its robots linked and r2 stopped once prep has started.
struct frozen_team {
  net_team t{4};
  process* launch = nullptr;
  pid_t r2 = -1, r1 = -1, r3 = -1;
  continue_at_exit guard;
  clock_type::time_point started;
  clock_type::time_point stopped_at;

  explicit frozen_team(const std::string& name, const std::string& loss) {
    t.write("task.yaml", freeze_task);
    auto team = t.write_team("team.yaml", name, "task.yaml", freeze_robots, freeze_speed);
    started = clock_type::now();
    launch = &t.start("launch", launch_args(team, t, loss));
    r1 = robot_pid(launch->pid(), "r1", 20s);
    r2 = robot_pid(launch->pid(), "r2", 20s);
    r3 = robot_pid(launch->pid(), "r3", 20s);
    {
      INFO(t.output("launch"));
      REQUIRE(r1 > 0);
      REQUIRE(r2 > 0);
      REQUIRE(r3 > 0);
    }
    bool prep = wait_until([&] { return printed(*launch, "r3", "start", "prep"); }, 20s);
    {
      INFO(t.output("launch"));
      REQUIRE(prep);
      // The team starts together (§8): r2 is linked with both before prep starts.
      REQUIRE(printed(*launch, "r2", "joined", "r1"));
      REQUIRE(printed(*launch, "r2", "joined", "r3"));
      REQUIRE_FALSE(printed(*launch, "r1", "start", "x"));
    }
    guard.pid = r2;
    ::kill(r2, SIGSTOP);
    stopped_at = clock_type::now();
    bool stopped = wait_until([&] { return proc_state(r2) == 'T'; }, 5s);
    REQUIRE(stopped);
  }
};

}  // namespace

SCENARIO("across processes a success waits for a frozen teammate's answer, continued before the loss timeout",
         "[net][processes][answers][sigstop]") {
  GIVEN("prep THEN x THEN fin; r2 (able to do x) stopped while r3 does prep; loss timeout 8 s") {
    frozen_team ft("answer_freeze_cont", "8");
    auto& l = *ft.launch;
    WHEN("r1 starts x, x's run time passes with r2 still stopped, then r2 gets SIGCONT") {
      bool x_started = wait_until([&] { return printed(l, "r1", "start", "x"); }, 20s);
      auto seen_start = clock_type::now();
      {
        INFO(ft.t.output("launch"));
        REQUIRE(x_started);
      }
      // The stimulus, not a synchronization: leave r2 stopped for x's run time (0.5 s of wall
      // time) and a second more, so that r1's run would have ended well before r2 can answer.
      auto x_wall = seconds_d(x_duration / freeze_speed);
      wait_until([&] { return clock_type::now() - seen_start >= x_wall + 1s || !l.running(); }, x_wall + 2s);
      bool ended_while_frozen = printed(l, "r1", "end", "x");
      bool lost_while_frozen = printed(l, "r1", "lost", "r2");
      std::string output_at_cont = ft.t.output("launch");
      auto cont_at = clock_type::now();
      ::kill(ft.r2, SIGCONT);
      launched o;
      collect(ft.t, l, o, 40s, ft.started);

      THEN("r1's success waited for r2; the team ends done, every leaf once, r2 completed nothing") {
        INFO("output when r2 was continued:\n" << output_at_cont);
        INFO("r2 stopped for " << seconds_d(cont_at - ft.stopped_at).count() << " s of wall time");
        // The premise: a freeze shorter than the loss timeout, so r2 stays a linked teammate.
        REQUIRE_FALSE(lost_while_frozen);
        // r2 was stopped before r1's claim existed: it cannot have answered it.
        CHECK_FALSE(ended_while_frozen);
        check_once(o, freeze_leaves, 3);
        INFO("trace (leaves and robots):\n" << excerpt_of(o.trace));
        auto starts = events_of(o.trace, "r1", "start", "0.1");
        auto ends = events_of(o.trace, "r1", "end", "0.1");
        REQUIRE(starts.size() == 1);
        REQUIRE(ends.size() == 1);
        // World time when r2 was continued, at least: r1's start (exact, from the trace) plus the
        // wall time since the test saw its line (seen after it happened) times the speed.
        double cont_world = starts[0].t + seconds_d(cont_at - seen_start).count() * freeze_speed;
        INFO("r1 started x at " << starts[0].t << ", its run time ended at " << starts[0].t + x_duration
                                << ", r2 continued at world time >= " << cont_world << ", r1 ended x at "
                                << ends[0].t);
        CHECK(ends[0].t >= cont_world - 0.02);
        check_completed_nothing(o, "r2");
        CHECK(events_of(o.trace, "r1", "lost", "r2").empty());
        CHECK(events_of(o.trace, "r3", "lost", "r2").empty());
      }
      ft.t.check_clean();
    }
  }
}

SCENARIO(
    "across processes a success waits for a frozen teammate until it is lost, and the teammate back does "
    "not redo it",
    "[net][processes][answers][sigstop]") {
  GIVEN("prep THEN x THEN fin; r2 (able to do x) stopped while r3 does prep; loss timeout 4 s") {
    frozen_team ft("answer_freeze_lost", "4");
    auto& l = *ft.launch;
    WHEN("r2 stays stopped until r1 has ended x, then gets SIGCONT while r3 still does fin") {
      bool x_ended = wait_until([&] { return printed(l, "r1", "end", "x"); }, 30s);
      bool fin_started = printed(l, "r3", "start", "fin");
      bool fin_ended = printed(l, "r3", "end", "fin");
      ::kill(ft.r2, SIGCONT);
      {
        INFO(ft.t.output("launch"));
        REQUIRE(x_ended);
      }
      launched o;
      collect(ft.t, l, o, 40s, ft.started);

      THEN("r1 ended x only once it had lost r2; done, every leaf once, r2 completed nothing") {
        INFO("fin started / ended when r2 was continued: " << fin_started << " / " << fin_ended);
        check_once(o, freeze_leaves, 3);
        INFO("trace (leaves and robots):\n" << excerpt_of(o.trace));
        auto starts = events_of(o.trace, "r1", "start", "0.1");
        auto ends = events_of(o.trace, "r1", "end", "0.1");
        auto lost = events_of(o.trace, "r1", "lost", "r2");
        REQUIRE(starts.size() == 1);
        REQUIRE(ends.size() == 1);
        REQUIRE(!lost.empty());
        // r2 was linked when x started (it was stopped, not yet lost), so x's success waited for
        // its answer, which never came: it counted once r2 was lost, past x's own run time.
        CHECK(lost.front().t >= starts[0].t);
        CHECK(ends[0].t >= lost.front().t - 0.001);
        CHECK(ends[0].t > starts[0].t + x_duration + 0.1);
        check_completed_nothing(o, "r2");
        CHECK(!events_of(o.trace, "r2", "frozen").empty());
        CHECK(lost_in(o.report).count("r2") == 1);
      }
      ft.t.check_clean();
    }
  }
}

SCENARIO("a teammate frozen through a run's end and the team's end finds it done when it comes back",
         "[net][processes][answers][sigstop]") {
  GIVEN("prep THEN x THEN fin; r2 (able to do x) stopped while r3 does prep; loss timeout 4 s") {
    frozen_team ft("answer_freeze_after", "4");
    auto& l = *ft.launch;
    WHEN("r2 stays stopped until r1 and r3 have finished and exited, then gets SIGCONT") {
      bool others_gone = wait_until([&] { return exited(ft.r1) && exited(ft.r3); }, 40s);
      bool r2_still_stopped = proc_state(ft.r2) == 'T';
      ::kill(ft.r2, SIGCONT);
      {
        INFO(ft.t.output("launch"));
        REQUIRE(others_gone);
        REQUIRE(r2_still_stopped);
      }
      launched o;
      collect(ft.t, l, o, 40s, ft.started);

      THEN("r2 exits having completed nothing: done, every leaf once, no duplicate") {
        check_once(o, freeze_leaves, 3);
        INFO("trace (leaves and robots):\n" << excerpt_of(o.trace));
        check_completed_nothing(o, "r2");
        auto starts = events_of(o.trace, "r1", "start", "0.1");
        auto ends = events_of(o.trace, "r1", "end", "0.1");
        REQUIRE(starts.size() == 1);
        REQUIRE(ends.size() == 1);
        CHECK(ends[0].t > starts[0].t + x_duration + 0.1);  // it waited for r2's loss
        CHECK(!events_of(o.trace, "r2", "frozen").empty());
      }
      ft.t.check_clean();
    }
  }
}
