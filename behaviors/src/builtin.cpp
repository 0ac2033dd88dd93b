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

class condition : public behavior {
public:
  void start(behavior_context& ctx) override {
    if (ctx.holds(ctx.spec().condition)) ctx.succeed();
  }
  void world_changed(behavior_context& ctx, const std::string& p, bool v) override {
    if (p == ctx.spec().condition && v) ctx.succeed();
  }
};

class maintain : public behavior {
public:
  void start(behavior_context& ctx) override { restore(ctx); }
  void resume(behavior_context& ctx) override { restore(ctx); }
  void pause(behavior_context& ctx) override { cancel(ctx); }
  void cancel(behavior_context& ctx) override {
    if (restoring_) ctx.cancel_timer(timer_);
    restoring_ = false;
  }
  void world_changed(behavior_context& ctx, const std::string& p, bool v) override {
    if (p != ctx.spec().condition) return;
    if (!v && !restoring_) {
      ctx.achieved(false);
      restore(ctx);
    }
  }
  void release(behavior_context& ctx) override {
    cancel(ctx);
    ctx.succeed();
  }

private:
  void restore(behavior_context& ctx) {
    const auto& cond = ctx.spec().condition;
    if (ctx.holds(cond)) {
      ctx.achieved(true);
      return;
    }
    restoring_ = true;
    timer_ = ctx.after(ctx.spec().duration / ctx.speed(), [this, &ctx, cond] {
      restoring_ = false;
      ctx.set(cond, true);
      ctx.achieved(true);
    });
  }
  bool restoring_ = false;
  timer_id timer_ = 0;
};

}  // namespace

std::unique_ptr<behavior> make_timed(const task::behavior_spec&) { return std::make_unique<timed>(); }
std::unique_ptr<behavior> make_condition(const task::behavior_spec&) { return std::make_unique<condition>(); }
std::unique_ptr<behavior> make_maintain(const task::behavior_spec&) { return std::make_unique<maintain>(); }

}  // namespace teamtree::behaviors
