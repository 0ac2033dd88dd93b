# teamtree::behaviors — the behavior interface, the registry and the built-in behaviors.
add_library(teamtree_behaviors src/behavior.cpp src/builtin.cpp src/registry.cpp)
add_library(teamtree::behaviors ALIAS teamtree_behaviors)
set_target_properties(teamtree_behaviors PROPERTIES EXPORT_NAME behaviors OUTPUT_NAME teamtree_behaviors)
target_include_directories(teamtree_behaviors PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(teamtree_behaviors PUBLIC teamtree::task PRIVATE teamtree_warnings)
install(TARGETS teamtree_behaviors EXPORT teamtreeTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
