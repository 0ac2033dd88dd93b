// A custom behavior in C++: `wave` takes its duration, sets `waved` in the world and succeeds;
// `plan_path` is a blocking call run off the scheduler threads. Both are registered under the
// kinds a task file names, then a scenario runs in this process.
#include <cstdio>
#include <iostream>

#include "teamtree/behaviors/registry.hpp"
#include "teamtree/sim/team_run.hpp"
#include "teamtree/task/loader.hpp"
#include "teamtree/task/task_tree.hpp"

namespace {

// A behavior never blocks: start() arranges work and returns; completion comes later.
class wave : public teamtree::behaviors::behavior {
 public:
  void start(teamtree::behaviors::behavior_context& ctx) override {
    timer_ = ctx.after(ctx.spec().duration / ctx.speed(), [&ctx] {
      ctx.set("waved", true);  // a world effect
      ctx.succeed();           // or ctx.fail("why")
    });
  }
  void cancel(teamtree::behaviors::behavior_context& ctx) override { ctx.cancel_timer(timer_); }

 private:
  teamtree::behaviors::timer_id timer_ = 0;
};

// Stands for a driver or a planner: it may block, since it runs on a thread of its own.
bool call_my_planner(const std::string& object) {
  return !object.empty();
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: wave_team SCENARIO.yaml\n";
    return 2;
  }
  try {
    auto scenario = teamtree::task::load_scenario_file(argv[1]);
    auto registry = teamtree::behaviors::registry::with_builtins();
    registry.add("wave", [](const teamtree::task::behavior_spec&) { return std::make_unique<wave>(); });
    registry.add_blocking(
        "plan_path", [](const teamtree::task::behavior_spec& spec) -> std::optional<std::string> {
          return call_my_planner(spec.object) ? std::nullopt : std::optional<std::string>("no path");
        });
    auto report = teamtree::sim::run_scenario(scenario, {}, registry);
    // The trace in world-time order: who started and ended what, when.
    auto tree = teamtree::task::task_tree::build(scenario.task);
    auto team = teamtree::sim::team_of(scenario);  // by rank, as trace events name robots
    for (const auto& e : report.trace)
      if (e.node >= 0 && (e.event == "start" || e.event == "end"))
        std::printf("[%6.1f] %s %s %s\n", e.t, team.at(static_cast<size_t>(e.robot)).id.c_str(),
                    e.event.c_str(), tree.at(e.node).label().c_str());
    // A blocking job takes the (wall) time it took, even on the virtual clock.
    std::printf("outcome: %s\nmakespan: %.1f s\n", teamtree::sim::to_string(report.result).c_str(),
                report.makespan);
    return report.result == teamtree::sim::outcome::done ? 0 : 1;
  } catch (const std::exception& e) {  // a bad file: its errors, FILE:LINE:COL each
    std::cerr << e.what() << "\n";
    return 2;
  }
}
