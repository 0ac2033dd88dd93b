# teamtree::task — the task model without actors: parsing, validation, ids, fingerprint,
# DOT export, bounds and the activation rules as pure functions.
teamtree_library(task
  SOURCES
  src/behavior_spec.cpp
  src/bounds.cpp
  src/diagnostic.cpp
  src/dot.cpp
  src/expr.cpp
  src/fingerprint.cpp
  src/params.cpp
  src/parser.cpp
  src/printer.cpp
  src/robot_order.cpp
  src/rules/activation.cpp
  src/rules/between_steps.cpp
  src/rules/child_views.cpp
  src/rules/choice_rules.cpp
  src/rules/peer_rules.cpp
  src/rules/and_rule.cpp
  src/rules/or_rule.cpp
  src/rules/or_choices.cpp
  src/rules/then_rule.cpp
  src/rules/while_rule.cpp
  src/scalar_positions.cpp
  src/scenario_loader.cpp
  src/task_loader.cpp
  src/task_spec.cpp
  src/task_tree.cpp
  src/validate.cpp
  src/yaml_fields.cpp
  src/yaml_input.cpp
  src/yaml_nesting.cpp
  PUBLIC nlohmann_json::nlohmann_json
  PRIVATE yaml-cpp)
