#include "raw_caf.hpp"

#include <algorithm>
#include <fstream>
#include <string>
#include <vector>

namespace teamtree::bench {

namespace {
using lap_atom = caf::atom_constant<caf::atom("bn_lap")>;
}  // namespace

template <class Msg>
double ring_hop_us(caf::actor_system& sys, int ring, int laps, int repeats, Msg token) {
  std::vector<double> samples;
  for (int rep = 0; rep < repeats; ++rep) {
    caf::scoped_actor self{sys};
    auto done = caf::actor_cast<caf::actor>(self);
    // Each actor forwards to the next; the last one counts laps and reports when done.
    std::vector<caf::actor> actors(static_cast<size_t>(ring));
    auto next = std::make_shared<std::vector<caf::actor>>(static_cast<size_t>(ring));
    for (int i = 0; i < ring; ++i) {
      (*next)[static_cast<size_t>(i)] =
          sys.spawn([next, i, ring, laps, done](caf::event_based_actor* a) -> caf::behavior {
            auto left = std::make_shared<int>(laps);
            return {[=](const Msg& m) {
              if (i == ring - 1 && --*left == 0) {
                a->send(done, lap_atom::value);
                return;
              }
              a->send((*next)[static_cast<size_t>((i + 1) % ring)], m);
            }};
          });
    }
    auto t0 = std::chrono::steady_clock::now();
    self->send((*next)[0], token);
    self->receive([](lap_atom) {});
    std::chrono::duration<double, std::micro> d = std::chrono::steady_clock::now() - t0;
    samples.push_back(d.count() / (static_cast<double>(ring) * laps));
    for (auto& a : *next) self->send_exit(a, caf::exit_reason::kill);
    next->clear();
  }
  std::sort(samples.begin(), samples.end());
  return samples[samples.size() / 2];
}

double raw_hop_us(caf::actor_system& sys, int ring, int laps, int repeats) {
  return ring_hop_us(sys, ring, laps, repeats, lap_atom::value);
}

double raw_struct_hop_us(caf::actor_system& sys, int ring, int laps, int repeats) {
  return ring_hop_us(sys, ring, laps, repeats, hop_msg{1.0, true});
}

double raw_flood_rate(caf::actor_system& sys, int count) {
  caf::scoped_actor self{sys};
  auto done = caf::actor_cast<caf::actor>(self);
  auto consumer = sys.spawn([count, done](caf::event_based_actor* a) -> caf::behavior {
    auto left = std::make_shared<int>(count);
    return {[=](int) {
      if (--*left == 0) a->send(done, lap_atom::value);
    }};
  });
  auto t0 = std::chrono::steady_clock::now();
  auto producer = sys.spawn([consumer, count](caf::event_based_actor* a) {
    for (int i = 0; i < count; ++i) a->send(consumer, i);
  });
  self->receive([](lap_atom) {});
  std::chrono::duration<double> d = std::chrono::steady_clock::now() - t0;
  self->send_exit(consumer, caf::exit_reason::kill);
  return count / d.count();
}

void register_bench_messages(caf::actor_system_config& cfg) {
  cfg.add_message_type<hop_msg>("bench.hop_msg");
}

long rss_kib() {
  std::ifstream f("/proc/self/status");
  std::string line;
  while (std::getline(f, line))
    if (line.rfind("VmRSS:", 0) == 0) return std::stol(line.substr(6));
  return 0;
}

double raw_actor_kib(caf::actor_system& sys, int count) {
  long before = rss_kib();
  std::vector<caf::actor> actors;
  actors.reserve(static_cast<size_t>(count));
  for (int i = 0; i < count; ++i)
    actors.push_back(sys.spawn([](caf::event_based_actor*) -> caf::behavior { return {[](int) {}}; }));
  long after = rss_kib();
  caf::scoped_actor self{sys};
  for (auto& a : actors) self->send_exit(a, caf::exit_reason::kill);
  return static_cast<double>(after - before) / count;
}

}  // namespace teamtree::bench
