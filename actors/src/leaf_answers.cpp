// What a run's success waits for (docs/semantics.md §5): the claims it contested, and across
// processes every linked teammate's answer to its own claim; and the answers this copy gives.

#include <algorithm>

#include "leaf_state.hpp"

namespace teamtree::actors {

using task::node_status;

// Whether a success must wait: a claim this run contested still stands (its holder has not yet
// heard ours, or its withdrawal is on the way), or a teammate has not yet answered our claim.
// Completing now could complete what a teammate completes too.
bool completion_open(const leaf_state& st) {
  if (!st.unanswered.empty()) return true;
  const auto& claims = st.peers.claims();
  return std::any_of(st.contested.begin(), st.contested.end(), [&](int r) {
    return std::any_of(claims.begin(), claims.end(), [&](const task::claim& c) { return c.robot == r; });
  });
}

// A teammate's claim on this exclusive behavior, new to us, across processes: answer it once it
// is handled, so that its run knows every claim of ours made before it.
bool wants_answer(const leaf_state& st, const peer_msg& m) {
  if (!st.ctx->env->across_processes() || m.status != node_status::active || !is_exclusive(st)) return false;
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
  for (const auto& [r, node] : self->state.links.all())
    if (r == m.robot) send_answer(self, node, m.since);
}

// A teammate answered our claim, or was lost: not waited for any more.
void drop_unanswered(leaf_state& st, int robot) {
  st.unanswered.erase(std::remove(st.unanswered.begin(), st.unanswered.end(), robot), st.unanswered.end());
}

}  // namespace teamtree::actors
