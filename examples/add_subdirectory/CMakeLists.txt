# A project that vendors safe_terrain_planner with add_subdirectory() instead of installing it:
#   cmake -S examples/add_subdirectory -B build-sub -DSTP_SOURCE_DIR=<checkout>
# It builds the firmware example on the core component and the consumer on the umbrella target,
# and checks that the subproject added nothing but its libraries and left our settings alone.
cmake_minimum_required(VERSION 3.20)
project(stp_add_subdirectory_example LANGUAGES CXX)
set(STP_SOURCE_DIR "${CMAKE_CURRENT_LIST_DIR}/../.." CACHE PATH "The safe_terrain_planner checkout")

set(_build_type_before "${CMAKE_BUILD_TYPE}")
add_subdirectory("${STP_SOURCE_DIR}" safe_terrain_planner)
if(NOT "${CMAKE_BUILD_TYPE}" STREQUAL "${_build_type_before}")
  message(FATAL_ERROR "add_subdirectory(safe_terrain_planner) changed CMAKE_BUILD_TYPE to '${CMAKE_BUILD_TYPE}'")
endif()
foreach(_target stp grid_test planner_benchmark stp_consumer_example)
  if(TARGET ${_target})
    message(FATAL_ERROR "add_subdirectory(safe_terrain_planner) added its own target '${_target}'")
  endif()
endforeach()

add_executable(firmware ../firmware/main.cpp)
target_link_libraries(firmware PRIVATE safe_terrain_planner::core)
add_executable(consumer ../consumer/main.cpp)
target_link_libraries(consumer PRIVATE safe_terrain_planner::safe_terrain_planner)
