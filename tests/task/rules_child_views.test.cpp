// A goal's children with their tallies (task/child_views.hpp) and the per-child activation of
// a THEN or an AND (child_activation), against the plain computations over the whole vector
// that they stand for: a goal reads them at every report, so they must agree after any
// sequence of reports.

#include <catch2/catch.hpp>
#include <random>

#include "teamtree/task/activation.hpp"
#include "teamtree/task/between_steps.hpp"
#include "teamtree/task/child_views.hpp"

using namespace teamtree::task;

namespace {

child_view random_view(std::mt19937& rng) {
  child_view v;
  v.status = static_cast<node_status>(std::uniform_int_distribution<int>(0, 3)(rng));
  v.active_here = rng() % 3 == 0;
  v.active_elsewhere = rng() % 4 == 0;
  v.achieved = rng() % 4 == 0;
  v.held_here = rng() % 4 == 0;
  v.remaining = static_cast<double>(rng() % 5);
  return v;
}

// The tallies counted from scratch.
void check_tallies(const child_views& c) {
  size_t done = 0, failed = 0, here = 0, busy = 0, first_open = c.size();
  std::vector<size_t> held;
  for (size_t i = 0; i < c.size(); ++i) {
    done += c[i].status == node_status::done;
    failed += c[i].status == node_status::failed;
    here += c[i].active_here;
    busy += c[i].active_here || c[i].held_here;
    if (c[i].held_here) held.push_back(i);
    if (c[i].status != node_status::done && first_open == c.size()) first_open = i;
  }
  CHECK(c.done() == done);
  CHECK(c.failed() == failed);
  CHECK(c.active_here() == here);
  CHECK(c.busy() == busy);
  CHECK(c.first_open() == first_open);
  auto listed = c.held();
  std::sort(listed.begin(), listed.end());
  CHECK(listed == held);
}

// The status rule as it read the whole vector before the tallies (docs/semantics.md §2).
node_status status_from_scratch(node_kind k, const std::vector<child_view>& children) {
  size_t done = 0, failed = 0;
  bool active = false;
  for (const auto& c : children) {
    done += c.status == node_status::done;
    failed += c.status == node_status::failed;
    active = active || c.active_here || c.held_here;
  }
  if (k == node_kind::then_node || k == node_kind::and_node) {
    if (failed) return node_status::failed;
    if (done == children.size()) return node_status::done;
  } else if (k == node_kind::or_node) {
    if (done) return node_status::done;
    if (failed == children.size()) return node_status::failed;
  } else if (k == node_kind::while_node) {
    if (failed) return node_status::failed;
    if (children.size() == 2 && children[0].status == node_status::done) return node_status::done;
  }
  return active ? node_status::active : node_status::inactive;
}

}  // namespace

TEST_CASE("child views: the tallies follow every change of a child's view", "[rules][child_views]") {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 200; ++trial) {
    size_t n = 1 + rng() % 12;
    std::vector<child_view> start(n);
    for (auto& v : start) v = random_view(rng);
    child_views c(start);
    check_tallies(c);
    for (int step = 0; step < 40; ++step) {
      size_t i = rng() % n;
      c.set(i, random_view(rng));
      check_tallies(c);
      for (auto k : {node_kind::then_node, node_kind::and_node, node_kind::or_node, node_kind::while_node})
        CHECK(goal_status(k, c) == status_from_scratch(k, c.all()));
    }
  }
}

TEST_CASE("child views: a THEN's first open child moves on as its steps are DONE, back if one is open again",
          "[rules][child_views]") {
  child_views c(std::vector<child_view>(4));
  CHECK(c.first_open() == 0);
  child_view done;
  done.status = node_status::done;
  c.set(1, done);
  CHECK(c.first_open() == 0);
  c.set(0, done);
  CHECK(c.first_open() == 2);  // past the step that was DONE first
  c.set(2, done);
  c.set(3, done);
  CHECK(c.first_open() == 4);
  CHECK(goal_status(node_kind::then_node, c) == node_status::done);
  c.set(1, child_view{});
  CHECK(c.first_open() == 1);
}

TEST_CASE("child views: one child's activation is its entry of the whole THEN's or AND's",
          "[rules][child_views]") {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 500; ++trial) {
    size_t n = 1 + rng() % 10;
    std::vector<child_view> views(n);
    for (auto& v : views) v = random_view(rng);
    // A THEN's earlier steps DONE, as the rule sees them mostly; sometimes not.
    if (rng() % 2) {
      size_t k = rng() % (n + 1);
      for (size_t i = 0; i < k; ++i) views[i].status = node_status::done;
    }
    child_views c(views);
    rule_params p;
    p.lookahead = static_cast<int>(rng() % 4);
    p.decay = 0.25 + 0.25 * static_cast<double>(rng() % 3);
    activation in{static_cast<double>(rng() % 3) * 0.5, rng() % 2 == 0};
    auto self = static_cast<node_status>(rng() % 4);
    for (auto k : {node_kind::then_node, node_kind::and_node}) {
      REQUIRE(activates_per_child(k));
      auto all = child_activations(k, in, self, views, p);
      for (size_t i = 0; i < n; ++i) CHECK(child_activation(k, in, self, c, i, p) == all[i]);
      if (k == node_kind::then_node && self != node_status::done && self != node_status::failed &&
          in.level > 0) {
        // A level only in the window (update() visits nothing outside it); all of it when enabled.
        auto w = then_window(c.first_open(), n, p);
        for (size_t i = 0; i < n; ++i) {
          bool inside = i >= w.first && i < w.last;
          if (all[i].level > 0) CHECK(inside);
          if (in.enabled) CHECK((all[i].level > 0) == inside);
        }
      }
    }
  }
  CHECK_FALSE(activates_per_child(node_kind::or_node));
  CHECK_FALSE(activates_per_child(node_kind::while_node));
}

TEST_CASE("child views: a report's hold and release as over the plain vector",
          "[rules][child_views][between]") {
  // The rule of note_child_report read over the whole vector (its first version), as the model.
  auto model = [](std::vector<child_view>& children, size_t i, const child_view& r) {
    child_view& c = children.at(i);
    bool was_done = c.status == node_status::done, was_active_here = c.active_here, held = false;
    if (r.status == node_status::done) {
      held = r.held_here && (!was_done || c.held_here);
    } else if (r.status == node_status::inactive && r.held_here && (was_active_here || c.held_here)) {
      held = true;
      for (size_t j = 0; j < children.size(); ++j)
        if (j != i && children[j].active_here) held = false;
    }
    c = r;
    c.held_here = held;
    if (r.active_here && !was_active_here)
      for (size_t j = 0; j < children.size(); ++j)
        if (j != i) children[j].held_here = false;
  };
  std::mt19937 rng(3);
  for (int trial = 0; trial < 200; ++trial) {
    size_t n = 1 + rng() % 8;
    std::vector<child_view> plain(n);
    child_views views(plain);
    for (int step = 0; step < 30; ++step) {
      size_t i = rng() % n;
      child_view r = random_view(rng);
      model(plain, i, r);
      note_child_report(views, i, r);
      for (size_t j = 0; j < n; ++j) {
        CHECK(views[j].held_here == plain[j].held_here);
        CHECK(views[j].status == plain[j].status);
      }
      check_tallies(views);
      if (rng() % 10 == 0) {
        auto a = let_go(views);
        for (auto& v : plain) v.held_here = false;
        check_tallies(views);
        CHECK(views.held().empty());
        for (size_t j : a) CHECK((views[j].active_here && views[j].status != node_status::done));
      }
    }
  }
}
