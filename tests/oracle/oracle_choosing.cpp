// §5: what a robot chooses at a decision round, and what a start does.
#include <algorithm>
#include <cmath>

#include "oracle_model.hpp"

namespace teamtree::oracle::detail {

bool model::runs_nothing(int r) const {
  for (int n = 0; n < N_; ++n)
    if (c_[r][n].running) return false;
  return true;
}

bool model::claimed(int r, node_index n) const {
  int peers = 0;
  for (int q = 0; q < R_; ++q)
    if (q != r && c_[q][n].running) ++peers;
  return leaf_[n].joint ? peers >= leaf_[n].max_agents : peers > 0;
}

std::vector<choice_item> model::choose(int r) const {
  struct cand {
    node_index n;
    double score;
    double urgency;
  };
  std::vector<cand> el;
  for (int n = 0; n < N_; ++n) {
    if (!tree_.at(n).is_leaf()) continue;
    const auto& li = leaf_[n];
    if (!act_[r][n].e) continue;
    double level = seen_level(r, n);
    if (!(level > 0)) continue;
    if (any_done_[n] || any_failed_[n] || c_[r][n].running) continue;
    if (claimed(r, n)) continue;
    if (!capable_[r][n]) continue;
    if (li.joint && li.able < li.min_agents) continue;
    bool pre = true;
    for (auto& l : li.pre) pre &= holds(l);
    if (!pre) continue;
    el.push_back({n, level * suit_[r][n], li.urgency});
  }
  std::sort(el.begin(), el.end(), [](const cand& x, const cand& y) {
    if (x.score != y.score) return x.score > y.score;
    if (x.urgency != y.urgency) return x.urgency > y.urgency;
    return x.n < y.n;
  });
  if (el.empty()) return {};
  std::vector<char> left_out(el.size(), 0);  // others' spread leaves (§5 Spreading, 4)
  if (runs_nothing(r)) {
    // §5 Spreading. 1: the leaves tied with the best, in node order, but of alternatives of
    // one OR only the first.
    std::vector<size_t> tied;
    for (size_t i = 0; i < el.size() && el[i].score == el[0].score && el[i].urgency == el[0].urgency; ++i)
      tied.push_back(i);
    std::sort(tied.begin(), tied.end(), [&](size_t x, size_t y) { return el[x].n < el[y].n; });
    std::vector<size_t> spread;
    for (size_t i : tied) {
      bool alt = false;
      for (size_t j : spread) alt |= alternatives(el[i].n, el[j].n);
      if (!alt) spread.push_back(i);
    }
    // 2: places, one a leaf, or a joint leaf as many as it still needs agents.
    std::vector<int> begin(spread.size()), width(spread.size());
    int total = 0;
    for (size_t k = 0; k < spread.size(); ++k) {
      node_index n = el[spread[k]].n;
      int w = 1;
      if (leaf_[n].joint) {
        int engaged = 0;
        for (int q = 0; q < R_; ++q)
          if (q != r && c_[q][n].running) ++engaged;
        w = std::max(1, leaf_[n].min_agents - engaged);
      }
      begin[k] = total;
      width[k] = w;
      total += w;
    }
    // 3: this robot's place among the idle teammates able to do the first spread leaf.
    node_index first = el[spread[0]].n;
    int place = 0, idle = 1;
    for (int q = 0; q < R_; ++q) {
      if (q == r || !runs_nothing(q) || !capable_[q][first]) continue;
      ++idle;
      if (suit_[q][first] > suit_[r][first] || (suit_[q][first] == suit_[r][first] && q < r)) ++place;
    }
    if (place >= total) return {};
    size_t mine = 0;
    for (size_t k = 0; k < spread.size(); ++k)
      if (begin[k] <= place && place < begin[k] + width[k]) mine = k;
    // 4: the spread leaves whose places begin below the number of those robots are theirs.
    for (size_t k = 0; k < spread.size(); ++k)
      if (k != mine && begin[k] < idle) left_out[spread[k]] = 1;
    // The robot's own spread leaf first.
    size_t at = spread[mine];
    auto item = el[at];
    el.erase(el.begin() + static_cast<long>(at));
    el.insert(el.begin(), item);
    char lo = left_out[at];
    left_out.erase(left_out.begin() + static_cast<long>(at));
    left_out.insert(left_out.begin(), lo);
  }
  // §5 Starting: the walk takes each leaf whose resources are free, unless it is an
  // alternative of a leaf already taken in this walk.
  std::set<std::string> used;
  for (int n = 0; n < N_; ++n)
    if (c_[r][n].running) used.insert(leaf_[n].res.begin(), leaf_[n].res.end());
  std::vector<choice_item> out;
  for (size_t i = 0; i < el.size(); ++i) {
    const auto& e = el[i];
    if (left_out[i]) continue;
    bool free = true;
    for (auto& x : leaf_[e.n].res) free &= !used.count(x);
    if (!free) continue;
    bool alt = false;
    for (auto& o : out) alt |= alternatives(e.n, o.n);
    if (alt) continue;
    used.insert(leaf_[e.n].res.begin(), leaf_[e.n].res.end());
    out.push_back({e.n, e.score});
  }
  return out;
}

bool model::alternatives(node_index a, node_index b) const {
  return a != b && tree_.at(common_ancestor(a, b)).kind == node_kind::or_node;
}

node_index model::common_ancestor(node_index a, node_index b) const {
  std::set<node_index> up;
  for (node_index x = a; x >= 0; x = tree_.at(x).parent) up.insert(x);
  for (node_index x = b; x >= 0; x = tree_.at(x).parent)
    if (up.count(x)) return x;
  return a;
}

bool model::start(int r, node_index n) {
  auto& c = c_[r][n];
  // §5 Starting: refused if running, DONE, FAILED, level 0 or claimed by the time it arrives.
  bool done = false, failed = false;
  for (int q = 0; q < R_; ++q) {
    done |= c_[q][n].done;
    failed |= c_[q][n].failed;
  }
  if (c.running || done || failed || !(seen_level(r, n) > 0) || claimed(r, n)) {
    trace(r, n, "refused");
    return false;
  }
  const auto& li = leaf_[n];
  c.running = true;
  c.suspended = false;
  c.waiting = false;
  c.progressing = false;
  ++c.starts;
  trace(r, n, "start");
  // §2: its goals are ACTIVE here from this start on, however soon it ends; an exclusive one
  // stays so (claimed) until it is DONE or FAILED, even when the leaf ends at once.
  for (node_index g = tree_.at(n).parent; g >= 0; g = tree_.at(g).parent)
    if (tree_.at(g).collab == collaboration::exclusive) gclaim_[r][g] = 1;
  // §6: a start that arrives when the leaf has a level but is not enabled (a stale choice) is
  // accepted, and the behavior is suspended at once.
  if (!act_[r][n].e) {
    c.suspended = true;
    trace(r, n, "suspend");
  }
  switch (li.kind) {
    case leaf_kind::timed:
      c.work_left = li.duration;
      break;
    case leaf_kind::condition:  // §6: at once if it holds at start; paused, it waits
      if (holds(li.cond) && !c.suspended) succeed(r, n);
      break;
    case leaf_kind::maintain:
      if (holds(li.cond)) {
        c.achieved = true;
        c.working = false;
        trace(r, n, "achieved");
      } else {
        c.achieved = false;
        c.working = true;
        c.work_left = li.duration;
      }
      break;
  }
  return true;
}

void model::rounds() {
  int count = 0;
  while (!ended_) {
    std::vector<std::vector<choice_item>> ch(R_);
    std::vector<int> order;
    for (int r = 0; r < R_; ++r) {
      ch[r] = choose(r);
      if (!ch[r].empty()) order.push_back(r);
    }
    ++res_.rounds;  // the round that chooses nothing counts too
    // §2 between steps: a robot that takes nothing this round lets go at once.
    // What that frees (an OR's other alternatives) is chosen from in another round.
    bool let = false;
    for (int r = 0; r < R_; ++r)
      if (ch[r].empty() && let_go(r)) let = true;
    if (let) propagate();
    if (order.empty() && !let) return;
    std::stable_sort(order.begin(), order.end(), [&](int x, int y) {
      if (ch[x][0].score != ch[y][0].score) return ch[x][0].score > ch[y][0].score;
      return x < y;
    });
    if (++count > opt_.max_rounds_per_instant) {
      give_up("too many rounds at one instant");
      return;
    }
    for (int r : order) {
      std::set<node_index> started;
      for (auto& item : ch[r])
        if (start(r, item.n)) started.insert(item.n);
      let_go(r, started);
      propagate();
      check_end();
      if (ended_) return;
    }
  }
}

}  // namespace teamtree::oracle::detail
