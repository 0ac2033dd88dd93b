# The single-robot runtime: every node a CAF actor, the simulated world, the virtual and real
# clocks. Each file is its own executable and ctest entry.
teamtree_test(run_semantics_test SOURCES semantics.test.cpp LIBS teamtree::sim TIMEOUT 120)
teamtree_test(run_determinism_test SOURCES determinism.test.cpp LIBS teamtree::sim TIMEOUT 120)
teamtree_test(run_quiet_test SOURCES quiet.test.cpp LIBS teamtree::sim TIMEOUT 120)
teamtree_test(run_behaviors_test SOURCES behaviors.test.cpp LIBS teamtree::sim TIMEOUT 120)
teamtree_test(run_cli_test SOURCES cli_run.test.cpp LIBS nlohmann_json::nlohmann_json TIMEOUT 120)
add_dependencies(run_cli_test teamtree)
