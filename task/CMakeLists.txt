# teamtree::task — the task model without actors: parsing, validation, ids, fingerprint,
# DOT export, bounds and the activation rules as pure functions.
add_library(teamtree_task
  src/behavior_spec.cpp
  src/bounds.cpp
  src/diagnostic.cpp
  src/dot.cpp
  src/expr.cpp
  src/fingerprint.cpp
  src/parser.cpp
  src/printer.cpp
  src/rules/activation.cpp
  src/rules/and_rule.cpp
  src/rules/or_rule.cpp
  src/rules/then_rule.cpp
  src/rules/while_rule.cpp
  src/scalar_positions.cpp
  src/scenario_loader.cpp
  src/task_loader.cpp
  src/task_spec.cpp
  src/task_tree.cpp
  src/validate.cpp
  src/yaml_fields.cpp)
add_library(teamtree::task ALIAS teamtree_task)
set_target_properties(teamtree_task PROPERTIES EXPORT_NAME task OUTPUT_NAME teamtree_task)
target_include_directories(teamtree_task PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(teamtree_task PRIVATE yaml-cpp teamtree_warnings)
install(TARGETS teamtree_task EXPORT teamtreeTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
