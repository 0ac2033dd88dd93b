#pragma once
// How a change reaches a team in one process: through a relay tree rooted at the robot it comes
// from, not from that robot to all (R − 1 sends by one actor, R − 1 deliveries).
//
// Robot `me` sits at position p = (me − origin) mod R of the tree rooted at `origin` (position
// 0); it passes the news on to the robots at positions k·p + 1 … k·p + k below R. Every robot
// hears a change once, from one robot, along a path that depends on (origin, me) only, so CAF's
// order between two actors holds per origin and destination as it did for direct sends. A robot
// sends at most k messages a change; the farthest robot is ⌈log_k((k − 1)·R + 1)⌉ − 1 hops away
// (R = 10,000, k = 8: 5 hops); the team still receives R − 1 messages a change, one each.

namespace teamtree::actors {

/// k: a robot passes a change on to at most this many teammates. Teams up to k + 1 robots hear
/// every change straight from its origin.
constexpr int relay_fanout = 8;

/// The fan-out of a run. With the virtual clock robots decide only when nothing is in flight, so
/// a change's hops change no outcome, and it travels the tree. With the real clock a robot
/// decides once its own wave has settled (at most 2 ms under steady traffic), and a claim or a
/// DONE still hops away lets it take or redo a teammate's job (586 robots at speed 100 did jobs
/// twice in every run through the tree): its origin tells every teammate itself, as a team in
/// one process did before the tree.
inline int relay_fanout_for(bool virtual_clock, int team_size) {
  return virtual_clock ? relay_fanout : team_size - 1;
}

/// Calls `f(robot)` for each teammate that robot `me` passes a change from `origin` on to.
template <class F>
void for_each_relay_target(int origin, int me, int team_size, F&& f, int fanout = relay_fanout) {
  if (team_size <= 1 || origin < 0 || origin >= team_size || me < 0 || me >= team_size) return;
  long p = ((static_cast<long>(me) - origin) % team_size + team_size) % team_size;
  for (long c = p * fanout + 1; c <= p * fanout + fanout && c < team_size; ++c)
    f(static_cast<int>((origin + c) % team_size));
}

/// Hops from `origin` to `me` in origin's relay tree (0 for the origin itself).
inline int relay_hops(int origin, int me, int team_size, int fanout = relay_fanout) {
  if (team_size <= 1) return 0;
  long p = ((static_cast<long>(me) - origin) % team_size + team_size) % team_size;
  int hops = 0;
  for (; p > 0; p = (p - 1) / fanout) ++hops;
  return hops;
}

}  // namespace teamtree::actors
