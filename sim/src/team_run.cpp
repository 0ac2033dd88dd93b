#include "teamtree/sim/team_run.hpp"

#include <sys/resource.h>

#include <algorithm>
#include <caf/all.hpp>
#include <cstdlib>
#include <fstream>
#include <set>

#include "teamtree/actors/deadlines.hpp"
#include "teamtree/actors/messages.hpp"
#include "teamtree/actors/robot.hpp"
#include "teamtree/sim/capacity.hpp"
#include "teamtree/sim/run_driver.hpp"
#include "teamtree/sim/world_actor.hpp"
#include "teamtree/task/bounds.hpp"
#include "virtual_clock.hpp"

namespace teamtree::sim {

using namespace teamtree::actors;

namespace {

long current_rss_kib() {
  std::ifstream f("/proc/self/status");
  std::string line;
  while (std::getline(f, line))
    if (line.rfind("VmRSS:", 0) == 0) return std::stol(line.substr(6));
  return 0;
}

}  // namespace

void check_behavior_kinds(const task::scenario_spec& s, const behaviors::registry& reg) {
  reg.check_kinds(s.task);
}

std::vector<task::robot_spec> team_of(const task::scenario_spec& s, int count) {
  std::vector<task::robot_spec> robots = s.robots;
  if (count > 0 || robots.empty()) {
    // Identical robots able to do everything the scenario's robots can (or the task needs).
    task::robot_spec proto;
    std::set<std::string> caps;
    for (const auto& r : s.robots) caps.insert(r.capabilities.begin(), r.capabilities.end());
    if (s.robots.empty())
      for (const auto& [name, b] : s.task.behaviors)
        caps.insert(b.capabilities.begin(), b.capabilities.end());
    proto.capabilities.assign(caps.begin(), caps.end());
    int n = count > 0 ? count : 1;
    int width = static_cast<int>(std::to_string(n).size());
    robots.clear();
    for (int i = 1; i <= n; ++i) {
      std::string num = std::to_string(i);
      proto.id = "r" + std::string(static_cast<size_t>(width) - num.size(), '0') + num;
      robots.push_back(proto);
    }
  }
  std::stable_sort(robots.begin(), robots.end(),
                   [](const auto& a, const auto& b) { return task::robot_id_less(a.id, b.id); });
  return robots;
}

run_report run_scenario(const task::scenario_spec& scenario, const run_options& opt,
                        const behaviors::registry& registry) {
  check_behavior_kinds(scenario, registry);
  auto tree = std::make_shared<const task::task_tree>(task::task_tree::build(scenario.task));
  // Refused before anything is made (even the team's list) rather than out of memory later.
  std::size_t team_size = opt.robots > 0 ? static_cast<std::size_t>(opt.robots)
                                         : std::max<std::size_t>(1, scenario.robots.size());
  if (auto avail = available_memory_kib())
    if (auto why = too_big_for_memory(team_size, tree->size(), *avail)) throw std::runtime_error(*why);
  auto robots = team_of(scenario, opt.robots);
  bool virt = opt.clock.value_or(scenario.clock.kind) == task::clock_kind::virtual_clock;
  double speed = opt.speed.value_or(scenario.clock.speed);
  std::uint64_t seed = opt.seed.value_or(scenario.seed);
  double stall_timeout = opt.stall_timeout_s.value_or(scenario.stall_timeout_s);

  long rss_before = current_rss_kib();
  caf::actor_system_config cfg;
  register_messages(cfg);
  cfg.add_message_type<stalled_msg>("teamtree.stalled_msg");
  configure_scheduler(cfg, opt.scheduler, static_cast<std::size_t>(std::max(1, opt.threads)));
  cfg.set("logger.verbosity", caf::atom("quiet"));
  auto start_wall = std::chrono::steady_clock::now();
  run_report report;
  run_end end;
  {
    // The env outlives the actor system: ~actor_system waits for actors still writing into it.
    run_env env(virt, speed);
    env_watch watched(opt.on_env, env);  // between the env and the system: see env_watch.hpp
    if (!virt) env.set_claim_window(opt.claim_window_s.value_or(default_claim_window_s) * speed);
    caf::actor_system sys{cfg};
    if (opt.on_event)
      env.log().observe([&](const trace_event& e) {
        opt.on_event(e, e.robot >= 0 ? robots[static_cast<size_t>(e.robot)].id : "world", *tree);
      });
    caf::scoped_actor driver{sys};
    auto world = spawn_world(sys, &env, scenario.predicates, scenario.values, scenario.events);
    std::vector<caf::actor> robot_actors;
    // One copy of the team and of its counts for every robot: linear in the team.
    auto team = std::make_shared<const std::vector<task::robot_spec>>(robots);
    auto able = std::make_shared<const std::vector<int>>(task::able_in_team(*tree, robots));
    auto ranking =
        std::make_shared<const task::team_ranking>(task::rank_team(*tree, robots, scenario.objects));
    // How the robots reach each other's copies (relay_tree.hpp): one handle an actor.
    auto directory = robots.size() > 1 ? std::make_shared<team_directory>(static_cast<int>(robots.size()),
                                                                          static_cast<int>(tree->size()))
                                       : nullptr;
    for (size_t i = 0; i < robots.size(); ++i) {
      auto rc = robot_config_for(scenario, tree, team, static_cast<int>(i), seed, registry);
      rc.directory = directory;
      rc.able_in_team = able;
      rc.ranking = ranking;
      rc.env = &env;
      rc.world_actor = world;
      rc.hub = opt.hub;
      rc.driver = caf::actor_cast<caf::actor>(driver);
      robot_actors.push_back(spawn_robot(sys, std::move(rc)));
      driver->monitor(robot_actors.back());
    }
    clock_api clock;
    if (virt) {
      clock = sys.spawn(virtual_clock, &env, robot_actors, caf::actor_cast<caf::actor>(driver));
      env.set_clock(clock);
    }
    // No robot starts before every node actor of the team is initialized (in its peer group).
    for (size_t ready = 0; ready < robot_actors.size();)
      driver->receive(
          [&](ready_atom) { ++ready; },
          [&](const caf::down_msg& dm) {
            throw std::runtime_error("a robot actor ended while starting: " + sys.render(dm.reason));
          });
    // Every node actor is initialized now (spawned in its robot's initialization).
    report.rss_spawned_kib = current_rss_kib();
    report.rss_before_kib = rss_before;
    if (opt.hub) {
      // Counted like any message of the run: the world's handler ends it.
      opt.hub->on_world_write([world, &env](const behaviors::report& r) {
        env.begin_work();
        write_world(world, r);
      });
      if (opt.wait_controllers > 0 &&
          !opt.hub->wait_for_controllers(static_cast<size_t>(opt.wait_controllers),
                                         std::chrono::steady_clock::now() +
                                             std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                                 std::chrono::duration<double>(opt.controllers_timeout_s)))) {
        opt.hub->end_run();
        for (const auto& r : robot_actors) driver->send_exit(r, caf::exit_reason::kill);
        driver->send_exit(world, caf::exit_reason::kill);
        if (clock) driver->send_exit(clock, caf::exit_reason::kill);
        throw std::runtime_error("only " + std::to_string(opt.hub->controllers()) + " of " +
                                 std::to_string(opt.wait_controllers) + " controllers connected within " +
                                 std::to_string(opt.controllers_timeout_s) + " s");
      }
    }
    env.start_wall_clock();
    auto run_start = std::chrono::steady_clock::now();
    // Hold the run busy while it is set up, so the clock cannot see a quiet moment midway.
    env.begin_work();
    for (const auto& r : robot_actors) env.send(driver.ptr(), world, world_subscribe_msg{r});
    for (size_t i = 0; i < scenario.events.size(); ++i) {
      const auto& ev = scenario.events[i];
      if (virt)
        env.send(
            driver.ptr(), clock,
            schedule_msg{ev.at, caf::actor_cast<caf::actor>(world), -1, static_cast<std::int64_t>(i), i});
      else {
        env.begin_timer();
        caf::delayed_anon_send(world, env.wall_for(ev.at), timer_msg{i});  // not holding the driver
      }
    }
    for (const auto& r : robot_actors) env.send(driver.ptr(), r, go_atom::value);
    env.handled();

    run_driver run(driver.ptr(), env, *tree, robots, robot_actors, stall_timeout, last_event_at(scenario),
                   virt ? run_driver::end_wait::quiet : run_driver::end_wait::settle);
    end = run.run({});
    report.run_wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - run_start).count();
    auto rss_before_run = report.rss_before_kib;
    auto rss_spawned = report.rss_spawned_kib;
    auto run_wall = report.run_wall_s;
    report = make_report(env, *tree, robots, end.result, end.reason);
    report.rss_before_kib = rss_before_run;
    report.rss_spawned_kib = rss_spawned;
    report.run_wall_s = run_wall;
    if (opt.hub) opt.hub->end_run();
    for (const auto& r : robot_actors) driver->send_exit(r, caf::exit_reason::kill);
    driver->send_exit(world, caf::exit_reason::kill);
    if (clock) driver->send_exit(clock, caf::exit_reason::kill);
  }
  report.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_wall).count();
  read_usage(report);  // again: the peak includes the teardown
  return report;
}

}  // namespace teamtree::sim
