find_package(GTest REQUIRED)
include(GoogleTest)

# Real DEMs are read from ../shared/dems beside the checkout (never committed); tests that need
# them skip with a message when the folder is absent. STP_DEM_DIR in the environment overrides.
set(STP_TEST_DEM_DIR "${PROJECT_SOURCE_DIR}/../shared/dems" CACHE PATH "Folder with the shared real DEMs")

# One test binary per module: stp_add_test_module(<module> <sources...>) builds <module>_test.
function(stp_add_test_module module)
  add_executable(${module}_test ${ARGN})
  target_link_libraries(${module}_test PRIVATE safe_terrain_planner GTest::gtest GTest::gtest_main stp_warnings)
  target_include_directories(${module}_test PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
  target_compile_definitions(${module}_test PRIVATE
    STP_TEST_DEM_DIR="${STP_TEST_DEM_DIR}"
    STP_TEST_BINARY_DIR="${CMAKE_CURRENT_BINARY_DIR}")
  gtest_discover_tests(${module}_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

stp_add_test_module(grid
  grid/GridGeometryTest.cpp
  grid/ElevationGridTest.cpp
  grid/HeadingTest.cpp
  grid/GeoTiffTest.cpp
  grid/SyntheticTerrainTest.cpp
)

stp_add_test_module(surfaces
  surfaces/OffsetSurfaceTest.cpp
  surfaces/HorizontalOffsetTest.cpp
  surfaces/ConservativeTerrainTest.cpp
  surfaces/SafetyMapTest.cpp
)
# The same kernels without the run-time AVX2 path (baseline x86-64 / SSE2), for bit-identical results.
add_test(NAME surfaces_test.baseline_kernels
  COMMAND surfaces_test --gtest_filter=OffsetSurface.*:HorizontalOffset.*:ConservativeTerrain.*:SafetyMap.*)
set_tests_properties(surfaces_test.baseline_kernels PROPERTIES ENVIRONMENT STP_BASELINE_KERNELS=1 TIMEOUT 600)
