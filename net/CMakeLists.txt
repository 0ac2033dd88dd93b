# teamtree::net — robots in different processes (a robot process, net::run_robot_process, drives
# its robot with sim's run driver): handshake, node directories, loss and return,
# TLS (caf_openssl) with the team's own certificates (OpenSSL: libssl-dev).
find_package(OpenSSL REQUIRED)
find_package(Boost 1.74 REQUIRED)  # Asio and Beast (header-only): the controllers' endpoint
# A person's page, compiled in: no files to install beside the binary, no build step.
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/assets/person.html PERSON_HTML)
configure_file(src/person_page.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/person_page.cpp @ONLY)
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/assets/view.html VIEW_HTML)
configure_file(src/view_page.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/view_page.cpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS assets/person.html assets/view.html)
teamtree_library(net
  SOURCES src/endpoint.cpp ${CMAKE_CURRENT_BINARY_DIR}/person_page.cpp src/view_server.cpp src/run_view.cpp ${CMAKE_CURRENT_BINARY_DIR}/view_page.cpp src/link.cpp src/protocol.cpp src/world_proxy.cpp src/certs.cpp src/tls.cpp src/tls_guard.cpp
          src/transport.cpp src/robot_process.cpp src/world_process.cpp
  PUBLIC teamtree::sim teamtree::view CAF::io CAF::openssl
  PRIVATE spdlog::spdlog OpenSSL::SSL OpenSSL::Crypto Boost::headers)
target_include_directories(teamtree_net PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
