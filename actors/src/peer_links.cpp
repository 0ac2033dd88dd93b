#include "peer_links.hpp"

#include <algorithm>

namespace teamtree::actors {

bool peer_links::add(int robot, caf::actor node) {
  for (auto& [r, a] : links_)
    if (r == robot) {
      if (a == node) return false;
      a = std::move(node);  // the robot came back as a new process
      return true;
    }
  links_.emplace_back(robot, std::move(node));
  return true;
}

void peer_links::remove(int robot) {
  links_.erase(
      std::remove_if(links_.begin(), links_.end(), [robot](const auto& l) { return l.first == robot; }),
      links_.end());
}

}  // namespace teamtree::actors
