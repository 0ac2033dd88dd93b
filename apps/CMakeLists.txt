add_executable(teamtree
  main.cpp
  check_command.cpp
  dot_command.cpp
  run_command.cpp
  serve_setup.cpp
  run_metrics.cpp
  progress_line.cpp
  line_writer.cpp
  live_output.cpp
  net_setup.cpp
  world_command.cpp
  robot_command.cpp
  launch_command.cpp
  team_processes.cpp
  team_report.cpp
  chaos_command.cpp
  certs_command.cpp
  gantt_command.cpp
  replay_command.cpp
  view_lines.cpp
  task_input.cpp)
target_compile_definitions(teamtree PRIVATE TEAMTREE_VERSION="${PROJECT_VERSION}")
target_link_libraries(teamtree PRIVATE teamtree::task teamtree::sim teamtree::net teamtree::view spdlog::spdlog CLI11::CLI11 nlohmann_json::nlohmann_json teamtree_warnings)
install(TARGETS teamtree EXPORT teamtreeTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
