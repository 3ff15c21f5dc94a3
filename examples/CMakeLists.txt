# The examples built in-tree against the library target (STP_BUILD_EXAMPLES). examples/consumer/ is
# also a standalone project that CI builds against the installed package (see .ci/test).
add_executable(stp_consumer_example consumer/main.cpp)
target_link_libraries(stp_consumer_example PRIVATE safe_terrain_planner::safe_terrain_planner stp_warnings)
