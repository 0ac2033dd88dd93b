// libFuzzer target: the expression parser on any bytes. What parses and validates goes
// through the rest of the task layer (fuzz_support.hpp); what does not is a task_error.

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fuzz_support.hpp"

using namespace teamtree::task;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  task_spec spec;
  try {
    spec.roots.push_back(parse_expression(text, text_origin{"fuzz", 1, 1}));
  } catch (const task_error& e) {
    teamtree::fuzz::check_error(e);
    return 0;
  }
  add_default_behaviors(spec);
  auto diags = validate(spec, nullptr);
  teamtree::fuzz::check_diagnostics(diags);
  for (const auto& d : diags)
    if (d.level == severity::error) return 0;  // past a tree limit: nothing else may walk it
  teamtree::fuzz::exercise(spec, 2);
  return 0;
}
