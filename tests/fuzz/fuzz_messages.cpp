// The decoding of every message that crosses processes, from bytes, as CAF's binary
// deserializer (the BASP payload format) meets them, then what our handlers check before they
// take one in: no crash, no undefined behavior, no unbounded allocation, and a message that
// passes the checks changes a node's peer state without breaking it.
//
// The first byte picks the message type; the rest is its serialized form.

#include <caf/all.hpp>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "teamtree/actors/messages.hpp"
#include "teamtree/net/protocol.hpp"
#include "teamtree/task/peers.hpp"

using namespace teamtree;

namespace {

void require(bool ok, const char* what) {
  if (ok) return;
  std::fprintf(stderr, "fuzz property broken: %s\n", what);
  std::abort();
}

caf::actor_system& system_for_decoding() {
  static caf::actor_system_config cfg = [] {
    caf::actor_system_config c;
    net::register_net_messages(c);
    c.set("scheduler.max-threads", static_cast<std::size_t>(1));
    return c;
  }();
  // Never destroyed: CAF's actor_system destructor at exit runs after libFuzzer's own
  // teardown has begun and crashes in ref_counted::deref (seen after 15 M runs).
  static auto* sys = new caf::actor_system{cfg};
  return *sys;
}

template <class T>
bool decode(const uint8_t* data, size_t size, T& out) {
  caf::binary_deserializer source{system_for_decoding(), reinterpret_cast<const char*>(data), size};
  return !source(out);
}

// A peer message that passes the check may be applied: the peer state stays consistent.
void take_peer(const actors::peer_msg& m) {
  if (!actors::well_formed(m, m.node, 8)) return;
  task::peer_state st;
  st.apply(task::peer_report{m.robot, m.status, m.level, m.score, m.since, m.achieved});
  require(std::isfinite(st.level_sum()), "a well-formed peer message keeps the level sum finite");
  if (const auto* best = st.strongest()) require(best->robot == m.robot, "the only claim is the strongest");
  st.drop_robot(m.robot);
  require(!st.claimed(), "a dropped robot holds no claim");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  const uint8_t kind = data[0] % 11;
  ++data;
  --size;
  std::vector<task::robot_spec> team(3);
  team[0].id = "r1";
  team[1].id = "r2";
  team[2].id = "r3";
  switch (kind) {
    case 0: {
      actors::peer_msg m;
      if (decode(data, size, m)) take_peer(m);
      break;
    }
    case 1: {
      actors::robot_state_msg m;
      if (decode(data, size, m)) (void)actors::well_formed(m, 3);
      break;
    }
    case 2: {
      actors::world_set_msg m;
      decode(data, size, m);
      break;
    }
    case 3: {
      actors::world_update_msg m;
      decode(data, size, m);
      break;
    }
    case 4: {
      net::hello_msg m;
      if (decode(data, size, m)) (void)net::check_hello(m, "team", "fingerprint", team, 0);
      break;
    }
    case 5: {
      net::hello_reply m;
      if (decode(data, size, m)) (void)net::check_hello(m.me, "team", "fingerprint", team, 0);
      break;
    }
    case 6: {
      net::hello_done_msg m;
      decode(data, size, m);
      break;
    }
    case 7: {
      net::bye_msg m;
      decode(data, size, m);
      break;
    }
    case 8: {
      net::resync_msg m;
      decode(data, size, m);
      break;
    }
    case 9: {
      net::team_ready_msg m;
      decode(data, size, m);
      break;
    }
    default: {
      actors::world_subscribe_msg m;
      decode(data, size, m);
      break;
    }
  }
  return 0;
}
