#include "teamtree/actors/robot.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <set>

#include "behavior_node.hpp"
#include "goal_node.hpp"
#include "node_context.hpp"
#include "peer_courier.hpp"
#include "robot_state.hpp"
#include "teamtree/actors/deadlines.hpp"
#include "teamtree/actors/messages.hpp"
#include "teamtree/task/bounds.hpp"
#include "teamtree/task/choice.hpp"
#include "teamtree/task/peers.hpp"

namespace teamtree::actors {

using task::node_status;
using decide_now_atom = caf::atom_constant<caf::atom("tt_decide")>;

// Real clock: decide once the run has no consequence in flight — siblings activated together
// arrive as a burst, and a decision on the first alone would send a robot to the farther of two
// jobs; a teammate's news (its claim, its idle state) and the world's answer to a write come in
// before the choice too. The handler that makes the run quiet tells the robot
// (run_env::notify_when_settled), after every message queued before. In one process the robot
// asks at once: at a change the run is never quiet (the message being handled is in flight),
// and a message to itself first was one of the eight of a chain step. Across processes it
// first lets the messages already queued be handled (decide_now), as before: teammates' claims
// are not counted in flight there, so the quiet point need not come after them (64 processes
// measured no difference either way through the noise, so the older order stays).
void changed(robot_ptr self) {
  auto& st = self->state;
  if (st.cfg.env->virtual_clock() || st.decide_pending || st.ended) return;
  st.decide_pending = true;
  if (st.cfg.env->across_processes())
    self->send(self, decide_now_atom::value);
  else
    st.cfg.env->notify_when_settled(caf::actor_cast<caf::actor>(self));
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
std::vector<task::candidate> candidates(robot_state& st, bool wanted_only) {
  view_adapter view(st.world);
  std::vector<task::candidate> out;
  out.reserve(wanted_only ? st.wanted.size() : st.leaves.size());
  std::vector<size_t> places;
  if (wanted_only) {
    places.assign(st.wanted.begin(), st.wanted.end());
  } else {
    places.resize(st.leaves.size());
    for (size_t i = 0; i < places.size(); ++i) places[i] = i;
  }
  double now = st.cfg.env->now();
  double window = st.cfg.env->claim_window();
  for (size_t i : places) {
    auto& l = st.leaves[i];
    const auto& spec = st.ctx->tree->at(l.node).behavior;
    task::candidate c;
    c.node = l.node;
    c.level = l.last.level;
    c.enabled = l.last.enabled;
    c.finished = l.last.status == node_status::done || l.last.status == node_status::failed;
    c.suitability = l.suitability;
    if (spec.collab == task::collaboration::exclusive) {
      task::claims_summary claims{l.last.claims, task::rank{l.last.claim_score, l.last.claim_robot},
                                  l.last.claim_since};
      c.claimed = !task::may_contest(claims, task::rank{c.score(), st.cfg.index}, now, window);
    } else {
      c.claimed = l.last.full;
      c.slots = std::max(1, spec.min_agents - l.last.engaged);
    }
    c.running = l.last.phase != leaf_phase::idle || st.held.count(l.node);
    c.capable = l.capable && l.served;
    c.spread = l.outside_kind.empty();
    c.preconditions = !c.enabled || c.level <= 0 || c.finished || l.probe->preconditions_hold(spec, view);
    c.resources = &spec.resources;
    c.urgency = l.urgency;
    c.spec = &spec;
    // A joint behavior the team cannot staff is not started (the stall report names it).
    if (spec.collab != task::collaboration::exclusive && l.able_in_team < spec.min_agents) c.capable = false;
    out.push_back(c);
  }
  return out;
}

// The starts it ordered.
int act(robot_ptr self, const std::vector<task::node_index>& chosen) {
  int ordered = 0;
  auto& st = self->state;
  std::vector<std::string> world_true;
  for (const auto& [p, v] : st.world)
    if (v) world_true.push_back(p);
  for (task::node_index n : chosen) {
    const auto& res = st.ctx->tree->at(n).behavior.resources;
    bool free = std::none_of(res.begin(), res.end(),
                             [&](const std::string& r) { return st.busy_resources.count(r); });
    if (!free || st.held.count(n)) continue;
    st.held[n] = robot_state::hold{res, ++st.orders};
    st.busy_resources.insert(res.begin(), res.end());
    // Decision latency: from the later of "this robot became free" and "this leaf became
    // wanted" to its start: the robot's reaction, not the time it waited for teammates.
    auto now = std::chrono::steady_clock::now();
    auto since = st.wanted_since.find(static_cast<size_t>(st.leaf_of(n)));
    std::optional<std::chrono::steady_clock::time_point> t0 = st.last_end;
    if (since != st.wanted_since.end() && (!t0 || since->second > *t0)) t0 = since->second;
    if (t0) {
      std::chrono::duration<double, std::micro> d = now - *t0;
      st.cfg.env->log().latency_us(d.count());
    }
    st.last_end.reset();
    ++ordered;
    st.cfg.env->send_node(self, st.ctx->nodes[static_cast<size_t>(n)],
                          start_msg{n, st.orders, world_true, st.leaf(n).suitability, st.values});
  }
  return ordered;
}

void release(robot_state& st, task::node_index n) {
  auto it = st.held.find(n);
  if (it == st.held.end()) return;
  for (const auto& r : it->second.resources) st.busy_resources.erase(r);
  st.held.erase(it);
  st.last_end = std::chrono::steady_clock::now();
}

void decide(robot_ptr self) {
  auto& st = self->state;
  st.decide_pending = false;
  // After a freeze, or at the start: nothing new before the team's state.
  if (st.ended || st.cfg.env->quarantined() || st.relinking || st.awaiting_world) return;
  int ordered =
      act(self, task::choose(candidates(st, true), st.busy_resources, &st.team, st.ctx->tree.get()));
  let_go_elsewhere(self);
  // A start is told by its leaf's confirmation; a refused one brings the robot back here.
  if (ordered == 0 && !st.cfg.in_process_team) announce_activity(self);
}

void on_root_status(robot_ptr self, const status_msg& m) {
  auto& st = self->state;
  if (m.slot < 0 || static_cast<size_t>(m.slot) >= st.roots.size() || st.ended) return;
  st.roots[static_cast<size_t>(m.slot)] = m.status;
  bool all_done =
      std::all_of(st.roots.begin(), st.roots.end(), [](node_status s) { return s == node_status::done; });
  bool any_failed =
      std::any_of(st.roots.begin(), st.roots.end(), [](node_status s) { return s == node_status::failed; });
  if (!all_done && !any_failed) return;
  st.ended = true;
  st.cfg.env->ended.store(true);
  self->send(st.cfg.driver, task_end_msg{st.cfg.index, all_done ? task_outcome::done : task_outcome::failed,
                                         all_done ? std::string() : "task failed: " + m.fail_path});
}

// What blocks each wanted leaf on this robot, for the team's stall report.
std::vector<task::leaf_block> explain(robot_state& st) {
  auto cs = candidates(st, false);
  std::vector<std::vector<std::string>> pre(cs.size()), caps(cs.size());
  std::vector<std::string> joint(cs.size()), busy_with(cs.size()), stuck(cs.size()), unserved(cs.size());
  view_adapter view(st.world);
  for (size_t i = 0; i < cs.size(); ++i) {
    const auto& spec = st.ctx->tree->at(cs[i].node).behavior;
    for (const auto& p : spec.preconditions) {
      auto l = task::parse_literal(p);
      if (view.holds(l.predicate) != l.value) pre[i].push_back(p);
    }
    caps[i] = st.leaves[i].missing_capabilities;
    if (!st.leaves[i].served) unserved[i] = st.leaves[i].outside_kind;
    // Running with nothing pending: a condition that never comes, a behavior that makes no
    // progress. (A maintenance behavior holding its condition does its job.)
    if (st.leaves[i].last.phase == leaf_phase::holding && spec.kind != "maintain")
      stuck[i] = spec.kind == "condition" ? "condition '" + spec.condition + "'"
                                          : "something outside the team (nothing pending)";
    for (const auto& [n, h] : st.held) {
      const auto& res = h.resources;
      bool overlap = std::any_of(res.begin(), res.end(), [&](const std::string& r) {
        return std::find(spec.resources.begin(), spec.resources.end(), r) != spec.resources.end();
      });
      if (overlap)
        busy_with[i] += (busy_with[i].empty() ? "" : ", ") + st.ctx->tree->at(n).label() + " (" +
                        st.ctx->tree->at(n).id + ")";
    }
    if (spec.collab == task::collaboration::exclusive) continue;
    if (st.leaves[i].able_in_team < spec.min_agents)
      joint[i] = "needs " + std::to_string(spec.min_agents) + ", the team has " +
                 std::to_string(st.leaves[i].able_in_team) + " able";
    else if (st.leaves[i].last.phase == leaf_phase::paused || cs[i].claimed)
      joint[i] = "needs " + std::to_string(spec.min_agents) + " engaged at once";
  }
  return task::blocks_of(cs, st.cfg.index, pre, caps, joint, busy_with, stuck, unserved);
}

void send_explanations(robot_ptr self) {
  auto& st = self->state;
  const auto blocks = explain(st);  // the same for each explanation owed
  for (; st.explanations_owed > 0; --st.explanations_owed) {
    explanation_msg m{st.cfg.index, blocks};
    if (st.cfg.env->virtual_clock())
      st.cfg.env->send(self, st.cfg.env->clock(), std::move(m));
    else
      self->send(st.cfg.driver, std::move(m));
  }
}

void on_leaf(robot_ptr self, const leaf_msg& m) {
  auto& st = self->state;
  const int at = st.leaf_of(m.node);
  if (at < 0) return;
  const auto place = static_cast<size_t>(at);
  auto& l = st.leaves[place];
  st.leaves_working += (m.phase == leaf_phase::working) - (l.last.phase == leaf_phase::working);
  st.leaves_busy += (m.phase != leaf_phase::idle) - (l.last.phase != leaf_phase::idle);
  l.last = m;
  bool finished = m.status == node_status::done || m.status == node_status::failed;
  if (m.enabled && m.level > 0 && !finished && !m.full) {
    if (st.wanted.insert(place).second) st.wanted_since[place] = std::chrono::steady_clock::now();
  } else {
    st.wanted.erase(place);
    st.wanted_since.erase(place);
  }
  bool running = m.phase != leaf_phase::idle;
  auto h = st.held.find(m.node);
  bool refused = false;
  if (!running && h != st.held.end() && m.order >= h->second.order) {
    // Ended, or a start that the leaf refused (it has seen the order and runs nothing).
    refused = !h->second.ran && m.status != node_status::done;
    release(st, m.node);
    if (m.status == node_status::done) st.finished_here.push_back({m.node});
  } else if (running && h == st.held.end()) {
    // Running without a hold (it should not happen): hold its resources, as they are used.
    const auto& res = st.ctx->tree->at(m.node).behavior.resources;
    st.held[m.node] = robot_state::hold{res, m.order, true};
    st.busy_resources.insert(res.begin(), res.end());
  } else if (running) {
    h->second.ran = true;
  }
  if (running) settle_finished(st, m.node);
  // A refused start no longer keeps what it was to go on next to.
  if (refused) let_go_elsewhere(self);
  update_activity(self);
  changed(self);
  if (m.answers_ask && st.asks_out > 0 && --st.asks_out == 0) send_explanations(self);
}

caf::behavior robot_actor(robot_ptr self, robot_config cfg) {
  auto& st = self->state;
  st.cfg = std::move(cfg);
  st.world = st.cfg.world;
  for (const auto& [name, v] : st.cfg.values) st.values[name] = v.dump();
  auto ctx = std::make_shared<node_context>();
  ctx->env = st.cfg.env;
  ctx->tree = st.cfg.tree;
  ctx->robot = st.cfg.index;
  ctx->robot_id = st.cfg.spec.id;
  ctx->speed = st.cfg.spec.speed;
  ctx->seed = st.cfg.seed;
  ctx->registry = st.cfg.registry;
  ctx->hub = st.cfg.hub;
  ctx->person = st.cfg.spec.kind == "human";
  ctx->robot_actor = caf::actor_cast<caf::actor>(self);
  const auto& tree = *st.cfg.tree;
  auto measures = task::measure_all(tree);
  ctx->initial_remaining = task::initial_remaining(tree);
  if (!st.cfg.team || st.cfg.team->empty())
    st.cfg.team = std::make_shared<const std::vector<task::robot_spec>>(1, st.cfg.spec);
  ctx->team_size = static_cast<int>(st.cfg.team->size());
  ctx->team = st.cfg.team;
  if (!st.cfg.able_in_team)
    st.cfg.able_in_team = std::make_shared<const std::vector<int>>(task::able_in_team(tree, *st.cfg.team));
  st.team.me = st.cfg.index;
  // Teammates in other processes are not available until they link (they then say what they
  // do); a lost one is not available either: it must not hold a place in spreading ties.
  st.team.idle.assign(st.cfg.team->size(), st.cfg.in_process_team);
  st.team.idle.set(static_cast<size_t>(st.cfg.index), true);
  st.teammates.assign(st.cfg.team->size(), robot_activity::idle);
  // Across processes a robot meets its team before it works (the driver's join wait): until
  // then teammates must not leave it a job in spreading (a robot still waiting for one slow
  // link held pour for the whole join timeout while five idle teammates deferred to it).
  if (!st.cfg.in_process_team) st.activity = robot_activity::starting;
  st.team.robots = st.cfg.team.get();
  st.team.objects = &st.cfg.objects;
  if (!st.cfg.ranking)
    st.cfg.ranking =
        std::make_shared<const task::team_ranking>(task::rank_team(tree, *st.cfg.team, st.cfg.objects));
  st.team.ranking = st.cfg.ranking.get();
  if (ctx->team_size > 1 && st.cfg.in_process_team && st.cfg.directory) {
    ctx->directory = st.cfg.directory;
    st.cfg.directory->set_robot(st.cfg.index, caf::actor_cast<caf::actor>(self));
  } else {
    st.cfg.directory = nullptr;
  }
  // Nodes are linked to the robot: a node that dies takes the robot down with its reason.
  ctx->nodes.resize(tree.size());
  st.ctx = ctx;
  // Exactly as many as there are leaves: a team of 10,000 robots holds 10,000 of these lists.
  st.leaf_index.assign(tree.size(), -1);
  st.leaves.reserve(static_cast<size_t>(std::count_if(tree.nodes().begin(), tree.nodes().end(),
                                                      [](const task::tree_node& n) { return n.is_leaf(); })));
  for (size_t i = 0; i < tree.size(); ++i) {
    auto idx = static_cast<task::node_index>(i);
    const task::tree_node& n = tree.at(idx);
    if (!n.is_leaf()) {
      ctx->nodes[i] = spawn_goal_node(self, node_context_ptr(ctx), idx);
      if (st.cfg.directory) st.cfg.directory->set_node(st.cfg.index, idx, ctx->nodes[i]);
      continue;
    }
    ctx->nodes[i] = spawn_behavior_node(self, node_context_ptr(ctx), idx, st.cfg.world_actor);
    if (st.cfg.directory) st.cfg.directory->set_node(st.cfg.index, idx, ctx->nodes[i]);
    robot_leaf l;
    l.node = idx;
    l.last.node = idx;
    for (const auto& cap : n.behavior.capabilities)
      if (std::find(st.cfg.spec.capabilities.begin(), st.cfg.spec.capabilities.end(), cap) ==
          st.cfg.spec.capabilities.end())
        l.missing_capabilities.push_back(cap);
    l.capable = l.missing_capabilities.empty();
    l.suitability = task::suitability_for(n.behavior, st.cfg.spec, st.cfg.objects);
    l.able_in_team = (*st.cfg.able_in_team)[i];
    l.urgency = task::urgency(tree, idx, measures);
    l.probe = st.cfg.registry->create(n.behavior);  // kinds were checked before the run
    st.leaf_index[i] = static_cast<int>(st.leaves.size());
    st.leaves.push_back(std::move(l));
  }
  st.roots.assign(tree.roots().size(), node_status::inactive);
  if (!st.cfg.in_process_team) st.courier = spawn_peer_courier(self, node_context_ptr(ctx));
  attach_outside(self);
  // One robot a process: it hears of its process's freezes.
  if (st.cfg.env->freeze_after_s > 0) st.cfg.env->set_freeze_listener(caf::actor_cast<caf::actor>(self));

  return {
      [self](const leaf_msg& m) {
        auto g = self->state.cfg.env->guard(self);
        on_leaf(self, m);
        publish_person_state(self);
        // A leaf's word is most often the last of a change's wave: then the robot decides
        // here, not at a notice queued after it (one message and one wake-up fewer a step).
        auto& st = self->state;
        if (st.decide_pending && !st.cfg.env->across_processes() &&
            st.cfg.env->settles_with(caf::actor_cast<caf::actor>(self)))
          decide(self);
      },
      [self](controllers_atom) { refresh_served(self); },
      [self](person_claim_atom, const std::string& node) { on_person_claim(self, node); },
      [self](ready_atom) {
        auto& st = self->state;
        if (++st.ready_nodes == st.ctx->nodes.size()) self->send(st.cfg.driver, ready_atom::value);
      },
      [self](go_atom) {
        auto g = self->state.cfg.env->guard(self);
        auto& st = self->state;
        if (st.activity == robot_activity::starting) {
          st.activity = st.announced = robot_activity::idle;
          if (st.cfg.team->size() > 1) tell_team(self, robot_state_msg{st.cfg.index, st.activity});
          for (const auto& [r, a] : st.remote_robots) {
            (void)a;
            st.team.idle.set(static_cast<size_t>(r), takes_part(st, r, st.teammates[static_cast<size_t>(r)]));
          }
        }
        for (task::node_index r : st.ctx->tree->roots())
          st.cfg.env->send_node(self, st.ctx->nodes[static_cast<size_t>(r)], activation_msg{1.0, true});
      },
      [self](const status_msg& m) {
        auto g = self->state.cfg.env->guard(self);
        on_root_status(self, m);
      },
      [self](const world_update_msg& m) {
        auto g = self->state.cfg.env->remote_guard(self);
        auto& st = self->state;
        std::int32_t node = 0, robot = 0;
        if (parse_done_mark(m.predicate, node, robot)) {
          // A DONE remembered by the world: a teammate's, which its leaf takes as the
          // teammate's word (uncounted, like any message from another process), or this
          // robot's own from an earlier run of its process (a restart after the team had
          // finished and left: nobody else can tell it).
          // (Only a team across processes has them: in one process these sends would not be
          // counted like the peer messages the leaves' handlers take them for.)
          if (!m.value || !st.cfg.env->across_processes() ||
              static_cast<size_t>(robot) >= st.cfg.team->size() ||
              static_cast<size_t>(node) >= st.ctx->nodes.size() ||
              st.ctx->tree->at(node).kind != task::node_kind::behavior)
            return;
          const auto& leaf = st.ctx->nodes[static_cast<size_t>(node)];
          if (robot == st.cfg.index)
            self->send(leaf, done_before_msg{node});
          else
            self->send(leaf, peer_msg{node, robot, node_status::done, 0, 0, 0, false, false});
          return;
        }
        st.world[m.predicate] = m.value;
        for (const auto& [n, res] : st.held) {
          (void)res;
          st.cfg.env->send(self, st.ctx->nodes[static_cast<size_t>(n)], m);
        }
        changed(self);
      },
      [self](const world_value_msg& m) {
        auto g = self->state.cfg.env->remote_guard(self);
        auto& st = self->state;
        st.values[m.name] = m.json;
        for (const auto& [n, res] : st.held) {
          (void)res;
          st.cfg.env->send(self, st.ctx->nodes[static_cast<size_t>(n)], m);
        }
      },
      [self](const decide_msg&) {
        auto g = self->state.cfg.env->guard(self);
        auto& st = self->state;
        st.chosen = st.ended
                        ? std::vector<task::node_index>{}
                        : task::choose(candidates(st, true), st.busy_resources, &st.team, st.ctx->tree.get());
        double best = 0;
        bool again = false;
        if (!st.chosen.empty()) {
          const auto& l = st.leaf(st.chosen.front());
          best = l.last.level * l.suitability;
        } else if (!st.ended) {
          // It takes nothing this round: its goals let go at once, and what that frees (an OR's
          // other alternatives) is chosen from in another round.
          again = let_go_elsewhere(self);
        }
        st.cfg.env->send(self, st.cfg.env->clock(),
                         decided_msg{st.cfg.index, !st.chosen.empty() || again, best});
      },
      [self](const act_msg&) {
        auto g = self->state.cfg.env->guard(self);
        auto& st = self->state;
        auto chosen = std::move(st.chosen);
        st.chosen.clear();
        act(self, chosen);
        let_go_elsewhere(self);
      },
      [self](decide_now_atom) {
        auto& st = self->state;
        if (!st.decide_pending) return;
        if (st.cfg.env->settled()) return decide(self);
        st.cfg.env->notify_when_settled(caf::actor_cast<caf::actor>(self));
      },
      [self](settled_atom) {  // the run fell quiet, or the wait reached its deadline
        if (self->state.decide_pending) decide(self);
      },
      [self](const robot_state_msg& m) {
        auto g = self->state.cfg.env->remote_guard(self);
        on_teammate_state(self, m);
      },
      [self](courier_atom) { return self->state.courier; },
      [self](const team_ready_robots_msg& m) {
        auto& st = self->state;
        for (auto r : m.robots) {
          if (r < 0 || static_cast<size_t>(r) >= st.cfg.team->size() || r == st.cfg.index) continue;
          st.ready_teammates.insert(r);
          // Its word may come after its loss (the driver passes it on): a lost one holds no place.
          if (st.activity != robot_activity::starting && st.remote_robots.count(r))
            st.team.idle.set(static_cast<size_t>(r), takes_part(st, r, st.teammates[static_cast<size_t>(r)]));
        }
      },
      [self](halt_atom) {
        auto& st = self->state;
        st.ended = true;
        for (const auto& [n, res] : st.held) {
          (void)res;
          st.cfg.env->send(self, st.ctx->nodes[static_cast<size_t>(n)], abort_msg{n, "robot stopping"});
        }
      },
      [self](const team_link_msg& m) {
        auto g = self->state.cfg.env->remote_guard(self);
        auto& st = self->state;
        if (m.robot < 0 || static_cast<size_t>(m.robot) >= st.cfg.team->size() || m.robot == st.cfg.index ||
            !m.courier || !m.robot_actor) {
          // The link checked team and fingerprint already; anything else is bad input: named
          // and dropped.
          spdlog::error("robot {}: dropped the link news of robot #{} (not a teammate, or no courier)",
                        st.cfg.spec.id, m.robot);
          return;
        }
        st.remote_robots[m.robot] = m.robot_actor;
        for (const auto& n : st.ctx->nodes)
          st.cfg.env->send(self, n, peer_link_msg{m.robot, m.courier, m.full});
        st.cfg.env->send_remote(self, m.robot_actor, robot_state_msg{st.cfg.index, st.activity});
        st.left.erase(m.robot);
        st.ctx->trace(-1, "joined", (*st.cfg.team)[static_cast<size_t>(m.robot)].id);
        if (st.awaiting.erase(m.robot) && st.awaiting.empty()) end_quarantine(self, false);
      },
      [self](frozen_atom, double gap) { on_frozen(self, gap); },
      [self](world_synced_atom) { on_world_synced(self); },
      [self](const await_state_msg& m) { on_await_state(self, m); },
      [self](state_wait_over_atom) { on_state_wait_over(self); },
      [self](const quarantine_over_msg& m, std::uint64_t freeze) {
        if (freeze == self->state.freezes) end_quarantine(self, m.force);
      },
      [self](const peer_lost_msg& m) {
        auto g = self->state.cfg.env->remote_guard(self);
        auto& st = self->state;
        if (!st.remote_robots.erase(m.robot)) return;
        if (m.finished) {
          st.left.insert(m.robot);
          if (st.awaiting.erase(m.robot) && st.awaiting.empty()) end_quarantine(self, false);
        } else if (st.freeze_window) {
          // Lost again before the freeze's deadline: its state may not have come; wait for it.
          st.awaiting.insert(m.robot);
          if (!st.cfg.env->quarantined()) st.relinking = true;
        }
        if (static_cast<size_t>(m.robot) < st.teammates.size()) {
          auto& was = st.teammates[static_cast<size_t>(m.robot)];
          if (was == robot_activity::working) st.cfg.env->working_robots.fetch_sub(1);
          was = robot_activity::idle;  // gone: runs nothing of ours, takes nothing new
          st.team.idle.set(static_cast<size_t>(m.robot), false);
        }
        for (const auto& n : st.ctx->nodes) st.cfg.env->send(self, n, m);
        st.ctx->trace(-1, m.finished ? "left" : "lost", (*st.cfg.team)[static_cast<size_t>(m.robot)].id);
        changed(self);
      },
      [self](const explain_msg&) {
        auto g = self->state.cfg.env->guard(self);
        auto& st = self->state;
        // First the leaves' whole state (leaf_ask_atom): what waits is told only when asked.
        ++st.explanations_owed;
        if (st.asks_out > 0) return;
        if (st.leaves.empty()) return send_explanations(self);
        st.asks_out = st.leaves.size();
        for (const auto& l : st.leaves)
          st.cfg.env->send(self, st.ctx->nodes[static_cast<size_t>(l.node)], leaf_ask_atom::value);
      },
  };
}

}  // namespace

caf::actor spawn_robot(caf::actor_system& sys, robot_config cfg) {
  return sys.spawn(robot_actor, std::move(cfg));
}

}  // namespace teamtree::actors
