#pragma once
// Where behaviors carried out outside meet the controllers that carry them out
// (docs/controller-protocol.md). The endpoint attaches each controller that said hello; an
// external behavior gives its run to one that serves its robot and kind; the controller's
// reports come back to the run. No networking here: the endpoint (net/) implements the ports.
// Thread-safe: the endpoint calls from its I/O thread, behaviors from their nodes; nothing is
// called back while the hub's lock is held.

#include <chrono>
#include <condition_variable>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <vector>

#include "teamtree/behaviors/reports.hpp"
#include "teamtree/task/params.hpp"

namespace teamtree::behaviors {

/// One attempt of one leaf on one robot, as a controller is told of it (`start`).
struct outside_run {
  std::string id;  // "r1/0.1/2": robot / node / the hub's count
  std::string robot;
  std::string node;
  std::string behavior;  // goto(table)
  std::string kind;      // what a controller serves: the base name, goto
  std::string goal;      // the nearest named goal above
  task::value params = task::value::object();
  bool maintain = false;  // WHILE's condition: achieved / lost until released
  int attempt = 1;
};

/// A connected controller, as the endpoint implements it: send never blocks (a bounded
/// queue; a controller that does not read is dropped by the endpoint).
class controller_port {
 public:
  virtual ~controller_port() = default;
  virtual void send(const task::value& message) = 0;
};

/// Where a run hears its controller's reports (on the endpoint's thread).
using run_listener = std::function<void(const report&)>;

class controller_hub {
 public:
  /// A controller that said hello: it serves `kinds` ("*": every kind) of `robot`.
  int attach(const std::string& robot, std::vector<std::string> kinds, std::string name,
             std::shared_ptr<controller_port> port, bool wants_state);
  /// It is gone: each of its runs hears `failed` ("controller … disconnected").
  void detach(int controller);
  /// A report from a controller about one of its runs, or a world write / claim of its robot.
  /// False, with `error`, when it is not the controller's to make.
  bool deliver(int controller, const report& r, std::string& error);

  bool serves(const std::string& robot, const std::string& kind) const;
  /// Gives the run to a controller that serves it (the one attached first); false when none
  /// does. `run.id` is set here.
  bool start(outside_run& run, run_listener listener);
  /// cancel / pause / resume / release (and `why`, for cancel) to the run's controller. A
  /// cancel or release ends the run here: later reports about it are refused.
  void tell(const std::string& run, const std::string& type, const std::string& why = {});

  /// `changed` is called (on any thread, never under the lock) when the controllers of
  /// `robot` change: what is eligible there may have changed.
  void watch(const std::string& robot, std::function<void()> changed);
  /// A claim from a person's page (or controller) for `robot`: `claimed(node)` on its robot.
  void on_claim(const std::string& robot, std::function<void(const std::string&)> claimed);
  /// A world write from a controller (value or set), outside any run: `write(report)`.
  void on_world_write(std::function<void(const report&)> write);
  /// Sends `state` to the controllers of `robot` that asked for it (people's pages).
  void publish_state(const std::string& robot, const task::value& state);
  /// The runs of `robot` now, as `state.asks` lists them.
  task::value runs_of(const std::string& robot) const;

  std::size_t controllers() const;
  /// Waits (blocking: not on a scheduler thread) until `n` controllers are attached; false
  /// when the deadline passes first.
  bool wait_for_controllers(std::size_t n, std::chrono::steady_clock::time_point deadline) const;
  /// The run is over: its watchers, claim and world-write callbacks go (controllers stay).
  void end_run();

 private:
  struct controller {
    std::string robot;
    std::vector<std::string> kinds;
    std::string name;
    std::shared_ptr<controller_port> port;
    bool wants_state = false;
  };
  struct running {
    int controller = 0;
    outside_run run;
    run_listener listener;
    double progress = -1;
  };
  std::vector<std::function<void()>> watchers_of(const std::string& robot) const;

  mutable std::mutex m_;
  mutable std::condition_variable attached_;
  int next_controller_ = 0;
  std::uint64_t next_run_ = 0;
  std::map<int, controller> controllers_;
  std::map<std::string, running> runs_;
  std::multimap<std::string, std::function<void()>> watchers_;
  std::map<std::string, std::function<void(const std::string&)>> claims_;
  std::function<void(const report&)> world_write_;
};

/// A start message (docs/controller-protocol.md) for a run.
task::value start_message(const outside_run& run);

}  // namespace teamtree::behaviors
