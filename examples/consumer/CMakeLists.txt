# A separate project that uses the installed package, as a user would:
#   cmake -S examples/consumer -B build-consumer -DCMAKE_PREFIX_PATH=<install prefix>
cmake_minimum_required(VERSION 3.20)
project(stp_consumer LANGUAGES CXX)
find_package(safe_terrain_planner 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE safe_terrain_planner::safe_terrain_planner)
