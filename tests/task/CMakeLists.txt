teamtree_test(task_parser_test SOURCES parser.test.cpp LIBS teamtree::task)
teamtree_test(task_loader_test SOURCES loader.test.cpp LIBS teamtree::task)
teamtree_test(task_model_test SOURCES model.test.cpp LIBS teamtree::task)
teamtree_test(task_limits_test SOURCES limits.test.cpp LIBS teamtree::task)
