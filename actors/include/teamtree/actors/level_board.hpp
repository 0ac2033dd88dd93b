#pragma once
// Every node's activation level, where the live view reads it (docs/live-view.md): each node
// actor stores its own with a relaxed atomic write as its activation changes, and the view
// samples the board when a browser wants a frame. No message, no lock; a run without a view
// has no board.

#include <atomic>
#include <cstddef>
#include <memory>

namespace teamtree::actors {

class level_board {
 public:
  level_board(std::size_t robots, std::size_t nodes)
      : robots_(robots), nodes_(nodes), levels_(new std::atomic<float>[robots * nodes]) {
    for (std::size_t i = 0; i < robots * nodes; ++i) levels_[i].store(-1.0f, std::memory_order_relaxed);
  }
  std::size_t robots() const { return robots_; }
  std::size_t nodes() const { return nodes_; }
  void set(int robot, int node, double level) {
    if (auto* c = slot(robot, node)) c->store(static_cast<float>(level), std::memory_order_relaxed);
  }
  /// < 0: never activated.
  double get(int robot, int node) const {
    auto* c = const_cast<level_board*>(this)->slot(robot, node);
    return c ? c->load(std::memory_order_relaxed) : -1.0;
  }

 private:
  std::atomic<float>* slot(int robot, int node) {
    if (robot < 0 || node < 0 || static_cast<std::size_t>(robot) >= robots_ ||
        static_cast<std::size_t>(node) >= nodes_)
      return nullptr;
    return &levels_[static_cast<std::size_t>(robot) * nodes_ + static_cast<std::size_t>(node)];
  }
  std::size_t robots_, nodes_;
  std::unique_ptr<std::atomic<float>[]> levels_;
};

}  // namespace teamtree::actors
