#pragma once
// Steps and checks of the behavior node tests (behavior_node.test.cpp, behavior_answers.test.cpp):
// a teammate's report, the leaf's start as its robot orders it and its parent's answer, the
// leaf's trace, its timers.

#include <algorithm>
#include <catch2/catch.hpp>
#include <string>

#include "node_fixture.hpp"

namespace teamtree::testing::actors {

using ta::activation_msg;
using ta::leaf_msg;
using ta::peer_msg;
using ta::status_msg;
using tt::node_status;

// Leaf a (node 1) of the THEN at the root (node 0), robot 0 of a team of two.
constexpr tt::node_index leaf = 1;

inline peer_msg from_teammate(node_status s) {
  peer_msg m;
  m.node = leaf;
  m.robot = 1;
  m.status = s;
  m.score = 1;
  return m;
}

// The number of the leaf's last report to its parent, which says it is active here.
inline std::uint32_t start_report(node_fixture& f) {
  auto up = f.node(0).of<status_msg>();
  return !up.empty() && up.back().active_here ? up.back().seq : 0;
}

enum class parent { answers, silent };

// Starts the leaf, as its robot would; its parent answers the start as a goal does with the
// real clock (docs/semantics.md §3, "A start the parent has not seen"): with the activation it
// gave it, (1, enabled), stamped with the start's report.
inline void start_leaf(node_fixture& f, parent p = parent::answers) {
  ta::start_msg go;
  go.node = leaf;
  go.order = 1;
  f.tell(go);
  if (auto seq = start_report(f); p == parent::answers && seq > 0) f.tell(activation_msg{1.0, true, seq});
}

// Whether the leaf's trace has `event`.
inline bool traced(node_fixture& f, const std::string& event) {
  auto trace = f.env().log().sorted();
  return std::any_of(trace.begin(), trace.end(),
                     [&](const auto& e) { return e.node == leaf && e.event == event; });
}

// A success that waits: not DONE, and still working for the robot.
inline void check_success_waits(node_fixture& f) {
  CHECK_FALSE(traced(f, "end"));
  CHECK(f.node(0).of<status_msg>().back().status != node_status::done);
  CHECK(f.robot().of<leaf_msg>().back().phase == ta::leaf_phase::working);
}

// A teammate's copy got one answer from us (robot 0) to its claim begun at `since`.
inline void check_answered_once(inbox& copy, double since) {
  auto answers = copy.of<ta::peer_ack_msg>();
  REQUIRE(answers.size() == 1);
  CHECK(answers[0].node == leaf);
  CHECK(answers[0].robot == 0);
  CHECK(answers[0].since == since);
}

// Fires the run's timers (its behavior's, a confirm wait's) until none is left.
inline void run_out_timers(node_fixture& f) {
  for (int i = 0; i < 10 && f.fire_timers() > 0;) ++i;
}

}  // namespace teamtree::testing::actors
