# teamtree_library(NAME SOURCES … PUBLIC …): one library a top-level folder, as
# teamtree::NAME, with its include/ folder public, installed and exported.
function(teamtree_library name)
  cmake_parse_arguments(L "" "" "SOURCES;PUBLIC;PRIVATE" ${ARGN})
  add_library(teamtree_${name} ${L_SOURCES})
  add_library(teamtree::${name} ALIAS teamtree_${name})
  set_target_properties(teamtree_${name} PROPERTIES EXPORT_NAME ${name} OUTPUT_NAME teamtree_${name})
  target_include_directories(teamtree_${name} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(teamtree_${name} PUBLIC ${L_PUBLIC} PRIVATE ${L_PRIVATE} teamtree_warnings)
  install(TARGETS teamtree_${name} EXPORT teamtreeTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endfunction()
