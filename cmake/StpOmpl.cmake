# Wraps OMPL as an imported target `ompl::ompl`.
#
# Debian's libompl-dev 1.5.2 ships an omplConfig.cmake that only sets variables. Its
# OMPL_INCLUDE_DIRS also lists /usr/include, which must never be a non-system -I path (it breaks
# #include_next in libstdc++), and OMPL_LIBRARIES names Boost and ODE libraries whose -dev
# packages it does not depend on. This module keeps only OMPL's own include directory (plus
# Eigen, which OMPL's headers use) and fails with a clear message when a library is missing.
# It is installed with the package so that consumers get the same target.
if(TARGET ompl::ompl)
  return()
endif()

find_package(ompl QUIET CONFIG)
if(NOT ompl_FOUND AND NOT OMPL_FOUND)
  message(FATAL_ERROR "OMPL not found: install libompl-dev (Debian) or set ompl_DIR")
endif()

set(_stp_ompl_includes "")
foreach(_dir IN LISTS OMPL_INCLUDE_DIRS)
  if(NOT _dir STREQUAL "/usr/include" AND NOT _dir STREQUAL "")
    list(APPEND _stp_ompl_includes "${_dir}")
  endif()
endforeach()

set(_stp_ompl_libraries "")
foreach(_lib IN LISTS OMPL_LIBRARIES)
  if(IS_ABSOLUTE "${_lib}" AND NOT EXISTS "${_lib}")
    message(FATAL_ERROR
      "OMPL links ${_lib}, which is missing. On Debian install: "
      "libboost-serialization-dev libboost-filesystem-dev libboost-system-dev libode-dev")
  endif()
  if(NOT IS_ABSOLUTE "${_lib}")
    find_library(_stp_ompl_dep_${_lib} NAMES ${_lib})
    if(NOT _stp_ompl_dep_${_lib})
      message(FATAL_ERROR "OMPL links '${_lib}', which is not installed (Debian: libode-dev)")
    endif()
    set(_lib "${_stp_ompl_dep_${_lib}}")
  endif()
  list(APPEND _stp_ompl_libraries "${_lib}")
endforeach()

add_library(ompl::ompl INTERFACE IMPORTED)
set_target_properties(ompl::ompl PROPERTIES
  INTERFACE_INCLUDE_DIRECTORIES "${_stp_ompl_includes}"
  INTERFACE_LINK_LIBRARIES "${_stp_ompl_libraries}")
unset(_stp_ompl_includes)
unset(_stp_ompl_libraries)
