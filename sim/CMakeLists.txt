# teamtree::sim — the simulated world, the virtual clock, running scenarios and their reports.
teamtree_library(sim
  SOURCES src/capacity.cpp src/run_driver.cpp src/run_report.cpp src/team_run.cpp src/trace_settle.cpp src/virtual_clock.cpp src/world_actor.cpp
  PUBLIC teamtree::actors nlohmann_json::nlohmann_json)
