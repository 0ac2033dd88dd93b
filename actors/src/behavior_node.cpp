#include "behavior_node.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cstdio>
#include <limits>
#include <utility>

#include "leaf_context.hpp"
#include "leaf_state.hpp"
#include "stale_withdrawal.hpp"
#include "teamtree/actors/messages.hpp"
#include "teamtree/behaviors/builtin.hpp"

namespace teamtree::actors {

using task::collaboration;
using task::node_status;
using confirm_atom = caf::atom_constant<caf::atom("tt_confirm")>;

leaf_state::~leaf_state() = default;

namespace {

void fail_on_exception(leaf_ptr self, const std::string& where, const std::string& what);

// Runs user behavior code; an exception is a bug in it: the behavior fails at once (FAILED,
// no retries) with the reason, and the robot goes on (no crash, no hang).
template <class F>
void guarded(leaf_ptr self, const char* where, F&& f) {
  try {
    f();
  } catch (const std::exception& e) {
    fail_on_exception(self, where, e.what());
  } catch (...) {
    fail_on_exception(self, where, "unknown exception");
  }
}

task::rank my_rank(const leaf_state& st) {
  return task::rank{st.score, st.ctx->robot};
}

// The run ended (done, failed, aborted): the behavior's timers are void.
void end_run(leaf_ptr self) {
  auto& st = self->state;
  if (st.run) st.run->close();
  st.phase = run_phase::none;
  st.suspended = false;
  st.waiting = false;
  st.impl_paused = false;
  st.achieved = false;
  st.awaiting_answers = false;
  if (st.sync) st.sync->release = st.sync->confirm = false;
}

void abort_run(leaf_ptr self, const std::string& why) {
  auto& st = self->state;
  if (!st.running()) return;
  guarded(self, "cancel()", [&] { st.impl->cancel(*st.run); });
  if (!st.running()) return;  // cancel() threw: the node failed
  end_run(self);
  st.status = node_status::inactive;
  st.ctx->trace(st.me, "abort", why);
}

// Pauses or resumes the behavior so that it runs only while enabled and (joint) with enough agents.
void update_pause(leaf_ptr self) {
  auto& st = self->state;
  if (!st.running()) return;
  bool pause = st.suspended || st.waiting;
  if (pause == st.impl_paused) return;
  st.impl_paused = pause;
  guarded(self, pause ? "pause()" : "resume()", [&] {
    if (pause)
      st.impl->pause(*st.run);
    else
      st.impl->resume(*st.run);
  });
}

// Completions wait while this process is quarantined after a freeze, or while a teammate whose
// state we wait for has not sent it: what we would complete may be theirs by now.
bool held_back(const leaf_state& st) {
  return st.ctx->env->quarantined() || (st.sync && !st.sync->awaiting.empty());
}

bool synced(const leaf_sync& s, int robot) {
  return robot >= 0 && static_cast<size_t>(robot) < s.synced_from.size() &&
         s.synced_from[static_cast<size_t>(robot)];
}
void mark_synced(leaf_sync& s, int robot, int team_size) {
  if (s.synced_from.empty()) s.synced_from.resize(static_cast<size_t>(team_size));
  s.synced_from[static_cast<size_t>(robot)] = true;  // a peer message's robot is checked (takes)
}

void on_activation(leaf_ptr self) {
  auto& st = self->state;
  if (st.running()) {
    if (st.input.level <= 0) {
      if (st.achieved && held_back(st)) {
        // A release ends the maintenance as done: a completion, held back like the others (the
        // team's state, on its way, may say a teammate has ended it meanwhile).
        sync_of(st).release = true;
      } else if (st.achieved) {
        st.ctx->trace(st.me, "released");
        guarded(self, "release()", [&] { st.impl->release(*st.run); });  // maintenance: ends, done
        if (st.running()) abort_run(self, "released but did not end");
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

// Joint: engaged = this robot and every peer ACTIVE on it (task::joint_engagement).
void check_joint(leaf_ptr self) {
  auto& st = self->state;
  const auto& b = spec_of(st);
  if (!st.running() || b.collab == collaboration::exclusive) return;
  auto v = task::joint_engagement(st.peers, my_rank(st), b.min_agents, b.max_agents);
  if (v.withdraw) {
    st.ctx->env->log().conflict(st.ctx->env->now() - st.started_at);
    abort_run(self, "joint behavior has " + std::to_string(v.engaged) + " agents, max_agents " +
                        std::to_string(b.max_agents) + ": " + st.ctx->robot_id +
                        " ranks lowest and withdraws");
    return;
  }
  if (v.short_of_agents != st.waiting) {
    st.waiting = v.short_of_agents;
    st.ctx->trace(st.me, v.short_of_agents ? "wait" : "join",
                  std::to_string(v.engaged) + " of " + std::to_string(b.min_agents) + " agents engaged");
    update_pause(self);
  }
}

std::string score_text(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", s);
  return buf;
}

// Exclusive: two robots ACTIVE on it resolve to the same winner on both sides (§5).
void check_conflict(leaf_ptr self) {
  auto& st = self->state;
  if (!st.running() || !is_exclusive(st)) return;
  const task::claim* winner = task::exclusive_loser(st.peers, my_rank(st));
  if (!winner) return;
  const auto& ctx = *st.ctx;
  std::string why = winner->score != st.score
                        ? ctx.robot_name(winner->robot) + " is better placed (score " +
                              score_text(winner->score) + " against " + score_text(st.score) + " here)"
                        : ctx.robot_name(winner->robot) + " is as well placed (score " +
                              score_text(st.score) + ") and comes first in robot order";
  ctx.env->log().conflict(ctx.env->now() - st.started_at);
  abort_run(self, "conflict: " + why + ": it keeps it");
}

// The node's outcome comes from elsewhere (a teammate, or this robot's earlier run): what runs
// here stops, and the outcome is adopted, not told again.
void adopt(leaf_ptr self, node_status s, const char* detail) {
  auto& st = self->state;
  if (st.running()) {
    guarded(self, "cancel()", [&] { st.impl->cancel(*st.run); });
    end_run(self);
  }
  st.status = s;
  st.told.news(s, 0);
  st.ctx->trace(st.me, s == node_status::done ? "done" : "failed", detail);
}

// A success that waited for answers: once it has them all, it counts (the held completion is
// the last thing the run did: it goes on as a fresh success).
void settle_completion(leaf_ptr self) {
  auto& st = self->state;
  if (st.phase != run_phase::confirming || !st.awaiting_answers || completion_open(st)) return;
  st.awaiting_answers = false;
  st.contested.clear();
  if (held_back(st)) {
    sync_of(st).confirm = true;
    return;
  }
  st.phase = run_phase::running;
  on_run_succeeded(self);
}

void on_peer(leaf_ptr self, const peer_msg& m) {
  auto& st = self->state;
  auto& env = *st.ctx->env;
  const bool answer = wants_answer(st, m);
  if (env.across_processes() && !m.sync && m.status == node_status::active && m.since > 0 &&
      is_exclusive(st) &&
      std::none_of(st.peers.claims().begin(), st.peers.claims().end(),
                   [&](const task::claim& c) { return c.robot == m.robot; }))
    env.note_claim_age(env.now() - m.since);  // a new claim: how late it came
  if (!st.peers.apply(task::peer_report{m.robot, m.status, m.level, m.score, m.since, m.achieved})) {
    if (answer) answer_claim(self, m);
    return;
  }
  if (st.peers.done() && st.status != node_status::done) {
    if (m.status == node_status::done) st.done_by = m.robot;
    adopt(self, node_status::done, "by a teammate");
  } else if (st.peers.failed() && st.status != node_status::done && st.status != node_status::failed) {
    // The why travels with the failure, so the report says it whichever robot writes it.
    if (m.status == node_status::failed && !m.reason.empty())
      st.fail_reason = "at " + st.ctx->robot_name(m.robot) + ": " + m.reason;
    adopt(self, node_status::failed, "at a teammate");
  } else {
    check_conflict(self);
    check_joint(self);
    settle_completion(self);
  }
  report(self);
  if (answer) answer_claim(self, m);  // after our own news (an abort the claim caused)
}

void start_run(leaf_ptr self, const start_msg& m) {
  auto& st = self->state;
  st.order = std::max(st.order, m.order);
  const auto& ctx = *st.ctx;
  const auto& spec = spec_of(st);
  task::rank me{st.input.level * m.suitability, ctx.robot};
  bool taken = is_exclusive(st)
                   ? !task::may_contest(st.peers.summary(), me, ctx.env->now(), ctx.env->claim_window())
                   : static_cast<int>(st.peers.claims().size()) >= spec.max_agents;
  if (st.running() || st.status == node_status::done || st.status == node_status::failed ||
      st.input.level <= 0 || taken) {
    st.leaf_reported = false;  // a stale order: the arbiter's view was older; it learns ours
    report(self);
    return;
  }
  st.world.clear();
  for (const auto& p : m.world_true) st.world[p] = true;
  st.values = m.values;
  st.suitability = m.suitability;
  st.score = me.score;
  ++st.attempts;
  try {
    st.impl = ctx.hub && !ctx.outside_kind(st.me).empty() ? behaviors::make_external(ctx.hub)
                                                          : ctx.registry->create(spec);
  } catch (const std::exception& e) {
    st.failures = spec.max_retries + 1;
    st.status = node_status::failed;
    st.fail_reason = e.what();
    ctx.trace(st.me, "fail", e.what());
    report(self);
    return;
  }
  st.run = std::make_unique<leaf_context>(self, static_cast<std::uint64_t>(st.attempts));
  st.phase = run_phase::running;
  st.suspended = !st.input.enabled;
  st.waiting = false;
  st.impl_paused = false;
  st.achieved = false;
  st.status = node_status::active;
  st.started_at = ctx.env->now();
  st.contested.clear();
  st.unanswered.clear();
  st.awaiting_answers = false;
  if (is_exclusive(st)) {
    for (const auto& c : st.peers.claims()) st.contested.push_back(c.robot);
    st.unanswered = ctx.answerers(st.links);
  }
  ctx.trace(st.me, "start");
  // The claim goes out before the behavior does anything, and the parent hears the start
  // before anything start() may report (an instant success is then DONE "held", §2). The
  // robot hears it once, below or in the report start() makes: nothing reads its word between.
  report(self, robot_word::later);
  guarded(self, "start()", [&] { st.impl->start(*st.run); });
  if (!st.running()) return;
  if (st.suspended) ctx.trace(st.me, "suspend");
  check_conflict(self);  // a claim we contested: the verdict may already be known
  check_joint(self);
  if (st.running() && st.suspended && !st.impl_paused) {
    st.impl_paused = true;
    guarded(self, "pause()", [&] { st.impl->pause(*st.run); });
  }
  report(self);
}

void fail_on_exception(leaf_ptr self, const std::string& where, const std::string& what) {
  auto& st = self->state;
  if (st.run) st.run->close();
  st.phase = run_phase::none;
  st.suspended = st.waiting = st.impl_paused = st.achieved = false;
  st.status = node_status::failed;
  st.failures = std::max(st.failures, 1);
  st.fail_reason = "exception in " + where + ": " + what;
  st.ctx->trace(st.me, "failed", st.fail_reason);
  report(self);
}

// After any call into the behavior: its progress (timers pending or not) is news for the robot.
template <class F>
void into_behavior(leaf_ptr self, const char* where, F&& f) {
  guarded(self, where, std::forward<F>(f));
  report(self);
}

// The team's state is known again: what came due meanwhile happens now, unless a teammate's
// DONE or stronger claim has ended the run in between (its timers are then void).
void release_held(leaf_ptr self) {
  auto& st = self->state;
  if (held_back(st) || !st.sync) return;
  auto timers = std::exchange(st.sync->timers, {});
  auto jobs = std::exchange(st.sync->jobs, {});
  auto closures = std::exchange(st.sync->closures, {});
  for (auto tok : timers)
    if (st.run) into_behavior(self, "a timer", [&] { st.run->fire(tok); });
  for (const auto& j : jobs)
    if (st.run) into_behavior(self, "a job's completion", [&] { st.run->job_ended(j); });
  for (const auto& fn : closures)
    if (st.run) into_behavior(self, "a message from outside", [&] { (*fn)(); });
  // (What runs below may end this run and clear the flags: each is read just before its use.)
  if (std::exchange(st.sync->confirm, false) && st.phase == run_phase::confirming) {
    st.phase = run_phase::running;
    on_run_succeeded(self);
  }
  if (std::exchange(st.sync->release, false)) on_activation(self);
  if (auto m = std::exchange(st.sync->start, std::nullopt)) start_run(self, *m);
}

caf::behavior behavior_node(leaf_ptr self, node_context_ptr ctx, task::node_index me, world_api world) {
  self->state.ctx = std::move(ctx);
  self->state.me = me;
  self->state.world_actor = std::move(world);
  const auto& c = *self->state.ctx;
  self->state.remaining_matters = c.remaining_matters(me);
  self->state.last_view.remaining = c.initial_remaining[static_cast<size_t>(me)];
  c.enter_team(self);
  return {
      [self](const activation_msg& m) {
        auto g = self->state.ctx->env->guard(self);
        auto& st = self->state;
        st.parent_seen = std::max(st.parent_seen, m.seen);
        if (st.running() && st.ctx->tree->at(st.me).parent >= 0 &&
            stale_withdrawal(m, st.reports.active_since)) {
          st.withheld = task::activation{m.level, m.enabled};  // the parent answers our start
          return;
        }
        st.withheld.reset();
        st.input = task::activation{m.level, m.enabled};
        st.hold = m.hold;
        self->state.ctx->env->show_level(self->state.ctx->robot, self->state.me, m.level);
        on_activation(self);
        settle_completion(self);  // a success that waited for the parent's answer, or a hold
      },
      [self](const start_msg& m) {
        auto g = self->state.ctx->env->guard(self);
        auto& st = self->state;
        // The team's state is on its way: it may say that this is done or held.
        if (held_back(st)) return void(sync_of(st).start = m);
        start_run(self, m);
      },
      [self](leaf_ask_atom) {
        auto g = self->state.ctx->env->guard(self);
        tell_robot(self, true);
      },
      [self](const abort_msg& m) {
        auto g = self->state.ctx->env->guard(self);
        if (self->state.sync) self->state.sync->start.reset();
        abort_run(self, m.why);
        report(self);
      },
      [self](const timer_msg& m) {
        auto g = self->state.ctx->env->guard(self);
        auto& env = *self->state.ctx->env;
        env.timer_done();
        env.alive();  // a timer that comes very late is how a frozen process may learn it first
        auto& st = self->state;
        if (!st.run) return;
        if (held_back(st)) return sync_of(st).timers.push_back(m.token);
        into_behavior(self, "a timer", [&] { st.run->fire(m.token); });
      },
      [self](const job_done_msg& m) {
        auto g = self->state.ctx->env->guard(self);
        auto& st = self->state;
        st.ctx->env->job_done();
        if (!st.run) return;
        if (held_back(st)) return sync_of(st).jobs.push_back(m);
        into_behavior(self, "a job's completion", [&] { st.run->job_ended(m); });
      },
      [self](const quarantine_msg& m) {
        auto g = self->state.ctx->env->guard(self);
        auto& st = self->state;
        auto& sync = sync_of(st);
        sync.awaiting.clear();
        for (auto r : m.awaiting)
          if (r != st.ctx->robot) sync.awaiting.insert(r);
        // Our teammates may have taken what we run while we were frozen: we yield to any of
        // their claims (the lowest rank), and say so when we link again.
        // (The lowest finite score: CAF 0.17 cannot serialize an infinity — it loops forever.)
        if (st.running()) st.score = std::numeric_limits<double>::lowest();
      },
      [self](confirm_atom, int attempt) {
        auto& st = self->state;
        if (st.phase != run_phase::confirming || attempt != st.attempts)
          return;              // aborted or adopted meanwhile
        st.ctx->env->alive();  // as a timer: it may come late, after a freeze
        if (held_back(st)) {
          sync_of(st).confirm = true;
          return;
        }
        st.phase = run_phase::running;
        on_run_succeeded(self);
      },
      [self](const await_state_msg& m) {
        auto g = self->state.ctx->env->guard(self);
        auto& st = self->state;
        auto& sync = sync_of(st);
        for (auto r : m.robots)
          if (r != st.ctx->robot && !synced(sync, r)) sync.awaiting.insert(r);
      },
      [self](const quarantine_over_msg& m) {
        auto g = self->state.ctx->env->guard(self);
        if (m.force && self->state.sync) self->state.sync->awaiting.clear();
        release_held(self);
      },
      [self](const world_update_msg& m) {
        auto g = self->state.ctx->env->guard(self);
        auto& st = self->state;
        if (!st.running()) return;
        st.world[m.predicate] = m.value;
        // Also while paused: a maintenance behavior must know that its condition was lost.
        into_behavior(self, "world_changed()",
                      [&] { st.impl->world_changed(*st.run, m.predicate, m.value); });
      },
      [self](const world_value_msg& m) {
        auto g = self->state.ctx->env->guard(self);
        auto& st = self->state;
        if (!st.running()) return;
        st.values[m.name] = m.json;
        task::value v = task::value::parse(m.json, nullptr, false);
        if (v.is_discarded()) return;
        into_behavior(self, "value_changed()", [&] { st.impl->value_changed(*st.run, m.name, v); });
      },
      [self](const closure_msg& m) {
        // From another thread (a process's pipe, a controller): not a counted message.
        auto& st = self->state;
        if (!st.run || st.run->closed() || st.run->generation() != m.generation || !m.fn) return;
        if (held_back(st)) return sync_of(st).closures.push_back(m.fn);
        into_behavior(self, "a message from outside", [&] { (*m.fn)(); });
      },
      [self](const peer_msg& m) {
        auto g = self->state.ctx->env->remote_guard(self);
        auto& st = self->state;
        if (!st.ctx->takes(self, st.me, m)) return;
        // A whole state is sent only once the sender has linked with us again: it is no late
        // claim of a robot we lost, though our robot's link news (revive) may still be on the
        // way — its claim must count, or we would take what it holds.
        if (m.sync) {
          st.peers.revive(m.robot);
          mark_synced(sync_of(st), m.robot, st.ctx->team_size);
        }
        on_peer(self, m);
        if (m.sync && self->state.sync->awaiting.erase(m.robot)) release_held(self);
      },
      [self](const peer_ack_msg& m) {
        auto g = self->state.ctx->env->remote_guard(self);
        auto& st = self->state;
        if (m.node != st.me || m.robot < 0 || m.robot >= st.ctx->team_size || !st.running() ||
            m.since != st.started_at)
          return;  // another run's answer, or nonsense
        drop_unanswered(st, m.robot);
        settle_completion(self);
      },
      [self](const done_before_msg&) {
        auto g = self->state.ctx->env->remote_guard(self);
        auto& st = self->state;
        if (st.status == node_status::done) return;  // our own mark, echoed: nothing new
        adopt(self, node_status::done, "by an earlier run of this robot");
        report(self);
      },
      [self](const peer_link_msg& m) {
        auto g = self->state.ctx->env->guard(self);
        auto& st = self->state;
        st.peers.revive(m.robot);
        st.links.add(m.robot, m.node);
        // Its claim may have come before its link (two paths into this process): answered now.
        if (st.ctx->env->across_processes() && is_exclusive(st))
          for (const auto& c : st.peers.claims())
            if (c.robot == m.robot)
              st.ctx->env->send_remote(self, m.node, peer_ack_msg{st.me, st.ctx->robot, c.since});
        // The whole state at once to the new (or returning) copy; a conflict it reveals is
        // settled by the usual rule on both sides. Nothing to tell is told only to a copy that
        // waits for it (a freeze): elsewhere it is what the copy assumes.
        node_status s = st.running() ? node_status::active : st.status;
        if (s != node_status::done && s != node_status::failed && s != node_status::active)
          s = node_status::inactive;
        if (s == node_status::inactive && !m.full) return;
        double lvl = s == node_status::active && !is_exclusive(st) ? st.input.level : 0;
        peer_msg pm{
            st.me, st.ctx->robot, s, lvl, st.score, st.started_at, s == node_status::active && st.achieved,
            true};
        if (s == node_status::failed) pm.reason = peer_reason(st);
        st.ctx->env->send_remote(self, m.node, std::move(pm));
      },
      [self](const peer_lost_msg& m) {
        auto g = self->state.ctx->env->guard(self);
        auto& st = self->state;
        // Its own word to the world may have died with it (killed right after the end): the
        // world must remember its DONE for its restart after we have all left.
        if (!m.finished && st.status == node_status::done && st.done_by == m.robot &&
            st.ctx->env->across_processes())
          st.ctx->env->send_world(self, st.world_actor, world_set_msg{done_mark(st.me, m.robot), true});
        st.links.remove(m.robot);
        drop_unanswered(st, m.robot);
        if (st.peers.drop_robot(m.robot)) {
          check_joint(self);
          report(self);  // its claim is gone: the work is available again
        }
        settle_completion(self);
      },
  };
}

}  // namespace

void on_run_succeeded(leaf_ptr self) {
  auto& st = self->state;
  auto& env = *st.ctx->env;
  if (completion_open(st)) {
    // We outrank a claim we contested, so its holder withdraws when it hears ours — unless its
    // run ends before that: then its DONE comes instead, and we adopt it (on_peer). A teammate
    // that has not answered our claim may have claimed too, unaware: its claim comes first.
    st.phase = run_phase::confirming;
    st.awaiting_answers = true;
    report(self);
    return;
  }
  double early = st.started_at + env.confirm_window() - env.now();
  if (!env.virtual_clock() && is_exclusive(st) && early > 0 && st.ctx->team_size > 1) {
    // A success within the claim window of its start (an instant condition, a short job) waits
    // the window out: a teammate's claim made at the same moment may still outrank ours, and a
    // completion that the verdict then takes back would be a duplicate. (A robot alone has
    // nobody to be outranked by.)
    st.phase = run_phase::confirming;
    self->delayed_send(self, env.wall_for(early), confirm_atom::value, st.attempts);
    report(self);
    return;
  }
  end_run(self);
  st.status = node_status::done;
  st.ctx->trace(st.me, "end");
  report(self);
  // Across processes the world remembers it too, for a teammate that hears it only later.
  if (env.across_processes())
    env.send_world(self, st.world_actor, world_set_msg{done_mark(st.me, st.ctx->robot), true});
}

void on_run_failed(leaf_ptr self, std::string reason) {
  auto& st = self->state;
  end_run(self);
  ++st.failures;
  const auto& spec = spec_of(st);
  st.ctx->trace(st.me, "fail", reason);
  if (st.failures > spec.max_retries) {
    st.status = node_status::failed;
    st.fail_reason = "failed " + std::to_string(st.failures) + " times, last: " + reason;
    st.ctx->trace(st.me, "failed", "after " + std::to_string(st.failures) + " tries: " + reason);
  } else {
    st.status = node_status::inactive;  // retried when the arbiter picks it again
  }
  report(self);
}

void on_run_achieved(leaf_ptr self, bool h) {
  auto& st = self->state;
  if (st.achieved == h) return;
  st.achieved = h;
  st.ctx->trace(st.me, h ? "achieved" : "lost");
  report(self);
}

caf::actor spawn_behavior_node(caf::event_based_actor* robot, node_context_ptr ctx, task::node_index me,
                               world_api world) {
  return robot->spawn<caf::linked>(behavior_node, std::move(ctx), me, std::move(world));
}

}  // namespace teamtree::actors
