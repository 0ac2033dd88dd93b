# Each test file is its own executable and ctest entry, run in random order.
function(teamtree_test name)
  cmake_parse_arguments(T "" "TIMEOUT" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE teamtree_catch_main ${T_LIBS} teamtree_warnings)
  target_compile_definitions(${name} PRIVATE
    TEAMTREE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    TEAMTREE_BINARY="$<TARGET_FILE:teamtree>")
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 120)
  endif()
  add_test(NAME ${name} COMMAND ${name} --order rand --warn NoAssertions)
  set_tests_properties(${name} PROPERTIES TIMEOUT ${T_TIMEOUT}
    ENVIRONMENT "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/lsan.supp")
endfunction()

add_library(teamtree_catch_main STATIC catch_main.cpp)
target_link_libraries(teamtree_catch_main PUBLIC Catch2::Catch2)

add_subdirectory(task)
add_subdirectory(actors)
add_subdirectory(cli)
add_subdirectory(run)
add_subdirectory(team)
add_subdirectory(view)
add_subdirectory(net)
add_subdirectory(oracle)

# find_package(teamtree) from a user project, against an installed build.
add_test(NAME install_consumer_test
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/install_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(install_consumer_test PROPERTIES TIMEOUT 300)

# The sources follow .clang-format (issue 10).
add_test(NAME format_check COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/check_format.sh)

# The libFuzzer targets, built with clang in a project of their own and run briefly.
add_test(NAME fuzz_test
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/fuzz_test.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/tests/fuzz-build 20)
set_tests_properties(fuzz_test PROPERTIES TIMEOUT 900 SKIP_RETURN_CODE 77)

# Every benchmark once at its smallest size: one that breaks or stops completing fails; no figure
# is asserted (figures belong in bench/run_all's tables, not in timed tests).
if(TEAMTREE_BUILD_BENCH)
  add_test(NAME bench_smoke COMMAND bash ${PROJECT_SOURCE_DIR}/bench/run_all --build ${PROJECT_BINARY_DIR} --smoke)
  set_tests_properties(bench_smoke PROPERTIES TIMEOUT 600)
endif()
