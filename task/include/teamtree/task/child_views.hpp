#pragma once
// A goal's views of its children, with what its rules read of all of them kept as each one
// changes: how many are DONE, FAILED, keeping it ACTIVE here (active here or held, §2), the
// first child not DONE, the children held. A goal with many children (a THEN of 200 steps)
// then takes one child's report in time independent of their number; read over a plain
// vector, every report cost a pass over all of them (docs/design-notes.md, "A wide goal").

#include <cstddef>
#include <cstdint>
#include <vector>

#include "teamtree/task/activation.hpp"

namespace teamtree::task {

class child_views {
 public:
  child_views() = default;
  explicit child_views(std::vector<child_view> views);

  std::size_t size() const { return views_.size(); }
  const child_view& operator[](std::size_t i) const { return views_[i]; }
  const std::vector<child_view>& all() const { return views_; }
  /// The views, for a caller that keeps a plain vector (the tallies go with the object).
  std::vector<child_view> release() && { return std::move(views_); }

  /// Child i's view is now v.
  void set(std::size_t i, const child_view& v);

  std::size_t done() const { return done_; }
  std::size_t failed() const { return failed_; }
  std::size_t active_here() const { return active_here_; }
  /// Children active here or held: each keeps the goal ACTIVE here (§2, "Between steps").
  std::size_t busy() const { return busy_; }
  /// The children held (§2), in no particular order: few at a time.
  const std::vector<std::size_t>& held() const { return held_; }
  /// The first child not DONE; size() when every child is.
  std::size_t first_open() const { return first_open_; }

 private:
  void count(const child_view& v, int sign);
  std::vector<child_view> views_;
  std::uint32_t done_ = 0, failed_ = 0, active_here_ = 0, busy_ = 0, first_open_ = 0;  // ≤ max_nodes
  std::vector<std::size_t> held_;
};

}  // namespace teamtree::task
