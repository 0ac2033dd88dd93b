#include "teamtree/task/or_choices.hpp"

#include <algorithm>

namespace teamtree::task {

bool or_choices::apply(int robot, int alternative, double since) {
  if (robot < 0 || static_cast<size_t>(robot) >= alternative_.size()) return false;
  auto r = static_cast<size_t>(robot);
  bool fresh = alternative >= 0 && (alternative_[r] != alternative || since_[r] != since);
  alternative_[r] = alternative < 0 ? -1 : alternative;
  since_[r] = since;
  return fresh;
}

void or_choices::drop_robot(int robot) {
  if (robot < 0 || static_cast<size_t>(robot) >= alternative_.size()) return;
  alternative_[static_cast<size_t>(robot)] = -1;
}

bool or_choices::chosen_elsewhere(int j) const {
  return std::find(alternative_.begin(), alternative_.end(), j) != alternative_.end();
}

bool or_choices::other_elsewhere(int i) const {
  return std::any_of(alternative_.begin(), alternative_.end(), [i](int a) { return a >= 0 && a != i; });
}

int or_choices::alternative_of(int robot) const {
  if (robot < 0 || static_cast<size_t>(robot) >= alternative_.size()) return -1;
  return alternative_[static_cast<size_t>(robot)];
}

double or_choices::since_of(int robot) const {
  if (robot < 0 || static_cast<size_t>(robot) >= since_.size()) return -1;
  return since_[static_cast<size_t>(robot)];
}

bool or_completion_held(const or_choices& team, int kept, bool all_answered) {
  return kept >= 0 && (!all_answered || team.other_elsewhere(kept));
}

}  // namespace teamtree::task
