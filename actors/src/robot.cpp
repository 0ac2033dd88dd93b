#include "teamtree/actors/robot.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>

#include "teamtree/actors/behavior_node.hpp"
#include "teamtree/actors/goal_node.hpp"
#include "teamtree/task/bounds.hpp"

namespace teamtree::actors {

using task::node_status;
using decide_now_atom = caf::atom_constant<caf::atom("tt_decide")>;

double suitability_for(const task::behavior_spec& b, const task::robot_spec& r,
                       const std::map<std::string, std::array<double, 2>>& objects) {
  auto o = r.suitability.find(b.name);
  double s = o != r.suitability.end() ? o->second : b.suitability;
  if (!b.object.empty() && r.position) {
    auto it = objects.find(b.object);
    if (it != objects.end()) {
      double dx = it->second[0] - (*r.position)[0], dy = it->second[1] - (*r.position)[1];
      s /= 1 + std::sqrt(dx * dx + dy * dy);
    }
  }
  return s;
}

namespace {

class view_adapter : public behaviors::world_view {
public:
  explicit view_adapter(const std::map<std::string, bool>& w) : w_(w) {}
  bool holds(const std::string& p) const override {
    auto it = w_.find(p);
    return it != w_.end() && it->second;
  }

private:
  const std::map<std::string, bool>& w_;
};

// Every leaf (for explanations, aligned with st.leaves), or only the wanted ones: enabled with
// a level and not finished, which the robot keeps track of so that a decision costs what is
// wanted, not the size of the tree.
std::vector<candidate> candidates(robot_state& st, bool wanted_only) {
  view_adapter view(st.world);
  std::vector<candidate> out;
  out.reserve(wanted_only ? st.wanted.size() : st.leaves.size());
  std::vector<size_t> all;
  if (!wanted_only) {
    all.resize(st.leaves.size());
    for (size_t i = 0; i < all.size(); ++i) all[i] = i;
  }
  for (size_t i : wanted_only ? std::vector<size_t>(st.wanted.begin(), st.wanted.end()) : all) {
    auto& l = st.leaves[i];
    const auto& spec = st.ctx->tree->at(l.node).behavior;
    candidate c;
    c.node = l.node;
    c.level = l.last.level;
    c.enabled = l.last.enabled;
    auto s = static_cast<node_status>(l.last.status);
    c.finished = s == node_status::done || s == node_status::failed;
    c.claimed = l.last.claimed;
    c.running = l.last.running || st.held.count(l.node);
    c.capable = l.capable;
    c.preconditions = !c.enabled || c.level <= 0 || c.finished || l.probe->preconditions_hold(spec, view);
    c.resources = &spec.resources;
    c.suitability = l.suitability;
    c.urgency = l.urgency;
    c.capabilities = &spec.capabilities;
    // A joint behavior the team cannot staff is not started (the stall report names it).
    if (spec.collab != task::collaboration::exclusive && l.able_in_team < spec.min_agents) c.capable = false;
    out.push_back(c);
  }
  return out;
}

// Robot-level state to the team, on change: idle robots take part in spreading ties.
template <class Self>
void tell_idle(Self* self) {
  auto& st = self->state;
  // Idle means no behavior confirmed running: a start the leaf refuses never makes news.
  bool idle = true;
  for (const auto& l : st.leaves) idle = idle && !l.last.running;
  if (idle == st.told_idle || st.cfg.team.size() <= 1) return;
  st.told_idle = idle;
  st.team.idle[static_cast<size_t>(st.cfg.index)] = idle;
  if (st.team_group) st.cfg.env->send_peers(self, st.team_group, static_cast<int>(st.cfg.team.size()), robot_idle_msg{st.cfg.index, idle});
  for (const auto& [r, a] : st.remote_robots) {
    (void)r;
    st.cfg.env->send_remote(self, a, robot_idle_msg{st.cfg.index, idle});
  }
}

void act(caf::stateful_actor<robot_state>* self, const std::vector<task::node_index>& chosen) {
  auto& st = self->state;
  std::vector<std::string> world_true;
  for (const auto& [p, v] : st.world)
    if (v) world_true.push_back(p);
  for (task::node_index n : chosen) {
    const auto& res = st.ctx->tree->at(n).behavior.resources;
    bool free = std::none_of(res.begin(), res.end(), [&](const std::string& r) { return st.busy_resources.count(r); });
    if (!free || st.held.count(n)) continue;
    if (st.held.empty()) st.cfg.env->busy_robots.fetch_add(1);
    st.held[n] = res;
    st.busy_resources.insert(res.begin(), res.end());
    // Decision latency: from the later of "this robot became free" and "this leaf became
    // wanted" to its start: the robot's reaction, not the time it waited for teammates.
    auto now = std::chrono::steady_clock::now();
    auto since = st.wanted_since.find(st.leaf_of[n]);
    std::optional<std::chrono::steady_clock::time_point> t0 = st.last_end;
    if (since != st.wanted_since.end() && (!t0 || since->second > *t0)) t0 = since->second;
    if (t0) {
      std::chrono::duration<double, std::micro> d = now - *t0;
      st.cfg.env->log().latency_us(d.count());
    }
    st.last_end.reset();
    st.cfg.env->send_node(self, st.ctx->nodes[static_cast<size_t>(n)],
                          start_msg{n, world_true, st.leaves[st.leaf_of[n]].suitability});
  }
}

void release(robot_state& st, task::node_index n) {
  auto it = st.held.find(n);
  if (it == st.held.end()) return;
  for (const auto& r : it->second) st.busy_resources.erase(r);
  st.held.erase(it);
  if (st.held.empty()) st.cfg.env->busy_robots.fetch_sub(1);
  st.last_end = std::chrono::steady_clock::now();
}

// Real clock: decide after the messages already queued have been handled.
void changed(caf::stateful_actor<robot_state>* self) {
  auto& st = self->state;
  if (st.cfg.env->virtual_clock() || st.decide_pending || st.ended) return;
  // Decide after what is already queued: siblings activated together arrive as a burst, and a
  // decision on the first alone would send a robot to the farther of two jobs.
  st.decide_pending = true;
  self->send(self, decide_now_atom::value);
}

void on_root_status(caf::stateful_actor<robot_state>* self, const status_msg& m) {
  auto& st = self->state;
  if (m.slot < 0 || static_cast<size_t>(m.slot) >= st.roots.size() || st.ended) return;
  st.roots[static_cast<size_t>(m.slot)] = static_cast<node_status>(m.status);
  bool all_done = std::all_of(st.roots.begin(), st.roots.end(), [](node_status s) { return s == node_status::done; });
  bool any_failed = std::any_of(st.roots.begin(), st.roots.end(), [](node_status s) { return s == node_status::failed; });
  if (!all_done && !any_failed) return;
  st.ended = true;
  st.cfg.env->ended.store(true);
  self->send(st.cfg.driver, task_end_msg{st.cfg.index, static_cast<std::uint8_t>(all_done ? 0 : 1),
                                         all_done ? std::string() : "task failed: " + m.fail_path});
}

}  // namespace

caf::behavior robot_actor(caf::stateful_actor<robot_state>* self, robot_config cfg) {
  auto& st = self->state;
  st.cfg = std::move(cfg);
  st.world = st.cfg.world;
  auto ctx = std::make_shared<node_context>();
  ctx->env = st.cfg.env;
  ctx->tree = st.cfg.tree;
  ctx->robot = st.cfg.index;
  ctx->robot_id = st.cfg.spec.id;
  ctx->speed = st.cfg.spec.speed;
  ctx->seed = st.cfg.seed;
  ctx->registry = st.cfg.registry;
  ctx->robot_actor = caf::actor_cast<caf::actor>(self);
  const auto& tree = *st.cfg.tree;
  auto measures = task::measure_all(tree);
  for (const auto& m : measures) ctx->total_work.push_back(m.total_work);
  if (st.cfg.team.empty()) st.cfg.team.push_back(st.cfg.spec);
  ctx->team_size = static_cast<int>(st.cfg.team.size());
  st.team.me = st.cfg.index;
  st.team.idle.assign(st.cfg.team.size(), true);
  for (const auto& r : st.cfg.team) st.team.capabilities.push_back(&r.capabilities);
  if (ctx->team_size > 1 && st.cfg.in_process_team) {
    // One group per node: the copies of that node on every robot of the team.
    auto& groups = self->system().groups();
    for (size_t i = 0; i < tree.size(); ++i) ctx->peer_groups.push_back(groups.get_local("teamtree/node/" + tree.nodes()[i].id));
    st.team_group = groups.get_local("teamtree/robots");
    self->join(st.team_group);
  }
  // Nodes are linked to the robot: a node that dies takes the robot down with its reason.
  ctx->nodes.resize(tree.size());
  st.ctx = ctx;
  for (size_t i = 0; i < tree.size(); ++i) {
    auto idx = static_cast<task::node_index>(i);
    const task::tree_node& n = tree.at(idx);
    if (n.is_leaf()) {
      ctx->nodes[i] = spawn_behavior_node(self, node_context_ptr(ctx), idx, st.cfg.world_actor);
      robot_leaf l;
      l.node = idx;
      l.last.node = idx;
      for (const auto& cap : n.behavior.capabilities)
        if (std::find(st.cfg.spec.capabilities.begin(), st.cfg.spec.capabilities.end(), cap) == st.cfg.spec.capabilities.end())
          l.missing_capabilities.push_back(cap);
      l.capable = l.missing_capabilities.empty();
      l.suitability = suitability_for(n.behavior, st.cfg.spec, st.cfg.objects);
      l.able_in_team = 0;
      for (const auto& r : st.cfg.team)
        l.able_in_team += std::all_of(n.behavior.capabilities.begin(), n.behavior.capabilities.end(), [&](const std::string& c) {
          return std::find(r.capabilities.begin(), r.capabilities.end(), c) != r.capabilities.end();
        });
      l.urgency = task::urgency(tree, idx, measures);
      l.probe = st.cfg.registry->create(n.behavior);  // kinds were checked before the run
      st.leaf_of[idx] = st.leaves.size();
      st.leaves.push_back(std::move(l));
    } else {
      ctx->nodes[i] = self->spawn<caf::linked>(goal_node, node_context_ptr(ctx), idx);
    }
  }
  st.roots.assign(tree.roots().size(), node_status::inactive);

  return {
      [self](const leaf_msg& m) {
        auto g = self->state.cfg.env->guard();
        auto& st = self->state;
        auto it = st.leaf_of.find(m.node);
        if (it == st.leaf_of.end()) return;
        auto& l = st.leaves[it->second];
        bool was_running = l.last.running;
        l.last = m;
        auto s = static_cast<node_status>(m.status);
        if (m.enabled && m.level > 0 && s != node_status::done && s != node_status::failed && !m.claimed) {
          if (st.wanted.insert(it->second).second) st.wanted_since[it->second] = std::chrono::steady_clock::now();
        } else {
          st.wanted.erase(it->second);
          st.wanted_since.erase(it->second);
        }
        if (!m.running && (was_running || st.held.count(m.node))) {
          // A start that the leaf refused also lands here: it reports not running.
          release(st, m.node);
        }
        if (m.running != was_running) tell_idle(self);
        changed(self);
      },
      [self](ready_atom) {
        auto& st = self->state;
        if (++st.ready_nodes == st.ctx->nodes.size()) self->send(st.cfg.driver, ready_atom::value);
      },
      [self](go_atom) {
        auto g = self->state.cfg.env->guard();
        auto& st = self->state;
        for (task::node_index r : st.ctx->tree->roots())
          st.cfg.env->send_node(self, st.ctx->nodes[static_cast<size_t>(r)], activation_msg{1.0, true});
      },
      [self](const status_msg& m) {
        auto g = self->state.cfg.env->guard();
        on_root_status(self, m);
      },
      [self](const world_update_msg& m) {
        auto g = self->state.cfg.env->guard();
        auto& st = self->state;
        st.world[m.predicate] = m.value;
        for (const auto& [n, res] : st.held) {
          (void)res;
          st.cfg.env->send(self, st.ctx->nodes[static_cast<size_t>(n)], m);
        }
        changed(self);
      },
      [self](const decide_msg& m) {
        auto g = self->state.cfg.env->guard();
        auto& st = self->state;
        st.chosen = st.ended ? std::vector<task::node_index>{} : choose(candidates(st, true), st.busy_resources, &st.team);
        (void)m;
        double best = 0;
        if (!st.chosen.empty()) {
          const auto& l = st.leaves[st.leaf_of[st.chosen.front()]];
          best = l.last.level * l.suitability;
        }
        st.cfg.env->send(self, st.cfg.env->clock(), decided_msg{st.cfg.index, !st.chosen.empty(), best});
      },
      [self](const act_msg&) {
        auto g = self->state.cfg.env->guard();
        auto& st = self->state;
        auto chosen = std::move(st.chosen);
        st.chosen.clear();
        act(self, chosen);
      },
      [self](decide_now_atom) {
        auto& st = self->state;
        // In one process the run counts what is in flight: wait (2 ms at most) until the wave
        // that triggered this decision has settled, so that siblings activated together are
        // weighed together.
        auto now = std::chrono::steady_clock::now();
        if (!st.first_change) st.first_change = now;
        if (!st.cfg.env->settled() && now - *st.first_change < std::chrono::milliseconds(2)) {
          self->delayed_send(self, std::chrono::microseconds(50), decide_now_atom::value);
          return;
        }
        st.first_change.reset();
        st.decide_pending = false;
        if (st.ended) return;
        act(self, choose(candidates(st, true), st.busy_resources, &st.team));
      },
      [self](const robot_idle_msg& m) {
        auto g = self->state.cfg.env->guard();
        auto& st = self->state;
        if (m.robot == st.cfg.index || m.robot < 0 || static_cast<size_t>(m.robot) >= st.team.idle.size()) return;
        if (!st.cfg.in_process_team && st.team.idle[static_cast<size_t>(m.robot)] != m.idle)
          st.cfg.env->busy_robots.fetch_add(m.idle ? -1 : 1);  // a team across processes: count them here
        st.team.idle[static_cast<size_t>(m.robot)] = m.idle;
        changed(self);
      },
      [self](directory_atom) { return self->state.ctx->nodes; },
      [self](halt_atom) {
        auto& st = self->state;
        st.ended = true;
        for (const auto& [n, res] : st.held) {
          (void)res;
          st.cfg.env->send(self, st.ctx->nodes[static_cast<size_t>(n)], abort_msg{n, "robot stopping"});
        }
      },
      [self](const team_link_msg& m) {
        auto g = self->state.cfg.env->guard();
        auto& st = self->state;
        if (m.robot < 0 || static_cast<size_t>(m.robot) >= st.cfg.team.size() || m.robot == st.cfg.index ||
            m.nodes.size() != st.ctx->nodes.size()) {
          // The link checked team and fingerprint already; a directory that does not fit is
          // bad input: named and dropped.
          spdlog::error("robot {}: dropped the node directory of robot #{} ({} nodes, this tree has {})",
                        st.cfg.spec.id, m.robot, m.nodes.size(), st.ctx->nodes.size());
          return;
        }
        st.remote_robots[m.robot] = m.robot_actor;
        for (size_t i = 0; i < m.nodes.size(); ++i)
          st.cfg.env->send(self, st.ctx->nodes[i], peer_link_msg{m.robot, m.nodes[i]});
        st.cfg.env->send_remote(self, m.robot_actor, robot_idle_msg{st.cfg.index, st.told_idle});
        st.ctx->trace(-1, "joined", st.cfg.team[static_cast<size_t>(m.robot)].id);
      },
      [self](const peer_lost_msg& m) {
        auto g = self->state.cfg.env->guard();
        auto& st = self->state;
        if (!st.remote_robots.erase(m.robot)) return;
        if (static_cast<size_t>(m.robot) < st.team.idle.size()) {
          if (!st.team.idle[static_cast<size_t>(m.robot)]) st.cfg.env->busy_robots.fetch_sub(1);
          st.team.idle[static_cast<size_t>(m.robot)] = true;  // lost: runs nothing of ours
        }
        for (const auto& n : st.ctx->nodes) st.cfg.env->send(self, n, m);
        st.ctx->trace(-1, m.finished ? "left" : "lost", st.cfg.team[static_cast<size_t>(m.robot)].id);
        changed(self);
      },
      [self](const explain_msg&) {
        auto g = self->state.cfg.env->guard();
        auto& st = self->state;
        auto cs = candidates(st, false);
        std::vector<std::vector<std::string>> pre(cs.size()), caps(cs.size());
        view_adapter view(st.world);
        for (size_t i = 0; i < cs.size(); ++i) {
          const auto& spec = st.ctx->tree->at(cs[i].node).behavior;
          for (const auto& p : spec.preconditions) {
            auto l = task::parse_literal(p);
            if (view.holds(l.predicate) != l.value) pre[i].push_back(p);
          }
          caps[i] = st.leaves[i].missing_capabilities;
        }
        std::vector<std::string> joint(cs.size());
        for (size_t i = 0; i < cs.size(); ++i) {
          const auto& spec = st.ctx->tree->at(cs[i].node).behavior;
          if (spec.collab == task::collaboration::exclusive) continue;
          if (st.leaves[i].able_in_team < spec.min_agents)
            joint[i] = "is a joint behavior short of agents: needs " + std::to_string(spec.min_agents) + ", the team has " +
                       std::to_string(st.leaves[i].able_in_team) + " able";
          else if (cs[i].running || cs[i].claimed)
            joint[i] = "is a joint behavior short of agents: needs " + std::to_string(spec.min_agents) + " engaged at once";
        }
        auto waits = explain_waits(cs, *st.ctx->tree, st.cfg.spec.id, pre, caps, joint);
        if (st.cfg.env->virtual_clock())
          st.cfg.env->send(self, st.cfg.env->clock(), explanation_msg{st.cfg.index, waits});
        else
          self->send(st.cfg.driver, explanation_msg{st.cfg.index, waits});
      },
  };
}

}  // namespace teamtree::actors
