# CheckLayering.cmake must fail on each kind of violation and pass a clean tree.
#   cmake -DCHECK=<CheckLayering.cmake> -DWORK=<scratch dir> -P LayeringSelfTest.cmake
cmake_minimum_required(VERSION 3.20)
function(expect_check name expected_result)
  set(root "${WORK}/${name}")
  file(REMOVE_RECURSE "${root}")
  math(EXPR last "${ARGC} - 2")
  foreach(path_index RANGE 2 ${last} 2)
    math(EXPR text_index "${path_index} + 1")
    file(WRITE "${root}/${ARGV${path_index}}" "${ARGV${text_index}}\n")
  endforeach()
  execute_process(COMMAND "${CMAKE_COMMAND}" -DROOT=${root} -P "${CHECK}" RESULT_VARIABLE result
                  OUTPUT_QUIET ERROR_VARIABLE errors)
  if(expected_result STREQUAL "fails" AND result EQUAL 0)
    message(FATAL_ERROR "the layering check passed '${name}', which it must refuse")
  elseif(expected_result STREQUAL "passes" AND NOT result EQUAL 0)
    message(FATAL_ERROR "the layering check refused the clean tree '${name}':\n${errors}")
  endif()
endfunction()

set(grid "include/stp/grid/Grid.hpp" "#include \"stp/Error.hpp\"")
expect_check(clean passes ${grid}
  "include/stp/planner/SafePlanner.hpp" "#include \"stp/grid/Grid.hpp\"\n#include <ompl/base/State.h>"
  "src/cli/main.cpp" "#include \"render/Image.hpp\"\n#include \"stp/planner/SafePlanner.hpp\""
  "src/cli/render/Image.hpp" "#include <vector>")
expect_check(core_includes_planner fails ${grid}
  "include/stp/surfaces/SafetyMap.hpp" "#include \"stp/planner/SafePlanner.hpp\"")
expect_check(core_includes_gdal fails ${grid} "src/grid/Reader.cpp" "#include <gdal_priv.h>")
expect_check(core_includes_ompl fails ${grid} "include/stp/dubins/Space.hpp" "#include <ompl/base/StateSpace.h>")
expect_check(io_includes_its_peer_ompl fails ${grid} "src/io/Export.cpp" "#include \"stp/ompl/Goal.hpp\"")
expect_check(ompl_includes_the_planner fails ${grid} "include/stp/ompl/Goal.hpp" "#include \"stp/planner/SafePlanner.hpp\"")
expect_check(relative_path_into_another_folder fails ${grid} "src/io/Export.cpp" "#include \"../cli/Json.hpp\"")
expect_check(private_header_of_a_higher_module fails ${grid} "src/io/Export.cpp" "#include \"planner/Corridor.hpp\"")
expect_check(unknown_module fails ${grid} "include/stp/gui/Window.hpp" "#include <vector>")
message(STATUS "the layering check refuses every kind of violation and passes a clean tree")
