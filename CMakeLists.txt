cmake_minimum_required(VERSION 3.16)
project(teamtree VERSION 0.1.0 LANGUAGES CXX)

# Why C++17: Boost 1.74's Asio breaks under GCC 12 in C++20 mode (see CAF-NOTES).
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")

option(TEAMTREE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(TEAMTREE_BUILD_TESTS "Build the Catch2 test suite" ON)
option(TEAMTREE_BUILD_BENCH "Build the benchmarks" ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

include(GNUInstallDirs)
include(teamtree_warnings)
include(teamtree_library)

find_package(Threads REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(spdlog REQUIRED)
find_package(CAF REQUIRED)
if(NOT TARGET CAF::openssl)
  message(FATAL_ERROR "libcaf_openssl (Debian: libcaf-dev) not found: teams across processes speak TLS")
endif()
find_package(OpenSSL 3 REQUIRED)  # libssl-dev: making the team's certificates, checking the peer's

add_subdirectory(task)
add_subdirectory(behaviors)
add_subdirectory(actors)
add_subdirectory(sim)
add_subdirectory(view)
add_subdirectory(net)
add_subdirectory(apps)

if(TEAMTREE_BUILD_BENCH)
  add_subdirectory(bench)
endif()

if(TEAMTREE_BUILD_TESTS)
  find_package(Catch2 2 REQUIRED)
  enable_testing()
  add_subdirectory(tests)
  add_subdirectory(examples)
endif()

# Exported package: find_package(teamtree) gives teamtree::task (and later the others).
include(CMakePackageConfigHelpers)
install(EXPORT teamtreeTargets NAMESPACE teamtree:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/teamtree)
configure_package_config_file(cmake/teamtreeConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/teamtreeConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/teamtree)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/teamtreeConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/teamtreeConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/teamtreeConfigVersion.cmake
  cmake/FindCAF.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/teamtree)
