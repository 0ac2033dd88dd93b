#include "teamtree/task/behavior_spec.hpp"

namespace teamtree::task {

std::string_view to_string(collaboration c) {
  switch (c) {
    case collaboration::exclusive:
      return "exclusive";
    case collaboration::shared:
      return "shared";
    case collaboration::joint:
      return "joint";
  }
  return "?";
}

literal parse_literal(const std::string& text) {
  if (!text.empty() && text[0] == '!') return {text.substr(1), false};
  return {text, true};
}

}  // namespace teamtree::task
