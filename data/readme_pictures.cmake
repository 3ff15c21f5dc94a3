# Regenerates the README pictures from the demo DEM: data/readme_map.png and readme_profile.png (a
# still-air plan), readme_flight.png and readme_flight_profile.png (a plan with wind-aware limits for
# 8 m/s, a 20 % control reserve and an 8 m tracking margin, flown by stp simulate in 8 m/s from the
# west with 1 m/s gusts):
#   cmake -DSTP=build/stp -P data/readme_pictures.cmake   [-DOUT_DIR=DIR to keep all files of the run]
# A fixed seed and an iteration budget make the path repeatable (the time budget is only a cap).
get_filename_component(_data ${CMAKE_CURRENT_LIST_DIR} ABSOLUTE)
set(_out ${CMAKE_CURRENT_BINARY_DIR}/readme_plan)
if(DEFINED OUT_DIR)
  set(_out ${OUT_DIR})
endif()
set(_args plan ${_data}/demo_alpine.tif --start 2600855,1198315,ccw --goal 2603335,1195145 --snap
          --seed 1 --iterations 8000 --budget 60 --out ${_out})
execute_process(COMMAND ${STP} ${_args} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "stp plan failed (${rc}): ${out}${err}")
endif()
message(STATUS "${out}")
file(COPY_FILE ${_out}/map.png ${_data}/readme_map.png)
file(COPY_FILE ${_out}/profile.png ${_data}/readme_profile.png)

set(_wind ${_out}_wind)
foreach(_step
    "plan;${_data}/demo_alpine.tif;--start;2600855,1198315,ccw;--goal;2603335,1195145;--snap;--seed;1;--iterations;8000;--budget;60;--wind-max;8;--control-reserve;0.2;--tracking-margin;8;--out;${_wind}"
    "simulate;${_wind};--wind-speed;8;--wind-from-deg;270;--gust-sigma;1;--seed;1")
  execute_process(COMMAND ${STP} ${_step} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "stp ${_step} failed (${rc}): ${out}${err}")
  endif()
  message(STATUS "${out}")
endforeach()
file(COPY_FILE ${_wind}/flight.png ${_data}/readme_flight.png)
file(COPY_FILE ${_wind}/flight_profile.png ${_data}/readme_flight_profile.png)
if(NOT DEFINED OUT_DIR)
  file(REMOVE_RECURSE ${_out} ${_wind})  # the other files of the runs are not kept
endif()
