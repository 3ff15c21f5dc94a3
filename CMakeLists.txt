cmake_minimum_required(VERSION 3.20)
project(safe_terrain_planner VERSION 0.1.0 LANGUAGES CXX
  DESCRIPTION "Safe low-altitude path planning for fixed-wing aircraft over steep terrain")

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Tests, benchmarks and examples default on only when this is the top-level project, so that
# add_subdirectory() users get just the library.
set(_stp_top_level OFF)
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(_stp_top_level ON)
endif()
option(STP_BUILD_TESTS "Build the GoogleTest unit suite" ${_stp_top_level})
option(STP_BUILD_BENCHMARKS "Build the Google Benchmark binaries" ${_stp_top_level})
option(STP_BUILD_EXAMPLES "Build the examples in-tree" ${_stp_top_level})
option(STP_BUILD_CLI "Build and install the stp command-line tool" ON)
option(STP_BUILD_FUZZERS "Build the libFuzzer targets (clang only)" OFF)
set(STP_SANITIZE "" CACHE STRING "Sanitizers for every target, e.g. 'address;undefined' or 'thread'")

list(APPEND CMAKE_MODULE_PATH "${PROJECT_SOURCE_DIR}/cmake")
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(GDAL REQUIRED)
include(StpOmpl)

if(STP_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "STP_BUILD_FUZZERS needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
  endif()
  # Coverage instrumentation for everything; the fuzzer main is linked into the targets only.
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
if(STP_SANITIZE)
  list(JOIN STP_SANITIZE "," _stp_sanitizers)
  add_compile_options(-fsanitize=${_stp_sanitizers} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${_stp_sanitizers})
endif()

# Warnings for our own targets only; linked PRIVATE so nothing reaches consumers.
add_library(stp_warnings INTERFACE)
target_compile_options(stp_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion)

configure_file(include/stp/version.hpp.in "${PROJECT_BINARY_DIR}/include/stp/version.hpp" @ONLY)

add_library(safe_terrain_planner
  src/io/GeoTiff.cpp
  src/io/SafetyLayerFiles.cpp
  src/io/PngWriter.cpp
  src/grid/SyntheticTerrain.cpp
  src/dubins/DubinsPath.cpp
  src/dubins/DubinsAirplane.cpp
  src/path/FlightPath.cpp
  src/tracking/PathTracker.cpp
  src/planner/PathAudit.cpp
  src/planner/SafePlanner.cpp
  src/planner/BandCorridor.cpp
  src/ompl/TerrainValidity.cpp
  src/ompl/BandStateSampler.cpp
  src/ompl/CircleGoalRegion.cpp
  src/surfaces/SurfaceKernels.cpp
  src/surfaces/OffsetSurface.cpp
  src/surfaces/HorizontalOffset.cpp
  src/surfaces/SafetyMap.cpp
  src/ompl/DubinsAirplaneStateSpace.cpp
  src/ompl/DubinsAirplaneLengthObjective.cpp
  src/export/PathSamples.cpp
  src/export/GeodeticTransform.cpp
  src/export/PathFiles.cpp
  src/export/MavlinkMission.cpp
  src/export/MissionWaypoints.cpp
  src/render/MissionPictures.cpp
)
add_library(safe_terrain_planner::safe_terrain_planner ALIAS safe_terrain_planner)
target_compile_features(safe_terrain_planner PUBLIC cxx_std_17)
set_target_properties(safe_terrain_planner PROPERTIES CXX_EXTENSIONS OFF POSITION_INDEPENDENT_CODE ON)
target_include_directories(safe_terrain_planner PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(safe_terrain_planner
  PUBLIC Eigen3::Eigen ompl::ompl
  PRIVATE GDAL::GDAL $<BUILD_INTERFACE:stp_warnings>)

if(STP_BUILD_CLI)
  add_executable(stp
    src/cli/main.cpp
    src/cli/InfoCommand.cpp
    src/cli/SynthCommand.cpp
    src/cli/RenderCommand.cpp
    src/cli/PlanCommand.cpp
    src/cli/SurfacesCommand.cpp
  )
  target_link_libraries(stp PRIVATE safe_terrain_planner stp_warnings)
  install(TARGETS stp RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

if(STP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(STP_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
if(STP_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(STP_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()

# Package export: headers, library, config, version file, and the OMPL wrapper.
install(DIRECTORY include/stp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.hpp")
install(FILES "${PROJECT_BINARY_DIR}/include/stp/version.hpp" DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/stp)
install(TARGETS safe_terrain_planner EXPORT safe_terrain_plannerTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
set(_stp_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/safe_terrain_planner)
install(EXPORT safe_terrain_plannerTargets NAMESPACE safe_terrain_planner:: DESTINATION ${_stp_cmake_dir})
configure_package_config_file(cmake/safe_terrain_plannerConfig.cmake.in
  "${PROJECT_BINARY_DIR}/safe_terrain_plannerConfig.cmake" INSTALL_DESTINATION ${_stp_cmake_dir})
write_basic_package_version_file("${PROJECT_BINARY_DIR}/safe_terrain_plannerConfigVersion.cmake"
  COMPATIBILITY SameMajorVersion)
install(FILES
  "${PROJECT_BINARY_DIR}/safe_terrain_plannerConfig.cmake"
  "${PROJECT_BINARY_DIR}/safe_terrain_plannerConfigVersion.cmake"
  cmake/StpOmpl.cmake
  DESTINATION ${_stp_cmake_dir})
