# A project of its own that uses an installed teamtree:
#   cmake --install build --prefix /tmp/tt
#   cmake -S examples/02-custom-behavior -B /tmp/wave -DCMAKE_PREFIX_PATH=/tmp/tt && cmake --build /tmp/wave
#   /tmp/wave/wave_team examples/02-custom-behavior/scenario.yaml
cmake_minimum_required(VERSION 3.16)
project(teamtree_wave LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(teamtree REQUIRED)
add_executable(wave_team wave_team.cpp)
target_link_libraries(wave_team PRIVATE teamtree::sim)
