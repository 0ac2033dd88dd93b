#include "node_context.hpp"

#include <spdlog/spdlog.h>

namespace teamtree::actors {

bool node_context::remaining_matters(task::node_index i) const {
  for (task::node_index p = tree->at(i).parent; p >= 0; p = tree->at(p).parent)
    if (tree->at(p).kind == task::node_kind::or_node) return true;
  return false;
}

std::vector<int> node_context::answerers(const peer_links& links) const {
  std::vector<int> out;
  if (env->across_processes()) {
    for (const auto& l : links.all()) out.push_back(l.first);
  } else if (answers_claims()) {
    for (int r = 0; r < team_size; ++r)
      if (r != robot) out.push_back(r);
  }
  return out;
}

std::string node_context::robot_name(int index) const {
  if (team && index >= 0 && static_cast<size_t>(index) < team->size())
    return (*team)[static_cast<size_t>(index)].id;
  return "#" + std::to_string(index);
}

void node_context::trace(task::node_index node, std::string event, std::string detail) const {
  double t = env->now();
  env->last_progress.store(t);
  env->log().record(trace_event{t, env->round(), robot, node, std::move(event), std::move(detail), 0});
}

void node_context::enter_team(caf::event_based_actor* self) const {
  self->send(robot_actor, ready_atom::value);
}

bool node_context::well_formed_peer(task::node_index me, const peer_msg& m) const {
  if (m.robot == robot) return false;  // our own, come back (no path sends it)
  if (well_formed(m, me, team_size)) return true;
  spdlog::warn("robot {} node {}: dropped a malformed peer message (node #{}, robot #{})", robot_id,
               tree->at(me).id, m.node, m.robot);
  return false;
}

std::string node_context::outside_kind(task::node_index i) const {
  const auto& b = tree->at(i).behavior;
  if (b.kind != "external" && !(person && hub)) return "";
  return b.base.empty() ? b.name : b.base;
}

}  // namespace teamtree::actors
