# The examples built in-tree against the library targets (STP_BUILD_EXAMPLES). Each folder is also
# a standalone project that CI builds as a user would (.ci/package): consumer/ and firmware/
# against the installed package, add_subdirectory/ from the checkout, header_only/ with the
# include directory alone.
add_executable(stp_consumer_example consumer/main.cpp)
target_link_libraries(stp_consumer_example PRIVATE safe_terrain_planner::safe_terrain_planner stp_warnings)
add_executable(stp_firmware_example firmware/main.cpp)
target_link_libraries(stp_firmware_example PRIVATE safe_terrain_planner::core stp_warnings)
