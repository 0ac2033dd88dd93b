# The single-robot runtime: every node a CAF actor, the simulated world, the virtual and real
# clocks. Each file is its own executable and ctest entry.
teamtree_test(run_semantics_test SOURCES semantics.test.cpp LIBS teamtree::sim TIMEOUT 120)
teamtree_test(run_determinism_test SOURCES determinism.test.cpp LIBS teamtree::sim TIMEOUT 120)
teamtree_test(run_trace_settle_test SOURCES trace_settle.test.cpp LIBS teamtree::sim)
teamtree_test(run_quiet_test SOURCES quiet.test.cpp LIBS teamtree::sim TIMEOUT 120)
teamtree_test(run_behaviors_test SOURCES behaviors.test.cpp LIBS teamtree::sim TIMEOUT 120)
teamtree_test(run_cli_test SOURCES cli_run.test.cpp LIBS nlohmann_json::nlohmann_json TIMEOUT 120)
add_dependencies(run_cli_test teamtree)
# Issue 8: real-clock stalls of every kind and their reasons; reports that add up.
teamtree_test(run_stall_test SOURCES stall.test.cpp LIBS teamtree::sim nlohmann_json::nlohmann_json TIMEOUT 180)
add_dependencies(run_stall_test teamtree)
teamtree_test(run_report_sanity_test SOURCES report_sanity.test.cpp LIBS teamtree::sim TIMEOUT 180)
# A scenario's rule parameters take effect.
teamtree_test(run_rules_test SOURCES rules.test.cpp LIBS teamtree::sim TIMEOUT 120)
# kind: command behaviors and behavior params: programs run per attempt, their exit codes, stdout
# messages (run_command_test); timeouts, cancellation of their process groups, no orphan when the
# robot dies (run_command_cancel_test).
teamtree_test(run_command_test SOURCES command.test.cpp LIBS teamtree::sim nlohmann_json::nlohmann_json TIMEOUT 600)
add_dependencies(run_command_test teamtree)
teamtree_test(run_command_cancel_test SOURCES command_cancel.test.cpp LIBS teamtree::sim nlohmann_json::nlohmann_json TIMEOUT 600)
add_dependencies(run_command_cancel_test teamtree)
