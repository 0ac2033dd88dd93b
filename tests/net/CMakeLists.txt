# A team across processes on 127.0.0.1 (docs/semantics.md §4, §8, §9): the world and every robot as real
# `teamtree` processes started by the tests, on free ports, over TLS (the default; the harness
# makes each team file's certificates); faults by signals (SIGKILL, SIGSTOP, SIGCONT, SIGINT);
# `teamtree launch`; authenticated teams and hostile connections (tls). Each file is its own
# executable and ctest entry.
teamtree_test(net_team_test SOURCES team.test.cpp
  LIBS teamtree::task nlohmann_json::nlohmann_json TIMEOUT 300)
add_dependencies(net_team_test teamtree)
teamtree_test(net_faults_test SOURCES faults.test.cpp
  LIBS nlohmann_json::nlohmann_json TIMEOUT 300)
add_dependencies(net_faults_test teamtree)
teamtree_test(net_launch_test SOURCES launch.test.cpp
  LIBS nlohmann_json::nlohmann_json TIMEOUT 300)
add_dependencies(net_launch_test teamtree)
teamtree_test(net_tls_test SOURCES tls.test.cpp
  LIBS nlohmann_json::nlohmann_json OpenSSL::SSL OpenSSL::Crypto TIMEOUT 300)
add_dependencies(net_tls_test teamtree)
# Issue 8 across processes: WHILE across robot processes, contested claims, the merged trace
# and line-buffered output.
teamtree_test(net_while_across_test SOURCES while_across.test.cpp
  LIBS nlohmann_json::nlohmann_json TIMEOUT 300)
add_dependencies(net_while_across_test teamtree)
teamtree_test(net_contest_test SOURCES contest.test.cpp
  LIBS nlohmann_json::nlohmann_json TIMEOUT 300)
add_dependencies(net_contest_test teamtree)
teamtree_test(net_launch_trace_test SOURCES launch_trace.test.cpp
  LIBS nlohmann_json::nlohmann_json TIMEOUT 300)
add_dependencies(net_launch_trace_test teamtree)
# Issue 9: `teamtree chaos` for a few trials (kill, stop, restart), and a network partition
# between robots in Linux network namespaces (root only; skipped otherwise).
teamtree_test(net_chaos_test SOURCES chaos.test.cpp
  LIBS nlohmann_json::nlohmann_json TIMEOUT 300)
add_dependencies(net_chaos_test teamtree)
teamtree_test(net_partition_test SOURCES partition.test.cpp
  LIBS nlohmann_json::nlohmann_json TIMEOUT 180)
add_dependencies(net_partition_test teamtree)
