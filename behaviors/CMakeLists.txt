# teamtree::behaviors — the behavior interface, the registry and the built-in behaviors.
teamtree_library(behaviors
  SOURCES src/behavior.cpp src/builtin.cpp src/command.cpp src/controller_hub.cpp src/external.cpp src/registry.cpp src/reports.cpp
          src/supervised_process.cpp
  PUBLIC teamtree::task
  PRIVATE spdlog::spdlog Threads::Threads)
