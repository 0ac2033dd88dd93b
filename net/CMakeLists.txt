# teamtree::net — robots in different processes (a robot process, net::run_robot_process, drives
# its robot with sim's run driver): handshake, node directories, loss and return,
# TLS (caf_openssl) with the team's own certificates (OpenSSL: libssl-dev).
find_package(OpenSSL REQUIRED)
find_package(Boost 1.74 REQUIRED)  # Asio and Beast (header-only): the controllers' endpoint
# A person's page, compiled in: no files to install beside the binary, no build step.
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/assets/person.html PERSON_HTML)
configure_file(src/person_page.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/person_page.cpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS assets/person.html)
teamtree_library(net
  SOURCES src/endpoint.cpp ${CMAKE_CURRENT_BINARY_DIR}/person_page.cpp src/link.cpp src/protocol.cpp src/world_proxy.cpp src/certs.cpp src/tls.cpp src/tls_guard.cpp
          src/transport.cpp src/robot_process.cpp src/world_process.cpp
  PUBLIC teamtree::sim CAF::io CAF::openssl
  PRIVATE spdlog::spdlog OpenSSL::SSL OpenSSL::Crypto Boost::headers)
target_include_directories(teamtree_net PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
