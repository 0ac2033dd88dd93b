# Seeing a run (issue 12). Each file is its own executable and ctest entry.
# GET /metrics' formatter (view::prometheus_text): the exposition format, escapes, histogram.
teamtree_test(view_metrics_test SOURCES metrics.test.cpp LIBS teamtree::view)
# The trace read back (view::read_trace), the Gantt chart (view::gantt_svg) on hand-made traces,
# and `teamtree gantt` / `run --gantt` on real runs, in one process and from a launched team.
teamtree_test(view_trace_file_test SOURCES trace_file.test.cpp LIBS teamtree::view TIMEOUT 120)
teamtree_test(view_gantt_test SOURCES gantt.test.cpp LIBS teamtree::view TIMEOUT 120)
teamtree_test(view_gantt_cli_test SOURCES gantt_cli.test.cpp LIBS nlohmann_json::nlohmann_json TIMEOUT 120)
add_dependencies(view_gantt_cli_test teamtree)
teamtree_test(view_gantt_launch_test SOURCES gantt_launch.test.cpp
  LIBS teamtree::view nlohmann_json::nlohmann_json TIMEOUT 300)
add_dependencies(view_gantt_launch_test teamtree)
# The live view's model (view::team_view) and the replay (view::replay), pure: statuses, holds,
# robots, frames and cursors, epochs, the event caps; pause, play, seek, speed on a test's clock.
teamtree_test(view_live_view_test SOURCES live_view.test.cpp LIBS teamtree::view)
teamtree_test(view_replay_test SOURCES replay.test.cpp LIBS teamtree::view)
