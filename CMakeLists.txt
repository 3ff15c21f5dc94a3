cmake_minimum_required(VERSION 3.20)
project(safe_terrain_planner VERSION 0.1.0 LANGUAGES CXX
  DESCRIPTION "Safe low-altitude path planning for fixed-wing aircraft over steep terrain")

# Tests, benchmarks, examples and the tool default on only when this is the top-level project, so
# that add_subdirectory() users get just the library; the build type too is ours to set only there.
set(_stp_top_level OFF)
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(_stp_top_level ON)
  if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
  endif()
endif()
option(STP_BUILD_TESTS "Build the GoogleTest unit suite" ${_stp_top_level})
option(STP_BUILD_BENCHMARKS "Build the Google Benchmark binaries" ${_stp_top_level})
option(STP_BUILD_EXAMPLES "Build the examples in-tree" ${_stp_top_level})
option(STP_BUILD_CLI "Build and install the stp command-line tool" ${_stp_top_level})
option(STP_BUILD_FUZZERS "Build the libFuzzer targets (clang only)" OFF)
set(STP_SANITIZE "" CACHE STRING "Sanitizers for every target, e.g. 'address;undefined' or 'thread'")

list(APPEND CMAKE_MODULE_PATH "${PROJECT_SOURCE_DIR}/cmake")
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

find_package(GDAL REQUIRED)
# Header-only; the core's simulator (include/stp/sim) uses its vector types in its interface.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
# Header-only, used inside src/ only: the installed package does not need it.
find_package(nlohmann_json 3 REQUIRED)
if(STP_BUILD_CLI OR STP_BUILD_FUZZERS)
  # The tool's option parsing (header-only; the library does not use it).
  find_package(CLI11 CONFIG REQUIRED)
endif()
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

# The components, lowest first; each links only those before it (tests/layering checks the
# includes). Every component is one library exported as safe_terrain_planner::<name>.
#   core     grids, surfaces, Dubins geometry, paths, tracking, safety, sim: the standard library
#            and Eigen (header-only) only
#   io       GeoTIFF, geodetic transforms and mission exports (GDAL and PROJ, linked privately)
#   ompl     the OMPL state space, validity checkers, sampler, circle goal (OMPL in its headers)
#   planner  the SafePlanner facade (OMPL private)
function(stp_add_component name)
  add_library(stp_${name} ${ARGN})
  add_library(safe_terrain_planner::${name} ALIAS stp_${name})
  target_compile_features(stp_${name} PUBLIC cxx_std_17)
  set_target_properties(stp_${name} PROPERTIES EXPORT_NAME ${name} OUTPUT_NAME safe_terrain_planner_${name}
                                               CXX_EXTENSIONS OFF POSITION_INDEPENDENT_CODE ON)
  target_include_directories(stp_${name} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
    $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  # src/ holds the private headers: each module's own and the helpers they share (src/detail/).
  target_include_directories(stp_${name} PRIVATE "${PROJECT_SOURCE_DIR}/src")
  target_link_libraries(stp_${name} PRIVATE $<BUILD_INTERFACE:stp_warnings>)
endfunction()

stp_add_component(core
  src/grid/SyntheticTerrain.cpp
  src/surfaces/SurfaceKernels.cpp
  src/surfaces/OffsetSurface.cpp
  src/surfaces/HorizontalOffset.cpp
  src/surfaces/SafetyMap.cpp
  src/surfaces/SafetyTiling.cpp
  src/dubins/DubinsPath.cpp
  src/dubins/DubinsAirplane.cpp
  src/dubins/MediumAltitude.cpp
  src/path/FlightPath.cpp
  src/path/PathSamples.cpp
  src/tracking/PathTracker.cpp
  src/safety/LoiterPlacement.cpp
  src/safety/PathAudit.cpp
  src/safety/MissionWaypoints.cpp
  src/sim/FixedWingModel.cpp
  src/sim/WindModel.cpp
  src/sim/PathGuidance.cpp
  src/sim/FlightSimulation.cpp
  src/sim/FlightBandAudit.cpp
  src/sim/WindAwareLimits.cpp
  src/sim/MissionFlight.cpp
)
target_link_libraries(stp_core PUBLIC Eigen3::Eigen)

stp_add_component(io
  src/io/GeoTiff.cpp
  src/io/MosaicVrt.cpp
  src/io/RasterSource.cpp
  src/io/Reprojection.cpp
  src/io/VrtSources.cpp
  src/io/SafetyLayerFiles.cpp
  src/io/SafetyTileFiles.cpp
  src/io/GeodeticTransform.cpp
  src/io/CrsTransforms.cpp
  src/io/PathFiles.cpp
  src/io/PathFile.cpp
  src/io/MavlinkMission.cpp
  src/io/FlightExport.cpp
)
target_link_libraries(stp_io PUBLIC stp_core PRIVATE GDAL::GDAL $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)

stp_add_component(ompl
  src/ompl/DubinsAirplaneStateSpace.cpp
  src/ompl/DubinsAirplaneLengthObjective.cpp
  src/ompl/TerrainValidity.cpp
  src/ompl/BandStateSampler.cpp
  src/ompl/CircleGoalRegion.cpp
)
target_link_libraries(stp_ompl PUBLIC stp_core ompl::ompl)

stp_add_component(planner
  src/planner/SafePlanner.cpp
  src/planner/PlanningProblem.cpp
  src/planner/SolutionKeeper.cpp
  src/planner/PlanningPhases.cpp
  src/planner/PlanOutcome.cpp
  src/planner/BandCorridor.cpp
)
target_link_libraries(stp_planner PUBLIC stp_core PRIVATE stp_ompl)

# Everything at once, as one target: what most applications link.
add_library(safe_terrain_planner INTERFACE)
add_library(safe_terrain_planner::safe_terrain_planner ALIAS safe_terrain_planner)
target_link_libraries(safe_terrain_planner INTERFACE stp_core stp_io stp_ompl stp_planner)

if(STP_BUILD_CLI)
  # The tool's pictures (hillshade, maps, profiles, PNG through GDAL): the tool's own code, not
  # installed; the render tests link it too.
  add_library(stp_render STATIC
    src/cli/render/MissionPictures.cpp
    src/cli/render/PngWriter.cpp
  )
  target_include_directories(stp_render PUBLIC "${PROJECT_SOURCE_DIR}/src/cli"
                                        PRIVATE "${PROJECT_SOURCE_DIR}/src")  # io/GdalSession.hpp
  target_link_libraries(stp_render PUBLIC stp_core PRIVATE GDAL::GDAL stp_warnings)
  # stp serve: the HTTP server (Debian's libcpp-httplib-dev, a compiled library with a pkg-config
  # file), the page embedded from src/cli/serve/page.html, and what it shares with stp plan.
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(CPP_HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
  set(_stp_page "${CMAKE_CURRENT_BINARY_DIR}/stp_serve_page.cpp")
  add_custom_command(OUTPUT "${_stp_page}"
    COMMAND ${CMAKE_COMMAND} "-DIN=${PROJECT_SOURCE_DIR}/src/cli/serve/page.html" "-DOUT=${_stp_page}"
            -DNAMESPACE=stp::cli::serve -DFUNCTION=pageHtml -P "${PROJECT_SOURCE_DIR}/cmake/EmbedText.cmake"
    DEPENDS src/cli/serve/page.html cmake/EmbedText.cmake VERBATIM)
  add_library(stp_serve STATIC src/cli/Planning.cpp src/cli/serve/PlanServer.cpp "${_stp_page}")
  target_include_directories(stp_serve PUBLIC "${PROJECT_SOURCE_DIR}/src/cli" "${PROJECT_SOURCE_DIR}/src")
  target_link_libraries(stp_serve PUBLIC stp_render stp_io stp_planner CLI11::CLI11 nlohmann_json::nlohmann_json
                                  PRIVATE PkgConfig::CPP_HTTPLIB stp_warnings)
  add_executable(stp
    src/cli/main.cpp
    src/cli/InfoCommand.cpp
    src/cli/SynthCommand.cpp
    src/cli/RenderCommand.cpp
    src/cli/PlanCommand.cpp
    src/cli/SimulateCommand.cpp
    src/cli/SurfacesCommand.cpp
    src/cli/ServeCommand.cpp
  )
  target_include_directories(stp PRIVATE "${PROJECT_SOURCE_DIR}/src")  # io/Json.hpp
  target_link_libraries(stp PRIVATE stp_serve stp_render stp_io stp_planner CLI11::CLI11 nlohmann_json::nlohmann_json stp_warnings)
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

# The Python bindings (python/, a user of the library): on by default at top level when pybind11,
# Python's headers and numpy are found, and off under sanitizers (an uninstrumented interpreter
# cannot load an instrumented module).
set(_stp_python_default OFF)
if(_stp_top_level AND NOT STP_SANITIZE AND NOT STP_BUILD_FUZZERS)
  find_package(Python3 3.8 QUIET COMPONENTS Interpreter Development.Module)
  find_package(pybind11 2.6 CONFIG QUIET)
  if(Python3_FOUND AND pybind11_FOUND)
    execute_process(COMMAND "${Python3_EXECUTABLE}" -c "import numpy" RESULT_VARIABLE _stp_numpy_missing
                    OUTPUT_QUIET ERROR_QUIET)
    if(NOT _stp_numpy_missing)
      set(_stp_python_default ON)
    elseif(NOT DEFINED STP_BUILD_PYTHON)
      message(STATUS "Python bindings off: ${Python3_EXECUTABLE} cannot import numpy "
                     "(name another interpreter with -DPython3_EXECUTABLE=...)")
    endif()
  elseif(NOT DEFINED STP_BUILD_PYTHON)
    message(STATUS "Python bindings off: pybind11 (pybind11-dev) or Python's headers (python3-dev) not found")
  endif()
endif()
option(STP_BUILD_PYTHON "Build the Python bindings (python/)" ${_stp_python_default})
if(STP_BUILD_PYTHON)
  add_subdirectory(python)
endif()

# Package export: headers, one export set per component (so that a consumer of core needs neither
# GDAL nor OMPL), the config with its components, the version file and the OMPL wrapper.
install(DIRECTORY include/stp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.hpp")
install(FILES "${PROJECT_BINARY_DIR}/include/stp/version.hpp" DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/stp)
set(_stp_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/safe_terrain_planner)
foreach(_component core io ompl planner)
  install(TARGETS stp_${_component} EXPORT safe_terrain_planner_${_component}
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
    RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(EXPORT safe_terrain_planner_${_component} NAMESPACE safe_terrain_planner::
    FILE safe_terrain_planner-${_component}-targets.cmake DESTINATION ${_stp_cmake_dir})
endforeach()
install(TARGETS safe_terrain_planner EXPORT safe_terrain_planner_all)
install(EXPORT safe_terrain_planner_all NAMESPACE safe_terrain_planner::
  FILE safe_terrain_planner-all-targets.cmake DESTINATION ${_stp_cmake_dir})
configure_package_config_file(cmake/safe_terrain_plannerConfig.cmake.in
  "${PROJECT_BINARY_DIR}/safe_terrain_plannerConfig.cmake" INSTALL_DESTINATION ${_stp_cmake_dir})
write_basic_package_version_file("${PROJECT_BINARY_DIR}/safe_terrain_plannerConfigVersion.cmake"
  COMPATIBILITY SameMajorVersion)
install(FILES
  "${PROJECT_BINARY_DIR}/safe_terrain_plannerConfig.cmake"
  "${PROJECT_BINARY_DIR}/safe_terrain_plannerConfigVersion.cmake"
  cmake/StpOmpl.cmake
  DESTINATION ${_stp_cmake_dir})
