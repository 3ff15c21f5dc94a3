# The components' dependencies run one way: core <- io, core <- ompl <- planner <- cli. This script
# reads every #include of the headers and sources under ROOT (include/stp/<module>/,
# src/<module>/ and the Python bindings' python/src/) and fails, naming the file and the line, when a module includes one it may not:
# a module above it, a peer (io and ompl), a private folder of another module through "../", or
# GDAL / PROJ / OMPL from a module that must compile without them.
#   cmake -DROOT=<source dir> -P CheckLayering.cmake
cmake_minimum_required(VERSION 3.20)
if(NOT ROOT)
  message(FATAL_ERROR "usage: cmake -DROOT=<source dir> -P CheckLayering.cmake")
endif()

# The modules each module may include (besides itself); "stp" is the root folder (Error.hpp,
# Heading.hpp, version.hpp) and "detail" its private helpers.
set(_core_base stp detail)
set(allowed_grid ${_core_base})
set(allowed_dubins ${_core_base})
set(allowed_path ${_core_base} dubins)
set(allowed_surfaces ${_core_base} grid)
set(allowed_safety ${_core_base} grid dubins path surfaces)
set(allowed_tracking ${_core_base} grid dubins path surfaces safety)
set(allowed_sim ${_core_base} grid dubins path surfaces safety tracking)
set(_core grid dubins path surfaces safety tracking sim)
set(allowed_io ${_core_base} ${_core})
set(allowed_ompl ${_core_base} ${_core})
set(allowed_planner ${_core_base} ${_core} ompl)
set(allowed_cli ${_core_base} ${_core} io ompl planner)
# The tools layer: the Python bindings (python/src/) use the library as an application does, through
# the public headers of the core, io and the planner facade (no OMPL, no private helpers).
set(allowed_python stp ${_core} io planner)
set(allowed_detail stp)
set(allowed_stp detail)
# Third-party headers a module may not see: the core compiles with the standard library alone.
set(_gdal "gdal|ogr_|ogrsf_|cpl_|proj\\.h|proj/")
set(_ompl "ompl/")
foreach(m stp detail ${_core})
  set(forbidden_${m} "${_gdal}|${_ompl}")
endforeach()
set(forbidden_io "${_ompl}")
set(forbidden_ompl "${_gdal}")
set(forbidden_planner "${_gdal}")
set(forbidden_cli "")
set(forbidden_python "${_gdal}|${_ompl}")

set(violations "")
file(GLOB_RECURSE files RELATIVE "${ROOT}" "${ROOT}/include/stp/*.hpp" "${ROOT}/src/*.hpp" "${ROOT}/src/*.cpp"
     "${ROOT}/python/src/*.hpp" "${ROOT}/python/src/*.cpp")
foreach(file IN LISTS files)
  # The module is the first folder below include/stp/ or src/; files directly in include/stp/ are
  # the root module, except the umbrella header, which includes everything by design.
  if(file STREQUAL "include/stp/stp.hpp")
    continue()
  endif()
  string(REGEX REPLACE "^(include/stp|src)/" "" rest "${file}")
  if(file MATCHES "^python/")
    set(module python)
  elseif(rest MATCHES "/")
    string(REGEX REPLACE "/.*" "" module "${rest}")
  else()
    set(module stp)
  endif()
  if(NOT DEFINED allowed_${module})
    list(APPEND violations "${file}: module '${module}' has no place in the layering (tests/package/CheckLayering.cmake)")
    continue()
  endif()
  file(STRINGS "${ROOT}/${file}" lines REGEX "^[ \t]*#[ \t]*include")
  foreach(line IN LISTS lines)
    if(line MATCHES "#[ \t]*include[ \t]*[\"<]stp/([^\"/>]+)/")
      set(target "${CMAKE_MATCH_1}")
    elseif(line MATCHES "#[ \t]*include[ \t]*[\"<]stp/[^/]+[\">]")
      set(target stp)
    elseif(line MATCHES "#[ \t]*include[ \t]*\"\\.\\./")
      list(APPEND violations "${file}: reaches into another folder with a relative path: ${line}")
      continue()
    elseif(file MATCHES "^src/" AND line MATCHES "#[ \t]*include[ \t]*\"([a-z_]+)/")
      # A private header of another module's src/ folder ("io/GdalSession.hpp"), or of one of the
      # module's own subfolders ("render/Image.hpp" in src/cli).
      set(target "${CMAKE_MATCH_1}")
      if(NOT IS_DIRECTORY "${ROOT}/src/${module}/${target}" AND NOT target STREQUAL module
         AND NOT target IN_LIST allowed_${module})
        list(APPEND violations "${file}: includes a private header of '${target}': ${line}")
      endif()
      continue()
    else()
      if(forbidden_${module} AND line MATCHES "#[ \t]*include[ \t]*<(${forbidden_${module}})")
        list(APPEND violations "${file}: module '${module}' must not include ${line}")
      endif()
      continue()
    endif()
    if(NOT target STREQUAL module AND NOT target IN_LIST allowed_${module})
      list(APPEND violations "${file}: module '${module}' includes '${target}', which is above it or a peer: ${line}")
    endif()
  endforeach()
endforeach()

list(LENGTH files count)
if(violations)
  list(JOIN violations "\n  " text)
  message(FATAL_ERROR "layering violations:\n  ${text}")
endif()
message(STATUS "layering: ${count} files, every include runs down the components")
