// What a leaf tells, on every change of its state (behavior_node.cpp): its peer copies first
// (§4: a claim must reach them as early as possible), then its parent (the team view, §2), then
// its robot (what the arbiter needs). Each hears only what is news for it.
#include <utility>

#include "leaf_context.hpp"
#include "leaf_state.hpp"
#include "teamtree/actors/messages.hpp"

namespace teamtree::actors {

using task::node_status;

namespace {

// The level the arbiter sees: our parent's, plus what shared or joint peers add (§4).
double team_level(const leaf_state& st) {
  if (is_exclusive(st) || st.input.level <= 0) return st.input.level;
  return st.input.level + st.peers.level_sum();
}

leaf_phase phase_of(const leaf_state& st) {
  if (!st.running()) return leaf_phase::idle;
  if (st.phase == run_phase::confirming) return leaf_phase::working;
  if (st.impl_paused) return leaf_phase::paused;
  return st.run && st.run->pending() ? leaf_phase::working : leaf_phase::holding;
}

}  // namespace

std::string peer_reason(const leaf_state& st) {
  std::string r = !st.fail_reason.empty() ? st.fail_reason
                  : st.failures > 0       ? "failed " + std::to_string(st.failures) + " times"
                                          : std::string{};
  if (r.size() > max_peer_reason) r.resize(max_peer_reason);
  return r;
}

void report(leaf_ptr self, robot_word robot) {
  auto& st = self->state;
  const auto& ctx = *st.ctx;
  const task::tree_node& n = ctx.tree->at(st.me);
  // A withdrawal held while running (stale_withdrawal.hpp) applies once the run is over.
  if (st.withheld && !st.running()) st.input = *std::exchange(st.withheld, std::nullopt);
  // Peers first (§4): a claim must reach them as early as possible.
  node_status ps = st.running() ? node_status::active
                                : (st.status == node_status::active ? node_status::inactive : st.status);
  double pl = ps == node_status::active && !is_exclusive(st) ? st.input.level : 0;
  bool pa = ps == node_status::active && st.achieved;
  if (st.told.news(ps, pl, pa)) {
    peer_msg pm{st.me, ctx.robot, ps, pl, st.score, st.started_at, pa};
    if (ps == node_status::failed) pm.reason = peer_reason(st);
    ctx.tell_peers(self, std::move(pm), st.links);
  }

  task::child_view v;
  v.status = st.status;
  v.active_here = st.running();
  v.active_elsewhere =
      st.peers.claimed() && st.status != node_status::done && st.status != node_status::failed;
  // WHILE's "c is achieved" is team knowledge: here, or at a peer that maintains it.
  v.achieved = st.status != node_status::done && (st.achieved || st.peers.achieved());
  v.remaining = st.status == node_status::done ? 0 : n.behavior.duration;
  // Done while it ran here: the robot may go on next to it (task/between_steps.hpp).
  v.held_here = st.status == node_status::done && (st.last_view.active_here || st.last_view.held_here);
  if (v.status != st.last_view.status || v.active_here != st.last_view.active_here ||
      v.active_elsewhere != st.last_view.active_elsewhere || v.achieved != st.last_view.achieved ||
      (st.remaining_matters && v.remaining != st.last_view.remaining)) {
    st.last_view = v;
    auto seq = st.reports.next(v.active_here);
    auto m = status_of(ctx.slot_of(st.me), v, seq);  // a leaf's view never says progressed
    if (v.status == node_status::failed)
      m.fail_path = n.label() + "(" + n.id + "): " +
                    (!st.fail_reason.empty() ? st.fail_reason
                     : st.failures > 0       ? "failed " + std::to_string(st.failures) + " times"
                                             : "failed at a teammate");
    ctx.env->send_node(self, ctx.parent_of(st.me), std::move(m));
  }
  if (robot == robot_word::now) tell_robot(self, false);
}

void tell_robot(leaf_ptr self, bool asked) {
  auto& st = self->state;
  const auto& ctx = *st.ctx;
  const task::tree_node& n = ctx.tree->at(st.me);
  leaf_msg l;
  l.node = st.me;
  l.level = team_level(st);
  l.enabled = st.input.enabled;
  l.status = st.status;
  l.phase = phase_of(st);
  l.order = st.order;
  if (is_exclusive(st)) {
    auto s = st.peers.summary();
    l.claims = s.any;
    l.claim_score = s.strongest.score;
    l.claim_robot = s.strongest.robot;
    l.claim_since = s.oldest_since;
  } else {
    l.engaged = static_cast<std::int32_t>(st.peers.claims().size());
    l.full = l.engaged >= n.behavior.max_agents;
  }
  // The arbiter needs a level only while the leaf is enabled: a later THEN step's level (it
  // sees the task coming), even whether it has one, is no news for it. A stall's explanation
  // names the leaves that wait, with a level and not enabled: the robot asks for them then.
  const leaf_msg& o = st.last_leaf;
  bool level_news = l.level != o.level && (l.enabled || o.enabled);
  l.answers_ask = asked;
  if (asked || !st.leaf_reported || level_news || l.enabled != o.enabled || l.status != o.status ||
      l.phase != o.phase || l.order != o.order || l.full != o.full || l.engaged != o.engaged ||
      l.claims != o.claims || l.claim_score != o.claim_score || l.claim_robot != o.claim_robot ||
      l.claim_since != o.claim_since) {
    st.leaf_reported = true;
    st.last_leaf = l;
    ctx.env->send_node(self, ctx.robot_actor, l);
  }
}

}  // namespace teamtree::actors
