// libFuzzer target: a task file from any bytes (load_task_text). What loads goes through
// the rest of the task layer (fuzz_support.hpp); what does not is a task_error — any other
// exception escapes and counts as a crash.

#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_support.hpp"
#include "teamtree/task/loader.hpp"

using namespace teamtree::task;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    task_spec spec = load_task_text(text, "fuzz.yaml");
    teamtree::fuzz::exercise(spec, 3);
  } catch (const task_error& e) {
    teamtree::fuzz::check_error(e);
  }
  return 0;
}
