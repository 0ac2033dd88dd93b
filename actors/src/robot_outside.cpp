// The robot's side of controllers and people (docs/controller-protocol.md): a leaf carried out
// outside is eligible only while a controller serves it; a person's claim raises their
// suitability for that leaf; a person's page hears what is asked of them.

#include "robot_state.hpp"

namespace teamtree::actors {

namespace {
// A person's explicit choice outweighs any robot's suitability (docs/controller-protocol.md).
constexpr double person_claim_boost = 1e6;
}  // namespace

void attach_outside(robot_ptr self) {
  auto& st = self->state;
  auto* hub = st.cfg.hub;
  for (auto& l : st.leaves) {
    l.outside_kind = st.ctx->outside_kind(l.node);
    l.served = l.outside_kind.empty() || (hub && hub->serves(st.cfg.spec.id, l.outside_kind));
  }
  if (!hub) return;
  caf::weak_actor_ptr me = caf::actor_cast<caf::weak_actor_ptr>(self->ctrl());
  auto tell = [me](auto... xs) {
    if (auto strong = caf::actor_cast<caf::strong_actor_ptr>(me))
      caf::anon_send(caf::actor_cast<caf::actor>(strong), xs...);
  };
  hub->watch(st.cfg.spec.id, [tell] { tell(controllers_atom::value); });
  hub->on_claim(st.cfg.spec.id, [tell](const std::string& node) { tell(person_claim_atom::value, node); });
}

void refresh_served(robot_ptr self) {
  auto& st = self->state;
  for (auto& l : st.leaves)
    l.served = l.outside_kind.empty() || (st.cfg.hub && st.cfg.hub->serves(st.cfg.spec.id, l.outside_kind));
  changed(self);
  publish_person_state(self);
}

void on_person_claim(robot_ptr self, const std::string& node) {
  auto& st = self->state;
  task::node_index n = st.ctx->tree->find(node);
  if (st.leaf_of(n) < 0) return;
  auto& l = st.leaf(n);
  if (l.person_claimed) return;
  l.person_claimed = true;
  l.suitability *= person_claim_boost;
  st.ctx->trace(n, "claimed by a person", st.cfg.spec.id);
  changed(self);
}

void publish_person_state(robot_ptr self) {
  auto& st = self->state;
  if (!st.cfg.hub || !st.ctx->person) return;
  const auto& tree = *st.ctx->tree;
  task::value jobs = task::value::array();
  std::map<int, std::vector<std::string>> doing;
  for (const auto& l : st.leaves) {
    const auto& m = l.last;
    const bool finished = m.status == task::node_status::done || m.status == task::node_status::failed;
    if (m.phase != leaf_phase::idle) doing[st.cfg.index].push_back(tree.at(l.node).label());
    if (m.claims && !finished && m.phase == leaf_phase::idle && m.claim_robot != st.cfg.index)
      doing[m.claim_robot].push_back(tree.at(l.node).label());
    if (m.enabled && m.level > 0 && !finished && !m.claims && m.phase == leaf_phase::idle && l.capable &&
        l.served)
      jobs.push_back({{"node", tree.at(l.node).id},
                      {"behavior", tree.at(l.node).label()},
                      {"goal", tree.at(l.node).parent >= 0 ? tree.at(tree.at(l.node).parent).label() : ""}});
  }
  task::value team = task::value::array();
  for (size_t r = 0; r < st.cfg.team->size(); ++r) {
    task::value d = task::value::array();
    for (const auto& b : doing[static_cast<int>(r)]) d.push_back(b);
    team.push_back({{"robot", (*st.cfg.team)[r].id}, {"kind", (*st.cfg.team)[r].kind}, {"doing", d}});
  }
  task::value state{{"type", "state"},
                    {"robot", st.cfg.spec.id},
                    {"asks", st.cfg.hub->runs_of(st.cfg.spec.id)},
                    {"jobs", jobs},
                    {"team", team}};
  std::string text = state.dump();
  if (text == st.person_state) return;
  st.person_state = std::move(text);
  st.cfg.hub->publish_state(st.cfg.spec.id, state);
}

}  // namespace teamtree::actors
