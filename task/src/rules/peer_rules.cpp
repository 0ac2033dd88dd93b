// The peer rules (docs/semantics.md §4–§5): team view, news, verdicts.
#include <algorithm>
#include <climits>

#include "teamtree/task/peers.hpp"

namespace teamtree::task {

bool outranks(const rank& a, const rank& b) {
  if (a.score != b.score) return a.score > b.score;
  return a.robot < b.robot;
}

bool peer_state::apply(const peer_report& m) {
  auto it = std::lower_bound(claims_.begin(), claims_.end(), m.robot,
                             [](const claim& c, int r) { return c.robot < r; });
  bool present = it != claims_.end() && it->robot == m.robot;
  switch (m.status) {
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
    case node_status::active: {
      if (std::find(gone_.begin(), gone_.end(), m.robot) != gone_.end()) return false;
      claim c{m.robot, m.level, m.score, m.since, m.achieved};
      if (present) {
        if (it->level == c.level && it->score == c.score && it->since == c.since &&
            it->achieved == c.achieved)
          return false;
        *it = c;
        return true;
      }
      claims_.insert(it, c);
      return true;
    }
    case node_status::inactive:
      if (!present) return false;
      claims_.erase(it);
      return true;
  }
  return false;
}

void peer_state::revive(int robot) {
  gone_.erase(std::remove(gone_.begin(), gone_.end(), robot), gone_.end());
}

bool peer_state::drop_robot(int robot) {
  if (std::find(gone_.begin(), gone_.end(), robot) == gone_.end()) gone_.push_back(robot);
  auto it =
      std::find_if(claims_.begin(), claims_.end(), [robot](const claim& c) { return c.robot == robot; });
  if (it == claims_.end()) return false;
  claims_.erase(it);
  return true;
}

bool peer_state::achieved() const {
  return std::any_of(claims_.begin(), claims_.end(), [](const claim& c) { return c.achieved; });
}

double peer_state::level_sum() const {
  double sum = 0;
  for (const auto& c : claims_) sum += c.level;
  return sum;
}

const claim* peer_state::strongest() const {
  const claim* best = nullptr;
  for (const auto& c : claims_)
    if (!best || outranks(c.rank_of(), best->rank_of())) best = &c;
  return best;
}

claims_summary peer_state::summary() const {
  claims_summary s;
  if (const claim* best = strongest()) {
    s.any = true;
    s.strongest = best->rank_of();
    s.oldest_since = claims_.front().since;
    for (const auto& c : claims_) s.oldest_since = std::min(s.oldest_since, c.since);
  }
  return s;
}

int peer_state::first_claimant() const {
  return claims_.empty() ? INT_MAX : claims_.front().robot;
}

bool peer_news::news(node_status s, double level, bool achieved) {
  bool out = false;
  if (s == node_status::done || s == node_status::failed)
    out = status_ != s;
  else if (s == node_status::active)
    out = status_ != node_status::active || level != level_ || achieved != achieved_;
  else
    out = status_ == node_status::active;  // leaving ACTIVE: once
  if (out) {
    status_ = s;
    level_ = level;
    achieved_ = s == node_status::active && achieved;
  } else if (s == node_status::inactive) {
    status_ = s;
  }
  return out;
}

bool exclusive_goal_yields(const peer_state& peers, bool claimed_here, int me) {
  return peers.claimed() && (!claimed_here || peers.first_claimant() < me);
}

const claim* exclusive_loser(const peer_state& peers, const rank& me) {
  const claim* best = peers.strongest();
  return best && outranks(best->rank_of(), me) ? best : nullptr;
}

bool may_contest(const claims_summary& claims, const rank& me, double now, double window) {
  if (!claims.any) return true;
  if (window <= 0 || now - claims.oldest_since >= window) return false;  // younger than the window only
  return outranks(me, claims.strongest);
}

joint_verdict joint_engagement(const peer_state& peers, const rank& me, int min_agents, int max_agents) {
  joint_verdict v;
  v.engaged = 1 + static_cast<int>(peers.claims().size());
  if (v.engaged > max_agents) {
    int ahead = 0;
    for (const auto& c : peers.claims()) ahead += outranks(c.rank_of(), me);
    v.withdraw = ahead >= max_agents;
  }
  v.short_of_agents = v.engaged < min_agents;
  return v;
}

}  // namespace teamtree::task
