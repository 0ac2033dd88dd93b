teamtree_test(cli_test SOURCES cli.test.cpp LIBS teamtree::task nlohmann_json::nlohmann_json)
add_dependencies(cli_test teamtree)
teamtree_test(cli_limits_test SOURCES limits_cli.test.cpp LIBS teamtree::task)
add_dependencies(cli_limits_test teamtree)
