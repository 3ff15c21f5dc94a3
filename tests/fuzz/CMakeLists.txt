# libFuzzer targets (clang only): cmake -DCMAKE_CXX_COMPILER=clang++ -DSTP_BUILD_FUZZERS=ON
# Each links the library built with -fsanitize=fuzzer-no-link plus ASan/UBSan (STP_SANITIZE).
function(stp_add_fuzzer name)
  add_executable(${name} ${ARGN})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_include_directories(${name} PRIVATE "${PROJECT_SOURCE_DIR}/src")
  target_link_libraries(${name} PRIVATE safe_terrain_planner GDAL::GDAL)
endfunction()

stp_add_fuzzer(geotiff_fuzzer GeoTiffFuzzer.cpp)
stp_add_fuzzer(command_line_fuzzer CommandLineFuzzer.cpp)
# The tool's parsing is on CLI11.
target_link_libraries(command_line_fuzzer PRIVATE CLI11::CLI11)
