// What a run's success waits for (docs/semantics.md §3 and §5): the claims it contested; with
// the real clock every teammate's answer to its own claim, and its parent's answer to its
// start; and the answers this copy gives.

#include <algorithm>

#include "leaf_state.hpp"

namespace teamtree::actors {

using task::node_status;

// Whether a success must wait: a claim this run contested still stands (its holder has not yet
// heard ours, or its withdrawal is on the way), a teammate has not yet answered our claim, our
// parent has not yet answered our start, or an OR above holds us (a teammate on another of its
// alternatives). Completing now could complete what a teammate completes too.
bool completion_open(const leaf_state& st) {
  if (!st.unanswered.empty() || st.hold) return true;
  if (!st.ctx->env->virtual_clock() && st.ctx->tree->at(st.me).parent >= 0 &&
      !start_answered(st.parent_seen, st.reports.active_since))
    return true;
  const auto& claims = st.peers.claims();
  return std::any_of(st.contested.begin(), st.contested.end(), [&](int r) {
    return std::any_of(claims.begin(), claims.end(), [&](const task::claim& c) { return c.robot == r; });
  });
}

// A teammate's claim on this exclusive behavior, new to us: answer it once it is handled, so
// that its run knows every claim of ours made before it.
bool wants_answer(const leaf_state& st, const peer_msg& m) {
  if (!st.ctx->answers_claims() || m.status != node_status::active || !is_exclusive(st)) return false;
  const auto& claims = st.peers.claims();
  return std::none_of(claims.begin(), claims.end(),
                      [&](const task::claim& c) { return c.robot == m.robot && c.since == m.since; });
}

void answer_claim(leaf_ptr self, const peer_msg& m) {
  self->state.ctx->answer(self, self->state.me, m.robot, m.since, self->state.links);
}

// A teammate answered our claim, or was lost: not waited for any more.
void drop_unanswered(leaf_state& st, int robot) {
  drop_robot_from(st.unanswered, robot);
}

}  // namespace teamtree::actors
