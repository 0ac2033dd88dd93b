#include "goal_node.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <optional>
#include <utility>

#include "stale_withdrawal.hpp"
#include "teamtree/actors/messages.hpp"
#include "teamtree/task/between_steps.hpp"
#include "teamtree/task/bounds.hpp"
#include "teamtree/task/child_views.hpp"
#include "teamtree/task/or_choices.hpp"
#include "teamtree/task/peers.hpp"

namespace teamtree::actors {

namespace {

using task::node_status;

struct goal_state {
  static inline const char* name = "teamtree.goal";
  node_context_ptr ctx;
  task::node_index me = 0;
  task::activation input;
  task::child_views children;
  std::vector<task::activation> sent;
  std::vector<std::uint32_t> sent_seen;       // the stamp of what was sent (activation_msg::seen)
  std::vector<std::uint32_t> seen;            // each child's last report (status_msg::seq)
  std::vector<std::string> child_fail_paths;  // sized at a child's first failure
  node_status status = node_status::inactive;
  bool claimed_here = false;  // exclusive goal: stays ACTIVE here between its children
  // The parent's view of us before our first report (an idle goal with its whole work to do):
  // a first report that says nothing new is not sent.
  task::child_view last_view;
  report_numbers reports;                    // numbers the reports to the parent (stale_withdrawal.hpp)
  std::optional<task::activation> withheld;  // a stale withdrawal (stale_withdrawal.hpp)
  task::activation live_input;               // the last input with a level: what a held one replaces
  task::peer_state peers;
  task::peer_news told;
  bool remaining_matters = false;
  bool peers_care = true;  // whether its claims mean anything to its peer copies
  // Let go of while the robot went on under our parent: our INACTIVE says "held" until we are
  // active again (let_go_msg::handed_over).
  bool handed_over = false;
  peer_links links;  // peer copies in other processes
  // Real clock: the starts under us that we answer once our parent has answered the report
  // that asked it (child, that report's number), and the latest stamp our parent sent.
  std::uint32_t parent_seen = 0;
  struct owed_answer {
    size_t child;
    std::uint32_t start;  // the child's report that asked (its start, or an ask)
    std::uint32_t asked;  // our report that asked our parent in turn (0: not yet sent)
  };
  std::vector<owed_answer> owed_answers;
  // Real clock, an OR in a team (task/or_choices.hpp): the alternative we work on (-1: none),
  // numbered; the teammates that have not yet answered it; theirs; and the hold from above.
  bool choosing = false;
  int choice = -1;
  double choice_since = -1;  // world time of the choice: later than the last, also after a restart
  std::vector<int> choice_unanswered;
  task::or_choices team_choices;
  bool input_hold = false;
  std::vector<char> sent_hold;  // what each child was last sent (activation_msg::hold)
  // What the last pass over the children's activations read of the goal itself (update), and
  // the children touched since, whose activation or answer may be news.
  struct pass {
    bool made = false;
    task::activation in;
    node_status status = node_status::inactive;
    bool hold = false;
    size_t first_open = 0;
  };
  pass last_pass;
  std::vector<size_t> touched;
};

// The hold for child i: from above, or ours when it is the alternative we keep.
bool hold_for(const goal_state& st, size_t i) {
  if (st.input_hold) return true;
  return st.choosing && static_cast<int>(i) == st.choice &&
         task::or_completion_held(st.team_choices, st.choice, st.choice_unanswered.empty());
}

// An OR's choice: the first alternative active here (the one its rule keeps of those).
int choice_here(const goal_state& st) {
  if (st.status == node_status::done || st.status == node_status::failed) return -1;
  for (size_t i = 0; i < st.children.size(); ++i)
    if (st.children[i].active_here) return static_cast<int>(i);
  return -1;
}

// Tells child i, again, what we last sent it, stamped with its start.
void answer_start(caf::stateful_actor<goal_state>* self, size_t i) {
  auto& st = self->state;
  const auto& ctx = *st.ctx;
  st.sent_seen[i] = st.seen[i];
  st.touched.push_back(i);  // its answer is what it was last sent: the next pass looks again
  ctx.env->send_node(self, ctx.nodes[static_cast<size_t>(ctx.tree->at(st.me).children[i])],
                     activation_msg{st.sent[i].level, st.sent[i].enabled, st.seen[i], st.sent_hold[i] != 0});
}

// The answers held for our own parent's: each due once the parent has answered the report that
// asked for it.
void pay_answers(caf::stateful_actor<goal_state>* self) {
  auto& st = self->state;
  auto& owed = st.owed_answers;
  auto due = std::stable_partition(owed.begin(), owed.end(), [&](const goal_state::owed_answer& o) {
    return o.asked == 0 || !start_answered(st.parent_seen, o.asked);
  });
  std::vector<goal_state::owed_answer> paid(due, owed.end());
  owed.erase(due, owed.end());
  for (const auto& o : paid) {
    st.touched.push_back(o.child);  // no longer owed: what it is sent may be news again
    if (st.children[o.child].active_here && st.sent_seen[o.child] < st.seen[o.child])
      answer_start(self, o.child);
  }
}

// While child i's start awaits the verdict from above, what we send it is stamped before that
// start: a withdrawal is held by the running child, and nothing counts as the answer.
std::uint32_t stamp_for(const goal_state& st, size_t i) {
  std::uint32_t stamp = st.seen[i];
  for (const auto& o : st.owed_answers)
    if (o.child == i) stamp = std::min(stamp, o.start - 1);
  return stamp;
}

bool answer_owed(const goal_state& st, size_t i) {
  return std::any_of(st.owed_answers.begin(), st.owed_answers.end(),
                     [i](const goal_state::owed_answer& o) { return o.child == i; });
}

// Whether child i is told nothing by a pass that sends it `out` (update).
bool nothing_new(const goal_state& st, size_t i, const task::activation& out) {
  return out == st.sent[i] && hold_for(st, i) == (st.sent_hold[i] != 0) &&
         (answer_owed(st, i) ||
          !withdrawal_to_repeat(st.sent[i], st.sent_seen[i], st.seen[i], st.children[i].active_here));
}

#ifndef NDEBUG
// Debug builds check update()'s shortcut against the full pass it stands for: each child it
// visits gets the full rule's activation, and every other child would have been told nothing.
bool agrees_with_full_pass(const goal_state& st, task::node_kind kind, const task::activation& in,
                           const std::vector<size_t>& visit, const task::rule_params& p) {
  auto out = task::child_activations(kind, in, st.status, st.children.all(), p);
  for (size_t i = 0; i < out.size(); ++i) {
    if (std::binary_search(visit.begin(), visit.end(), i)) {
      if (out[i] != task::child_activation(kind, in, st.status, st.children, i, p)) return false;
    } else if (!nothing_new(st, i, out[i])) {
      return false;
    }
  }
  return true;
}
#endif

// Asks our parent for its answer: our view as it stands, numbered, marked as asking.
std::uint32_t ask_parent(caf::stateful_actor<goal_state>* self) {
  auto& st = self->state;
  const auto& v = st.last_view;
  auto seq = st.reports.next(v.active_here);
  auto m = status_of(st.ctx->slot_of(st.me), v, seq);
  m.asks = true;
  st.ctx->env->send_node(self, st.ctx->parent_of(st.me), std::move(m));
  return seq;
}

void update(caf::stateful_actor<goal_state>* self) {
  auto& st = self->state;
  const auto& ctx = *st.ctx;
  const task::tree_node& n = ctx.tree->at(st.me);

  node_status s = task::goal_status(n.kind, st.children);
  if (s != node_status::done && st.peers.done()) s = node_status::done;
  if (s != node_status::done && s != node_status::failed && st.peers.failed()) s = node_status::failed;

  task::activation in = st.input;
  if (n.collab == task::collaboration::exclusive) {
    // Claimed by a peer that ranks before us (or any peer, if we hold no claim): yield.
    if (task::exclusive_goal_yields(st.peers, st.claimed_here, ctx.robot)) {
      st.claimed_here = false;
      in = task::activation{};
    } else {
      if (s == node_status::active) st.claimed_here = true;
      if (s == node_status::inactive && st.claimed_here) s = node_status::active;
    }
    if (s == node_status::done || s == node_status::failed) st.claimed_here = false;
  } else if (n.collab == task::collaboration::joint && in.level > 0) {
    in.level += st.peers.level_sum();  // help is needed: peers add their level
  }
  if (s != st.status) {
    st.status = s;
    ctx.trace(st.me, std::string(task::to_string(s)));
  }
  if (st.status != node_status::inactive) st.handed_over = false;

  bool choice_news = false;
  std::vector<task::child_view> merged;  // choosing: the children with teammates' choices
  if (st.choosing) {
    // A teammate's choice counts as its alternative active there, whatever its leaves' claims
    // have told us yet: its OR's word comes in order with its answers (task/or_choices.hpp).
    merged = st.children.all();
    for (size_t j = 0; j < merged.size(); ++j)
      merged[j].active_elsewhere =
          merged[j].active_elsewhere || st.team_choices.chosen_elsewhere(static_cast<int>(j));
    int c = choice_here(st);
    if (c != st.choice) {
      st.choice = c;
      // Later than our last: a teammate tells a new choice from one said again by its time.
      st.choice_since =
          std::max(ctx.env->now(), std::nextafter(st.choice_since, std::numeric_limits<double>::infinity()));
      st.choice_unanswered = c >= 0 ? ctx.answerers(st.links) : std::vector<int>{};
      choice_news = true;
    }
  }
  // What child i gets, sent when it is news for it.
  auto consider = [&](size_t i, const task::activation& out) {
    if (nothing_new(st, i, out)) return;  // an owed answer is the repeat (pay_answers)
    const bool hold = hold_for(st, i);
    st.sent[i] = out;
    st.sent_hold[i] = hold;
    st.sent_seen[i] = stamp_for(st, i);
    if (st.children[i].status == node_status::done && out.level <= 0) {
      // A DONE child does nothing with its withdrawal (a THEN's earlier steps): only the view
      // shows the level. Not sent, it costs the child and its robot a message each.
      ctx.env->show_level(ctx.robot, n.children[i], 0);
      return;
    }
    ctx.env->send_node(self, ctx.nodes[static_cast<size_t>(n.children[i])],
                       activation_msg{out.level, out.enabled, st.sent_seen[i], hold});
  };
  // A wide THEN or AND whose own input, status and hold are those of its last pass gives new
  // activations only to the children touched since (a report, an answer) and, for a THEN,
  // around its first open child then and now: the others would be told nothing new. Its
  // report so costs what it changes, not its number of children. (A pass over a few children
  // costs less than the bookkeeping: the 1,023-node binary tree measured so.)
  constexpr size_t wide = 4;
  const auto& last = st.last_pass;
  if (st.children.size() > wide && task::activates_per_child(n.kind) && !st.choosing && last.made &&
      last.in == in && last.status == st.status && last.hold == st.input_hold) {
    auto& visit = st.touched;
    if (n.kind == task::node_kind::then_node)
      for (size_t k : {last.first_open, static_cast<size_t>(st.children.first_open())}) {
        auto w = task::then_window(k, st.children.size(), ctx.tree->rules());
        for (size_t i = w.first; i < w.last; ++i) visit.push_back(i);
      }
    std::sort(visit.begin(), visit.end());  // in the order of a full pass
    visit.erase(std::unique(visit.begin(), visit.end()), visit.end());
    assert(agrees_with_full_pass(st, n.kind, in, visit, ctx.tree->rules()));
    for (size_t i : visit)
      consider(i, task::child_activation(n.kind, in, st.status, st.children, i, ctx.tree->rules()));
  } else {
    auto out = task::child_activations(n.kind, in, st.status, st.choosing ? merged : st.children.all(),
                                       ctx.tree->rules());
    for (size_t i = 0; i < out.size(); ++i) consider(i, out[i]);
  }
  st.touched.clear();
  st.last_pass = goal_state::pass{true, in, st.status, st.input_hold, st.children.first_open()};

  // Claims and levels go to the peers. DONE and FAILED do not: every copy derives them from
  // its children, whose leaves tell every robot (one message a robot instead of one per goal).
  // A choosing OR tells its choice with each of them, a change of choice on its own, and DONE.
  if (st.peers_care || st.choosing) {
    node_status s = st.status;
    double lvl = 0;
    if (st.choosing && s == node_status::done) {
      // A choosing OR tells its DONE: on the path of its answers, before any of them, so a
      // teammate that chose another alternative meanwhile learns it before it may complete
      // (our leaves' DONE travels another path and may come later).
    } else if (s == node_status::done || s == node_status::failed) {
      s = node_status::inactive;  // leaving ACTIVE for good: peers drop our claim
    } else if (s == node_status::active && n.collab == task::collaboration::joint) {
      // Only joint goals ask for help with their level; a shared goal's claim says "active
      // here", which is all an OR above it needs (docs/design-notes.md: levels of shared goals).
      lvl = st.input.level;
    }
    if (st.told.news(s, lvl) || choice_news) {
      peer_msg pm{st.me, ctx.robot, s, lvl, 0, st.choosing ? st.choice_since : 0, false};
      pm.choice = st.choosing ? st.choice : -1;
      ctx.tell_peers(self, std::move(pm), st.links);
    }
  }

  task::child_view v;
  v.status = st.status;
  v.active_here = st.status == node_status::active;
  v.active_elsewhere =
      st.peers.claimed() && st.status != node_status::done && st.status != node_status::failed;
  v.achieved = st.status == node_status::done;
  // DONE through this robot's work: it may go on next to us (task/between_steps.hpp).
  v.held_here = (st.status == node_status::done && !st.children.held().empty()) ||
                (st.status == node_status::inactive && st.handed_over);
  // Remaining work and progress are read only by an OR above: without one, not worked out.
  v.remaining = st.status == node_status::done || !st.remaining_matters
                    ? 0
                    : task::remaining_work(n.kind, st.children.all());
  v.progressed = st.remaining_matters && std::any_of(st.children.all().begin(), st.children.all().end(),
                                                     [](const task::child_view& c) {
                                                       return c.status == node_status::done || c.progressed;
                                                     });
  // Whether it is held is told with the report that makes it DONE (task::note_child_report).
  bool changed = v.status != st.last_view.status || v.active_here != st.last_view.active_here ||
                 v.active_elsewhere != st.last_view.active_elsewhere ||
                 (st.remaining_matters &&
                  (v.remaining != st.last_view.remaining || v.progressed != st.last_view.progressed));
  // A root reports to its robot, which needs only the end of the task (DONE or FAILED).
  if (n.parent < 0 && v.status != node_status::done && v.status != node_status::failed) {
    st.last_view = v;
    return;
  }
  if (!changed) return;
  st.last_view = v;
  auto seq = st.reports.next(v.active_here);
  auto m = status_of(ctx.slot_of(st.me), v, seq);
  if (v.status == node_status::failed) {
    m.fail_path = n.label() + "(" + n.id + ")";
    for (size_t i = 0; i < st.children.size(); ++i)
      if (st.children[i].status == node_status::failed) {
        if (i < st.child_fail_paths.size()) m.fail_path += " > " + st.child_fail_paths[i];
        break;
      }
    if (st.peers.failed() && m.fail_path.find('>') == std::string::npos)
      m.fail_path += ": failed at a teammate";
  }
  ctx.env->send_node(self, ctx.parent_of(st.me), std::move(m));
}

void recompute(caf::stateful_actor<goal_state>* self) {
  update(self);
  // A withdrawal held while active here applies once nothing under us is active any more.
  auto& st = self->state;
  if (st.withheld && st.reports.active_since == 0) {
    st.input = *std::exchange(st.withheld, std::nullopt);
    update(self);
  }
}

caf::behavior goal_node(caf::stateful_actor<goal_state>* self, node_context_ptr ctx, task::node_index me) {
  auto& st = self->state;
  st.ctx = std::move(ctx);
  st.me = me;
  const task::tree_node& n = st.ctx->tree->at(me);
  st.remaining_matters = st.ctx->remaining_matters(me);
  st.last_view.remaining = st.ctx->initial_remaining[static_cast<size_t>(me)];
  // Who reads a goal's claim at a peer: an exclusive goal itself (claimed), a joint one (its
  // level), and an OR parent (the child active elsewhere gets the activation). A shared goal
  // under THEN, AND or WHILE, or a root, has nobody to tell.
  task::node_index parent = st.ctx->tree->at(me).parent;
  st.peers_care = n.collab != task::collaboration::shared ||
                  (parent >= 0 && st.ctx->tree->at(parent).kind == task::node_kind::or_node);
  st.sent.resize(n.children.size());
  st.sent_seen.resize(n.children.size());
  st.seen.resize(n.children.size());
  st.sent_hold.resize(n.children.size());
  // Real clock, a team, and someone to answer: an OR tells and answers choices.
  st.choosing = n.kind == task::node_kind::or_node && st.ctx->team_size > 1 && st.ctx->answers_claims();
  if (st.choosing) st.team_choices = task::or_choices(st.ctx->team_size);
  // Until a child reports, it needs its whole work.
  std::vector<task::child_view> first(n.children.size());
  for (size_t i = 0; i < n.children.size(); ++i)
    first[i].remaining = st.ctx->initial_remaining[static_cast<size_t>(n.children[i])];
  st.children = task::child_views(std::move(first));
  st.ctx->enter_team(self);
  return {
      [self](const activation_msg& m) {
        auto g = self->state.ctx->env->guard(self);
        auto& st = self->state;
        st.parent_seen = std::max(st.parent_seen, m.seen);
        if (st.ctx->tree->at(st.me).parent >= 0 && stale_withdrawal(m, st.reports.active_since)) {
          st.withheld = task::activation{m.level, m.enabled};  // the parent answers our start
          return;
        }
        st.withheld.reset();
        st.input = task::activation{m.level, m.enabled};
        st.input_hold = m.hold;
        if (m.level > 0) st.live_input = st.input;
        self->state.ctx->env->show_level(self->state.ctx->robot, self->state.me, m.level);
        recompute(self);
        pay_answers(self);
      },
      [self](const status_msg& m) {
        auto g = self->state.ctx->env->guard(self);
        auto& st = self->state;
        if (m.slot < 0 || static_cast<size_t>(m.slot) >= st.children.size() || m.status > node_status::failed)
          return;
        auto i = static_cast<size_t>(m.slot);
        const auto& c = st.children[i];
        const bool was_active_here = c.active_here;
        if (st.ctx->tree->at(st.me).parent >= 0 && st.live_input.level > 0 &&
            start_crossed_withdrawal(st.input, st.sent[i], st.sent_seen[i], m.seq, c.active_here,
                                     m.active_here)) {
          st.withheld = st.input;  // our parent chose it before it knew of this start
          st.input = st.live_input;
        }
        task::note_child_report(st.children, i, view_of(m));
        st.touched.push_back(i);
        // Real clock: a start is answered, changed or not (stale_withdrawal.hpp, start_answered),
        // with the verdict of every goal above, each read after everything sent to it before:
        // a root answers at once, a goal once its parent has answered the report that asks it
        // (its own start, or an ask). Owed from here on, so that nothing sent meanwhile counts
        // as the answer. The virtual clock's robots decide at quiet points.
        const bool to_answer =
            !st.ctx->env->virtual_clock() && st.sent_seen[i] < m.seq &&
            (m.asks || start_to_answer(was_active_here, m.active_here, st.sent_seen[i], m.seq));
        const bool is_root = st.ctx->tree->at(st.me).parent < 0;
        if (to_answer && !is_root) st.owed_answers.push_back({i, m.seq, 0});
        st.seen[i] = m.seq;
        if (!m.fail_path.empty() || i < st.child_fail_paths.size()) {
          st.child_fail_paths.resize(st.children.size());
          st.child_fail_paths[i] = m.fail_path;
        }
        const auto reported = st.reports.seq;
        recompute(self);
        if (to_answer) {
          auto& owed = st.owed_answers;
          if (is_root || st.status == node_status::done || st.status == node_status::failed) {
            // Nothing above to ask (a DONE goal's answer is 0 anyway).
            owed.erase(std::remove_if(
                           owed.begin(), owed.end(),
                           [&](const goal_state::owed_answer& o) { return o.child == i && o.asked == 0; }),
                       owed.end());
            st.touched.push_back(i);                                  // no longer owed
            if (st.sent_seen[i] < st.seen[i]) answer_start(self, i);  // unless update() just did
          } else {
            // A report sent just now that began our activity is our start, which our parent
            // answers; otherwise we ask.
            bool started = st.reports.seq != reported && st.reports.active_since == st.reports.seq;
            std::uint32_t asked = started ? st.reports.seq : ask_parent(self);
            for (auto& o : owed)
              if (o.child == i && o.asked == 0) o.asked = asked;
          }
        }
      },
      [self](const let_go_msg& m) {
        auto g = self->state.ctx->env->guard(self);
        auto& st = self->state;
        // DONE: what it held matters to nobody (its parent holds on to it until a start next
        // to it supersedes that: the robot's start is there, above us).
        if (st.status == node_status::done || st.status == node_status::failed) return;
        st.handed_over = m.handed_over;
        const task::tree_node& n = st.ctx->tree->at(st.me);
        for (size_t i : task::let_go(st.children))
          if (!st.ctx->tree->at(n.children[i]).is_leaf())
            st.ctx->env->send_node(self, st.ctx->nodes[static_cast<size_t>(n.children[i])],
                                   let_go_msg{n.children[i], false});
        recompute(self);
      },
      [self](const peer_msg& m) {
        auto g = self->state.ctx->env->remote_guard(self);
        auto& st = self->state;
        if (!st.ctx->takes(self, st.me, m)) return;
        if (m.sync) st.peers.revive(m.robot);  // linked again (see behavior_node)
        bool to_answer = false, changed = false;
        if (st.choosing) {
          // Its choice; nonsense (out of range, or with a status that is no work) is none.
          int c = m.status == node_status::active && m.choice >= 0 &&
                          static_cast<size_t>(m.choice) < st.children.size() && std::isfinite(m.since)
                      ? m.choice
                      : -1;
          int before = st.team_choices.alternative_of(m.robot);
          to_answer = st.team_choices.apply(m.robot, c, m.since);
          changed = before != st.team_choices.alternative_of(m.robot);
        }
        if (st.peers.apply(task::peer_report{m.robot, m.status, m.level, m.score, m.since, m.achieved}) ||
            changed)
          recompute(self);
        // After our own news (a withdrawal its choice caused): by this answer it has them.
        if (to_answer) st.ctx->answer(self, st.me, m.robot, m.since, st.links);
      },
      [self](const peer_ack_msg& m) {
        auto g = self->state.ctx->env->remote_guard(self);
        auto& st = self->state;
        if (!st.choosing || m.node != st.me || m.robot < 0 || m.robot >= st.ctx->team_size ||
            m.since != st.choice_since)
          return;  // an answer to an earlier choice, or nonsense
        if (!drop_robot_from(st.choice_unanswered, m.robot)) return;
        if (st.choice_unanswered.empty()) recompute(self);  // the hold may end
      },
      [self](const peer_link_msg& m) {
        auto g = self->state.ctx->env->guard(self);
        auto& st = self->state;
        st.peers.revive(m.robot);
        st.links.add(m.robot, m.node);  // the same copy again after a freeze: tell it again
        // The whole state at once to the new (or returning) copy: what is done, what is held.
        auto s = st.status;
        if (s == node_status::done || s == node_status::failed ||
            (s == node_status::active && (st.peers_care || st.choosing))) {
          double lvl =
              s == node_status::active && st.ctx->tree->at(st.me).collab == task::collaboration::joint
                  ? st.input.level
                  : 0;
          peer_msg pm{st.me, st.ctx->robot, s, lvl, 0, 0, false};
          if (st.choosing && s == node_status::active) {
            pm.choice = st.choice;
            pm.since = st.choice_since;
          }
          st.ctx->env->send_remote(self, m.node, std::move(pm));
        }
        // Its choice may have come before its link (two paths into this process): answered now.
        if (st.choosing && st.team_choices.alternative_of(m.robot) >= 0)
          st.ctx->env->send_remote(self, m.node,
                                   peer_ack_msg{st.me, st.ctx->robot, st.team_choices.since_of(m.robot)});
      },
      [self](const peer_lost_msg& m) {
        auto g = self->state.ctx->env->guard(self);
        auto& st = self->state;
        st.links.remove(m.robot);
        bool changed = false;
        if (st.choosing) {
          changed = st.team_choices.alternative_of(m.robot) >= 0;
          st.team_choices.drop_robot(m.robot);
          changed = drop_robot_from(st.choice_unanswered, m.robot) || changed;
        }
        if (st.peers.drop_robot(m.robot) || changed) recompute(self);
      },
  };
}

}  // namespace

caf::actor spawn_goal_node(caf::event_based_actor* robot, node_context_ptr ctx, task::node_index me) {
  return robot->spawn<caf::linked>(goal_node, std::move(ctx), me);
}

}  // namespace teamtree::actors
