#include "virtual_clock.hpp"

#include <algorithm>

namespace teamtree::sim {

using namespace teamtree::actors;

namespace {

void start_round(clock_ptr self) {
  auto& st = self->state;
  st.env->set_round(++st.round);
  st.now = clock_state::phase::deciding;
  st.to_act.clear();
  for (const auto& r : st.robots) st.env->send(self, r, decide_msg{st.round});
}

void deliver_next(clock_ptr self) {
  auto& st = self->state;
  // A blocking job still runs: time stands still until it ends (its result is then scheduled
  // at the world time it took, and may come before the next event).
  // Rounds at this instant go on meanwhile: what the job changes (a command's world writes)
  // starts a new round once it has settled.
  if (st.env->jobs() > 0) {
    st.now = clock_state::phase::events;
    return;
  }
  if (st.queue.empty()) {
    st.now = clock_state::phase::explaining;
    st.blocks.clear();
    for (const auto& r : st.robots) st.env->send(self, r, explain_msg{});
    return;
  }
  auto it = st.queue.begin();
  auto [at, kr, kn, token] = it->first;
  (void)kr, (void)kn;
  caf::actor target = it->second;
  st.index.erase({target.address(), token});
  st.queue.erase(it);
  st.env->set_virtual_now(at);
  st.now = clock_state::phase::events;
  st.env->send(self, target, timer_msg{token});
}

void on_quiescent(clock_ptr self) {
  auto& st = self->state;
  if (!st.env->settled()) return;  // a late notice: someone is busy again
  if (st.env->ended.load() && st.now != clock_state::phase::stopped) {
    // The task ended and its consequences have settled: time stops here.
    st.now = clock_state::phase::stopped;
    run_env::tell(self, st.driver, quiet_atom::value);
    return;
  }
  switch (st.now) {
    case clock_state::phase::events: {
      // More events at this same instant are delivered before anyone decides.
      double t = st.env->now();
      if (!st.queue.empty() && std::get<0>(st.queue.begin()->first) <= t) {
        deliver_next(self);
        return;
      }
      start_round(self);
      return;
    }
    case clock_state::phase::deciding:
      if (!st.to_act.empty()) {
        // The better-placed robot acts first, so that a job goes to it (§5: suitability).
        std::sort(st.to_act.begin(), st.to_act.end(), [](const auto& a, const auto& b) {
          return a.first != b.first ? a.first > b.first : a.second < b.second;
        });
        st.now = clock_state::phase::acting;
        st.acting = 0;
        st.env->send(self, st.robots[static_cast<size_t>(st.to_act[0].second)], act_msg{st.round});
      } else {
        deliver_next(self);
      }
      return;
    case clock_state::phase::acting:
      if (++st.acting < st.to_act.size()) {
        st.env->send(self, st.robots[static_cast<size_t>(st.to_act[st.acting].second)], act_msg{st.round});
        return;
      }
      start_round(self);
      return;
    case clock_state::phase::explaining:
      st.now = clock_state::phase::stopped;
      run_env::tell(self, st.driver, stalled_msg{st.blocks});
      return;
    case clock_state::phase::stopped:
      return;
  }
}

}  // namespace

actors::clock_api::behavior_type virtual_clock(clock_ptr self, run_env* env, std::vector<caf::actor> robots,
                                               caf::actor driver) {
  auto& st = self->state;
  st.env = env;
  st.robots = std::move(robots);
  st.driver = std::move(driver);
  return {
      [self](quiescent_atom) { on_quiescent(self); },
      [self](const schedule_msg& m) {
        auto g = self->state.env->guard(self);
        auto& st = self->state;
        clock_state::key k{m.at, m.key_robot, m.key_node, m.token};
        st.queue[k] = m.target;
        st.index[{m.target.address(), m.token}] = k;
      },
      [self](const unschedule_msg& m) {
        auto g = self->state.env->guard(self);
        auto& st = self->state;
        auto it = st.index.find({m.target.address(), m.token});
        if (it == st.index.end()) return;
        st.queue.erase(it->second);
        st.index.erase(it);
      },
      [self](const decided_msg& m) {
        auto g = self->state.env->guard(self);
        if (m.changed) self->state.to_act.emplace_back(m.score, m.robot);
      },
      [self](const explanation_msg& m) {
        auto g = self->state.env->guard(self);
        auto& st = self->state;
        st.blocks.insert(st.blocks.end(), m.blocks.begin(), m.blocks.end());
      },
  };
}

}  // namespace teamtree::sim
