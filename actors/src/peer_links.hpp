#pragma once
// The peer copies of one node that live in other processes, reached directly by actor handle.
// (Copies in this process are reached through the node's peer group.)

#include <caf/all.hpp>
#include <utility>
#include <vector>

namespace teamtree::actors {

class peer_links {
 public:
  /// False when that robot's copy was already linked (to the same actor).
  bool add(int robot, caf::actor node);
  void remove(int robot);
  const std::vector<std::pair<int, caf::actor>>& all() const { return links_; }

 private:
  std::vector<std::pair<int, caf::actor>> links_;
};

}  // namespace teamtree::actors
