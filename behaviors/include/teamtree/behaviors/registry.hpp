#pragma once
// Behaviors by name: a task file's `kind:` names one. The built-ins are registered under
// stable names (timed, condition, maintain); users add their own.

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "teamtree/behaviors/behavior.hpp"
#include "teamtree/task/task_spec.hpp"

namespace teamtree::behaviors {

using behavior_factory = std::function<std::unique_ptr<behavior>(const task::behavior_spec&)>;

/// A blocking job for add_blocking: nothing on success, a reason on failure.
using blocking_job = std::function<std::optional<std::string>(const task::behavior_spec&)>;

class registry {
 public:
  /// A registry with the built-in behaviors.
  static registry with_builtins();

  void add(const std::string& kind, behavior_factory factory);
  /// A behavior whose whole work is one blocking call (run off the scheduler threads).
  void add_blocking(const std::string& kind, blocking_job job);

  bool contains(const std::string& kind) const { return factories_.count(kind) > 0; }
  std::vector<std::string> kinds() const;
  /// Throws std::out_of_range naming the kind (and the closest known one) if unknown.
  std::unique_ptr<behavior> create(const task::behavior_spec& spec) const;
  /// Every behavior kind of the task must be registered before anything runs; throws
  /// task::task_error naming each unknown one, where it is described, and the registered kinds.
  void check_kinds(const task::task_spec& task) const;

 private:
  std::map<std::string, behavior_factory> factories_;
};

}  // namespace teamtree::behaviors
