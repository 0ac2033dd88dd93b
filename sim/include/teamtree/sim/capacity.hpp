#pragma once
// Whether a team fits this machine's memory before it is spawned: a run that would not fit is
// refused with the figures, instead of running out of memory part way through spawning.

#include <cstddef>
#include <optional>
#include <string>

namespace teamtree::sim {

/// What one process's run costs, as measured by bench/team_stress (peak, CAF's own included),
/// with a margin: every node copy is an actor, and every robot keeps a word on each teammate.
struct memory_estimate {
  static constexpr double kib_per_node_actor = 5.0;
  static constexpr double bytes_per_robot_pair = 1.25;  // a robot's view of each teammate
  static constexpr double base_kib = 64.0 * 1024;       // the actor system, the tree, the report

  static double kib(std::size_t robots, std::size_t nodes) {
    double r = static_cast<double>(robots);
    return base_kib + r * static_cast<double>(nodes + 1) * kib_per_node_actor +
           r * r * bytes_per_robot_pair / 1024;
  }
};

/// Memory this process may still use, KiB: the kernel's MemAvailable, or the cgroup's limit
/// less its usage when lower; nullopt when neither can be read.
std::optional<double> available_memory_kib();

/// Why a team of `robots` on a tree of `nodes` does not fit in `available_kib`, with the
/// largest team of that tree that does; nullopt when it fits.
std::optional<std::string> too_big_for_memory(std::size_t robots, std::size_t nodes, double available_kib);

}  // namespace teamtree::sim
