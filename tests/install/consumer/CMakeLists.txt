# A user project: finds an installed teamtree and runs a one-robot task with it.
cmake_minimum_required(VERSION 3.16)
project(teamtree_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(teamtree REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE teamtree::sim)
