#pragma once
// Single actors under CAF 0.17's deterministic scheduler (caf/scheduler/test_coordinator.hpp):
// nothing runs until the test calls run(), which handles every queued message on this thread,
// one at a time. A test injects a message, runs, and reads what the actor sent to the probes
// standing in for its parent, children, robot or subscribers: no threads, no sleeps.

#include <caf/all.hpp>
#include <caf/scheduler/test_coordinator.hpp>
#include <memory>
#include <vector>

namespace teamtree::testing::actors {

/// Every message a probe received, in order.
struct inbox {
  std::vector<caf::message> got;

  /// The messages of type T (the probe's whole mailbox, other types left out).
  template <class T>
  std::vector<T> of() const {
    std::vector<T> out;
    for (const auto& m : got)
      if (m.match_elements<T>()) out.push_back(m.get_as<T>(0));
    return out;
  }
  template <class T>
  size_t count() const {
    return of<T>().size();
  }
  void clear() { got.clear(); }
};
using inbox_ptr = std::shared_ptr<inbox>;

using never_atom = caf::atom_constant<caf::atom("tt_never")>;

/// A probe's behavior: keeps whatever comes and answers nothing.
inline caf::behavior recording(caf::event_based_actor* self, inbox_ptr box) {
  self->set_default_handler([box](caf::scheduled_actor*, caf::message_view& x) -> caf::result<caf::message> {
    box->got.push_back(x.copy_content_to_message());
    return caf::message{};  // an empty reply to a plain send is never sent
  });
  return {[](never_atom) {}};  // a behavior needs one handler; everything else is recorded
}

class actor_fixture {
 public:
  actor_fixture()
      : sys_(configure(cfg_)), sched_(dynamic_cast<caf::scheduler::test_coordinator&>(sys_.scheduler())) {}
  ~actor_fixture() { stop(); }
  actor_fixture(const actor_fixture&) = delete;
  actor_fixture& operator=(const actor_fixture&) = delete;

  caf::actor_system& sys() { return sys_; }
  /// Handles every queued message; returns how many.
  size_t run() { return sched_.run(); }
  /// Fires every pending timer (delayed message) and handles what follows; returns how many fired.
  size_t fire_timers() {
    auto n = sched_.trigger_timeouts();
    sched_.run();
    return n;
  }

  /// A probe and what it receives.
  std::pair<caf::actor, inbox_ptr> probe() {
    auto box = std::make_shared<inbox>();
    return {keep(sys_.spawn(recording, box)), box};
  }
  /// A probe that first spawns an actor linked to itself with `make(self)` (node actors are
  /// spawned by their robot): the probe then stands in for that robot.
  template <class Make>
  std::pair<caf::actor, inbox_ptr> probe_spawning(Make make, caf::actor& spawned) {
    auto box = std::make_shared<inbox>();
    // The box goes as a spawn argument, not a capture alone: CAF 0.17 binds a reference to
    // the null argument tuple of a lambda spawned without arguments (UBSan stops there).
    auto p = sys_.spawn(
        [make, &spawned](caf::event_based_actor* self, inbox_ptr b) {
          spawned = make(self);
          return recording(self, b);
        },
        box);
    run();  // the probe's init spawns the actor, whose init runs too
    return {keep(p), box};
  }
  /// Kills what the test spawned (linked node actors die with their probe parent) and lets
  /// the scheduler finish, so that the actor system can shut down. A fixture that owns what
  /// its actors use (their run_env) calls it in its own destructor, before that is gone.
  void stop() {
    for (const auto& a : spawned_) caf::anon_send_exit(a, caf::exit_reason::kill);
    spawned_.clear();
    sched_.run();
  }
  caf::actor keep(caf::actor a) {
    spawned_.push_back(a);
    return a;
  }

 private:
  static caf::actor_system_config& configure(caf::actor_system_config& cfg) {
    cfg.set("scheduler.policy", caf::atom("testing"));
    cfg.set("logger.file-verbosity", caf::atom("quiet"));
    return cfg;
  }
  caf::actor_system_config cfg_;
  caf::actor_system sys_;
  caf::scheduler::test_coordinator& sched_;
  std::vector<caf::actor> spawned_;
};

}  // namespace teamtree::testing::actors
