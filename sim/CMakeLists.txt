# teamtree::sim — the simulated world, the virtual clock, running scenarios and their reports.
add_library(teamtree_sim src/run_report.cpp src/team_run.cpp src/virtual_clock.cpp src/world_actor.cpp)
add_library(teamtree::sim ALIAS teamtree_sim)
set_target_properties(teamtree_sim PROPERTIES EXPORT_NAME sim OUTPUT_NAME teamtree_sim)
target_include_directories(teamtree_sim PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(teamtree_sim PUBLIC teamtree::actors nlohmann_json::nlohmann_json PRIVATE teamtree_warnings)
install(TARGETS teamtree_sim EXPORT teamtreeTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
