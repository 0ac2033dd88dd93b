# The multi-robot team in one process: peers, self-organization, joint work (docs/semantics.md §3, §7,
# §8). Each file is its own executable and ctest entry.
teamtree_test(team_split_test SOURCES split.test.cpp LIBS teamtree::sim TIMEOUT 180)
teamtree_test(team_exclusive_test SOURCES exclusive.test.cpp LIBS teamtree::sim TIMEOUT 180)
teamtree_test(team_joint_test SOURCES joint.test.cpp LIBS teamtree::sim TIMEOUT 180)
teamtree_test(team_hetero_test SOURCES hetero.test.cpp LIBS teamtree::sim TIMEOUT 180)
teamtree_test(team_determinism_test SOURCES determinism.test.cpp LIBS teamtree::sim TIMEOUT 180)
# Issue 8: WHILE across robots (both clocks; 1, 2, 3, 6 robots; joint; nested; loss and resume)
# and the real clock's suitability (contested claims).
teamtree_test(team_while_across_test SOURCES while_across.test.cpp LIBS teamtree::sim TIMEOUT 180)
teamtree_test(team_contest_test SOURCES contest.test.cpp LIBS teamtree::sim nlohmann_json::nlohmann_json TIMEOUT 180)
add_dependencies(team_contest_test teamtree)
# An OR's alternatives started at once on different robots: the first keeps it, on every run.
teamtree_test(team_or_race_test SOURCES or_race.test.cpp LIBS teamtree::sim TIMEOUT 180)
# Changes along the relay tree (docs/semantics.md §4, "How a change travels"): team sizes at its
# depth boundaries, work far apart in it, robots that only relay; both clocks.
teamtree_test(team_relay_paths_test SOURCES relay_paths.test.cpp LIBS teamtree::sim TIMEOUT 180)
# ORs under load (docs/semantics.md §3 "A start the parent has not seen", §5 "Every teammate's
# answer", "Two alternatives at once"): OR-heavy trees, bursts, 1 to 300 robots, both clocks, and
# the binary pinned to one core beside a busy loop.
teamtree_test(team_alternatives_load_test SOURCES alternatives_load.test.cpp LIBS teamtree::sim nlohmann_json::nlohmann_json TIMEOUT 240)
set_tests_properties(team_alternatives_load_test PROPERTIES RESOURCE_LOCK busy_loops)  # see tests/net
# Wide goals (design-notes, session 16: a THEN or AND of more than four children passes only over
# the children touched; a stall's explanation asks the leaves): wide and nested THENs, ANDs,
# WHILE, OR, exclusive goals, lookaheads, stalls; both clocks; against the oracle; launch.
teamtree_test(team_wide_goals_test SOURCES wide_goals.test.cpp wide_goals_stall.test.cpp LIBS teamtree::sim teamtree_oracle_support nlohmann_json::nlohmann_json TIMEOUT 180)
add_dependencies(team_wide_goals_test teamtree)
