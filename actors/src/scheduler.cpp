// Work stealing over a queue with constant-time ends (why: teamtree/actors/scheduler.hpp).
// The waiting strategy is CAF's own, with its defaults: poll hard, then poll with short
// sleeps, then sleep on a condition variable that a job from outside wakes.
#include "teamtree/actors/scheduler.hpp"

#include <array>
#include <atomic>
#include <caf/defaults.hpp>
#include <caf/policy/unprofiled.hpp>
#include <caf/resumable.hpp>
#include <caf/scheduler/coordinator.hpp>
#include <condition_variable>
#include <deque>
#include <mutex>
#include <random>
#include <thread>

namespace teamtree::actors {

namespace {

// Ready jobs of one worker: its own at the front, thieves' pick at the back.
class job_deque {
 public:
  job_deque() = default;
  job_deque(const job_deque&) {}  // a worker's initial data is copied: empty
  void push_front(caf::resumable* job) {
    guard g(lock_);
    jobs_.push_front(job);
    size_.store(jobs_.size(), std::memory_order_release);
  }
  void push_back(caf::resumable* job) {
    guard g(lock_);
    jobs_.push_back(job);
    size_.store(jobs_.size(), std::memory_order_release);
  }
  caf::resumable* pop_front() { return pop(true); }
  caf::resumable* pop_back() { return pop(false); }
  bool empty() const { return size_.load(std::memory_order_acquire) == 0; }

 private:
  // Held for a push or a pop of a std::deque only: spinning is cheaper than sleeping.
  struct guard {
    explicit guard(std::atomic_flag& f) : flag(f) {
      for (int spins = 0; flag.test_and_set(std::memory_order_acquire); ++spins)
        if (spins > 64) std::this_thread::yield();
    }
    ~guard() { flag.clear(std::memory_order_release); }
    std::atomic_flag& flag;
  };
  caf::resumable* pop(bool front) {
    if (empty()) return nullptr;
    guard g(lock_);
    if (jobs_.empty()) return nullptr;
    caf::resumable* job = front ? jobs_.front() : jobs_.back();
    if (front)
      jobs_.pop_front();
    else
      jobs_.pop_back();
    size_.store(jobs_.size(), std::memory_order_release);
    return job;
  }
  std::atomic_flag lock_ = ATOMIC_FLAG_INIT;
  std::atomic<std::size_t> size_{0};
  std::deque<caf::resumable*> jobs_;
};

class deque_stealing : public caf::policy::unprofiled {
 public:
  struct poll_strategy {
    std::size_t attempts;
    std::size_t steal_interval;
    caf::timespan sleep;
  };

  struct coordinator_data {
    explicit coordinator_data(caf::scheduler::abstract_coordinator*) {}
    std::atomic<std::size_t> next_worker{0};
  };

  struct worker_data {
    explicit worker_data(caf::scheduler::abstract_coordinator* p)
        : uniform(0, p->num_workers() > 1 ? p->num_workers() - 2 : 0) {
      namespace ws = caf::defaults::work_stealing;
      strategies = {{{ws::aggressive_poll_attempts, ws::aggressive_steal_interval, caf::timespan{0}},
                     {ws::moderate_poll_attempts, ws::moderate_steal_interval, ws::moderate_sleep_duration},
                     {1, ws::relaxed_steal_interval, ws::relaxed_sleep_duration}}};
    }
    worker_data(const worker_data& other)
        : rengine(std::random_device{}()), uniform(other.uniform), strategies(other.strategies) {}
    job_deque queue;
    std::minstd_rand rengine{std::random_device{}()};
    std::uniform_int_distribution<std::size_t> uniform;
    std::array<poll_strategy, 3> strategies;
    std::mutex lock;  // for sleeping and waking
    std::condition_variable cv;
    bool sleeping = false;
  };

  template <class Coordinator>
  void central_enqueue(Coordinator* self, caf::resumable* job) {
    auto n = d(self).next_worker.fetch_add(1, std::memory_order_relaxed);
    self->worker_by_id(n % self->num_workers())->external_enqueue(job);
  }

  template <class Worker>
  void external_enqueue(Worker* self, caf::resumable* job) {
    auto& w = d(self);
    w.queue.push_back(job);
    std::lock_guard<std::mutex> g(w.lock);
    if (w.sleeping) w.cv.notify_one();
  }

  template <class Worker>
  void internal_enqueue(Worker* self, caf::resumable* job) {
    d(self).queue.push_front(job);
  }

  template <class Worker>
  void resume_job_later(Worker* self, caf::resumable* job) {
    d(self).queue.push_back(job);  // it gave up the worker: behind what waits
  }

  template <class Worker>
  caf::resumable* dequeue(Worker* self) {
    auto& w = d(self);
    for (std::size_t k = 0; k < 2; ++k) {
      const auto& s = w.strategies[k];
      for (std::size_t i = 0; i < s.attempts; ++i) {
        if (auto job = w.queue.pop_front()) return job;
        if (i % s.steal_interval == 0)
          if (auto job = try_steal(self)) return job;
        if (s.sleep.count() > 0) std::this_thread::sleep_for(s.sleep);
      }
    }
    const auto& relaxed = w.strategies[2];
    for (std::size_t i = 1;; ++i) {
      bool woken;
      {
        std::unique_lock<std::mutex> g(w.lock);
        w.sleeping = true;
        woken = w.cv.wait_for(g, relaxed.sleep, [&] { return !w.queue.empty(); });
        w.sleeping = false;
      }
      if (woken) {
        if (auto job = w.queue.pop_front()) return job;
      } else if (i % relaxed.steal_interval == 0) {
        if (auto job = try_steal(self)) return job;
      }
    }
  }

  template <class Worker, class F>
  void foreach_resumable(Worker* self, F f) {
    while (auto job = d(self).queue.pop_front()) f(job);
  }

  template <class Coordinator, class F>
  void foreach_central_resumable(Coordinator*, F) {}

 private:
  template <class Worker>
  caf::resumable* try_steal(Worker* self) {
    auto p = self->parent();
    if (p->num_workers() < 2) return nullptr;
    auto victim = d(self).uniform(d(self).rengine);
    if (victim == self->id()) victim = p->num_workers() - 1;
    return d(p->worker_by_id(victim)).queue.pop_back();  // the oldest job
  }
};

}  // namespace

void configure_scheduler(caf::actor_system_config& cfg, scheduler_policy policy, std::size_t threads) {
  cfg.set("scheduler.max-threads", threads > 0 ? threads : std::size_t{1});
  if (policy == scheduler_policy::sharing)
    cfg.set("scheduler.policy", caf::atom("sharing"));
  else
    cfg.load<caf::scheduler::coordinator<deque_stealing>>();
}

}  // namespace teamtree::actors
