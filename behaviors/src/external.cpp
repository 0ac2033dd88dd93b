// kind: external, and every behavior of a person (docs/controller-protocol.md): the run is
// given to a controller through the hub; its reports come back through the context's inbox.
// While the controller works, virtual world time stands still (like a blocking job's).

#include "outside_hold.hpp"
#include "teamtree/behaviors/builtin.hpp"
#include "teamtree/behaviors/controller_hub.hpp"

namespace teamtree::behaviors {

namespace {

class external : public behavior {
 public:
  explicit external(controller_hub* hub) : hub_(hub) {}
  ~external() override { stop("the run ended"); }

  void start(behavior_context& ctx) override {
    // A controller's work has side effects: it is asked once this robot's claim can no longer
    // be contested (the real clock's claim window), so that a robot that loses never starts it.
    if (ctx.claim_window() > 0 && !waiting_) {
      waiting_ = ctx.after(ctx.claim_window(), [this, &ctx] { ask(ctx); });
      return;
    }
    ask(ctx);
  }
  void cancel(behavior_context& ctx) override {
    if (waiting_) ctx.cancel_timer(std::exchange(waiting_, 0));
    stop("aborted");
  }
  void pause(behavior_context& ctx) override {
    if (waiting_) ctx.cancel_timer(std::exchange(waiting_, 0));
    unhold(ctx, {});  // world time goes on: the WHILE's condition must be restored meanwhile
    if (!id_.empty()) hub_->tell(id_, "pause");
  }

 private:
  void ask(behavior_context& ctx) {
    waiting_ = 0;
    const auto& spec = ctx.spec();
    if (!hub_)
      return ctx.fail("behavior '" + spec.name +
                      "' is carried out by a controller, and this run has no endpoint (--serve)");
    const run_place where = ctx.place();
    outside_run run;
    run.robot = where.robot;
    run.node = where.node;
    run.behavior = spec.name;
    run.kind = spec.base.empty() ? spec.name : spec.base;
    run.goal = where.goal;
    run.params = spec.params;
    run.maintain = where.maintains;
    run.attempt = where.attempt;
    auto inbox = ctx.inbox();
    if (!hub_->start(run,
                     [this, inbox, &ctx](const report& r) { inbox([this, &ctx, r] { on_report(ctx, r); }); }))
      return ctx.fail("no controller serves '" + run.kind + "' on " + run.robot);
    id_ = run.id;
    hold(ctx);
  }

 public:
  void resume(behavior_context& ctx) override {
    if (id_.empty()) return start(ctx);
    hub_->tell(id_, "resume");
    hold(ctx);
  }
  void release(behavior_context& ctx) override {
    if (waiting_) ctx.cancel_timer(std::exchange(waiting_, 0));
    if (!id_.empty()) hub_->tell(std::exchange(id_, {}), "release");
    ctx.succeed();
  }

 private:
  void on_report(behavior_context& ctx, const report& r) {
    switch (r.kind) {
      case report_kind::succeeded:
      case report_kind::failed:
        id_.clear();
        unhold(ctx, [&ctx, r] { apply_report(ctx, r); });
        break;
      case report_kind::achieved:
        // A maintenance behavior has done its part for now: world time may go on.
        if (ctx.place().maintains)
          unhold(ctx, [&ctx, r] { apply_report(ctx, r); });
        else
          apply_report(ctx, r);
        break;
      default:
        apply_report(ctx, r);
    }
  }
  void hold(behavior_context& ctx) { hold_.hold(ctx); }
  void unhold(behavior_context& ctx, std::function<void()> then) { hold_.release(ctx, std::move(then)); }
  void stop(const std::string& why) {
    if (hub_ && !id_.empty()) hub_->tell(std::exchange(id_, {}), "cancel", why);
  }

  controller_hub* hub_;
  std::string id_;  // the run the controller has, until it ends
  detail::outside_hold hold_;
  timer_id waiting_ = 0;  // the claim window, before the controller is asked
};

}  // namespace

std::unique_ptr<behavior> make_external(controller_hub* hub) {
  return std::make_unique<external>(hub);
}

}  // namespace teamtree::behaviors
