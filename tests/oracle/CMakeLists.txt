# An independent test oracle: a sequential implementation of docs/semantics.md compared with the
# runtime on random scenarios. Only runtime_runner.cpp includes CAF headers.
add_library(teamtree_oracle_support STATIC oracle.cpp oracle_model.cpp oracle_views.cpp oracle_choosing.cpp
            random_scenarios.cpp runtime_runner.cpp)
target_link_libraries(teamtree_oracle_support PUBLIC teamtree::task teamtree::sim PRIVATE teamtree_warnings)

teamtree_test(oracle_test SOURCES oracle.test.cpp LIBS teamtree_oracle_support TIMEOUT 600)
teamtree_test(oracle_examples_test SOURCES oracle_examples.test.cpp LIBS teamtree_oracle_support TIMEOUT 120)
