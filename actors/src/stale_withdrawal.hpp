#pragma once
// Withdrawals that cross a start (docs/semantics.md §3, "A withdrawal crossing a start").
//
// A goal chooses what each child gets from its view of its children, and a child that starts
// tells its parent so while the parent may be choosing from an older view. An OR copy that
// hears a teammate's claim on another alternative before its own child's start would withdraw
// that child, though the rule, seeing both, keeps the first alternative: the survivor would
// depend on which message came first. So a parent stamps each activation with the last report
// it had from the child (activation_msg::seen), a child ignores a withdrawal stamped before the
// report of its start, and a parent that gets such a report after withdrawing the child says
// its verdict again, stamped with it. A goal between the two (a THEN under the OR) may have
// passed the withdrawal down before its child's start reached it: it takes its last live
// activation back and holds the withdrawal too, so that only the goal that chose it answers.

#include <cstdint>

#include "teamtree/actors/messages.hpp"

namespace teamtree::actors {

/// How a node numbers its reports to its parent, and which one began what it is doing now.
struct report_numbers {
  std::uint32_t seq = 0;           // of the last report (status_msg::seq)
  std::uint32_t active_since = 0;  // the report that said "active here" first (0: not active)
  /// The number of the next report, which says whether the node is active here.
  std::uint32_t next(bool active_here) {
    ++seq;
    if (!active_here)
      active_since = 0;
    else if (active_since == 0)
      active_since = seq;
    return seq;
  }
};

/// Whether a child whose current run (or activity) began with report `start_report` (0: none)
/// keeps running despite `m`: a withdrawal chosen before the parent had that report.
inline bool stale_withdrawal(const activation_msg& m, std::uint32_t start_report) {
  return m.level <= 0 && start_report > 0 && m.seen < start_report;
}

/// Whether a parent says its unchanged choice `sent` (stamped `sent_seen`) to a child again:
/// the choice withdraws it, and a report the choice did not know (up to `seen`) says that the
/// child is active here — it may be holding a stale withdrawal.
inline bool withdrawal_to_repeat(const task::activation& sent, std::uint32_t sent_seen, std::uint32_t seen,
                                 bool child_active_here) {
  return sent.level <= 0 && child_active_here && seen > sent_seen;
}

/// Whether a goal whose input is a withdrawal and whose child now reports a start (a report
/// `seq` that the goal's last word to it, the withdrawal `sent` stamped `sent_seen`, did not
/// know) holds that withdrawal, back on its last live input: the start crossed the withdrawal
/// on its way down, and the goal that chose it has yet to hear of it.
inline bool start_crossed_withdrawal(const task::activation& input, const task::activation& sent,
                                     std::uint32_t sent_seen, std::uint32_t seq, bool was_active_here,
                                     bool active_here) {
  return input.level <= 0 && sent.level <= 0 && active_here && !was_active_here && seq > sent_seen;
}

/// Real clock: whether the parent has answered the start that began with report `start_report`
/// (0: nothing begun), `parent_seen` being the latest stamp the parent has sent. On a loaded
/// machine a goal runs late: its robot may start a child from a view the goal has not yet
/// corrected (an OR's second alternative while the goal has yet to read that the first one
/// started, or ended). The goal reads the start after that news, so its answer to the start —
/// the activation stamped with it — is the verdict; a run completes only once it has it
/// (docs/semantics.md §3, "A start the parent has not seen").
inline bool start_answered(std::uint32_t parent_seen, std::uint32_t start_report) {
  return start_report == 0 || parent_seen >= start_report;
}

/// Whether a goal answers a child's report `seq` with the activation it already sent
/// (stamped `sent_seen`): the report is a start (`was_active_here` → `active_here`) and what
/// the goal sent since did not know it.
inline bool start_to_answer(bool was_active_here, bool active_here, std::uint32_t sent_seen,
                            std::uint32_t seq) {
  return active_here && !was_active_here && sent_seen < seq;
}

}  // namespace teamtree::actors
