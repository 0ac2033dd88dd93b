# teamtree::actors — every goal and behavior node an actor, the robot (arbiter and supervisor).
add_library(teamtree_actors src/arbiter.cpp src/behavior_node.cpp src/goal_node.cpp src/messages.cpp
  src/node_context.cpp src/peer_view.cpp src/robot.cpp src/trace_log.cpp)
add_library(teamtree::actors ALIAS teamtree_actors)
set_target_properties(teamtree_actors PROPERTIES EXPORT_NAME actors OUTPUT_NAME teamtree_actors)
target_include_directories(teamtree_actors PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(teamtree_actors PUBLIC teamtree::task teamtree::behaviors CAF::core PRIVATE teamtree_warnings)
install(TARGETS teamtree_actors EXPORT teamtreeTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
