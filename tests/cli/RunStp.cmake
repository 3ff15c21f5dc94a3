# Runs the stp tool once and checks its exit code and output:
#   cmake -DSTP=<exe> -DARGS=<;-list> -DEXPECT_EXIT=<n> [-DEXPECT_OUTPUT=<regex>]
#         [-DREJECT_OUTPUT=<regex>] -P RunStp.cmake
execute_process(COMMAND ${STP} ${ARGS} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL EXPECT_EXIT)
  message(FATAL_ERROR "stp ${ARGS}: exit ${rc}, expected ${EXPECT_EXIT}\nstdout:\n${out}\nstderr:\n${err}")
endif()
if(DEFINED EXPECT_OUTPUT AND NOT "${out}${err}" MATCHES "${EXPECT_OUTPUT}")
  message(FATAL_ERROR "stp ${ARGS}: output does not match '${EXPECT_OUTPUT}'\nstdout:\n${out}\nstderr:\n${err}")
endif()
if(DEFINED REJECT_OUTPUT AND "${out}${err}" MATCHES "${REJECT_OUTPUT}")
  message(FATAL_ERROR "stp ${ARGS}: output matches '${REJECT_OUTPUT}'\nstdout:\n${out}\nstderr:\n${err}")
endif()
