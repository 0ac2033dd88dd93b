#include "leaf_context.hpp"

#include <algorithm>
#include <cstdio>

namespace teamtree::actors {

namespace {
// A blocking job on its own thread (a detached actor); its result goes back to the leaf.
void run_job(caf::blocking_actor* worker, std::function<std::optional<std::string>()> job, caf::actor leaf,
             std::uint64_t tok) {
  auto t0 = std::chrono::steady_clock::now();
  job_done_msg m{tok, false, {}, 0};
  try {
    if (auto failure = job()) m = job_done_msg{tok, true, *failure, 0};
  } catch (const std::exception& e) {
    m = job_done_msg{tok, true, std::string("exception: ") + e.what(), 0};
  }
  m.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  worker->send(leaf, m);
}
}  // namespace

leaf_context::leaf_context(self_ptr self, std::uint64_t generation)
    : self_(self), generation_(generation), attempt_(self->state.attempts) {}

std::mt19937_64& leaf_context::rng() {
  if (!rng_) {
    const auto& ctx = *self_->state.ctx;
    // Seeded per run, robot, node and attempt: reproducible whatever the thread count.
    std::uint64_t s = ctx.seed * 0x9E3779B97F4A7C15ull ^ (static_cast<std::uint64_t>(ctx.robot) << 40) ^
                      (static_cast<std::uint64_t>(self_->state.me) << 16) ^
                      static_cast<std::uint64_t>(attempt_);
    rng_.emplace(s);
  }
  return *rng_;
}

run_env& leaf_context::env() const {
  return *self_->state.ctx->env;
}
double leaf_context::now() const {
  return env().now();
}

bool leaf_context::holds(const std::string& p) const {
  auto it = self_->state.world.find(p);
  return it != self_->state.world.end() && it->second;
}

behaviors::timer_id leaf_context::after(double world_seconds, std::function<void()> fn) {
  behaviors::timer_id id = ++next_timer_;
  timers_[id] = std::move(fn);
  const auto& ctx = *self_->state.ctx;
  if (env().virtual_clock()) {
    env().send(self_, env().clock(),
               schedule_msg{env().now() + world_seconds, caf::actor_cast<caf::actor>(self_), ctx.robot,
                            self_->state.me, token(id)});
  } else {
    env().begin_timer();
    self_->delayed_send(self_, env().wall_for(world_seconds), timer_msg{token(id)});
  }
  return id;
}

void leaf_context::cancel_timer(behaviors::timer_id id) {
  if (!timers_.erase(id)) return;
  if (env().virtual_clock())
    env().send(self_, env().clock(), unschedule_msg{caf::actor_cast<caf::actor>(self_), token(id)});
}

void leaf_context::set(const std::string& p, bool v) {
  self_->state.world[p] = v;
  env().send_world(self_, self_->state.world_actor, world_set_msg{p, v});
}

void leaf_context::run_blocking(std::function<std::optional<std::string>()> job,
                                std::function<void(std::optional<std::string>)> done) {
  behaviors::timer_id id = ++next_timer_;
  jobs_[id] = std::move(done);
  env().begin_job();  // pending until job_done_msg is handled: like a timer, not a message
  auto leaf = caf::actor_cast<caf::actor>(self_);
  // Arguments go through spawn: CAF 0.17 dereferences a null tuple for argument-less functors.
  self_->spawn<caf::detached>(run_job, std::move(job), leaf, token(id));
}

void leaf_context::job_ended(const job_done_msg& m) {
  if ((m.token >> 32) != generation_) return;
  behaviors::timer_id id = m.token & 0xffffffffull;
  if (!jobs_.count(id)) return;
  if (!env().virtual_clock()) return finish_job(id, m.failed, m.reason);
  // World time stood still while the job ran; it ends when the time it really took has passed.
  bool failed = m.failed;
  std::string reason = m.reason;
  auto done = std::move(jobs_[id]);
  jobs_.erase(id);
  jobs_[++next_timer_] = {};  // still pending until its result is delivered
  behaviors::timer_id pending = next_timer_;
  after(m.wall_s * env().speed(), [this, pending, failed, reason, done = std::move(done)] {
    jobs_.erase(pending);
    done(failed ? std::optional<std::string>(reason) : std::nullopt);
  });
}

void leaf_context::finish_job(behaviors::timer_id id, bool failed, std::string reason) {
  auto done = std::move(jobs_[id]);
  jobs_.erase(id);
  done(failed ? std::optional<std::string>(std::move(reason)) : std::nullopt);
}

void leaf_context::fire(std::uint64_t tok) {
  if ((tok >> 32) != generation_) return;
  auto id = tok & 0xffffffffull;
  auto it = timers_.find(id);
  if (it == timers_.end()) return;
  auto fn = std::move(it->second);
  timers_.erase(it);
  fn();
}

std::optional<task::value> leaf_context::world_value(const std::string& name) const {
  auto it = self_->state.values.find(name);
  if (it == self_->state.values.end()) return std::nullopt;
  task::value v = task::value::parse(it->second, nullptr, false);
  if (v.is_discarded()) return std::nullopt;
  return v;
}

void leaf_context::set_value(const std::string& name, const task::value& v) {
  std::string json = v.dump(-1, ' ', false, task::value::error_handler_t::replace);
  self_->state.values[name] = json;
  env().send_world(self_, self_->state.world_actor, world_value_msg{name, std::move(json)});
}

void leaf_context::progress(double fraction, const std::string& note) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "%.0f%%", std::clamp(fraction, 0.0, 1.0) * 100);
  self_->state.ctx->trace(self_->state.me, "progress", note.empty() ? buf : std::string(buf) + " " + note);
}

behaviors::inbox_fn leaf_context::inbox() {
  caf::weak_actor_ptr leaf = caf::actor_cast<caf::weak_actor_ptr>(self_->ctrl());
  const std::uint64_t gen = generation_;
  return [leaf, gen](std::function<void()> fn) {
    if (auto strong = caf::actor_cast<caf::strong_actor_ptr>(leaf))
      caf::anon_send(caf::actor_cast<caf::actor>(strong),
                     closure_msg{gen, std::make_shared<std::function<void()>>(std::move(fn))});
  };
}

behaviors::run_place leaf_context::place() const {
  const auto& tree = *self_->state.ctx->tree;
  const auto& me = tree.at(self_->state.me);
  behaviors::run_place p{self_->state.ctx->robot_id, me.id, tree.name(), false, self_->state.attempts};
  if (me.parent >= 0) {
    const auto& parent = tree.at(me.parent);
    p.maintains = parent.kind == task::node_kind::while_node && parent.children.size() == 2 &&
                  parent.children[1] == self_->state.me;
    for (task::node_index n = me.parent; n >= 0; n = tree.at(n).parent)
      if (!tree.at(n).name.empty()) {
        p.goal = tree.at(n).name;
        break;
      }
  }
  return p;
}

behaviors::timer_id leaf_context::begin_outside() {
  behaviors::timer_id id = ++next_timer_;
  outside_[id] = std::chrono::steady_clock::now();
  env().begin_job();
  return id;
}

void leaf_context::end_outside(behaviors::timer_id id, std::function<void()> then) {
  auto it = outside_.find(id);
  if (it == outside_.end()) return;
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - it->second).count();
  outside_.erase(it);
  if (env().virtual_clock()) {
    jobs_[++next_timer_] = {};  // still pending until `then` has run
    behaviors::timer_id pending = next_timer_;
    after(wall_s * env().speed(), [this, pending, then = std::move(then)] {
      jobs_.erase(pending);
      then();
    });
  }
  // What begin_job counted, as a job_done_msg's handler would end it.
  env().job_done();
  env().handled();
  if (!env().virtual_clock()) then();
}

void leaf_context::close() {
  for (auto& [id, t0] : outside_) {
    (void)id, (void)t0;
    env().job_done();
    env().handled();
  }
  outside_.clear();
  for (auto& [id, fn] : timers_) {
    (void)fn;
    if (env().virtual_clock())
      env().send(self_, env().clock(), unschedule_msg{caf::actor_cast<caf::actor>(self_), token(id)});
  }
  timers_.clear();
  jobs_.clear();
  closed_ = true;
}

void leaf_context::succeed() {
  if (!closed_) on_run_succeeded(self_);
}
void leaf_context::fail(std::string reason) {
  if (!closed_) on_run_failed(self_, std::move(reason));
}
void leaf_context::achieved(bool h) {
  if (!closed_) on_run_achieved(self_, h);
}

const task::behavior_spec& leaf_context::spec() const {
  return self_->state.ctx->tree->at(self_->state.me).behavior;
}
double leaf_context::claim_window() const {
  // Alone, nobody can contest the claim.
  return self_->state.ctx->team_size > 1 ? env().claim_window() : 0;
}
double leaf_context::speed() const {
  return self_->state.ctx->speed;
}

}  // namespace teamtree::actors
