#pragma once
// Which alternative of an OR each teammate works on, as its OR copy said (real clock;
// docs/semantics.md §5, "Two alternatives at once").
//
// Two robots may take two alternatives of one OR, each before its copy of the other
// alternative has read the other's claim; a loaded machine can let both complete before either
// OR reads of the other. A leaf's claim goes to the copies of that leaf, so nothing orders it
// with anything the other robot's OR reads. OR copies therefore tell each other their choice
// and answer each other's, one pair of actors, in order: by a teammate's answer to our choice,
// every choice it made before it read ours has reached us. The alternative that keeps the
// activation (or_rule) holds its completion until every teammate has answered its choice and
// no teammate works on another alternative (their ORs, reading ours, withdraw theirs; or one of
// them completes first: a choosing OR tells its DONE, on the same path, before any answer).

#include <cstddef>
#include <vector>

namespace teamtree::task {

class or_choices {
 public:
  explicit or_choices(int robots = 0)
      : alternative_(static_cast<std::size_t>(robots), -1), since_(alternative_.size(), -1) {}

  /// Robot `robot` says it works on `alternative` (-1: none), a choice it made at world time
  /// `since` (each choice of a copy later than its last, also after a restart). Returns whether
  /// that is a choice we have not yet answered (to answer now). Out-of-range robots are ignored.
  bool apply(int robot, int alternative, double since);
  /// A robot lost or left: it works on nothing.
  void drop_robot(int robot);

  /// Whether some teammate works on alternative `j`.
  bool chosen_elsewhere(int j) const;
  /// Whether some teammate works on an alternative other than `i`.
  bool other_elsewhere(int i) const;
  /// The alternative robot `robot` works on (-1: none or unknown) and when it chose it.
  int alternative_of(int robot) const;
  double since_of(int robot) const;

 private:
  std::vector<int> alternative_;
  std::vector<double> since_;
};

/// Whether the run on alternative `kept` (the one the OR gives its activation, active here)
/// holds its completion: a teammate has not yet answered our choice, or works on another
/// alternative. (By the rule a teammate on a later one withdraws it once it reads ours; one on
/// another that it keeps — its view differs: it knows a part of its own DONE, say — withdraws
/// when its view catches up, or we do. Views converge, so one side always ends the hold.)
bool or_completion_held(const or_choices& team, int kept, bool all_answered);

}  // namespace teamtree::task
