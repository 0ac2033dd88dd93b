#include "teamtree/behaviors/builtin.hpp"

#include <random>

namespace teamtree::behaviors {

namespace {

class timed : public behavior {
 public:
  void start(behavior_context& ctx) override {
    left_ = ctx.spec().duration / ctx.speed();
    resume(ctx);
  }
  void resume(behavior_context& ctx) override {
    began_ = ctx.now();
    timer_ = ctx.after(left_, [this, &ctx] { finish(ctx); });
  }
  void pause(behavior_context& ctx) override {
    ctx.cancel_timer(timer_);
    left_ -= ctx.now() - began_;  // progress is kept
    if (left_ < 0) left_ = 0;
  }
  void cancel(behavior_context& ctx) override { ctx.cancel_timer(timer_); }

 private:
  void finish(behavior_context& ctx) {
    const auto& s = ctx.spec();
    if (s.failure_rate > 0 && std::uniform_real_distribution<double>(0, 1)(ctx.rng()) < s.failure_rate) {
      ctx.fail("simulated failure (failure_rate " + std::to_string(s.failure_rate) + ")");
      return;
    }
    apply_effects(s, ctx);
    ctx.succeed();
  }
  double left_ = 0;
  double began_ = 0;
  timer_id timer_ = 0;
};

// Succeeds once its condition holds; paused (suspended), it waits to be resumed.
class condition : public behavior {
 public:
  void start(behavior_context& ctx) override {
    paused_ = false;
    if (ctx.holds(ctx.spec().condition)) ctx.succeed();
  }
  void pause(behavior_context&) override { paused_ = true; }
  void resume(behavior_context& ctx) override { start(ctx); }
  void world_changed(behavior_context& ctx, const std::string& p, bool v) override {
    if (!paused_ && p == ctx.spec().condition && v) ctx.succeed();
  }

 private:
  bool paused_ = false;
};

// Makes its condition true unless it holds, says achieved, and keeps it: a loss is reported at
// once (also while paused) and restored (not while paused). Released, it is done.
class maintain : public behavior {
 public:
  void start(behavior_context& ctx) override {
    paused_ = false;
    check(ctx);
  }
  void resume(behavior_context& ctx) override {
    paused_ = false;
    check(ctx);
  }
  void pause(behavior_context& ctx) override {
    paused_ = true;
    stop_restoring(ctx);  // restoring starts again, whole, when resumed
  }
  void cancel(behavior_context& ctx) override { stop_restoring(ctx); }
  void world_changed(behavior_context& ctx, const std::string& p, bool) override {
    if (p == ctx.spec().condition) check(ctx);
  }
  void release(behavior_context& ctx) override {
    stop_restoring(ctx);
    ctx.succeed();
  }

 private:
  // The condition as it is now: achieved when it holds (someone else may have made it true
  // meanwhile: the restoring stops), else lost and, unless paused, being restored.
  void check(behavior_context& ctx) {
    const auto& cond = ctx.spec().condition;
    if (ctx.holds(cond)) {
      stop_restoring(ctx);
      if (!achieved_) ctx.achieved(achieved_ = true);
      return;
    }
    if (achieved_) ctx.achieved(achieved_ = false);
    if (paused_ || restoring_) return;
    restoring_ = true;
    timer_ = ctx.after(ctx.spec().duration / ctx.speed(), [this, &ctx, cond] {
      restoring_ = false;
      ctx.set(cond, true);
      check(ctx);
    });
  }
  void stop_restoring(behavior_context& ctx) {
    if (restoring_) ctx.cancel_timer(timer_);
    restoring_ = false;
  }
  bool paused_ = false;
  bool restoring_ = false;
  bool achieved_ = false;
  timer_id timer_ = 0;
};

}  // namespace

std::unique_ptr<behavior> make_timed(const task::behavior_spec&) {
  return std::make_unique<timed>();
}
std::unique_ptr<behavior> make_condition(const task::behavior_spec&) {
  return std::make_unique<condition>();
}
std::unique_ptr<behavior> make_maintain(const task::behavior_spec&) {
  return std::make_unique<maintain>();
}

}  // namespace teamtree::behaviors
