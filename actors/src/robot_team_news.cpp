// A robot's activity news (idle, working, holding): what it tells its team on a change, and
// what it makes of a teammate's. Idle robots take part in spreading ties (task/choice.hpp);
// across processes the stall watchdog also counts who works.
#include "robot_state.hpp"
#include "teamtree/actors/messages.hpp"
#include "teamtree/actors/relay_tree.hpp"

namespace teamtree::actors {

namespace {

// In this process: to the teammates this robot passes news about robot m.robot on to, along
// that robot's relay tree (relay_tree.hpp; every teammate when this robot is its origin and the
// clock is real).
void pass_on(robot_ptr self, const robot_state_msg& m) {
  auto& st = self->state;
  const auto& dir = st.cfg.directory;
  if (!dir) return;
  for_each_relay_target(
      m.robot, st.cfg.index, dir->robots(), [&](int r) { st.cfg.env->send_peer(self, dir->robot(r), m); },
      relay_fanout_for(st.cfg.env->virtual_clock(), dir->robots()));
}

}  // namespace

void tell_team(robot_ptr self, const robot_state_msg& m) {
  auto& st = self->state;
  pass_on(self, m);
  for (const auto& [r, a] : st.remote_robots) {
    (void)r;
    st.cfg.env->send_remote(self, a, m);
  }
}

bool takes_part(const robot_state& st, int r, robot_activity a) {
  return a == robot_activity::idle ||
         (a == robot_activity::starting && st.activity != robot_activity::starting &&
          st.ready_teammates.count(r));
}

void update_activity(robot_ptr self) {
  auto& st = self->state;
  if (st.activity == robot_activity::starting) return;  // until go: nothing runs yet
  robot_activity a = st.leaves_working > 0 ? robot_activity::working
                     : st.leaves_busy > 0  ? robot_activity::holding
                                           : robot_activity::idle;
  if (a == st.activity) return;
  if (a == robot_activity::working) st.cfg.env->working_robots.fetch_add(1);
  if (st.activity == robot_activity::working) st.cfg.env->working_robots.fetch_sub(1);
  bool idle_changed = (a == robot_activity::idle) != (st.activity == robot_activity::idle);
  st.activity = a;
  st.team.idle.set(static_cast<size_t>(st.cfg.index), a == robot_activity::idle);
  if (st.cfg.team->size() <= 1) return;
  // In one process the run counts workers itself, and teammates need only idle/busy.
  if (st.cfg.in_process_team) {
    if (idle_changed) tell_team(self, robot_state_msg{st.cfg.index, a});
    return;
  }
  // Across processes the watchdog needs every change, but a robot that stops working says so
  // only once it has decided and taken nothing new (decide): one going from job to job says
  // nothing, where its idle and busy news were half the messages between robot processes.
  if (a == robot_activity::working) announce_activity(self);
}

void announce_activity(robot_ptr self) {
  auto& st = self->state;
  if (st.activity == st.announced || st.activity == robot_activity::starting) return;
  st.announced = st.activity;
  tell_team(self, robot_state_msg{st.cfg.index, st.activity});
}

void on_teammate_state(robot_ptr self, const robot_state_msg& m) {
  auto& st = self->state;
  if (m.robot == st.cfg.index || !well_formed(m, static_cast<std::int32_t>(st.team.idle.size()))) return;
  pass_on(self, m);  // first, as a node passes on a peer's change
  auto& was = st.teammates[static_cast<size_t>(m.robot)];
  if (!st.cfg.in_process_team && was != m.activity) {
    // A team across processes: this process's watchdog counts its teammates' work too.
    if (m.activity == robot_activity::working) st.cfg.env->working_robots.fetch_add(1);
    if (was == robot_activity::working) st.cfg.env->working_robots.fetch_sub(1);
  }
  was = m.activity;
  st.team.idle.set(static_cast<size_t>(m.robot), takes_part(st, m.robot, m.activity));
  changed(self);
}

}  // namespace teamtree::actors
