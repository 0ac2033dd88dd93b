#pragma once
// The parameters of the activation rules (docs/semantics.md §3), set by a scenario's `rules:`.
// They travel with the task (task_spec::rules), so every robot of a team, in one process or
// many, runs the same rules, and the fingerprint tells a robot that runs others.

namespace teamtree::task {

struct rule_params {
  double decay = 0.5;  // d: later THEN steps, and x of a WHILE whose c is not achieved
  double boost = 0.5;  // β: the AND child active on this robot
  /// THEN: how many later steps see the task coming (a·d^j, not enabled); steps beyond get 0.
  /// Their level never enables anything, and without a horizon every step of a long THEN
  /// would re-send an activation to every later step (O(n) messages a step).
  int lookahead = 1;

  /// Ranges a scenario may set. d above 1 would rank a later step above the current one. β is
  /// bounded so that levels stay finite: (1 + β)^max_depth must not overflow a double.
  static constexpr double max_decay = 1.0;
  static constexpr double max_boost = 10.0;
  /// Each step of the horizon costs a message a step; past the widest THEN it changes nothing.
  static constexpr int max_lookahead = 1000;

  bool operator==(const rule_params& o) const {
    return decay == o.decay && boost == o.boost && lookahead == o.lookahead;
  }
  bool operator!=(const rule_params& o) const { return !(*this == o); }
};

}  // namespace teamtree::task
