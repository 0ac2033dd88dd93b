# teamtree::net — robots in different processes: handshake, node directories, loss and return.
add_library(teamtree_net src/link.cpp src/protocol.cpp src/world_proxy.cpp)
add_library(teamtree::net ALIAS teamtree_net)
set_target_properties(teamtree_net PROPERTIES EXPORT_NAME net OUTPUT_NAME teamtree_net)
target_include_directories(teamtree_net PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(teamtree_net PUBLIC teamtree::actors CAF::io PRIVATE teamtree_warnings)
install(TARGETS teamtree_net EXPORT teamtreeTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
