// Work stealing over a queue with constant-time ends (why: teamtree/actors/scheduler.hpp).
// The waiting strategy is CAF's own, with its defaults: poll hard, then poll with short
// sleeps, then sleep on a condition variable that a job from outside wakes.
#include "teamtree/actors/scheduler.hpp"

#include <array>
#include <atomic>
#include <caf/defaults.hpp>
#include <caf/detail/set_thread_name.hpp>
#include <caf/detail/thread_safe_actor_clock.hpp>
#include <caf/execution_unit.hpp>
#include <caf/ref_counted.hpp>
#include <caf/resumable.hpp>
#include <caf/scheduler/abstract_coordinator.hpp>
#include <condition_variable>
#include <deque>
#include <memory>
#include <mutex>
#include <random>
#include <set>
#include <thread>

namespace teamtree::actors {

namespace {

// Ready jobs of one worker: its own at the front, thieves' pick at the back.
class job_deque {
 public:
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

class stealing_coordinator;

// One scheduler thread. CAF 0.17's worker (caf/scheduler/worker.hpp) is the model, with two
// differences beside the queue: it sets no logger on its thread, and it does not name each job
// to the logger. CAF's log level here is quiet, yet its worker cross-casts every job to an
// actor (a dynamic_cast between types of different libraries: string compares of long
// mangled names) and looks the thread up in the logger's map under a lock, before and after
// every job, and so does every actor's resume while the thread has a logger: a fifth of all
// instructions of a chain of hops (callgrind, bench/decision_latency).
class stealing_worker final : public caf::execution_unit {
 public:
  stealing_worker(std::size_t id, stealing_coordinator& parent);
  void start();
  void join() { thread_.join(); }
  std::size_t id() const { return id_; }
  /// A job from any thread: behind the queued ones; wakes the worker if it sleeps.
  void external_enqueue(caf::resumable* job) {
    queue_.push_back(job);
    std::lock_guard<std::mutex> g(lock_);
    if (sleeping_) cv_.notify_one();
  }
  /// A job from this worker's own job: next, with its data still in cache.
  void exec_later(caf::resumable* job) override { queue_.push_front(job); }
  /// The oldest job, for a thief.
  caf::resumable* steal() { return queue_.pop_back(); }
  /// After the thread has ended: what is still queued.
  caf::resumable* take() { return queue_.pop_front(); }

 private:
  struct poll_strategy {
    std::size_t attempts;
    std::size_t steal_interval;
    caf::timespan sleep;
  };
  void run();
  caf::resumable* dequeue();
  caf::resumable* try_steal();

  std::size_t id_;
  stealing_coordinator& parent_;
  std::size_t max_throughput_;
  job_deque queue_;
  std::minstd_rand rengine_{std::random_device{}()};
  std::uniform_int_distribution<std::size_t> uniform_;
  std::array<poll_strategy, 3> strategies_;
  std::mutex lock_;  // for sleeping and waking
  std::condition_variable cv_;
  bool sleeping_ = false;
  std::thread thread_;
};

// The workers, the clock thread for timeouts and delayed messages, and the round-robin
// entry for jobs from outside (caf/scheduler/coordinator.hpp is the model).
class stealing_coordinator final : public caf::scheduler::abstract_coordinator {
 public:
  explicit stealing_coordinator(caf::actor_system& sys) : abstract_coordinator(sys) {}
  static caf::actor_system::module* make(caf::actor_system& sys, caf::detail::type_list<>) {
    return new stealing_coordinator(sys);
  }
  std::size_t workers() const { return workers_.size(); }
  stealing_worker& worker(std::size_t i) { return *workers_[i]; }

 protected:
  void start() override {
    for (std::size_t i = 0; i < num_workers(); ++i)
      workers_.emplace_back(std::make_unique<stealing_worker>(i, *this));
    for (auto& w : workers_) w->start();
    timer_ = std::thread{[this] {
      caf::detail::set_thread_name("caf.clock");
      system().thread_started();
      clock_.run_dispatch_loop();
      system().thread_terminates();
    }};
    abstract_coordinator::start();
  }
  void stop() override;
  void enqueue(caf::resumable* job) override {
    auto n = next_.fetch_add(1, std::memory_order_relaxed);
    workers_[n % workers_.size()]->external_enqueue(job);
  }
  caf::detail::thread_safe_actor_clock& clock() noexcept override { return clock_; }

 private:
  caf::detail::thread_safe_actor_clock clock_;
  std::vector<std::unique_ptr<stealing_worker>> workers_;
  std::atomic<std::size_t> next_{0};
  std::thread timer_;
};

stealing_worker::stealing_worker(std::size_t id, stealing_coordinator& parent)
    : caf::execution_unit(&parent.system()),
      id_(id),
      parent_(parent),
      max_throughput_(parent.max_throughput()),
      uniform_(0, parent.num_workers() > 1 ? parent.num_workers() - 2 : 0) {
  namespace ws = caf::defaults::work_stealing;
  strategies_ = {{{ws::aggressive_poll_attempts, ws::aggressive_steal_interval, caf::timespan{0}},
                  {ws::moderate_poll_attempts, ws::moderate_steal_interval, ws::moderate_sleep_duration},
                  {1, ws::relaxed_steal_interval, ws::relaxed_sleep_duration}}};
}

void stealing_worker::start() {
  thread_ = std::thread{[this] {
    caf::detail::set_thread_name("caf.multiplexer");
    system().thread_started();
    run();
    system().thread_terminates();
  }};
}

void stealing_worker::run() {
  for (;;) {
    auto job = dequeue();
    switch (job->resume(this, max_throughput_)) {
      case caf::resumable::resume_later:
        queue_.push_back(job);  // it gave up the worker: behind what waits
        break;
      case caf::resumable::done:
      case caf::resumable::awaiting_message:
        caf::intrusive_ptr_release(job);
        break;
      case caf::resumable::shutdown_execution_unit:
        return;
    }
  }
}

caf::resumable* stealing_worker::dequeue() {
  for (std::size_t k = 0; k < 2; ++k) {
    const auto& s = strategies_[k];
    for (std::size_t i = 0; i < s.attempts; ++i) {
      if (auto job = queue_.pop_front()) return job;
      if (i % s.steal_interval == 0)
        if (auto job = try_steal()) return job;
      if (s.sleep.count() > 0) std::this_thread::sleep_for(s.sleep);
    }
  }
  const auto& relaxed = strategies_[2];
  for (std::size_t i = 1;; ++i) {
    bool woken;
    {
      std::unique_lock<std::mutex> g(lock_);
      sleeping_ = true;
      woken = cv_.wait_for(g, relaxed.sleep, [&] { return !queue_.empty(); });
      sleeping_ = false;
    }
    if (woken) {
      if (auto job = queue_.pop_front()) return job;
    } else if (i % relaxed.steal_interval == 0) {
      if (auto job = try_steal()) return job;
    }
  }
}

caf::resumable* stealing_worker::try_steal() {
  auto n = parent_.workers();
  if (n < 2) return nullptr;
  auto victim = uniform_(rengine_);
  if (victim == id_) victim = n - 1;
  return parent_.worker(victim).steal();
}

// CAF's shutdown: a job that ends the worker that runs it, offered until every worker has run
// it (a thief may take it from the worker it was meant for); then the utility actors, the
// threads, what is still queued, the clock.
void stealing_coordinator::stop() {
  struct shutdown_job : caf::resumable, caf::ref_counted {
    resume_result resume(caf::execution_unit* eu, std::size_t) override {
      std::lock_guard<std::mutex> g(mtx);
      last = eu;
      cv.notify_all();
      return shutdown_execution_unit;
    }
    void intrusive_ptr_add_ref_impl() override { intrusive_ptr_add_ref(this); }
    void intrusive_ptr_release_impl() override { intrusive_ptr_release(this); }
    std::mutex mtx;
    std::condition_variable cv;
    caf::execution_unit* last = nullptr;
  };
  shutdown_job sh;
  std::set<stealing_worker*> alive;
  for (auto& w : workers_) {
    alive.insert(w.get());
    sh.ref();  // the job is released by nobody: keep it above zero
  }
  while (!alive.empty()) {
    (*alive.begin())->external_enqueue(&sh);
    std::unique_lock<std::mutex> g(sh.mtx);
    sh.cv.wait(g, [&] { return sh.last != nullptr; });
    alive.erase(static_cast<stealing_worker*>(sh.last));
    sh.last = nullptr;
  }
  stop_actors();
  for (auto& w : workers_) w->join();
  for (auto& w : workers_)
    while (auto job = w->take()) cleanup_and_release(job);
  clock_.cancel_dispatch_loop();
  timer_.join();
}

}  // namespace

void configure_scheduler(caf::actor_system_config& cfg, scheduler_policy policy, std::size_t threads) {
  cfg.set("scheduler.max-threads", threads > 0 ? threads : std::size_t{1});
  if (policy == scheduler_policy::sharing)
    cfg.set("scheduler.policy", caf::atom("sharing"));
  else
    cfg.load<stealing_coordinator>();
}

}  // namespace teamtree::actors
