#include <algorithm>
#include <chrono>

#include "robot_state.hpp"
#include "teamtree/actors/deadlines.hpp"

namespace teamtree::actors {

namespace {

// How long we wait for the team's state before going on without those missing.
std::chrono::steady_clock::duration state_deadline(const robot_state& st) {
  return std::max<std::chrono::steady_clock::duration>(
      quarantine_min, std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                          std::chrono::duration<double>(quarantine_factor * st.cfg.env->freeze_after_s)));
}

// Tells every leaf of this robot `m` (they hold back what the team's state may change).
template <class Message>
void tell_leaves(robot_ptr self, const Message& m) {
  auto& st = self->state;
  for (const auto& l : st.leaves) st.cfg.env->send(self, st.ctx->nodes[static_cast<size_t>(l.node)], m);
}

}  // namespace

// Frozen (SIGSTOP, a debugger) long enough that teammates may have counted us lost and taken
// our work: hold back every completion and start until each teammate has linked again and
// sent its state, or until the deadline (those missing are then presumed gone).
void on_frozen(robot_ptr self, double gap) {
  auto& st = self->state;
  st.ctx->trace(-1, "frozen", "for " + std::to_string(gap) + " s: waiting for the team's state");
  ++st.freezes;
  st.freeze_window = true;
  st.relinking = false;
  st.awaiting.clear();
  for (int r = 0; r < static_cast<int>(st.cfg.team->size()); ++r)
    if (r != st.cfg.index && !st.left.count(r)) st.awaiting.insert(r);
  // The world's state too: teammates that finished while we were frozen may have exited, and
  // only the world still knows their DONE (docs/semantics.md §8).
  st.awaiting_world = true;
  self->send(st.cfg.world_actor, world_subscribe_msg{caf::actor_cast<caf::actor>(self)});
  tell_leaves(self, quarantine_msg{std::vector<std::int32_t>(st.awaiting.begin(), st.awaiting.end())});
  self->send(st.cfg.driver, frozen_atom::value, gap);  // the driver has the link relink everyone
  self->delayed_send(self, state_deadline(st), quarantine_over_msg{true}, st.freezes);
}

// `force`: the deadline. It also frees leaves still waiting for the state of a teammate whose
// link ended the quarantine but that never sent it (that link had died while we were frozen):
// those missing at the deadline are presumed gone.
void end_quarantine(robot_ptr self, bool force) {
  auto& st = self->state;
  if (force) st.freeze_window = false;
  if (!force && st.awaiting_world) return;
  st.awaiting_world = false;
  bool held = st.cfg.env->quarantined() || st.relinking;
  if (!held && !force) return;
  st.cfg.env->end_quarantine();
  st.relinking = false;
  if (held)
    st.ctx->trace(-1, "resynced", force ? "deadline passed: going on without the teammates missing" : "");
  st.awaiting.clear();
  tell_leaves(self, quarantine_over_msg{force});
  changed(self);
}

void on_world_synced(robot_ptr self) {
  auto& st = self->state;
  st.world_synced = true;
  if (!st.awaiting_world) return;
  st.awaiting_world = false;
  if (st.awaiting.empty()) end_quarantine(self, false);
  changed(self);  // the start's wait for the world (no freeze) ends here
}

// Meeting the team, before go: what finished and what is held reaches us only after the
// links are made (the teammates' state) and the world has answered our subscription. The
// leaves wait for the first, the robot's decisions for the second.
void on_await_state(robot_ptr self, const await_state_msg& m) {
  auto& st = self->state;
  if (!st.world_synced) st.awaiting_world = true;
  if (m.robots.empty() && !st.awaiting_world) return;  // nobody and nothing to wait for
  if (!m.robots.empty()) tell_leaves(self, m);
  self->delayed_send(self, state_deadline(st), state_wait_over_atom::value);
}

void on_state_wait_over(robot_ptr self) {
  auto& st = self->state;
  // A freeze since (seen here, or only by another thread so far) has its own wait, deadline
  // and end; a leaf's release below holds back while the process is quarantined.
  if (st.freezes > 0 || st.cfg.env->quarantined()) return;
  st.awaiting_world = false;
  tell_leaves(self, quarantine_over_msg{true});
  changed(self);
}

}  // namespace teamtree::actors
