#include "teamtree/sim/capacity.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace teamtree::sim {

namespace {

std::optional<double> meminfo_kib(const char* field) {
  std::ifstream f("/proc/meminfo");
  std::string line;
  while (std::getline(f, line))
    if (line.rfind(field, 0) == 0) {
      std::istringstream in(line.substr(std::char_traits<char>::length(field)));
      double kib = 0;
      if (in >> kib) return kib;
    }
  return std::nullopt;
}

std::optional<double> file_bytes(const char* path) {
  std::ifstream f(path);
  std::string s;
  if (!(f >> s) || s == "max") return std::nullopt;
  try {
    return std::stod(s);
  } catch (...) {
    return std::nullopt;
  }
}

std::string gib(double kib) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f GiB", kib / (1024.0 * 1024.0));
  return buf;
}

}  // namespace

std::optional<double> available_memory_kib() {
  auto avail = meminfo_kib("MemAvailable:");
  auto limit = file_bytes("/sys/fs/cgroup/memory.max");
  auto used = file_bytes("/sys/fs/cgroup/memory.current");
  if (limit && used) {
    double cg = (*limit - *used) / 1024;
    if (!avail || cg < *avail) avail = cg;
  }
  return avail;
}

std::optional<std::string> too_big_for_memory(std::size_t robots, std::size_t nodes, double available_kib) {
  double need = memory_estimate::kib(robots, nodes);
  if (need <= available_kib) return std::nullopt;
  // The largest team that fits: kib() grows with robots, so bisect.
  std::size_t lo = 0, hi = robots;
  while (lo + 1 < hi) {
    std::size_t mid = lo + (hi - lo) / 2;
    (memory_estimate::kib(mid, nodes) <= available_kib ? lo : hi) = mid;
  }
  std::ostringstream out;
  out << robots << " robots of a " << nodes << "-node task are " << robots * nodes << " node actors, about "
      << gib(need) << " (" << memory_estimate::kib_per_node_actor << " KiB a node actor); this machine has "
      << gib(available_kib) << " available: at most " << lo << " robots of this task fit";
  return out.str();
}

}  // namespace teamtree::sim
