# A firmware-side project: the core component alone, found without GDAL or OMPL.
#   cmake -S examples/firmware -B build-firmware -DCMAKE_PREFIX_PATH=<install prefix>
cmake_minimum_required(VERSION 3.20)
project(stp_firmware_example LANGUAGES CXX)
find_package(safe_terrain_planner 0.1 REQUIRED COMPONENTS core)
add_executable(firmware main.cpp)
target_link_libraries(firmware PRIVATE safe_terrain_planner::core)
