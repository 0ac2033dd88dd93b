# The numbered examples, each run as a test and checked against its expected output
# (stable lines only), so that the examples and the docs quoting them never drift.
set(ex ${CMAKE_CURRENT_SOURCE_DIR})
add_test(NAME example_01_first_task
  COMMAND bash ${ex}/check_output.sh ${ex}/01-first-task/expected.txt
          "^\\[|^outcome:|^makespan:|^robot |^conflicts:" "s/^(makespan: [0-9.]+ s).*/\\1/"
          -- $<TARGET_FILE:teamtree> run ${ex}/01-first-task/scenario.yaml)
add_test(NAME example_02_custom_behavior
  COMMAND bash ${ex}/02-custom-behavior/test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
add_test(NAME example_03_team_of_processes
  COMMAND bash ${ex}/03-team-of-processes/test.sh $<TARGET_FILE:teamtree> ${PROJECT_SOURCE_DIR})
set_tests_properties(example_01_first_task PROPERTIES TIMEOUT 60)
set_tests_properties(example_02_custom_behavior PROPERTIES TIMEOUT 300)
set_tests_properties(example_03_team_of_processes PROPERTIES TIMEOUT 120)
# Controllers outside the process (Python, C++ on Asio) and a command, against real runs.
add_subdirectory(04-outside-world)
add_test(NAME example_04_outside_world
  COMMAND bash ${ex}/04-outside-world/test.sh $<TARGET_FILE:teamtree> $<TARGET_FILE:asio_controller>
          ${PROJECT_SOURCE_DIR})
set_tests_properties(example_04_outside_world PROPERTIES TIMEOUT 120)
