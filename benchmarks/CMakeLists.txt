# Google Benchmark binaries: benchmarks/<module>_benchmark.cpp
find_package(benchmark REQUIRED)
function(stp_add_benchmark module)
  add_executable(${module}_benchmark ${module}_benchmark.cpp ${ARGN})
  target_link_libraries(${module}_benchmark PRIVATE safe_terrain_planner benchmark::benchmark stp_warnings)
  target_include_directories(${module}_benchmark PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
  target_compile_definitions(${module}_benchmark PRIVATE STP_BENCH_DEM_DIR="${PROJECT_SOURCE_DIR}/../shared/dems")
endfunction()

stp_add_benchmark(grid)
stp_add_benchmark(surfaces)
stp_add_benchmark(planner)
stp_add_benchmark(io)
# Flyability in wind: planned paths flown in closed loop on the shared DEMs.
stp_add_benchmark(flight)
if(TARGET stp)
  # surfaces_command times the tool itself, as a process.
  target_compile_definitions(io_benchmark PRIVATE STP_BENCH_CLI="$<TARGET_FILE:stp>")
  add_dependencies(io_benchmark stp)
endif()

stp_add_benchmark(dubins)
# The word-search benchmark reaches the private kernels of src/dubins/detail.
target_include_directories(dubins_benchmark PRIVATE "${PROJECT_SOURCE_DIR}/src")

# Deadline and cancellation promptness, on the shared DEMs and the demo DEM.
stp_add_benchmark(reliability)
target_compile_definitions(reliability_benchmark PRIVATE STP_BENCH_DEMO_DEM="${PROJECT_SOURCE_DIR}/data/demo_alpine.tif")
