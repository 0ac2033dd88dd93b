# teamtree::behaviors — the behavior interface, the registry and the built-in behaviors.
teamtree_library(behaviors
  SOURCES src/behavior.cpp src/builtin.cpp src/registry.cpp
  PUBLIC teamtree::task)
