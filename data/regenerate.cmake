# Regenerates the demo DEM with the stp tool and, when REFERENCE is given, checks it is identical.
#   cmake -DSTP=build/stp -DOUT=data/demo_alpine.tif -P data/regenerate.cmake
# The one command that makes data/demo_alpine.tif:
set(_args synth alpine --seed 7 --cols 500 --rows 500 --cell-size 10 --origin-x 2600000 --origin-y 1200000
          --crs EPSG:2056 --out ${OUT})
execute_process(COMMAND ${STP} ${_args} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "stp synth failed (${rc}): ${err}")
endif()
if(DEFINED REFERENCE)
  execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${OUT} ${REFERENCE} RESULT_VARIABLE differs)
  if(differs)
    message(FATAL_ERROR "${OUT} differs from ${REFERENCE}: the committed demo DEM is not what the command makes")
  endif()
endif()
