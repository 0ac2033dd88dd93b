# teamtree::net — robots in different processes: handshake, node directories, loss and return.
teamtree_library(net
  SOURCES src/link.cpp src/protocol.cpp src/world_proxy.cpp
  PUBLIC teamtree::actors CAF::io
  PRIVATE spdlog::spdlog)
