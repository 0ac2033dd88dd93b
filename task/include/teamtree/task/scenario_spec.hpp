#pragma once
// A scenario: a task, the team that does it, the world it starts in, events and the clock.

#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "teamtree/task/task_spec.hpp"

namespace teamtree::task {

struct robot_spec {
  std::string id;
  std::vector<std::string> capabilities;
  std::optional<std::array<double, 2>> position;
  double speed = 1.0;                         // work rate: a behavior of duration d takes d / speed
  std::map<std::string, double> suitability;  // per behavior name, overrides the spec's
  std::string kind = "robot";                 // robot or human: for people reading reports
  std::string host = "127.0.0.1";             // a team across processes: where it listens
  int port = 0;                               // 0: the world's port + 1 + its rank
  source_pos pos;
};

/// Robot order (docs/semantics.md §1): ids compared with runs of digits as numbers, so that
/// r2 < r10 and r02 == r2 in rank; the team runs in this order and ties go to the first.
bool robot_id_less(const std::string& a, const std::string& b);

struct world_event {
  double at = 0;
  std::map<std::string, bool> set;
  std::map<std::string, value> values;
  source_pos pos;
};

enum class clock_kind { virtual_clock, real_clock };

struct clock_spec {
  clock_kind kind = clock_kind::virtual_clock;
  double speed = 1.0;  // real clock: world seconds per wall second
};

struct scenario_spec {
  std::string name;
  std::string team;  // a team across processes: its name (default: the scenario's)
  std::string world_host = "127.0.0.1";
  int world_port = 47100;  // where `teamtree world` listens
  std::string file;
  task_spec task;
  std::vector<robot_spec> robots;
  std::map<std::string, bool> predicates;
  std::map<std::string, value> values;  // world values beside the predicates (numbers, strings, …)
  std::map<std::string, std::array<double, 2>> objects;
  std::vector<world_event> events;
  clock_spec clock;
  std::uint64_t seed = 1;
  bool strict = false;           // behaviors in the tree must be described
  double stall_timeout_s = 5.0;  // real clock: wall seconds without progress before "stalled"
};

}  // namespace teamtree::task
