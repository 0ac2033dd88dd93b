#include "teamtree/sim/world_actor.hpp"

#include <algorithm>

#include "teamtree/actors/messages.hpp"

namespace teamtree::sim {

using namespace teamtree::actors;

namespace {

struct world_state {
  static inline const char* name = "teamtree.world";
  actors::run_env* env = nullptr;
  std::map<std::string, bool> predicates;
  std::map<std::string, std::string> values;  // as JSON text
  std::vector<task::world_event> events;      // scheduled by index (timer token)
  std::vector<caf::actor> subscribers;
  bool send_state = false;  // tell a new subscriber the whole world (robots that join late)
  std::string team;         // whose world it is (robots in other processes check it)
};

void set(world_actor_type::stateful_pointer<world_state> self, const std::string& p, bool v) {
  auto& st = self->state;
  auto it = st.predicates.find(p);
  if (it != st.predicates.end() && it->second == v) return;
  if (it == st.predicates.end() && !v) {
    st.predicates[p] = false;  // absent means false: nothing changed
    return;
  }
  st.predicates[p] = v;
  // The team's done marks are the runtime's memory, not world changes a user traces.
  std::int32_t node = 0, robot = 0;
  if (!actors::parse_done_mark(p, node, robot))
    st.env->log().record(
        trace_event{st.env->now(), st.env->round(), -1, -1, "world", p + "=" + (v ? "true" : "false"), 0});
  for (const auto& s : st.subscribers) st.env->send(self, s, world_update_msg{p, v});
}

void set_value(world_actor_type::stateful_pointer<world_state> self, const std::string& name,
               const std::string& json) {
  auto& st = self->state;
  auto it = st.values.find(name);
  if (it != st.values.end() && it->second == json) return;
  st.values[name] = json;
  st.env->log().record(trace_event{st.env->now(), st.env->round(), -1, -1, "world", name + "=" + json, 0});
  for (const auto& s : st.subscribers) st.env->send(self, s, world_value_msg{name, json});
}

world_actor_type::behavior_type world_actor(world_actor_type::stateful_pointer<world_state> self,
                                            run_env* env, std::map<std::string, bool> predicates,
                                            std::map<std::string, task::value> values,
                                            std::vector<task::world_event> events,
                                            bool send_state_on_subscribe, std::string team) {
  self->state.send_state = send_state_on_subscribe;
  self->state.team = std::move(team);
  self->state.env = env;
  self->state.predicates = std::move(predicates);
  for (const auto& [name, v] : values) self->state.values[name] = v.dump();
  self->state.events = std::move(events);
  // A subscriber in another process whose connection dropped (its heartbeats stopped for the
  // loss timeout: a freeze, or a starved CPU) subscribes again once it has reconnected; its old
  // handle is dead by then, so it is replaced, not kept.
  self->set_down_handler([self](const caf::down_msg& dm) {
    auto& subs = self->state.subscribers;
    subs.erase(std::remove_if(subs.begin(), subs.end(),
                              [&](const caf::actor& a) { return a.address() == dm.source; }),
               subs.end());
  });
  return {
      [self](const world_subscribe_msg& m) {
        auto g = self->state.env->guard(self);
        auto& st = self->state;
        if (!m.subscriber) return;
        auto& subs = st.subscribers;
        subs.erase(std::remove(subs.begin(), subs.end(), m.subscriber), subs.end());
        subs.push_back(m.subscriber);
        self->monitor(m.subscriber);
        // Across processes the whole state, every time: a subscriber that reconnects has missed
        // the updates sent while it was away.
        if (st.send_state) {
          for (const auto& [p, v] : st.predicates) st.env->send(self, m.subscriber, world_update_msg{p, v});
          for (const auto& [n, v] : st.values) st.env->send(self, m.subscriber, world_value_msg{n, v});
          st.env->send(self, m.subscriber, world_synced_atom::value);
        }
      },
      [self](epoch_atom) -> caf::result<std::string, std::int64_t> {
        return {self->state.team, self->state.env->epoch_ns()};
      },
      [self](const world_set_msg& m) {
        auto g = self->state.env->guard(self);
        set(self, m.predicate, m.value);
      },
      [self](const world_value_msg& m) {
        auto g = self->state.env->guard(self);
        set_value(self, m.name, m.json);
      },
      [self](const timer_msg& m) {
        // A scheduled world event came due.
        auto g = self->state.env->guard(self);
        self->state.env->timer_done();
        if (m.token >= self->state.events.size()) return;
        for (const auto& [p, v] : self->state.events[m.token].set) set(self, p, v);
        for (const auto& [n, v] : self->state.events[m.token].values) set_value(self, n, v.dump());
      },
  };
}

}  // namespace

world_actor_type spawn_world(caf::actor_system& sys, actors::run_env* env,
                             std::map<std::string, bool> predicates,
                             std::map<std::string, task::value> values, std::vector<task::world_event> events,
                             bool send_state_on_subscribe, std::string team) {
  return sys.spawn(world_actor, env, std::move(predicates), std::move(values), std::move(events),
                   send_state_on_subscribe, std::move(team));
}

void write_world(const actors::world_api& world, const behaviors::report& r) {
  if (r.kind == behaviors::report_kind::value)
    caf::anon_send(
        world, world_value_msg{r.text, r.val.dump(-1, ' ', false, task::value::error_handler_t::replace)});
  else if (r.kind == behaviors::report_kind::set)
    caf::anon_send(world, world_set_msg{r.text, r.val.get<bool>()});
}

}  // namespace teamtree::sim
