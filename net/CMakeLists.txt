# teamtree::net — robots in different processes (a robot process, net::run_robot_process, drives
# its robot with sim's run driver): handshake, node directories, loss and return,
# TLS (caf_openssl) with the team's own certificates (OpenSSL: libssl-dev).
find_package(OpenSSL REQUIRED)
teamtree_library(net
  SOURCES src/link.cpp src/protocol.cpp src/world_proxy.cpp src/certs.cpp src/tls.cpp src/tls_guard.cpp
          src/transport.cpp src/robot_process.cpp src/world_process.cpp
  PUBLIC teamtree::sim CAF::io CAF::openssl
  PRIVATE spdlog::spdlog OpenSSL::SSL OpenSSL::Crypto)
