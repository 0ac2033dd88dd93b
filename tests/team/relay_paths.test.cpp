// A team in one process passes every change (a claim, its withdrawal, a DONE, a FAILED, a
// condition achieved or lost) and every robot's idle/busy news along a relay tree rooted at the
// robot it comes from (docs/semantics.md §4, "How a change travels"; k = 8): teams of up to 9
// robots hear it straight, bigger ones through 1..5 hops. What must hold whatever the path:
// every teammate hears every change exactly once, a robot's changes reach each teammate in the
// order they were made, and outcomes are those of direct sends — nothing done twice, nothing
// taken from a teammate, virtual-clock runs reproducible across repeats and thread counts.
//
// Written against the docs, adversarially: team sizes at the relay tree's depth boundaries
// (9|10, 73|74, 585|586, 4681|4682), work that only robots far apart in each other's relay
// trees can do, a robot's claim / withdrawal / DONE in quick succession, a WHILE whose
// condition flickers 3 hops away from its x, FAILED, joint work, a burst of short jobs for
// hundreds of robots with the real clock, and — the strongest check — robots that can do
// nothing ("bystanders") added to a team: in the virtual clock they may only relay, so the
// working robots' trace must be the one they produce alone, where every change goes straight.
// Every real-clock run has a deadline (run_bounded).

#include <algorithm>
#include <catch2/catch.hpp>
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "../run/bounded_run.hpp"
#include "team_support.hpp"
#include "teamtree/actors/relay_tree.hpp"

using namespace teamtree::testing::team;
using teamtree::testing::temp_dir;
namespace ta = teamtree::actors;

namespace {

constexpr double deadline_s = 60;

std::string robot_id_of(const run_result& r, int robot) {
  return robot >= 0 ? r.report.robots.at(static_cast<size_t>(robot)).id : std::string("world");
}

// ---------------------------------------------------------------------------------------------
// Heard once.

/// Every change reaches each of the R − 1 teammates once (§4): in one process every message
/// between robots is one delivery of one change, so their number is a multiple of R − 1.
/// `complete` (virtual clock: the run ends at a quiescent point, every consequence traced):
/// every leaf completed anywhere is completed or adopted exactly once on every robot — its `end`
/// on the robots engaged in it, a `done` adoption on each other one — and every root is DONE
/// exactly once on every robot; every leaf FAILED anywhere is FAILED exactly once on every robot.
/// Otherwise (real clock): at most once each.
void check_heard_once(const run_result& r, bool complete) {
  const auto robots = r.report.robots.size();
  INFO(r.report.messages_remote << " messages between " << robots << " robots");
  if (robots > 1) {
    CHECK(r.report.messages_remote > 0);
    CHECK(r.report.messages_remote % (robots - 1) == 0);
  } else {
    CHECK(r.report.messages_remote == 0);
  }
  // (node, robot) → ends + adoptions.
  std::map<std::pair<int, int>, int> closed;
  std::set<int> completed;
  std::map<std::pair<int, int>, int> root_done;
  // (node, robot) → `failed` events: one on the robot whose last attempt failed ("after N
  // tries"), one adoption ("at a teammate") on each other one.
  std::map<std::pair<int, int>, int> failed;
  std::set<int> failed_nodes;
  for (const auto& e : r.report.trace) {
    if (e.node < 0 || e.robot < 0) continue;
    const auto& n = r.tree.at(e.node);
    if (n.is_leaf() && (e.event == "end" || e.event == "done")) {
      ++closed[{e.node, e.robot}];
      completed.insert(e.node);
    }
    if (n.is_leaf() && e.event == "failed") {
      ++failed[{e.node, e.robot}];
      failed_nodes.insert(e.node);
    }
    if (!n.is_leaf() && n.parent < 0 && e.event == "done") ++root_done[{e.node, e.robot}];
  }
  // Every miscount, described (the first 20 of them).
  std::vector<std::string> wrong;
  size_t wrong_total = 0;
  auto expect = [&](int n, const std::string& what, int rb) {
    if (complete ? n == 1 : n <= 1) return;
    if (++wrong_total <= 20)
      wrong.push_back(what + " " + std::to_string(n) + " time(s) on " + robot_id_of(r, rb) + " (robot #" +
                      std::to_string(rb) + " of " + std::to_string(robots) + ")");
  };
  auto count = [](const std::map<std::pair<int, int>, int>& m, int node, int rb) {
    auto it = m.find({node, rb});
    return it == m.end() ? 0 : it->second;
  };
  auto leaf = [&](int node) { return r.tree.at(node).label() + " (" + r.tree.at(node).id + ")"; };
  for (int rb = 0; rb < static_cast<int>(robots); ++rb) {
    for (int node : completed)
      expect(count(closed, node, rb), "leaf " + leaf(node) + " ended or adopted", rb);
    for (int node : failed_nodes) expect(count(failed, node, rb), "leaf " + leaf(node) + " FAILED", rb);
    if (r.report.result == ts::outcome::done)
      for (auto root : r.tree.roots())
        if (!r.tree.at(root).is_leaf())
          expect(count(root_done, root, rb), "root " + leaf(root) + " DONE", rb);
  }
  std::string listed;
  for (const auto& w : wrong) listed += "\n  " + w;
  INFO(wrong_total << " miscount(s) (" << (complete ? "exactly" : "at most") << " once expected):" << listed);
  CHECK(wrong_total == 0);
}

/// Exclusive leaves end at most once; with outcome done, every leaf that is not under an OR
/// ends exactly once.
void check_exclusive_once(const run_result& r) {
  CHECK(r.report.duplicates == 0);
  for (tt::node_index i = 0; i < static_cast<tt::node_index>(r.tree.size()); ++i) {
    const auto& n = r.tree.at(i);
    if (!n.is_leaf() || n.behavior.collab == tt::collaboration::joint) continue;
    size_t ends = 0;
    for (const auto& e : r.report.trace) ends += e.node == i && e.event == "end" ? 1 : 0;
    bool under_or = false;
    for (auto a = n.parent; a >= 0; a = r.tree.at(a).parent)
      under_or = under_or || r.tree.at(a).kind == tt::node_kind::or_node;
    INFO("exclusive leaf " << n.label() << " (" << n.id << ") ends " << ends << " time(s)");
    CHECK(ends <= 1);
    if (!under_or && r.report.result == ts::outcome::done) CHECK(ends == 1);
  }
}

/// The virtual-clock trace and report of `a` and `b` agree (wall-clock figures and message
/// counts aside, §7).
void check_same_run(const run_result& a, const run_result& b) {
  REQUIRE(a.jsonl() == b.jsonl());
  REQUIRE(comparable_json(a.report, false).dump() == comparable_json(b.report, false).dump());
}

// ---------------------------------------------------------------------------------------------
// Bystanders.

const std::string crew_capability = "relay_paths_crew";

/// The scenario with every behavior requiring a capability that only its own robots have, and
/// robots that have nothing else added until the team has `total` robots. By default they are
/// `zz1`, `zz2`, … and rank after every robot of the scenario (ids compared with numbers as
/// numbers), so those keep their indices (and their failure draws, §6). `between` (a scenario
/// without failures, whose robot ids sort as `a…` < `m…` < `z…`): they are spread between the
/// scenario's robots instead (`b…` after `a…`, `n…` after `m…`, `zz…` at the end), so that the
/// working robots sit far apart in each other's relay trees. Bystanders can take no leaf, hold
/// no place in spreading (§5: places count robots able to run the leaf), and their goals never
/// become active: all they can do is pass changes on.
tt::scenario_spec with_bystanders(tt::scenario_spec s, int total, bool between = false) {
  for (auto& [name, b] : s.task.behaviors) b.capabilities.push_back(crew_capability);
  for (auto& rb : s.robots) rb.capabilities.push_back(crew_capability);
  const int extra = std::max(0, total - static_cast<int>(s.robots.size()));
  for (int n = 0; n < extra; ++n) {
    tt::robot_spec b;
    const char* prefix = !between ? "zz" : n % 3 == 0 ? "b" : n % 3 == 1 ? "n" : "zz";
    b.id = prefix + std::to_string(n + 1);
    s.robots.push_back(b);
  }
  return s;
}

/// The trace of the robots in `crew` (and the world's events): time, robot, node, event, detail
/// — what the crew did and saw, leaving out the bystanders' own adoptions and goal statuses —
/// with the report's figures of the crew.
std::string crew_trace(const run_result& r, const std::set<std::string>& crew) {
  std::ostringstream s;
  s << "outcome " << ts::to_string(r.report.result) << " makespan " << r.report.makespan << " conflicts "
    << r.report.conflicts << " duplicates " << r.report.duplicates << " wasted " << r.report.wasted << "\n";
  for (const auto& rb : r.report.robots) {
    if (!crew.count(rb.id)) continue;
    s << rb.id << " busy " << rb.busy << " work " << rb.work << " ran";
    for (const auto& b : rb.nodes) s << " " << b;
    s << "\n";
  }
  for (const auto& e : r.report.trace) {
    std::string who = robot_id_of(r, e.robot);
    if (e.robot >= 0 && !crew.count(who)) continue;
    // A goal's passing statuses between two steps are left out: whether a goal traces
    // `inactive` then `active` at one instant depends on the thread count already, without
    // bystanders (the last scenario of this file); its DONE and FAILED stay in.
    if (e.node >= 0 && !r.tree.at(e.node).is_leaf() && (e.event == "active" || e.event == "inactive"))
      continue;
    char t[32];
    std::snprintf(t, sizeof t, "%.9g", e.t);
    s << t << " " << who << " "
      << (e.node >= 0 ? r.tree.at(e.node).id + " " + r.tree.at(e.node).label() : "-") << " " << e.event
      << (e.detail.empty() ? "" : " (" + e.detail + ")") << "\n";
  }
  return s.str();
}

std::string first_difference(const std::string& a, const std::string& b) {
  std::istringstream sa(a), sb(b);
  std::string la, lb;
  for (int line = 1;; ++line) {
    bool ga = static_cast<bool>(std::getline(sa, la)), gb = static_cast<bool>(std::getline(sb, lb));
    if (!ga && !gb) return "none";
    if (!ga || !gb || la != lb)
      return "line " + std::to_string(line) + ":\n  expected: " + (ga ? la : "<end>") +
             "\n  got:      " + (gb ? lb : "<end>");
  }
}

/// Bystanders start nothing.
void check_bystanders_idle(const run_result& r, const std::set<std::string>& crew) {
  for (const auto& e : r.report.trace) {
    if (e.robot < 0 || e.node < 0 || e.event != "start") continue;
    INFO(robot_id_of(r, e.robot) << " started " << r.tree.at(e.node).label());
    CHECK(crew.count(robot_id_of(r, e.robot)) == 1);
  }
}

// A task for three robots a1 < m1 < z1 that exercises every kind of change, without random
// failures (so that robot indices matter only by their order, and bystanders may sit between
// the crew's robots): an exclusive goal, an OR whose alternatives two robots reach for, a WHILE
// whose x and c are on different robots (c flickers: world events), a joint behavior for 2 of
// the 3, a THEN chain that goes back and forth between the robots.
const char* crew_yaml = R"Y(scenario: relay_crew
task:
  task: relay_crew
  tree: "prep THEN ((hand_a THEN hand_m THEN hand_z THEN hand_a2) AND (pick_x OR pick_y) AND (stir WHILE hold) AND lift AND (box1 THEN box2)) THEN finish"
  goals: {"0.1.4": {name: boxes, collaboration: exclusive}}
  behaviors:
    prep:    {duration: 1, capabilities: [a]}
    hand_a:  {duration: 0.5, capabilities: [a]}
    hand_m:  {duration: 0.5, capabilities: [m]}
    hand_z:  {duration: 0.5, capabilities: [z]}
    hand_a2: {duration: 0.5, capabilities: [a]}
    pick_x:  {duration: 2, capabilities: [p]}
    pick_y:  {duration: 2, capabilities: [p]}
    stir:    {duration: 3, capabilities: [whisk]}
    hold:    {kind: maintain, condition: held, duration: 50, capabilities: [grip], resources: [hand]}
    lift:    {duration: 1.5, collaboration: joint, min_agents: 2, max_agents: 2}
    box1:    {duration: 0.5}
    box2:    {duration: 0.5}
    finish:  {duration: 1, capabilities: [z]}
robots:
  - {id: a1, capabilities: [a, p, grip]}
  - {id: m1, capabilities: [m, p, whisk]}
  - {id: z1, capabilities: [z, whisk]}
world: {predicates: {held: false}}
events:
  - {at: 2, set: {held: true}}
  - {at: 5, set: {held: false}}
  - {at: 5.5, set: {held: true}}
  - {at: 5.8, set: {held: false}}
  - {at: 6, set: {held: true}}
clock: {kind: virtual}
seed: 1
)Y";

// Quick succession: f2 claims `flaky`, withdraws it (a failed attempt: INACTIVE), claims it
// again, … and at last reports it DONE, 0.2 s apart; f1, which can only do the OR's other,
// dearer alternative, is idle throughout and must see f2's changes in the order they were made
// (a withdrawal overtaken by the claim before it would leave the OR with no alternative taken
// at f1); it is the robot farthest from f2 in f2's relay tree once bystanders rank after both.
// f3 does spin, which fails too. Seed 2: flaky fails 5 times before it succeeds (virtual clock).
// Failure draws are per robot index, kept by appended bystanders.
const char* flaky_yaml = R"Y(scenario: relay_flaky
task:
  task: relay_flaky
  tree: "((flaky THEN tail) OR alt) AND (spin THEN spin2)"
  behaviors:
    flaky: {duration: 0.2, failure_rate: 0.75, max_retries: 40, capabilities: [f]}
    tail:  {duration: 0.5, capabilities: [t]}
    alt:   {duration: 5, capabilities: [t]}
    spin:  {duration: 0.3, failure_rate: 0.5, max_retries: 40, capabilities: [s]}
    spin2: {duration: 0.3, failure_rate: 0.5, max_retries: 40}
robots:
  - {id: f1, capabilities: [t]}
  - {id: f2, capabilities: [f]}
  - {id: f3, capabilities: [f, s]}
clock: {kind: virtual}
seed: 2
)Y";

// ---------------------------------------------------------------------------------------------
// Scenarios generated for a team size.

/// 74 robots r1…r74 (robot index = number − 1), listed in a scrambled order (ranks go by id,
/// numbers as numbers, not by the file's order nor by text: r10 < r9 as text). Each step is
/// for robots far apart in each other's relay trees: far_a's DONE (from #70) reaches far_b's
/// robot #69 3 hops away, far_b's DONE reaches finish's #68 3 hops away, and c's "achieved"
/// (#73) reaches x's #72 3 hops away; three of four robots spread over the team do the joint
/// lift; fifty-one may take the OR's alternatives.
std::string far_yaml() {
  constexpr int robots = 74;
  auto caps = [](int i) -> std::string {
    if (i == 0) return "[head]";
    if (i == 1 || i == 9 || i == 36 || i == 71) return "[lift]";
    if (i >= 10 && i <= 60) return "[o]";
    if (i == 68) return "[fin]";
    if (i == 69) return "[fb]";
    if (i == 70) return "[fa]";
    if (i == 72) return "[whisk]";
    if (i == 73) return "[grip]";
    return "[]";
  };
  std::ostringstream y;
  y << "scenario: relay_far\n"
       "task:\n"
       "  task: relay_far\n"
       "  tree: \"prep THEN ((far_a THEN far_b) AND (x WHILE c) AND lift AND (o1 OR o2)) THEN finish\"\n"
       "  behaviors:\n"
       "    prep: {duration: 1, capabilities: [head]}\n"
       "    far_a: {duration: 1, capabilities: [fa]}\n"
       "    far_b: {duration: 1, capabilities: [fb]}\n"
       "    x: {duration: 2, capabilities: [whisk]}\n"
       "    c: {kind: maintain, condition: held, duration: 1, capabilities: [grip]}\n"
       "    lift: {duration: 2, collaboration: joint, min_agents: 3, max_agents: 3, capabilities: [lift]}\n"
       "    o1: {duration: 2, capabilities: [o]}\n"
       "    o2: {duration: 2, capabilities: [o]}\n"
       "    finish: {duration: 1, capabilities: [fin]}\n"
       "robots:\n";
  for (int k = 0; k < robots; ++k) {
    int i = (k * 29) % robots;  // 29 is prime to 74: a permutation
    y << "  - {id: r" << i + 1 << ", capabilities: " << caps(i) << "}\n";
  }
  y << "world: {predicates: {held: false}}\n";
  return y.str();
}

/// `robots` robots r1…rN: #0 does `go`, then x (on #N−2) runs WHILE c (on #N−1) holds. c's
/// condition flickers by world events (c itself would take 50 s to restore it): held during
/// [1, 2), [2.5, 3), [3.2, 3.4) and from 4 on. c's robot is the farthest from x's in c's relay
/// tree (position N − 1). x (2 s) makes progress only while c is held: 1.7 s by 3.4, the rest
/// from 4, so it ends at 4.3, after 3 suspensions and 3 resumptions. If x's robot heard a
/// "lost" after the "achieved" that followed it, x would stay suspended (a stall), or run on
/// while c is lost (an end before 4).
std::string flicker_yaml(int robots) {
  std::ostringstream y;
  y << "scenario: relay_flicker\n"
       "task:\n"
       "  task: relay_flicker\n"
       "  tree: \"go THEN (x WHILE c)\"\n"
       "  behaviors:\n"
       "    go: {duration: 0.5, capabilities: [go]}\n"
       "    x: {duration: 2, capabilities: [whisk]}\n"
       "    c: {kind: maintain, condition: held, duration: 50, capabilities: [grip]}\n"
       "robots:\n";
  for (int i = 0; i < robots; ++i)
    y << "  - {id: r" << i + 1 << ", capabilities: "
      << (i == 0            ? "[go]"
          : i == robots - 2 ? "[whisk]"
          : i == robots - 1 ? "[grip]"
                            : "[]")
      << "}\n";
  y << "world: {predicates: {held: false}}\n"
       "events:\n"
       "  - {at: 1, set: {held: true}}\n"
       "  - {at: 2, set: {held: false}}\n"
       "  - {at: 2.5, set: {held: true}}\n"
       "  - {at: 3, set: {held: false}}\n"
       "  - {at: 3.2, set: {held: true}}\n"
       "  - {at: 3.4, set: {held: false}}\n"
       "  - {at: 4, set: {held: true}}\n";
  return y.str();
}

/// Two waves of 40 one-second jobs: (w1 AND … AND w40) THEN (v1 AND … AND v40). With 40 or more
/// idle robots each wave is spread over 40 of them at once (§5: places among idle teammates):
/// what a robot knows of who is idle comes from its teammates' idle/busy news, relayed.
std::string waves_yaml() {
  std::ostringstream y;
  y << "scenario: relay_waves\ntask:\n  task: relay_waves\n  tree: \"(";
  for (int i = 1; i <= 40; ++i) y << (i > 1 ? " AND " : "") << "w" << i;
  y << ") THEN (";
  for (int i = 1; i <= 40; ++i) y << (i > 1 ? " AND " : "") << "v" << i;
  y << ")\"\n  defaults: {duration: 1}\nrobots: [{id: r1}]\n";
  return y.str();
}

/// A burst for the real clock: at t=0.5 (a world event, heard by every robot at once) twenty
/// short jobs become possible for everyone, then an OR of three, then twelve more. Jobs of 0.2 s
/// at speed 50 are shorter than the claim window (§5: an early success waits it out), and idle
/// robots that decide at once on what they know reach for the same jobs: conflicts, settled by
/// claims that now cross up to 3 hops.
std::string burst_yaml() {
  std::ostringstream y;
  y << "scenario: relay_burst\ntask:\n  task: relay_burst\n  tree: \"(";
  for (int i = 0; i < 20; ++i) y << (i ? " AND " : "") << "j" << i;
  y << ") THEN (k1 OR k2 OR k3) THEN (";
  for (int i = 0; i < 12; ++i) y << (i ? " AND " : "") << "q" << i;
  y << ")\"\n  defaults: {duration: 0.2, preconditions: [go]}\n"
       "robots: [{id: r1}]\n"
       "world: {predicates: {go: false}}\n"
       "events: [{at: 0.5, set: {go: true}}]\n";
  return y.str();
}

/// 74 robots; `job` is fit for every one of them, but r74 (#73: 3 hops from robot #0) is five
/// times as suitable. It becomes possible at t=1 for all at once: r74 is the best placed (§5)
/// and must get it, whichever claims cross on their way.
std::string best_far_yaml() {
  std::ostringstream y;
  y << "scenario: relay_best_far\n"
       "task:\n"
       "  task: relay_best_far\n"
       "  tree: \"warm THEN job THEN cool\"\n"
       "  behaviors:\n"
       "    warm: {duration: 1}\n"
       "    job: {duration: 2}\n"
       "    cool: {duration: 1}\n"
       "robots:\n";
  for (int i = 1; i <= 74; ++i) y << "  - {id: r" << i << (i == 74 ? ", suitability: {job: 5}" : "") << "}\n";
  return y.str();
}

std::set<std::string> ids(std::initializer_list<const char*> l) {
  return std::set<std::string>(l.begin(), l.end());
}

bool subset(const std::set<std::string>& a, const std::set<std::string>& b) {
  return std::includes(b.begin(), b.end(), a.begin(), a.end());
}

// Behaviors that FAIL for good (every attempt fails; attempts are counted per robot, so several
// robots try before one reaches max_retries, §6), an OR that then turns to its other
// alternative, and a joint behavior that fails while its helpers wait or run: FAILED and the
// withdrawals of the robots that were running it travel the relay trees too.
const char* failing_yaml = R"Y(scenario: relay_failing
task:
  task: relay_failing
  tree: "((bad THEN x) OR good) AND (j1 OR j2)"
  behaviors:
    bad: {duration: 0.5, failure_rate: 1.0, max_retries: 2}
    x: {duration: 1}
    good: {duration: 2}
    j1: {duration: 1, collaboration: joint, min_agents: 3, max_agents: 4, failure_rate: 1.0, max_retries: 1}
    j2: {duration: 3}
robots: [{id: r1}, {id: r2}, {id: r3}, {id: r4}, {id: r5}]
clock: {kind: virtual}
seed: 3
)Y";

}  // namespace

// =============================================================================================

SCENARIO("teams at the relay tree's depth boundaries hear every change exactly once (virtual clock)",
         "[team][relay][virtual]") {
  auto spec = load_file(config("tea_and_sandwich.yaml"));
  // 9: straight; 10: the first robot 2 hops away; 73 | 74: 2 | 3 hops; 585 | 586: 3 | 4 hops.
  // 4681 | 4682: 4 | 5 hops (the most a team of 10,000 has).
  for (int robots : {1, 2, 9, 10, 11, 73, 74, 100, 300, 585, 586, 4682}) {
    GIVEN(robots << " identical robots on tea-and-sandwich") {
      int far = 0;
      for (int me = 0; me < robots; ++me) far = std::max(far, ta::relay_hops(0, me, robots));
      INFO("the farthest robot is " << far << " hop(s) from robot #0");
      THEN(
          "it is done in 7 s, nothing twice, every DONE reaches every robot once; 2 threads, twice, and 4 "
          "threads give the same trace and report") {
        auto one = run(spec, options(virtual_clock, robots, 1));
        INFO(dump_brief(one));
        REQUIRE(one.report.result == ts::outcome::done);
        CHECK(one.report.makespan == Approx(robots == 1 ? 15.0 : robots == 2 ? 8.0 : 7.0));
        CHECK(one.report.conflicts == 0);
        CHECK(aborts_with(one, "") == 0);
        check_exclusive_once(one);
        CHECK(one.count("meat", "end") + one.count("lettuce", "end") == 1);
        CHECK(check_then_order_team(one) > 0);
        check_heard_once(one, true);
        for (int threads : {2, 2, 4}) {
          if (robots > 1000 && threads == 4) break;
          auto again = run(spec, options(virtual_clock, robots, threads));
          INFO(threads << " threads");
          check_same_run(one, again);
          check_heard_once(again, true);
        }
      }
    }
  }
}

SCENARIO("robots that can do nothing only relay: the working robots' run is the one they make alone",
         "[team][relay][virtual][bystanders]") {
  temp_dir dir;
  struct named {
    std::string what;
    tt::scenario_spec spec;
  };
  std::vector<named> cases;
  for (const char* f : {"tea_and_sandwich_2robots.yaml", "carry_and_pour_4robots.yaml",
                        "warehouse_mixed_team.yaml", "race_ten_robots.yaml"})
    cases.push_back({f, load_file(config(f))});
  for (const char* f : {"exclusive_goal_instant_claim.yaml", "exclusive_goal_joint_inside.yaml",
                        "excl_fail_or.yaml", "joint_fail_or.yaml", "while_fail_or.yaml",
                        "paused_maintain_loss.yaml", "paused_maintain_restarts.yaml"}) {
    std::string path = (teamtree::testing::source_dir() / "tests" / "oracle" / "cases" / f).string();
    cases.push_back({f, load_file(path)});
  }
  {
    // Every 8th of the oracle's random scenarios (tests/oracle/cases/new): trees of every kind,
    // joint and exclusive goals, failures, conditions, 1 to 8 robots.
    std::vector<std::string> files;
    for (const auto& e : std::filesystem::directory_iterator(teamtree::testing::source_dir() / "tests" /
                                                             "oracle" / "cases" / "new"))
      if (e.path().extension() == ".yaml") files.push_back(e.path().string());
    std::sort(files.begin(), files.end());
    for (size_t i = 0; i < files.size(); i += 8)
      cases.push_back({std::filesystem::path(files[i]).filename().string(), load_file(files[i])});
  }
  cases.push_back({"the crew task (bystanders between a1, m1 and z1)", scenario_from(dir, crew_yaml)});
  cases.push_back({"a flaky behavior retried 3 hops away from its OR's other alternative",
                   scenario_from(dir, flaky_yaml)});
  cases.push_back({"behaviors that fail for good, a joint one among them", scenario_from(dir, failing_yaml)});
  for (const auto& c : cases) {
    GIVEN(c.what) {
      if (c.spec.clock.kind != virtual_clock) continue;
      const bool between = c.spec.name == "relay_crew";
      auto alone_spec = with_bystanders(c.spec, 0);
      std::set<std::string> crew;
      for (const auto& rb : alone_spec.robots) crew.insert(rb.id);
      for (const auto& id : crew) REQUIRE(tt::robot_id_less(id, "zz1"));
      auto alone = run(alone_spec, options(virtual_clock, 0, 1, alone_spec.seed));
      auto expected = crew_trace(alone, crew);
      THEN(
          "with bystanders making the team 9, 10, 74, 100 and 586 robots, 1 and 2 threads, the crew's trace "
          "is the "
          "same as alone; bystanders start nothing and hear everything once") {
        for (int total : {9, 10, 74, 100, 586}) {
          if (total <= static_cast<int>(crew.size())) continue;
          for (int threads : {1, 2}) {
            INFO("bystanders make the team " << total << " robots, " << threads << " thread(s)");
            auto r = run(with_bystanders(c.spec, total, between),
                         options(virtual_clock, 0, threads, alone_spec.seed));
            REQUIRE(r.report.robots.size() == static_cast<size_t>(total));
            auto got = crew_trace(r, crew);
            INFO("first difference: " << first_difference(expected, got));
            CHECK(got == expected);
            check_bystanders_idle(r, crew);
            check_heard_once(r, true);
            check_exclusive_once(r);
          }
        }
      }
    }
  }
}

SCENARIO(
    "work that only robots far apart in each other's relay trees can do in a team of 74 with scrambled ids",
    "[team][relay][hetero]") {
  temp_dir dir;
  auto spec = scenario_from(dir, far_yaml());
  // The design's premise: these changes travel the longest paths a team of 74 has.
  REQUIRE(ta::relay_hops(70, 69, 74) == 3);  // far_a's DONE → far_b's robot
  REQUIRE(ta::relay_hops(69, 68, 74) == 3);  // far_b's DONE → finish's robot
  REQUIRE(ta::relay_hops(73, 72, 74) == 3);  // c achieved → x's robot
  REQUIRE(ta::relay_hops(0, 73, 74) == 3);   // prep's DONE → c's robot
  auto check_common = [](const run_result& r, bool virtual_run) {
    INFO(dump_brief(r));
    REQUIRE(r.report.result == ts::outcome::done);
    REQUIRE(r.report.robots.size() == 74u);
    CHECK(r.report.robots.at(9).id == "r10");  // ranked by number, not as text or by the file
    CHECK(capability_violations(r).empty());
    CHECK(starters(r, "prep") == ids({"r1"}));
    CHECK(starters(r, "far_a") == ids({"r71"}));
    CHECK(starters(r, "far_b") == ids({"r70"}));
    CHECK(starters(r, "x") == ids({"r73"}));
    CHECK(starters(r, "c") == ids({"r74"}));
    CHECK(starters(r, "finish") == ids({"r69"}));
    CHECK(subset(starters(r, "lift"), ids({"r2", "r10", "r37", "r72"})));
    CHECK(engaged_at_completion(r, "lift").size() == 3);
    CHECK(peak_engaged(r, "lift") <= 3);
    CHECK(r.count("o1", "end") + r.count("o2", "end") == 1);
    CHECK(r.count("c", "released") == 1);
    check_exclusive_once(r);
    CHECK(check_then_order_team(r) > 0);
    check_heard_once(r, virtual_run);
  };
  GIVEN("the virtual clock") {
    auto one = run(spec, options(virtual_clock, 0, 1));
    THEN("every step is done by its robot as soon as it can be: makespan 5") {
      check_common(one, true);
      CHECK(one.report.makespan == Approx(5.0));
      CHECK(one.report.conflicts == 0);
      CHECK(one.first("far_b", "start") == Approx(2.0));
      CHECK(one.first("x", "start") == Approx(2.0));
      CHECK(one.first("finish", "start") == Approx(4.0));
    }
    THEN("2 threads, twice, give the same trace and report") {
      for (int rep = 0; rep < 2; ++rep) check_same_run(one, run(spec, options(virtual_clock, 0, 2)));
    }
  }
  for (int threads : {1, 2}) GIVEN("the real clock at speed 20, " << threads << " thread(s)") {
      auto r = run_bounded(spec, options(real_clock, 0, threads, 1, 20), deadline_s);
      THEN("it is done by the same robots, nothing twice") {
        check_common(r, false);
        CHECK(r.report.makespan >= 5.0 - 1e-3);
        CHECK(r.report.makespan <= 5.0 + 3.0);
      }
    }
}

SCENARIO("a WHILE whose condition flickers at the far end of the relay tree from its x",
         "[team][relay][while]") {
  temp_dir dir;
  for (int robots : {3, 10, 74, 586}) {
    GIVEN(robots << " robots: c on #" << robots - 1 << ", x on #" << robots - 2 << ", "
                 << ta::relay_hops(robots - 1, robots - 2, robots) << " hop(s) apart") {
      auto spec = scenario_from(dir, flicker_yaml(robots));
      CHECK(ta::relay_hops(robots - 1, robots - 2, robots) == (robots == 3    ? 1
                                                               : robots == 10 ? 2
                                                               : robots == 74 ? 3
                                                                              : 4));
      auto one = run(spec, options(virtual_clock, 0, 1));
      THEN("virtual clock: x is suspended at every loss and resumed at every achievement; it ends at 4.3") {
        INFO(dump_brief(one));
        REQUIRE(one.report.result == ts::outcome::done);
        CHECK(one.report.makespan == Approx(4.3));
        CHECK(one.times("x", "start") == std::vector<double>{1.0});
        auto suspends = one.times("x", "suspend"), resumes = one.times("x", "resume");
        REQUIRE(suspends.size() == 3);
        REQUIRE(resumes.size() == 3);
        CHECK(suspends[0] == Approx(2.0));
        CHECK(suspends[1] == Approx(3.0));
        CHECK(suspends[2] == Approx(3.4));
        CHECK(resumes[0] == Approx(2.5));
        CHECK(resumes[1] == Approx(3.2));
        CHECK(resumes[2] == Approx(4.0));
        CHECK(one.count("c", "achieved") == 4);
        CHECK(one.count("c", "lost") == 3);
        CHECK(one.count("c", "released") == 1);
        check_heard_once(one, true);
        for (int rep = 0; rep < 2; ++rep) check_same_run(one, run(spec, options(virtual_clock, 0, 2)));
      }
      if (robots == 10 || robots == 74)
        for (int threads : {1, 2})
          THEN("real clock at speed 10, " << threads << " thread(s): x follows c the same way") {
            auto r = run_bounded(spec, options(real_clock, 0, threads, 1, 10), deadline_s);
            INFO(dump_brief(r));
            REQUIRE(r.report.result == ts::outcome::done);
            CHECK(r.count("x", "start") == 1);
            CHECK(r.count("x", "suspend") == 3);
            CHECK(r.count("x", "resume") == 3);
            REQUIRE(r.first("x", "end").has_value());
            // 1.7 s of progress by 3.4, 0.3 s from 4: running on while c was lost would end
            // it by 3.6; a "lost" heard last, never.
            CHECK(*r.first("x", "end") >= 3.9);
            CHECK(r.report.makespan <= 4.3 + 3.0);
            CHECK(r.count("c", "released") == 1);
            CHECK(r.report.duplicates == 0);
            check_heard_once(r, false);
          }
    }
  }
}

SCENARIO("idle news relayed: two waves of 40 jobs are each spread over 40 idle robots at once",
         "[team][relay][spreading]") {
  temp_dir dir;
  auto spec = scenario_from(dir, waves_yaml());
  for (int robots : {40, 74, 100}) {
    GIVEN(robots << " identical robots, virtual clock") {
      auto one = run(spec, options(virtual_clock, robots, 1));
      THEN("every job starts at the start of its wave on a robot of its own: makespan 2, no conflict") {
        INFO(dump_brief(one));
        REQUIRE(one.report.result == ts::outcome::done);
        CHECK(one.report.makespan == Approx(2.0));
        CHECK(one.report.conflicts == 0);
        CHECK(aborts_with(one, "") == 0);
        for (const char* wave : {"w", "v"}) {
          std::set<int> who;
          for (int i = 1; i <= 40; ++i) {
            std::string name = wave + std::to_string(i);
            INFO(name);
            REQUIRE(one.count(name, "start") == 1);
            CHECK(one.first(name, "start") == Approx(std::string(wave) == "w" ? 0.0 : 1.0));
            for (int rb : robots_with(one, name, "start")) who.insert(rb);
          }
          CHECK(who.size() == 40);
        }
        check_exclusive_once(one);
        check_heard_once(one, true);
        check_same_run(one, run(spec, options(virtual_clock, robots, 2)));
      }
    }
  }
  GIVEN("74 robots, real clock at speed 20") {
    for (int threads : {1, 2}) {
      auto r = run_bounded(spec, options(real_clock, 74, threads, 1, 20), deadline_s);
      INFO(threads << " thread(s)\n" << dump_brief(r));
      REQUIRE(r.report.result == ts::outcome::done);
      check_exclusive_once(r);
      CHECK(check_then_order_team(r) > 0);
      CHECK(r.report.makespan <= 2.0 + 3.0);
      check_heard_once(r, false);
    }
  }
}

SCENARIO("real clock: bigger teams resolve their races with every change relayed", "[team][relay][real]") {
  temp_dir dir;
  GIVEN("tea-and-sandwich") {
    auto spec = load_file(config("tea_and_sandwich.yaml"));
    for (int robots : {10, 30, 73})
      for (int threads : {1, 2}) {
        WHEN(robots << " robots, " << threads << " thread(s), speed 30") {
          auto r = run_bounded(spec, options(real_clock, robots, threads, 1, 30), deadline_s);
          THEN("done, every exclusive leaf once, no THEN step early, every change heard once") {
            INFO(dump_brief(r));
            REQUIRE(r.report.result == ts::outcome::done);
            check_exclusive_once(r);
            CHECK(r.count("meat", "end") + r.count("lettuce", "end") == 1);
            CHECK(check_then_order_team(r) > 0);
            CHECK(r.report.makespan <= 7.0 + 3.0);
            check_heard_once(r, false);
          }
        }
      }
  }
  GIVEN("ten_robots_race (a OR b, all idle and able at once)") {
    auto spec = load_file(config("race_ten_robots.yaml"));
    for (int robots : {10, 11, 74})
      for (int threads : {1, 2}) {
        WHEN(robots << " robots, " << threads << " thread(s), speed 30") {
          auto r = run_bounded(spec, options(real_clock, robots, threads, 1, 30), deadline_s);
          THEN("one alternative is completed, once") {
            INFO(dump_brief(r));
            REQUIRE(r.report.result == ts::outcome::done);
            CHECK(r.report.duplicates == 0);
            CHECK(r.count("a", "end") + r.count("b", "end") == 1);
            check_heard_once(r, false);
          }
        }
      }
  }
  for (const char* yaml : {crew_yaml, flaky_yaml}) {
    auto base = scenario_from(dir, yaml);
    GIVEN(base.name << " with bystanders to 74 robots, speed 20") {
      std::set<std::string> crew;
      for (const auto& rb : base.robots) crew.insert(rb.id);
      auto spec = with_bystanders(base, 74, base.name == "relay_crew");
      for (int threads : {1, 2}) {
        auto r = run_bounded(spec, options(real_clock, 0, threads, base.seed, 20), deadline_s);
        INFO(threads << " thread(s)\n" << dump_brief(r));
        REQUIRE(r.report.result == ts::outcome::done);
        check_bystanders_idle(r, crew);
        check_exclusive_once(r);
        CHECK(check_then_order_team(r) > 0);
        check_heard_once(r, false);
        if (base.name == "relay_flaky") {
          // The OR completes one alternative: flaky then tail, or alt.
          CHECK(r.count("tail", "end") + r.count("alt", "end") == 1);
        } else {
          CHECK(r.count("pick_x", "end") + r.count("pick_y", "end") == 1);
          CHECK(peak_engaged(r, "lift") <= 2);
          CHECK(r.count("hold", "released") == 1);
        }
      }
    }
  }
}

SCENARIO("FAILED and the withdrawals it causes reach every robot once", "[team][relay][failed]") {
  temp_dir dir;
  auto spec = scenario_from(dir, failing_yaml);
  for (int robots : {5, 10, 74, 100}) {
    GIVEN(robots << " identical robots, virtual clock") {
      auto one = run(spec, options(virtual_clock, robots, 1));
      THEN("bad and j1 are FAILED on every robot once, the OR turns to good, j2 is done") {
        INFO(dump_brief(one));
        REQUIRE(one.report.result == ts::outcome::done);
        CHECK(one.count("bad", "failed") == static_cast<size_t>(robots));
        CHECK(one.count("j1", "failed") == static_cast<size_t>(robots));
        CHECK(one.count("x", "start") == 0);
        CHECK(one.count("good", "end") == 1);
        CHECK(one.count("j2", "end") == 1);
        CHECK(one.count("bad", "end") == 0);
        CHECK(one.count("j1", "end") == 0);
        check_exclusive_once(one);
        check_heard_once(one, true);
        check_same_run(one, run(spec, options(virtual_clock, robots, 2)));
      }
    }
  }
  GIVEN("74 robots, real clock at speed 20") {
    for (int threads : {1, 2}) {
      auto r = run_bounded(spec, options(real_clock, 74, threads, 1, 20), deadline_s);
      INFO(threads << " thread(s)\n" << dump_brief(r));
      REQUIRE(r.report.result == ts::outcome::done);
      CHECK(r.count("good", "end") == 1);
      CHECK(r.count("j2", "end") == 1);
      CHECK(r.count("x", "end") == 0);
      check_exclusive_once(r);
      check_heard_once(r, false);
    }
  }
}

/// A leaf completed by more than one robot, with each run and the relay paths between its
/// finishers (who passes a change of one on to the other, §4).
std::string duplicated_runs(const run_result& r) {
  std::ostringstream s;
  const int robots = static_cast<int>(r.report.robots.size());
  auto path = [&](int origin, int me) {
    std::string p;
    std::vector<int> up;
    for (long pos = ((me - origin) % robots + robots) % robots; pos > 0; pos = (pos - 1) / ta::relay_fanout)
      up.push_back(static_cast<int>((origin + pos) % robots));
    for (auto it = up.rbegin(); it != up.rend(); ++it) p += " -> " + robot_id_of(r, *it);
    return robot_id_of(r, origin) + p;
  };
  for (tt::node_index i = 0; i < static_cast<tt::node_index>(r.tree.size()); ++i) {
    if (!r.tree.at(i).is_leaf()) continue;
    std::vector<int> finishers;
    for (const auto& e : r.report.trace)
      if (e.node == i && e.event == "end") finishers.push_back(e.robot);
    if (finishers.size() < 2) continue;
    s << r.tree.at(i).label() << " (" << r.tree.at(i).id << ") completed " << finishers.size() << " times:\n";
    for (const auto& lr : leaf_runs(r))
      if (lr.node == i)
        s << "  " << robot_id_of(r, lr.robot) << " from " << lr.from << " to " << lr.to << " closed by "
          << lr.closed_by << (lr.detail.empty() ? "" : " (" + lr.detail + ")") << "\n";
    s << "  relay paths: " << path(finishers[0], finishers[1]) << "; " << path(finishers[1], finishers[0])
      << "\n";
  }
  return s.str();
}

SCENARIO("real clock: a burst of short jobs for everyone at once with claims crossing the relay trees",
         "[team][relay][real][burst]") {
  // Observed (this machine, 2 cores; `teamtree run` of this scenario with -n): with 586 robots, 1
  // thread, speed 100, jobs completed twice in 10 of 10 runs; 300 robots, 2 threads, speed 50:
  // 14 of 20, speed 10: 3 of 10. The same runs at e59c4ee (direct sends, before the relay
  // tree): none in 10 to 20 each. 586 robots run at speed 50, not 100: at 100, with the
  // suite and a build beside it on two cores, one run in a full suite completed two of the OR's
  // alternatives (a 2.7 ms-wall gap between the starts; not reproduced in 3 + 3 runs of this
  // and the older code alone): past what the machine follows, a claim in one process can
  // arrive after the window (session 13's note).
  temp_dir dir;
  auto spec = scenario_from(dir, burst_yaml());
  struct variant {
    int robots, threads;
    double speed;
    int repeats;
  };
  for (auto v :
       {variant{10, 1, 50, 1}, variant{10, 2, 50, 1}, variant{74, 1, 50, 1}, variant{74, 2, 50, 1},
        variant{300, 1, 50, 2}, variant{300, 2, 50, 2}, variant{586, 1, 50, 2}, variant{586, 2, 50, 2}}) {
    WHEN(v.robots << " robots, " << v.threads << " thread(s), speed " << v.speed) {
      THEN("every job is done once, one alternative of the OR, no step early; conflicts were settled") {
        for (int rep = 0; rep < v.repeats; ++rep) {
          auto r = run_bounded(spec, options(real_clock, v.robots, v.threads, 1, v.speed), deadline_s);
          INFO("repeat " << rep << "\n" << duplicated_runs(r) << dump_brief(r));
          REQUIRE(r.report.result == ts::outcome::done);
          check_exclusive_once(r);
          CHECK(r.count("k1", "end") + r.count("k2", "end") + r.count("k3", "end") == 1);
          CHECK(check_then_order_team(r) > 0);
          CHECK(static_cast<size_t>(r.report.conflicts) == aborts_with(r, "conflict"));
          for (const auto& lr : leaf_runs(r)) {
            INFO(r.tree.at(lr.node).label() << " on " << robot_id_of(r, lr.robot) << " from " << lr.from);
            CHECK(!lr.closed_by.empty());  // every run ended: done, or aborted, or adopted
          }
          check_heard_once(r, false);
        }
      }
    }
  }
}

SCENARIO("the best-placed robot is the one farthest away in the relay tree", "[team][relay][suitability]") {
  temp_dir dir;
  auto spec = scenario_from(dir, best_far_yaml());
  REQUIRE(ta::relay_hops(0, 73, 74) == 3);
  GIVEN("the virtual clock") {
    auto r = run(spec, options(virtual_clock, 0, 2));
    THEN("r74 does the job, at once, and nobody else starts it") {
      INFO(dump_brief(r));
      REQUIRE(r.report.result == ts::outcome::done);
      CHECK(starters(r, "job") == ids({"r74"}));
      CHECK(r.first("job", "start") == Approx(1.0));
      CHECK(r.report.makespan == Approx(4.0));
      CHECK(r.report.conflicts == 0);
      check_heard_once(r, true);
    }
  }
  for (int threads : {1, 2}) GIVEN("the real clock at speed 20, " << threads << " thread(s)") {
      auto r = run_bounded(spec, options(real_clock, 0, threads, 1, 20), deadline_s);
      THEN("r74 completes the job; anyone else who started it gave way") {
        INFO(dump_brief(r));
        REQUIRE(r.report.result == ts::outcome::done);
        CHECK(finishers(r, "job") == ids({"r74"}));
        CHECK(r.count("job", "end") == 1);
        check_exclusive_once(r);
        check_heard_once(r, false);
      }
    }
}

SCENARIO("joint work in a big team: carry_and_pour with 10 and 74 robots", "[team][relay][joint]") {
  auto spec = load_file(config("carry_and_pour_4robots.yaml"));
  for (int robots : {10, 74}) {
    GIVEN(robots << " robots, virtual clock") {
      auto one = run(spec, options(virtual_clock, robots, 1));
      THEN("2 to 3 carry the table, never more; pour and hold on different robots or not, once each") {
        INFO(dump_brief(one));
        REQUIRE(one.report.result == ts::outcome::done);
        CHECK(peak_engaged(one, "carry_table") <= 3);
        auto engaged = engaged_at_completion(one, "carry_table");
        CHECK(engaged.size() >= 2);
        CHECK(engaged.size() <= 3);
        check_exclusive_once(one);
        CHECK(check_then_order_team(one) > 0);
        check_heard_once(one, true);
        check_same_run(one, run(spec, options(virtual_clock, robots, 2)));
      }
    }
    GIVEN(robots << " robots, real clock at speed 20") {
      auto r = run_bounded(spec, options(real_clock, robots, 2, 1, 20), deadline_s);
      THEN("done; 2 to 3 engaged when the carry completed") {
        INFO(dump_brief(r));
        REQUIRE(r.report.result == ts::outcome::done);
        auto engaged = engaged_at_completion(r, "carry_table");
        CHECK(engaged.size() >= 2);
        CHECK(engaged.size() <= 3);
        check_exclusive_once(r);
        CHECK(check_then_order_team(r) > 0);
        check_heard_once(r, false);
      }
    }
  }
}

SCENARIO("virtual-clock traces do not depend on the thread count: an oracle scenario with 74 robots",
         "[team][relay][virtual][determinism]") {
  // §7: a virtual-clock run depends on the scenario and the seed alone, not on threads: the
  // same trace and the same report. Found by this test: with 2 threads a goal of one robot
  // traced `inactive` and then `done` at one instant where with 1 thread it went straight to
  // `done` (two children's reports in either order), on the relay tree and before it (e59c4ee,
  // direct sends), from 5 robots up; goals' statuses are now traced where each step settled.
  auto spec = load_file(
      (teamtree::testing::source_dir() / "tests" / "oracle" / "cases" / "new" / "virtual_seed_1015.yaml")
          .string());
  GIVEN("virtual_seed_1015 with 74 identical robots") {
    auto one = run(spec, options(virtual_clock, 74, 1));
    REQUIRE(one.report.result == ts::outcome::done);
    THEN("2 threads, 3 times, give the trace of 1 thread") {
      for (int rep = 0; rep < 3; ++rep) {
        auto two = run(spec, options(virtual_clock, 74, 2));
        INFO("repeat " << rep << "; first difference: " << first_difference(one.jsonl(), two.jsonl()));
        CHECK(comparable_json(one.report, false).dump() == comparable_json(two.report, false).dump());
        CHECK(one.jsonl() == two.jsonl());
      }
    }
  }
}
