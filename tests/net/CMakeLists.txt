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
# An OR raced across processes (docs/semantics.md §3, "A withdrawal crossing a start"): robots
# starting different alternatives at once; the first alternative started must win.
teamtree_test(net_or_race_test SOURCES or_race.test.cpp
  LIBS nlohmann_json::nlohmann_json TIMEOUT 300)
add_dependencies(net_or_race_test teamtree)
# "What a success waits for" across processes (docs/semantics.md §5; §8): a teammate frozen while
# another robot's run would end (its answer to the claim never comes until SIGCONT or its loss),
# and many short exclusive behaviors raced by 4–8 robot processes: nothing is done twice.
foreach(t answers_freeze answers_race)
  teamtree_test(net_${t}_test SOURCES ${t}.test.cpp LIBS nlohmann_json::nlohmann_json TIMEOUT 300)
  add_dependencies(net_${t}_test teamtree)
endforeach()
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
# The controllers' endpoint (docs/controller-protocol.md): kind: external behaviors carried out
# by the test's own controllers over JSON lines (teamtree run --serve and teamtree robot
# --serve), hostile input and the bounds, WebSocket and the person's page over HTTP.
teamtree_test(net_controllers_test SOURCES controllers.test.cpp
  LIBS nlohmann_json::nlohmann_json OpenSSL::Crypto Threads::Threads TIMEOUT 400)
add_dependencies(net_controllers_test teamtree)
teamtree_test(net_controllers_hostile_test SOURCES controllers_hostile.test.cpp
  LIBS nlohmann_json::nlohmann_json OpenSSL::Crypto Threads::Threads TIMEOUT 400)
add_dependencies(net_controllers_hostile_test teamtree)
teamtree_test(net_controllers_ws_test SOURCES controllers_ws.test.cpp
  LIBS nlohmann_json::nlohmann_json OpenSSL::Crypto Threads::Threads TIMEOUT 400)
add_dependencies(net_controllers_ws_test teamtree)
# A person's page (net/assets/person.html) in headless Chromium over the DevTools protocol,
# driven by a Python 3 (stdlib) script; skipped (77) without chromium. The screenshot is kept.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME net_person_page_test
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/person_page_test.py
            --teamtree $<TARGET_FILE:teamtree> --out ${CMAKE_CURRENT_BINARY_DIR}/person_page.png)
  set_tests_properties(net_person_page_test PROPERTIES TIMEOUT 180 SKIP_RETURN_CODE 77)
endif()
# Issue 12: GET /metrics on the endpoint (Prometheus text), scraped from teamtree run --serve and
# teamtree robot --serve during and after real-clock runs, against their reports.
teamtree_test(net_metrics_test SOURCES metrics.test.cpp
  LIBS teamtree::net nlohmann_json::nlohmann_json OpenSSL::Crypto Threads::Threads TIMEOUT 300)
add_dependencies(net_metrics_test teamtree)
# Issue 12, the live view over the network (docs/live-view.md), from Boost.Beast clients: GET
# /view and /state, the WebSocket's snapshot and frames against teamtree run --serve (both
# clocks, 1 to 4 robots), replay (pause, seek, speed, bad controls) and launch --serve; hostile
# browsers (never reading, floods, 1 MB controls, 40 at once, HTTP garbage).
find_package(Boost 1.74 REQUIRED)
teamtree_test(net_view_stream_test SOURCES view_stream.test.cpp
  LIBS nlohmann_json::nlohmann_json Boost::headers Threads::Threads TIMEOUT 600)
add_dependencies(net_view_stream_test teamtree)
teamtree_test(net_view_stream_replay_test SOURCES view_stream_replay.test.cpp
  LIBS nlohmann_json::nlohmann_json Boost::headers Threads::Threads TIMEOUT 600)
add_dependencies(net_view_stream_replay_test teamtree)
teamtree_test(net_view_stream_hostile_test SOURCES view_stream_hostile.test.cpp
  LIBS teamtree::net nlohmann_json::nlohmann_json Boost::headers Threads::Threads TIMEOUT 600)
add_dependencies(net_view_stream_hostile_test teamtree)
# The live view's page (net/assets/view.html) in headless Chromium during a real-clock run, until
# the root is done and the report shown; skipped (77) without chromium. The screenshot is kept.
if(Python3_Interpreter_FOUND)
  add_test(NAME net_view_page_test
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/view_page_test.py
            --teamtree $<TARGET_FILE:teamtree> --out ${CMAKE_CURRENT_BINARY_DIR}/view_page.png)
  set_tests_properties(net_view_page_test PROPERTIES TIMEOUT 180 SKIP_RETURN_CODE 77)
endif()
# The link's answer to a hello, alone (no process).
teamtree_test(net_hello_reply_test SOURCES hello_reply.test.cpp LIBS teamtree::net)
# The binary pinned to one core beside a busy loop, on OR-heavy trees: a team in one process
# (`run`) and a team of robot processes (`launch`); judged by tests/team/alternatives_checks.hpp.
teamtree_test(net_alternatives_pinned_test SOURCES alternatives_pinned.test.cpp
  LIBS nlohmann_json::nlohmann_json TIMEOUT 300)
add_dependencies(net_alternatives_pinned_test teamtree)
# Never beside the other suite that runs busy loops: two of them on one core is past what the
# runs' deadlines are for (a 300-robot run at speed 200 then takes 15 s instead of 2).
set_tests_properties(net_alternatives_pinned_test PROPERTIES RESOURCE_LOCK busy_loops)
