#pragma once
// The virtual clock (docs/semantics.md §7). World time stands still while messages are in flight and
// jumps to the next scheduled event only when the run is quiescent: the in-flight count of
// run_env is zero, which is exact, not guessed. At each quiescent point:
//   after events:        robots decide (decide_msg: each computes its choice, sends nothing)
//   after deciding:      the robots that chose something act (act_msg), one at a time, the best
//                        score first (ties: robot-id order), each followed by quiescence, then all decide
//                        again; if nobody chose anything, the next event (timer or world event) is delivered:
//                        one at a time, in (time, robot, node, token) order
// Acting one robot at a time keeps every wave of consequences (claims, refusals, joins) free of
// races between robots, so even the transient states in the trace are reproducible.
//   a blocking job runs: time stands still until it ends (rounds at this instant go on)
//   nothing scheduled:   the run is stalled: robots explain what they wait for
// So a run depends on the scenario and seed alone, not on threads or timing.

#include <caf/all.hpp>
#include <map>
#include <tuple>
#include <vector>

#include "teamtree/actors/messages.hpp"
#include "teamtree/actors/run_env.hpp"
#include "teamtree/sim/run_driver.hpp"

namespace teamtree::sim {

struct clock_state {
  static inline const char* name = "teamtree.clock";
  enum class phase { events, deciding, acting, explaining, stopped };
  using key = std::tuple<double, std::int64_t, std::int64_t, std::uint64_t>;
  actors::run_env* env = nullptr;
  std::vector<caf::actor> robots;
  caf::actor driver;
  std::map<key, caf::actor> queue;
  std::map<std::pair<caf::actor_addr, std::uint64_t>, key> index;  // for unschedule
  phase now = phase::events;
  std::uint64_t round = 0;
  std::vector<std::pair<double, std::int32_t>> to_act;  // (score, robot) of those that chose something
  size_t acting = 0;
  std::vector<task::leaf_block> blocks;  // the robots' explanations of a stall
};

using clock_ptr = actors::clock_api::stateful_pointer<clock_state>;

actors::clock_api::behavior_type virtual_clock(clock_ptr self, actors::run_env* env,
                                               std::vector<caf::actor> robots, caf::actor driver);

}  // namespace teamtree::sim
