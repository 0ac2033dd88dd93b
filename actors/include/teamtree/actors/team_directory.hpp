#pragma once
// The actors of a team in one process, by robot and node: how its robots reach each other
// (relay_tree.hpp), one handle an actor instead of a CAF group per node that every copy joined.
// Each robot fills its own row while it spawns its nodes, before it tells its driver it is
// ready; nothing reads a row before the team's go, which follows every robot's ready (the
// messages in between order the writes before the reads).

#include <caf/all.hpp>
#include <cstddef>
#include <vector>

namespace teamtree::actors {

class team_directory {
 public:
  team_directory(int robots, int nodes)
      : nodes_(nodes),
        robots_(static_cast<std::size_t>(robots)),
        copies_(static_cast<std::size_t>(robots) * static_cast<std::size_t>(nodes)) {}

  int robots() const { return static_cast<int>(robots_.size()); }
  int nodes() const { return nodes_; }
  const caf::actor& robot(int r) const { return robots_[static_cast<std::size_t>(r)]; }
  /// Robot r's copy of node n.
  const caf::actor& node(int r, int n) const { return copies_[slot(r, n)]; }

  void set_robot(int r, caf::actor a) { robots_[static_cast<std::size_t>(r)] = std::move(a); }
  void set_node(int r, int n, caf::actor a) { copies_[slot(r, n)] = std::move(a); }

 private:
  std::size_t slot(int r, int n) const {
    return static_cast<std::size_t>(r) * static_cast<std::size_t>(nodes_) + static_cast<std::size_t>(n);
  }
  int nodes_;
  std::vector<caf::actor> robots_;
  std::vector<caf::actor> copies_;  // robot-major
};

}  // namespace teamtree::actors
