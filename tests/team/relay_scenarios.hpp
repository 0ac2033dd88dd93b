#pragma once
// The scenarios of relay_paths.test.cpp.

#include <sstream>
#include <string>

namespace teamtree::testing::team::relay {

// A task for three robots a1 < m1 < z1 that exercises every kind of change, without random
// failures (so that robot indices matter only by their order, and bystanders may sit between
// the crew's robots): an exclusive goal, an OR whose alternatives two robots reach for, a WHILE
// whose x and c are on different robots (c flickers: world events), a joint behavior for 2 of
// the 3, a THEN chain that goes back and forth between the robots.
inline const char* crew_yaml = R"Y(scenario: relay_crew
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
inline const char* flaky_yaml = R"Y(scenario: relay_flaky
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
inline std::string far_yaml() {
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
inline std::string flicker_yaml(int robots) {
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
inline std::string waves_yaml() {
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
inline std::string burst_yaml() {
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
inline std::string best_far_yaml() {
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

// Behaviors that FAIL for good (every attempt fails; attempts are counted per robot, so several
// robots try before one reaches max_retries, §6), an OR that then turns to its other
// alternative, and a joint behavior that fails while its helpers wait or run: FAILED and the
// withdrawals of the robots that were running it travel the relay trees too.
inline const char* failing_yaml = R"Y(scenario: relay_failing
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

}  // namespace teamtree::testing::team::relay
