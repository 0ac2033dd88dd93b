// What a run's success waits for (docs/semantics.md §3 and §5): the claims it contested; with
// the real clock every teammate's answer to its own claim, and its parent's answer to its
// start; and the answers this copy gives.

#include <algorithm>

#include "leaf_state.hpp"

namespace teamtree::actors {

using task::node_status;

// Whether a success must wait: a claim this run contested still stands (its holder has not yet
// heard ours, or its withdrawal is on the way), or a teammate has not yet answered our claim.
// Completing now could complete what a teammate completes too.
bool completion_open(const leaf_state& st) {
  if (!st.unanswered.empty()) return true;
  if (!st.ctx->env->virtual_clock() && st.ctx->tree->at(st.me).parent >= 0 &&
      !start_answered(st.parent_seen, st.reports.active_since))
    return true;
  const auto& claims = st.peers.claims();
  return std::any_of(st.contested.begin(), st.contested.end(), [&](int r) {
    return std::any_of(claims.begin(), claims.end(), [&](const task::claim& c) { return c.robot == r; });
  });
}

namespace {
// Whether claims are answered: across processes, and in one process with the real clock — a
// loaded machine runs a copy late, and its claim can come after a short run of ours has ended,
// as from another process. The virtual clock's robots decide at quiet points, where every
// claim has arrived.
bool claims_answered(const leaf_state& st) {
  const auto& env = *st.ctx->env;
  return env.across_processes() || (!env.virtual_clock() && st.ctx->directory);
}
}  // namespace

// The teammates whose answer a new claim of ours waits for: across processes every linked
// copy, in one process every teammate.
std::vector<int> claim_answerers(const leaf_state& st) {
  std::vector<int> out;
  if (st.ctx->env->across_processes()) {
    for (const auto& l : st.links.all()) out.push_back(l.first);
  } else if (claims_answered(st)) {
    for (int r = 0; r < st.ctx->team_size; ++r)
      if (r != st.ctx->robot) out.push_back(r);
  }
  return out;
}

// A teammate's claim on this exclusive behavior, new to us: answer it once it is handled, so
// that its run knows every claim of ours made before it.
bool wants_answer(const leaf_state& st, const peer_msg& m) {
  if (!claims_answered(st) || m.status != node_status::active || !is_exclusive(st)) return false;
  const auto& claims = st.peers.claims();
  return std::none_of(claims.begin(), claims.end(),
                      [&](const task::claim& c) { return c.robot == m.robot && c.since == m.since; });
}

// Tells the copy `to` that its claim of the run begun at `since` has reached us.
void send_answer(leaf_ptr self, const caf::actor& to, double since) {
  auto& st = self->state;
  st.ctx->env->send_remote(self, to, peer_ack_msg{st.me, st.ctx->robot, since});
}

void answer_claim(leaf_ptr self, const peer_msg& m) {
  auto& st = self->state;
  if (!st.ctx->env->across_processes()) {
    // In this process: straight to the claimant's copy (its claim came straight too).
    st.ctx->env->send_peer(self, st.ctx->directory->node(m.robot, st.me),
                           peer_ack_msg{st.me, st.ctx->robot, m.since});
    return;
  }
  for (const auto& [r, node] : st.links.all())
    if (r == m.robot) send_answer(self, node, m.since);
}

// A teammate answered our claim, or was lost: not waited for any more.
void drop_unanswered(leaf_state& st, int robot) {
  st.unanswered.erase(std::remove(st.unanswered.begin(), st.unanswered.end(), robot), st.unanswered.end());
}

}  // namespace teamtree::actors
