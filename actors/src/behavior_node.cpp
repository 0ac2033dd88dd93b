#include "teamtree/actors/behavior_node.hpp"

#include <functional>

#include <spdlog/spdlog.h>

#include "teamtree/actors/messages.hpp"

namespace teamtree::actors {

using task::node_status;

namespace {
// A blocking job on its own thread (a detached actor); its result goes back to the leaf.
void run_job(caf::blocking_actor* worker, std::function<std::optional<std::string>()> job, caf::actor leaf,
             std::uint64_t tok) {
  job_done_msg m{tok, false, {}};
  try {
    if (auto failure = job()) m = job_done_msg{tok, true, *failure};
  } catch (const std::exception& e) {
    m = job_done_msg{tok, true, std::string("exception: ") + e.what()};
  }
  worker->send(leaf, m);
}
}  // namespace

/// The behavior_context of one run of the leaf's behavior.
class leaf_context : public behaviors::behavior_context {
public:
  leaf_context(caf::stateful_actor<leaf_state>* self, std::uint64_t generation)
      : self_(self), generation_(generation) {
    const auto& ctx = *self->state.ctx;
    // Seeded per run, robot, node and attempt: reproducible whatever the thread count.
    std::uint64_t s = ctx.seed * 0x9E3779B97F4A7C15ull ^ (static_cast<std::uint64_t>(ctx.robot) << 40) ^
                      (static_cast<std::uint64_t>(self->state.me) << 16) ^ static_cast<std::uint64_t>(self->state.attempts);
    rng_.seed(s);
  }

  double now() const override { return env().now(); }
  bool holds(const std::string& p) const override {
    auto it = self_->state.world.find(p);
    return it != self_->state.world.end() && it->second;
  }
  behaviors::timer_id after(double world_seconds, std::function<void()> fn) override {
    behaviors::timer_id id = ++next_timer_;
    timers_[id] = std::move(fn);
    const auto& ctx = *self_->state.ctx;
    if (env().virtual_clock()) {
      env().send(self_, env().clock(),
                 schedule_msg{env().now() + world_seconds, caf::actor_cast<caf::actor>(self_), ctx.robot,
                              self_->state.me, token(id)});
    } else {
      env().begin_timer();
      due_[id] = std::chrono::steady_clock::now() + env().wall_for(world_seconds);
      self_->delayed_send(self_, env().wall_for(world_seconds), timer_msg{token(id)});
    }
    return id;
  }
  void cancel_timer(behaviors::timer_id id) override {
    if (!timers_.erase(id)) return;
    if (env().virtual_clock())
      env().send(self_, env().clock(), unschedule_msg{caf::actor_cast<caf::actor>(self_), token(id)});
  }
  void set(const std::string& p, bool v) override {
    self_->state.world[p] = v;
    env().send(self_, self_->state.world_actor, world_set_msg{p, v});
  }
  void run_blocking(std::function<std::optional<std::string>()> job,
                    std::function<void(std::optional<std::string>)> done) override {
    behaviors::timer_id id = ++next_timer_;
    jobs_[id] = std::move(done);
    env().begin_work();  // counted until job_done_msg is handled
    auto leaf = caf::actor_cast<caf::actor>(self_);
    std::uint64_t tok = token(id);
    // Arguments go through spawn: CAF 0.17 dereferences a null tuple for argument-less functors.
    self_->spawn<caf::detached>(run_job, std::move(job), leaf, tok);
  }
  void succeed() override;
  void fail(std::string reason) override;
  void achieved(bool h) override;
  const task::behavior_spec& spec() const override { return self_->state.ctx->tree->at(self_->state.me).behavior; }
  double speed() const override { return self_->state.ctx->speed; }
  std::mt19937_64& rng() override { return rng_; }

  /// A timer of this run came due (one of an older run or a cancelled one is ignored). Real
  /// clock across processes: nothing when it came so late that this process must have been
  /// frozen (see run_env::frozen_after_s); then `frozen` says for how long.
  void fire(std::uint64_t tok, double& frozen) {
    frozen = 0;
    if ((tok >> 32) != generation_) return;
    auto id = tok & 0xffffffffull;
    auto it = timers_.find(id);
    if (it == timers_.end()) return;
    auto due = due_.find(id);
    if (due != due_.end()) {
      std::chrono::duration<double> late = std::chrono::steady_clock::now() - due->second;
      due_.erase(due);
      if (env().frozen_after_s > 0 && late.count() > env().frozen_after_s) {
        frozen = late.count();
        return;
      }
    }
    auto fn = std::move(it->second);
    timers_.erase(it);
    fn();
  }
  bool finish_job(const job_done_msg& m) {
    if ((m.token >> 32) != generation_) return false;
    auto it = jobs_.find(m.token & 0xffffffffull);
    if (it == jobs_.end()) return false;
    auto done = std::move(it->second);
    jobs_.erase(it);
    done(m.failed ? std::optional<std::string>(m.reason) : std::nullopt);
    return true;
  }
  /// Ends the run: its timers and jobs are void from now on.
  void close() {
    for (auto& [id, fn] : timers_) {
      (void)fn;
      if (env().virtual_clock())
        env().send(self_, env().clock(), unschedule_msg{caf::actor_cast<caf::actor>(self_), token(id)});
    }
    timers_.clear();
    due_.clear();
    jobs_.clear();
    closed_ = true;
  }
  bool closed() const { return closed_; }

private:
  run_env& env() const { return *self_->state.ctx->env; }
  std::uint64_t token(behaviors::timer_id id) const { return (generation_ << 32) | id; }

  caf::stateful_actor<leaf_state>* self_;
  std::uint64_t generation_;
  behaviors::timer_id next_timer_ = 0;
  std::map<behaviors::timer_id, std::function<void()>> timers_;
  std::map<behaviors::timer_id, std::chrono::steady_clock::time_point> due_;  // real clock
  std::map<behaviors::timer_id, std::function<void(std::optional<std::string>)>> jobs_;
  std::mt19937_64 rng_;
  bool closed_ = false;
};

leaf_state::~leaf_state() = default;

namespace {

using task::collaboration;

void fail_on_exception(caf::stateful_actor<leaf_state>* self, const std::string& where, const std::string& what);

// Runs user behavior code; an exception is a bug in it: the behavior fails at once (FAILED,
// no retries) with the reason, and the robot goes on (no crash, no hang).
template <class F>
void guarded(caf::stateful_actor<leaf_state>* self, const char* where, F&& f) {
  try {
    f();
  } catch (const std::exception& e) {
    fail_on_exception(self, where, e.what());
  } catch (...) {
    fail_on_exception(self, where, "unknown exception");
  }
}

bool is_exclusive(const leaf_state& st) { return st.ctx->tree->at(st.me).collab == collaboration::exclusive; }

// The level the arbiter sees: our parent's, plus what shared or joint peers add (§4).
double team_level(const leaf_state& st) {
  if (is_exclusive(st) || st.input.level <= 0) return st.input.level;
  return st.input.level + st.peers.level_sum();
}

// Claimed for the arbiter: exclusive and a peer holds it; joint and it is full.
bool claimed(const leaf_state& st) {
  const auto& b = st.ctx->tree->at(st.me).behavior;
  if (is_exclusive(st)) return st.peers.claimed();
  return static_cast<int>(st.peers.claims().size()) >= b.max_agents;
}

void report(caf::stateful_actor<leaf_state>* self) {
  auto& st = self->state;
  const auto& ctx = *st.ctx;
  const task::tree_node& n = ctx.tree->at(st.me);
  // Peers first (§4): a claim must reach them as early as possible.
  node_status ps = st.running ? node_status::active
                              : (st.status == node_status::active ? node_status::inactive : st.status);
  double pl = ps == node_status::active && !is_exclusive(st) ? st.input.level : 0;
  if (st.told.news(ps, pl)) ctx.tell_peers(self, st.me, ps, pl, st.suitability, st.links);

  task::child_view v;
  v.status = st.status;
  v.active_here = st.running;
  v.active_elsewhere = st.peers.claimed() && st.status != node_status::done;
  v.achieved = st.achieved;
  v.remaining = st.status == node_status::done ? 0 : n.behavior.duration;
  if (!st.reported || v.status != st.last_view.status || v.active_here != st.last_view.active_here ||
      v.active_elsewhere != st.last_view.active_elsewhere || v.achieved != st.last_view.achieved ||
      (st.remaining_matters && v.remaining != st.last_view.remaining)) {
    st.reported = true;
    st.last_view = v;
    status_msg m{ctx.slot_of(st.me), static_cast<std::uint8_t>(v.status), v.active_here, v.active_elsewhere,
                 v.achieved, v.remaining, {}};
    if (v.status == node_status::failed)
      m.fail_path = n.label() + "(" + n.id + "): " +
                    (!st.fail_reason.empty() ? st.fail_reason
                     : st.failures > 0       ? "failed " + std::to_string(st.failures) + " times"
                                             : "failed at a teammate");
    ctx.env->send_node(self, ctx.parent_of(st.me), std::move(m));
  }
  leaf_msg l{st.me, team_level(st), st.input.enabled, static_cast<std::uint8_t>(st.status), claimed(st), st.running};
  // The arbiter needs a level only while the leaf is enabled: a later THEN step's level
  // changing (it sees the task coming) is no news for it.
  bool level_news = l.level != st.last_leaf.level && (l.enabled || st.last_leaf.enabled);
  if (!st.leaf_reported || level_news || l.enabled != st.last_leaf.enabled || l.status != st.last_leaf.status ||
      l.running != st.last_leaf.running || l.claimed != st.last_leaf.claimed) {
    st.leaf_reported = true;
    st.last_leaf = l;
    ctx.env->send_node(self, ctx.robot_actor, l);
  }
}

// The run ended (done, failed, aborted): the behavior's timers are void.
void end_run(caf::stateful_actor<leaf_state>* self) {
  auto& st = self->state;
  if (st.run) st.run->close();
  st.running = false;
  st.suspended = false;
  st.waiting = false;
  st.impl_paused = false;
  st.achieved = false;
}

void abort_run(caf::stateful_actor<leaf_state>* self, const std::string& why) {
  auto& st = self->state;
  if (!st.running) return;
  st.impl->cancel(*st.run);
  end_run(self);
  st.status = node_status::inactive;
  st.ctx->trace(st.me, "abort", why);
}

// Pauses or resumes the behavior so that it runs only while enabled and (joint) with enough agents.
void update_pause(caf::stateful_actor<leaf_state>* self) {
  auto& st = self->state;
  if (!st.running) return;
  bool pause = st.suspended || st.waiting;
  if (pause == st.impl_paused) return;
  st.impl_paused = pause;
  guarded(self, pause ? "pause()" : "resume()", [&] {
    if (pause) st.impl->pause(*st.run);
    else st.impl->resume(*st.run);
  });
}

void on_activation(caf::stateful_actor<leaf_state>* self) {
  auto& st = self->state;
  if (st.running) {
    if (st.input.level <= 0) {
      if (st.achieved) {
        st.ctx->trace(st.me, "released");
        guarded(self, "release()", [&] { st.impl->release(*st.run); });  // maintenance: ends, done
        if (st.running) abort_run(self, "released but did not end");
      } else {
        abort_run(self, "activation withdrawn");
      }
    } else if (!st.input.enabled && !st.suspended) {
      st.suspended = true;
      st.ctx->trace(st.me, "suspend");
      update_pause(self);
    } else if (st.input.enabled && st.suspended) {
      st.suspended = false;
      st.ctx->trace(st.me, "resume");
      update_pause(self);
    }
  }
  report(self);
}

// Joint: engaged = this robot and every peer ACTIVE on it. Over max_agents the lowest-ranked
// (suitability, then robot id) withdraw; under min_agents nobody progresses.
void check_joint(caf::stateful_actor<leaf_state>* self) {
  auto& st = self->state;
  const auto& b = st.ctx->tree->at(st.me).behavior;
  if (!st.running || b.collab == collaboration::exclusive) return;
  const auto& claims = st.peers.claims();
  int engaged = 1 + static_cast<int>(claims.size());
  if (engaged > b.max_agents) {
    int ahead = 0;
    for (const auto& c : claims)
      ahead += c.suitability > st.suitability || (c.suitability == st.suitability && c.robot < st.ctx->robot);
    if (ahead >= b.max_agents) {
      st.ctx->env->log().conflict(st.ctx->env->now() - st.started_at);
      abort_run(self, "joint behavior has " + std::to_string(engaged) + " agents, max_agents " +
                          std::to_string(b.max_agents) + ": withdraws");
      return;
    }
  }
  bool short_of_agents = engaged < b.min_agents;
  if (short_of_agents != st.waiting) {
    st.waiting = short_of_agents;
    st.ctx->trace(st.me, short_of_agents ? "wait" : "join",
                  std::to_string(engaged) + " of " + std::to_string(b.min_agents) + " agents engaged");
    update_pause(self);
  }
}

// Exclusive: two robots ACTIVE on it resolve to the same winner on both sides (§5).
void check_conflict(caf::stateful_actor<leaf_state>* self) {
  auto& st = self->state;
  if (!st.running || !is_exclusive(st)) return;
  for (const auto& c : st.peers.claims()) {
    bool peer_wins = c.suitability > st.suitability || (c.suitability == st.suitability && c.robot < st.ctx->robot);
    if (!peer_wins) continue;
    st.ctx->env->log().conflict(st.ctx->env->now() - st.started_at);
    abort_run(self, "conflict: robot #" + std::to_string(c.robot) + " ranks higher and keeps it");
    return;
  }
}

void on_peer(caf::stateful_actor<leaf_state>* self, const peer_msg& m) {
  auto& st = self->state;
  if (!st.peers.apply(m)) return;
  if (st.peers.done() && st.status != node_status::done) {
    if (st.running) {
      st.impl->cancel(*st.run);
      end_run(self);
    }
    st.status = node_status::done;
    st.told.news(node_status::done, 0);  // adopted: not echoed
    st.ctx->trace(st.me, "done", "by a teammate");
  } else if (st.peers.failed() && st.status != node_status::done && st.status != node_status::failed) {
    if (st.running) {
      st.impl->cancel(*st.run);
      end_run(self);
    }
    st.status = node_status::failed;
    st.told.news(node_status::failed, 0);
    st.ctx->trace(st.me, "failed", "at a teammate");
  } else {
    check_conflict(self);
    check_joint(self);
  }
  report(self);
}

void start_run(caf::stateful_actor<leaf_state>* self, const start_msg& m) {
  auto& st = self->state;
  if (st.running || st.status == node_status::done || st.status == node_status::failed || st.input.level <= 0 ||
      (is_exclusive(st) && st.peers.claimed()) || claimed(st)) {
    st.leaf_reported = false;  // a stale order: the arbiter's view was older; it learns ours
    report(self);
    return;
  }
  const auto& ctx = *st.ctx;
  st.world.clear();
  for (const auto& p : m.world_true) st.world[p] = true;
  st.suitability = m.suitability;
  ++st.attempts;
  try {
    st.impl = ctx.registry->create(ctx.tree->at(st.me).behavior);
  } catch (const std::exception& e) {
    st.failures = ctx.tree->at(st.me).behavior.max_retries + 1;
    st.status = node_status::failed;
    ctx.trace(st.me, "fail", e.what());
    report(self);
    return;
  }
  st.run = std::make_unique<leaf_context>(self, static_cast<std::uint64_t>(st.attempts));
  st.running = true;
  st.suspended = !st.input.enabled;
  st.waiting = false;
  st.impl_paused = false;
  st.achieved = false;
  st.status = node_status::active;
  st.started_at = ctx.env->now();
  ctx.trace(st.me, "start");
  report(self);  // the claim goes out before the behavior does anything
  guarded(self, "start()", [&] { st.impl->start(*st.run); });
  if (!st.running) return;
  if (st.suspended) ctx.trace(st.me, "suspend");
  check_joint(self);
  if (st.suspended && !st.impl_paused) {
    st.impl_paused = true;
    st.impl->pause(*st.run);
  }
}

}  // namespace

namespace {
void fail_on_exception(caf::stateful_actor<leaf_state>* self, const std::string& where, const std::string& what) {
  auto& st = self->state;
  if (st.run) st.run->close();
  st.running = false;
  st.suspended = st.waiting = st.impl_paused = st.achieved = false;
  st.status = node_status::failed;
  st.failures = std::max(st.failures, 1);
  st.fail_reason = "exception in " + where + ": " + what;
  st.ctx->trace(st.me, "failed", st.fail_reason);
  report(self);
}
}  // namespace

void leaf_context::succeed() {
  if (closed_) return;
  auto& st = self_->state;
  end_run(self_);
  st.status = node_status::done;
  st.ctx->trace(st.me, "end");
  report(self_);
}

void leaf_context::fail(std::string reason) {
  if (closed_) return;
  auto& st = self_->state;
  end_run(self_);
  ++st.failures;
  const auto& spec = st.ctx->tree->at(st.me).behavior;
  st.ctx->trace(st.me, "fail", reason);
  if (st.failures > spec.max_retries) {
    st.status = node_status::failed;
    st.fail_reason = "failed " + std::to_string(st.failures) + " times, last: " + reason;
    st.ctx->trace(st.me, "failed", "after " + std::to_string(st.failures) + " tries: " + reason);
  } else {
    st.status = node_status::inactive;  // retried when the arbiter picks it again
  }
  report(self_);
}

void leaf_context::achieved(bool h) {
  if (closed_) return;
  auto& st = self_->state;
  if (st.achieved == h) return;
  st.achieved = h;
  st.ctx->trace(st.me, h ? "achieved" : "lost");
  report(self_);
}

caf::behavior behavior_node(caf::stateful_actor<leaf_state>* self, node_context_ptr ctx, task::node_index me,
                            caf::actor world) {
  self->state.ctx = std::move(ctx);
  self->state.me = me;
  self->state.world_actor = std::move(world);
  const auto& c = *self->state.ctx;
  self->state.remaining_matters = c.remaining_matters(me);
  if (c.team_size > 1 && !c.peer_groups.empty()) self->join(c.peer_groups[static_cast<size_t>(me)]);
  self->send(c.robot_actor, ready_atom::value);  // see goal_node: no work before every node is
  return {
      [self](const activation_msg& m) {
        auto g = self->state.ctx->env->guard();
        self->state.input = task::activation{m.level, m.enabled};
        on_activation(self);
      },
      [self](const start_msg& m) {
        auto g = self->state.ctx->env->guard();
        start_run(self, m);
      },
      [self](const abort_msg& m) {
        auto g = self->state.ctx->env->guard();
        abort_run(self, m.why);
        report(self);
      },
      [self](const timer_msg& m) {
        auto g = self->state.ctx->env->guard();
        self->state.ctx->env->timer_done();
        auto& st = self->state;
        if (!st.run) return;
        double frozen = 0;
        guarded(self, "a timer", [&] { st.run->fire(m.token, frozen); });
        if (frozen > 0 && st.running) {
          // Our teammates counted us lost and may have taken this: give it up, unfinished; the
          // state they send when we link again says whether it is still to do.
          abort_run(self, "this robot was frozen for " + std::to_string(frozen) + " s: its claim may have been taken");
          report(self);
        }
      },
      [self](const job_done_msg& m) {
        auto g = self->state.ctx->env->guard();
        if (self->state.run) guarded(self, "a job's completion", [&] { self->state.run->finish_job(m); });
      },
      [self](const world_update_msg& m) {
        auto g = self->state.ctx->env->guard();
        auto& st = self->state;
        if (!st.running) return;
        st.world[m.predicate] = m.value;
        if (!st.impl_paused) guarded(self, "world_changed()", [&] { st.impl->world_changed(*st.run, m.predicate, m.value); });
      },
      [self](const peer_msg& m) {
        auto g = self->state.ctx->env->guard();
        if (m.robot == self->state.ctx->robot) return;  // our own copy of a group message
        if (m.node != self->state.me) {  // a peer message for another node: bad input, named and dropped
          spdlog::warn("robot {} node {}: dropped a peer message for node #{} from robot #{}", self->state.ctx->robot_id,
                       self->state.ctx->tree->at(self->state.me).id, m.node, m.robot);
          return;
        }
        on_peer(self, m);
      },
      [self](const peer_link_msg& m) {
        auto g = self->state.ctx->env->guard();
        auto& st = self->state;
        st.peers.revive(m.robot);
        if (!st.links.add(m.robot, m.node)) return;
        // The whole state at once to the new (or returning) copy; a conflict it reveals is
        // settled by the usual rule on both sides.
        node_status s = st.running ? node_status::active : st.status;
        if (s == node_status::done || s == node_status::failed || s == node_status::active) {
          double lvl = s == node_status::active && !is_exclusive(st) ? st.input.level : 0;
          st.ctx->env->send_remote(self, m.node,
                                   peer_msg{st.me, st.ctx->robot, static_cast<std::uint8_t>(s), lvl, st.suitability});
        }
      },
      [self](const peer_lost_msg& m) {
        auto g = self->state.ctx->env->guard();
        auto& st = self->state;
        st.links.remove(m.robot);
        if (st.peers.drop_robot(m.robot)) {
          check_joint(self);
          report(self);  // its claim is gone: the work is available again
        }
      },
  };
}

caf::actor spawn_behavior_node(caf::event_based_actor* robot, node_context_ptr ctx, task::node_index me,
                               caf::actor world) {
  return robot->spawn<caf::linked>(behavior_node, std::move(ctx), me, std::move(world));
}

}  // namespace teamtree::actors
