#pragma once
// Raw CAF baselines measured in the same run as teamtree's figures, so ratios hold on a noisy
// machine: the cost of one message hop along a chain of plain actors, and of a flood.

#include <caf/all.hpp>
#include <chrono>

namespace teamtree::bench {

/// Median wall time of one hop (µs): a token goes `laps` times around a ring of `ring` actors.
double raw_hop_us(caf::actor_system& sys, int ring, int laps, int repeats);
/// The same with a small struct as the token (like teamtree's messages: user types are
/// matched by type name in CAF 0.17, atoms by number).
double raw_struct_hop_us(caf::actor_system& sys, int ring, int laps, int repeats);

struct hop_msg {
  double level = 0;
  bool enabled = false;
};
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, hop_msg& x) {
  return f(caf::meta::type_name("hop_msg"), x.level, x.enabled);
}
/// Registers hop_msg.
void register_bench_messages(caf::actor_system_config& cfg);

/// One-way throughput (messages/s): one producer floods one consumer with `count` messages.
double raw_flood_rate(caf::actor_system& sys, int count);

/// RSS growth per plain CAF actor (KiB), spawning `count` idle actors.
double raw_actor_kib(caf::actor_system& sys, int count);

/// Current resident set size of this process, KiB.
long rss_kib();

}  // namespace teamtree::bench
