#include "teamtree/task/child_views.hpp"

#include <algorithm>

namespace teamtree::task {

child_views::child_views(std::vector<child_view> views) : views_(std::move(views)) {
  for (std::size_t i = 0; i < views_.size(); ++i) {
    count(views_[i], 1);
    if (views_[i].held_here) held_.push_back(i);
  }
  while (first_open_ < views_.size() && views_[first_open_].status == node_status::done) ++first_open_;
}

void child_views::count(const child_view& v, int sign) {
  auto add = [sign](std::uint32_t& n, bool yes) {
    if (yes) n = sign > 0 ? n + 1 : n - 1;
  };
  add(done_, v.status == node_status::done);
  add(failed_, v.status == node_status::failed);
  add(active_here_, v.active_here);
  add(busy_, v.active_here || v.held_here);
}

void child_views::set(std::size_t i, const child_view& v) {
  child_view& c = views_.at(i);
  if (c.held_here != v.held_here) {
    if (v.held_here)
      held_.push_back(i);
    else
      held_.erase(std::find(held_.begin(), held_.end(), i));
  }
  count(c, -1);
  c = v;
  count(c, 1);
  // DONE is final in practice, so the first open child only moves on (amortized constant);
  // a child that is open again is the first open one if it comes before.
  if (v.status != node_status::done)
    first_open_ = std::min(first_open_, static_cast<std::uint32_t>(i));
  else if (i == first_open_)
    while (first_open_ < views_.size() && views_[first_open_].status == node_status::done) ++first_open_;
}

}  // namespace teamtree::task
