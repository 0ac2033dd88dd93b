teamtree_test(cli_test SOURCES cli.test.cpp LIBS teamtree::task nlohmann_json::nlohmann_json)
add_dependencies(cli_test teamtree)
teamtree_test(cli_limits_test SOURCES limits_cli.test.cpp LIBS teamtree::task)
add_dependencies(cli_limits_test teamtree)
# Issue 8: check catches what run would (unknown kinds, near-miss names, preconditions never set).
teamtree_test(cli_check_catches_test SOURCES check_catches.test.cpp LIBS teamtree::task TIMEOUT 120)
add_dependencies(cli_check_catches_test teamtree)
# Issue 12: run's progress line on a terminal (a pseudo-terminal, forkpty from libutil); its
# text and figures tested directly on apps/progress_line.cpp.
teamtree_test(cli_progress_line_test SOURCES progress_line.test.cpp ${PROJECT_SOURCE_DIR}/apps/progress_line.cpp
  LIBS teamtree::sim util TIMEOUT 180)
add_dependencies(cli_progress_line_test teamtree)
# Issue 13: a team too big for the machine is refused with the figures; 10,000 robots run.
teamtree_test(cli_capacity_test SOURCES capacity.test.cpp LIBS teamtree::sim TIMEOUT 180)
add_dependencies(cli_capacity_test teamtree)
# The actors' live lines, written by a thread of their own (apps/line_writer.cpp).
teamtree_test(cli_line_writer_test SOURCES line_writer.test.cpp ${PROJECT_SOURCE_DIR}/apps/line_writer.cpp TIMEOUT 120)
