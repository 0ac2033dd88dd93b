# Benchmarks: commands that print JSON, each measuring raw CAF in the same run.
add_library(teamtree_bench_support STATIC raw_caf.cpp trace_gaps.cpp tree_gen.cpp)
target_link_libraries(teamtree_bench_support PUBLIC teamtree::sim CAF::core PRIVATE teamtree_warnings)

add_executable(decision_latency decision_latency.cpp)
target_link_libraries(decision_latency PRIVATE teamtree_bench_support nlohmann_json::nlohmann_json teamtree_warnings)

add_executable(team_stress team_stress.cpp)
target_link_libraries(team_stress PRIVATE teamtree_bench_support nlohmann_json::nlohmann_json teamtree_warnings)

add_executable(claim_latency claim_latency.cpp)
target_link_libraries(claim_latency PRIVATE teamtree_bench_support teamtree::net CAF::openssl nlohmann_json::nlohmann_json teamtree_warnings)
target_compile_definitions(claim_latency PRIVATE TEAMTREE_BINARY="$<TARGET_FILE:teamtree>")
add_dependencies(claim_latency teamtree)

add_executable(contest contest.cpp)
target_link_libraries(contest PRIVATE teamtree::sim nlohmann_json::nlohmann_json teamtree_warnings)
target_compile_definitions(contest PRIVATE TEAMTREE_BINARY="$<TARGET_FILE:teamtree>")
add_dependencies(contest teamtree)

add_executable(bench_tables bench_tables.cpp)
target_link_libraries(bench_tables PRIVATE nlohmann_json::nlohmann_json teamtree_warnings)

add_executable(controller_latency controller_latency.cpp)
target_link_libraries(controller_latency PRIVATE teamtree_bench_support teamtree::net spdlog::spdlog nlohmann_json::nlohmann_json teamtree_warnings)

find_package(Boost 1.74 REQUIRED)  # view_cost's browser: a Beast WebSocket client
add_executable(view_cost view_cost.cpp)
target_link_libraries(view_cost PRIVATE teamtree_bench_support teamtree::net Boost::headers nlohmann_json::nlohmann_json teamtree_warnings)

add_executable(process_team process_team.cpp)
target_link_libraries(process_team PRIVATE nlohmann_json::nlohmann_json teamtree_warnings)
target_compile_definitions(process_team PRIVATE TEAMTREE_BINARY="$<TARGET_FILE:teamtree>"
  TEAMTREE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(process_team teamtree)
