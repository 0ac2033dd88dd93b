// libFuzzer target: a scenario file from any bytes (load_scenario_text), as if it sat in
// configs/, so that `task: tea_and_sandwich.yaml` reads the real task file. What loads goes
// through the rest of the task layer (fuzz_support.hpp); what does not is a task_error.

#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_support.hpp"
#include "teamtree/task/loader.hpp"

using namespace teamtree::task;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::string file = std::string(TEAMTREE_SOURCE_DIR) + "/configs/fuzz_scenario.yaml";
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    scenario_spec s = load_scenario_text(text, file);
    teamtree::fuzz::require(!s.robots.empty() && s.robots.size() <= limits::max_robots,
                            "a team within the limit");
    teamtree::fuzz::exercise(s.task, static_cast<int>(s.robots.size()));
  } catch (const task_error& e) {
    teamtree::fuzz::check_error(e);
  }
  return 0;
}
