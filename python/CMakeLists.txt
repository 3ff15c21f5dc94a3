# The Python bindings: the extension module safe_terrain_planner._core (pybind11) and the package
# around it, laid out in the build folder as build/python/safe_terrain_planner/ so that
# PYTHONPATH=build/python imports it; `pip install ./python` builds the same target (setup.py).
# A user of the library: it links the components and includes their public headers only.
find_package(Python3 3.8 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.6 CONFIG REQUIRED)

set(STP_PYTHON_PACKAGE_DIR "${CMAKE_CURRENT_BINARY_DIR}/safe_terrain_planner")
# NO_EXTRAS: no link-time optimisation (minutes of linking on a small machine for little gain).
pybind11_add_module(stp_python MODULE NO_EXTRAS
  src/Module.cpp
  src/Errors.cpp
  src/Grid.cpp
  src/Surfaces.cpp
  src/Dubins.cpp
  src/Planner.cpp
  src/Io.cpp
  src/Tracking.cpp
  src/Sim.cpp
)
set_target_properties(stp_python PROPERTIES OUTPUT_NAME _core LIBRARY_OUTPUT_DIRECTORY "${STP_PYTHON_PACKAGE_DIR}"
                                            CXX_EXTENSIONS OFF)
target_link_libraries(stp_python PRIVATE stp_planner stp_io stp_core stp_warnings)

# The pure-Python files of the package, copied next to the module (configure_file reruns CMake
# when one changes).
set(_stp_python_files __init__.py _core.pyi py.typed)
foreach(_file IN LISTS _stp_python_files)
  configure_file(safe_terrain_planner/${_file} "${STP_PYTHON_PACKAGE_DIR}/${_file}" COPYONLY)
endforeach()

if(STP_BUILD_TESTS)
  # The C++ side the Dubins tests compare with (core only).
  add_executable(stp_python_dubins_reference tests/DubinsReference.cpp)
  target_link_libraries(stp_python_dubins_reference PRIVATE stp_core stp_warnings)
  # pytest from Debian (python3-pytest); one ctest per file so that ctest -j runs them side by side.
  set(_stp_pytest_env
    "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR}"
    "PYTHONDONTWRITEBYTECODE=1"
    "STP_PYTHON_TEST_OUT=${CMAKE_CURRENT_BINARY_DIR}/test_out"
    "STP_DEMO_DEM=${PROJECT_SOURCE_DIR}/data/demo_alpine.tif"
    "STP_CMAKE_BUILD_DIR=${PROJECT_BINARY_DIR}"
    "STP_DUBINS_REFERENCE=$<TARGET_FILE:stp_python_dubins_reference>")
  if(TARGET stp)
    list(APPEND _stp_pytest_env "STP_CLI=$<TARGET_FILE:stp>")
  endif()
  foreach(_test grid surfaces errors dubins planner exports flight gil stubs typing example install)
    add_test(NAME python.${_test}
      COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
              "${CMAKE_CURRENT_SOURCE_DIR}/tests/test_${_test}.py")
    set_tests_properties(python.${_test} PROPERTIES ENVIRONMENT "${_stp_pytest_env}" TIMEOUT 300)
  endforeach()
endif()
