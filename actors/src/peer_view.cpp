#include "teamtree/actors/peer_view.hpp"

#include <algorithm>
#include <climits>

namespace teamtree::actors {

using task::node_status;

bool peer_view::apply(const peer_msg& m) {
  auto s = static_cast<node_status>(m.status);
  auto it = std::lower_bound(claims_.begin(), claims_.end(), m.robot,
                             [](const claim& c, int r) { return c.robot < r; });
  bool present = it != claims_.end() && it->robot == m.robot;
  switch (s) {
    case node_status::done:
      if (present) claims_.erase(it);
      if (done_) return present;
      done_ = true;
      return true;
    case node_status::failed:
      if (present) claims_.erase(it);
      if (failed_) return present;
      failed_ = true;
      return true;
    case node_status::active:
      if (std::find(gone_.begin(), gone_.end(), m.robot) != gone_.end()) return false;
      if (present) {
        if (it->level == m.level && it->suitability == m.suitability) return false;
        it->level = m.level;
        it->suitability = m.suitability;
        return true;
      }
      claims_.insert(it, claim{m.robot, m.level, m.suitability});
      return true;
    case node_status::inactive:
      if (!present) return false;
      claims_.erase(it);
      return true;
  }
  return false;
}

void peer_view::revive(int robot) { gone_.erase(std::remove(gone_.begin(), gone_.end(), robot), gone_.end()); }

bool peer_view::drop_robot(int robot) {
  if (std::find(gone_.begin(), gone_.end(), robot) == gone_.end()) gone_.push_back(robot);
  auto it = std::find_if(claims_.begin(), claims_.end(), [robot](const claim& c) { return c.robot == robot; });
  if (it == claims_.end()) return false;
  claims_.erase(it);
  return true;
}

double peer_view::level_sum() const {
  double sum = 0;
  for (const auto& c : claims_) sum += c.level;
  return sum;
}

int peer_view::first_claimant() const { return claims_.empty() ? INT_MAX : claims_.front().robot; }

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
  links_.erase(std::remove_if(links_.begin(), links_.end(), [robot](const auto& l) { return l.first == robot; }),
               links_.end());
}

bool peer_told::news(node_status s, double level) {
  bool out = false;
  if (s == node_status::done || s == node_status::failed) out = status_ != s;
  else if (s == node_status::active) out = status_ != node_status::active || level != level_;
  else out = status_ == node_status::active;  // leaving ACTIVE: once
  if (out) {
    status_ = s;
    level_ = level;
  } else if (s == node_status::inactive) {
    status_ = s;
  }
  return out;
}

}  // namespace teamtree::actors
