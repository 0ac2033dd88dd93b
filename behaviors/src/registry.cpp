#include "teamtree/behaviors/registry.hpp"

#include <stdexcept>

#include "teamtree/behaviors/builtin.hpp"
#include "teamtree/task/diagnostic.hpp"

namespace teamtree::behaviors {

namespace {
// One blocking call; the context runs it on a worker and reports back.
class blocking_behavior : public behavior {
 public:
  explicit blocking_behavior(blocking_job job) : job_(std::move(job)) {}
  void start(behavior_context& ctx) override {
    auto job = job_;
    task::behavior_spec spec = ctx.spec();
    ctx.run_blocking([job, spec] { return job(spec); },
                     [&ctx](std::optional<std::string> failure) {
                       if (failure)
                         ctx.fail(*failure);
                       else
                         ctx.succeed();
                     });
  }

 private:
  blocking_job job_;
};
}  // namespace

registry registry::with_builtins() {
  registry r;
  r.add("timed", make_timed);
  r.add("condition", make_condition);
  r.add("maintain", make_maintain);
  r.add("command", make_command);
  // Without an endpoint nothing serves it; a run with one gives its nodes the hub instead.
  r.add("external", [](const task::behavior_spec&) { return make_external(nullptr); });
  return r;
}

void registry::add(const std::string& kind, behavior_factory factory) {
  factories_[kind] = std::move(factory);
}

void registry::add_blocking(const std::string& kind, blocking_job job) {
  add(kind, [job](const task::behavior_spec&) { return std::make_unique<blocking_behavior>(job); });
}

std::vector<std::string> registry::kinds() const {
  std::vector<std::string> out;
  for (const auto& [k, f] : factories_) out.push_back(k);
  return out;
}

std::unique_ptr<behavior> registry::create(const task::behavior_spec& spec) const {
  auto it = factories_.find(spec.kind);
  if (it == factories_.end()) {
    std::string msg = "behavior '" + spec.name + "' has unknown kind '" + spec.kind + "'";
    std::string near = task::closest_match(spec.kind, kinds());
    if (!near.empty()) msg += ": did you mean '" + near + "'?";
    throw std::out_of_range(msg);
  }
  return it->second(spec);
}

void registry::check_kinds(const task::task_spec& task) const {
  std::vector<task::diagnostic> errors;
  for (const auto& [name, b] : task.behaviors) {
    if (contains(b.kind)) continue;
    std::string msg = "behavior '" + name + "' has unknown kind '" + b.kind + "'";
    std::string near = task::closest_match(b.kind, kinds());
    msg += near.empty() ? " (registered kinds:" : ": did you mean '" + near + "'? (registered kinds:";
    for (const auto& k : kinds()) msg += " " + k;
    msg += ")";
    errors.push_back({task::severity::error, task.file, b.pos.line, b.pos.col, msg});
  }
  if (!errors.empty()) throw task::task_error(errors);
}

}  // namespace teamtree::behaviors
