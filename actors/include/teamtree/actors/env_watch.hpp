#pragma once
// Lets a reader outside the actors (metrics, a progress line) see a run's env while it exists:
// `watch` is told of it when the run has made it, and with nullptr before it goes. Declared
// right after the env and before the actor system, it is destroyed after the system (every
// actor has stopped writing) and before the env.

#include <functional>
#include <utility>

#include "teamtree/actors/run_env.hpp"

namespace teamtree::actors {

using env_watcher = std::function<void(run_env*)>;

class env_watch {
 public:
  env_watch(env_watcher watch, run_env& env) : watch_(std::move(watch)) {
    if (watch_) watch_(&env);
  }
  ~env_watch() {
    if (watch_) watch_(nullptr);
  }
  env_watch(const env_watch&) = delete;
  env_watch& operator=(const env_watch&) = delete;

 private:
  env_watcher watch_;
};

}  // namespace teamtree::actors
