# teamtree::view — seeing a run: a trace read back, the team's view model (what every robot's
# copy of the tree shows), Gantt charts, metrics text. Free of actors and of networking.
teamtree_library(view
  SOURCES src/metrics.cpp src/team_view.cpp src/replay.cpp src/trace_file.cpp src/gantt_model.cpp src/gantt.cpp
  PUBLIC teamtree::task nlohmann_json::nlohmann_json)
