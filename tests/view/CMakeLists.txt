# Seeing a run (issue 12). Each file is its own executable and ctest entry.
# GET /metrics' formatter (view::prometheus_text): the exposition format, escapes, histogram.
teamtree_test(view_metrics_test SOURCES metrics.test.cpp LIBS teamtree::view)
