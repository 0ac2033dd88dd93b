# libFuzzer targets for the task layer, a project of its own: they are built with clang
# (-fsanitize=fuzzer,address,undefined) while teamtree builds with g++. The task sources are
# compiled here again, instrumented; the task layer needs nothing but yaml-cpp.
#   CXX=clang++ cmake -S tests/fuzz -B build/tests/fuzz-build -G Ninja && cmake --build build/tests/fuzz-build
# tests/fuzz/fuzz_test.sh does that and runs each target briefly (ctest entry fuzz_test).
cmake_minimum_required(VERSION 3.16)
project(teamtree_fuzz LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "the fuzz targets need clang (libFuzzer): configure with CXX=clang++")
endif()

find_package(yaml-cpp REQUIRED)

get_filename_component(TEAMTREE_ROOT "${CMAKE_CURRENT_SOURCE_DIR}/../.." ABSOLUTE)
file(GLOB TASK_SOURCES CONFIGURE_DEPENDS "${TEAMTREE_ROOT}/task/src/*.cpp" "${TEAMTREE_ROOT}/task/src/rules/*.cpp")

set(SANITIZE -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)

add_library(fuzz_task STATIC ${TASK_SOURCES})
target_include_directories(fuzz_task PUBLIC "${TEAMTREE_ROOT}/task/include")
target_compile_options(fuzz_task PUBLIC -g -O1 -Wall -Wextra ${SANITIZE} -fsanitize=fuzzer-no-link)
target_link_options(fuzz_task PUBLIC ${SANITIZE})
target_link_libraries(fuzz_task PUBLIC yaml-cpp)

foreach(target fuzz_parser fuzz_task_loader fuzz_scenario_loader)
  add_executable(${target} ${target}.cpp)
  target_compile_definitions(${target} PRIVATE TEAMTREE_SOURCE_DIR="${TEAMTREE_ROOT}")
  target_link_libraries(${target} PRIVATE fuzz_task)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()

# The messages that cross processes: our inspect() functions and checks, on CAF's own
# deserializer (CAF itself is the Debian build, not instrumented).
list(APPEND CMAKE_MODULE_PATH "${TEAMTREE_ROOT}/cmake")
find_package(CAF REQUIRED)
add_executable(fuzz_messages fuzz_messages.cpp "${TEAMTREE_ROOT}/actors/src/messages.cpp"
  "${TEAMTREE_ROOT}/net/src/protocol.cpp")
target_include_directories(fuzz_messages PRIVATE "${TEAMTREE_ROOT}/actors/include" "${TEAMTREE_ROOT}/net/include"
  "${TEAMTREE_ROOT}/behaviors/include")
target_link_libraries(fuzz_messages PRIVATE fuzz_task CAF::core)
target_link_options(fuzz_messages PRIVATE -fsanitize=fuzzer)
