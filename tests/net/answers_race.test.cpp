// "Nobody redoes what is done" across processes, for the rules of docs/semantics.md §5, "What a
// success waits for": a run of an exclusive behavior completes only once every teammate linked
// when it started has answered its claim (peer_ack_msg), or is lost; a contested claim must be
// gone first. All through `teamtree launch` (real processes on loopback, TLS), judged from the
// merged JSON report and the merged trace (answers_support.hpp).
//
// Many short exclusive behaviors (an AND of 1-s leaves at speed 15–20: 50–67 ms of wall time,
// shorter than a claim's way between processes on a loaded two-core machine) raced by 4–8
// identical robot processes, which all end their runs together and then reach for the same
// next leaf before they hear of each other: many conflicts, never a duplicate. Some launches
// run beside busy threads, and in some one robot process at a time is paused (SIGSTOP) for
// 40–150 ms, far below the loss timeout and the freeze threshold: the late claims and answers
// of a loaded machine, made on purpose. Run against the binary of commit 02f9049 (before the
// two rules), the paused launches of 8 robots count 1–6 duplicates each; with the rules they pass.

#include <random>

#include "answers_support.hpp"

using namespace teamtree::testing;
using namespace teamtree::testing::answers;
using namespace std::chrono_literals;

namespace {

std::string many_task(int leaves) {
  std::string tree, behaviors;
  for (int i = 1; i <= leaves; ++i) {
    tree += (i > 1 ? " AND " : "") + ("j" + std::to_string(i));
    behaviors += "  j" + std::to_string(i) + ": {duration: 1}\n";
  }
  return "task: many_short\ntree: \"" + tree + "\"\nbehaviors:\n" + behaviors;
}

// The delays of a loaded machine, made on purpose: one robot process of the launch at a time is
// stopped (SIGSTOP) for 40–150 ms and continued, at random, while the team works — longer than a
// run (50–67 ms), far shorter than half the loss timeout (0.5 s), so nobody counts it frozen or
// lost: its claims, answers and DONE are just late. (These pauses are the stimulus; nothing
// waits on them.) Only children of the launcher that are robot processes are signalled.
class stutter {
 public:
  stutter(pid_t launcher, int robots, unsigned seed) : launcher_(launcher) {
    thread_ = std::thread([this, robots, seed] { run(robots, seed); });
  }
  ~stutter() {
    stop_ = true;
    thread_.join();
  }
  int pauses() const { return pauses_; }

 private:
  bool ours(pid_t p) const {
    std::istringstream st(slurp("/proc/" + std::to_string(p) + "/status"));
    for (std::string l; std::getline(st, l);)
      if (l.rfind("PPid:", 0) == 0) return std::stol(l.substr(5)) == launcher_ && !exited(p);
    return false;
  }
  void run(int robots, unsigned seed) {
    std::vector<pid_t> pids;
    for (int i = 1; i <= robots && !stop_; ++i) {
      pid_t p = robot_pid(launcher_, "r" + std::to_string(i), 10s);
      if (p > 0) pids.push_back(p);
    }
    if (pids.empty()) return;
    std::mt19937 gen(seed);
    std::uniform_int_distribution<size_t> who(0, pids.size() - 1);
    std::uniform_int_distribution<int> pause_ms(40, 150), gap_ms(10, 60);
    while (!stop_) {
      pid_t p = pids[who(gen)];
      if (!ours(p)) {
        if (std::none_of(pids.begin(), pids.end(), [&](pid_t q) { return ours(q); })) return;
        continue;
      }
      ::kill(p, SIGSTOP);
      ++pauses_;
      std::this_thread::sleep_for(std::chrono::milliseconds(pause_ms(gen)));
      ::kill(p, SIGCONT);
      std::this_thread::sleep_for(std::chrono::milliseconds(gap_ms(gen)));
    }
  }

  pid_t launcher_;
  std::atomic<bool> stop_{false};
  std::atomic<int> pauses_{0};
  std::thread thread_;
};

struct race_case {
  int robots;
  int leaves;
  double speed;
  int load_threads;
  bool stutter;
};

struct race_tally {
  int launches = 0, conflicts = 0, contested_leaves = 0, pauses = 0;
  double wall = 0;
};

void launch_race(const race_case& c, int rep, race_tally& tally) {
  net_team t(1 + c.robots);
  t.write("task.yaml", many_task(c.leaves));
  std::vector<std::string> robots;
  for (int i = 1; i <= c.robots; ++i) robots.push_back("r" + std::to_string(i));
  auto team = t.write_team("team.yaml", "many_short", "task.yaml", robots, c.speed);
  launched o;
  int pauses = 0;
  {
    cpu_load load(c.load_threads);
    auto started = clock_type::now();
    auto& l = t.start("launch", launch_args(team, t, "1"));
    std::optional<stutter> st;
    if (c.stutter) st.emplace(l.pid(), c.robots, 1234u + static_cast<unsigned>(rep));
    collect(t, l, o, 60s, started);
    if (st) pauses = st->pauses();
  }
  INFO("launch " << rep << ": " << c.robots << " robot processes, " << c.leaves << " leaves of 1 s, speed "
                 << c.speed << ", " << c.load_threads << " busy threads beside, "
                 << (c.stutter ? std::to_string(pauses) + " pauses of a robot process" : "no pauses"));
  std::map<std::string, std::string> leaves;
  for (int i = 0; i < c.leaves; ++i) leaves["0." + std::to_string(i)] = "";
  check_once(o, leaves, static_cast<size_t>(c.robots));
  // A leaf started by two robots or more: a race for it really happened.
  std::map<std::string, std::set<std::string>> starters;
  for (const auto& e : o.trace)
    if (e.event == "start") starters[e.node].insert(e.robot);
  int contested = 0;
  for (const auto& [n, who] : starters) contested += who.size() > 1 ? 1 : 0;
  ++tally.launches;
  tally.conflicts += std::max(0, o.report.value("conflicts", 0));
  tally.contested_leaves += contested;
  tally.wall += o.wall;
  tally.pauses += pauses;
  t.check_clean();
}

}  // namespace

SCENARIO("across processes many short exclusive behaviors raced by several robots are each done once",
         "[net][processes][answers][race]") {
  GIVEN("an AND of 1-s leaves, identical robot processes that end their runs together") {
    const std::vector<race_case> cases{
        {8, 40, 20, 0, false}, {6, 30, 15, 0, false}, {4, 24, 20, 1, false},
        {8, 60, 20, 0, true},  {6, 40, 15, 0, true},  {8, 60, 20, 1, true},
    };
    WHEN("it is launched "
         << cases.size()
         << " times, 4 to 8 processes, speed 15 to 20, some under CPU load, some with processes paused") {
      THEN("every launch: exit 0, done, 0 duplicates, every leaf completed once; and races did happen") {
        race_tally tally;
        for (size_t i = 0; i < cases.size(); ++i) launch_race(cases[i], static_cast<int>(i), tally);
        std::ostringstream s;
        s << tally.launches << " launches: " << tally.conflicts << " conflicts, " << tally.contested_leaves
          << " leaves started by two robots or more, " << tally.pauses << " pauses of a robot process, "
          << std::fixed << std::setprecision(1) << tally.wall << " s of wall time";
        WARN(s.str());
        INFO(s.str());
        // Without races this would test nothing: robots that all end together reach for the
        // same next leaf before they hear of each other.
        CHECK(tally.conflicts >= tally.launches);
        CHECK(tally.contested_leaves >= tally.launches);
      }
    }
  }
}
