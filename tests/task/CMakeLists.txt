teamtree_test(task_parser_test SOURCES parser.test.cpp LIBS teamtree::task)
