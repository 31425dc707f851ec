# fix lb/spinner as a LAMMPS plugin, for a LAMMPS built with the PLUGIN package:
#
#   cmake -S cmake -B build/plugin -DLAMMPS_SOURCE_DIR=/path/to/lammps \
#         [-DLAMMPS_DIR=/prefix/lib/cmake/LAMMPS]
#   cmake --build build/plugin
#   # in an input:  plugin load /path/to/build/plugin/lbspinnerplugin.so
#
# A plugin is compiled against the headers of the LAMMPS that loads it, and LAMMPS does not
# install all of them (lammpsplugin.h, version.h, its bundled fmt/): as LAMMPS's own
# examples/plugins do, they are taken from the source tree (LAMMPS_SOURCE_DIR, its top directory
# or its src/; or LAMMPS_HEADER_DIR, a list of header directories). With LAMMPS_DIR (the CMake
# package of an installed LAMMPS) the plugin is also checked against and linked with that
# library; without it, LAMMPS's symbols are resolved when LAMMPS loads the plugin.
# Debian's LAMMPS (29 Sep 2021) has no PLUGIN package: there use target/release/lmp_spinner, or
# Python through python/.
cmake_minimum_required(VERSION 3.16)
project(lbspinner_plugin LANGUAGES CXX)
include(${CMAKE_CURRENT_SOURCE_DIR}/lbspinner_rust.cmake)
lbspinner_default_release()
include(CheckCXXSourceCompiles)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

set(LAMMPS_SOURCE_DIR "" CACHE PATH "the LAMMPS source tree the loading LAMMPS was built from")
set(LAMMPS_HEADER_DIR "" CACHE STRING "LAMMPS header directories (default: LAMMPS_SOURCE_DIR's src)")
set(LAMMPS_SIZES smallbig CACHE STRING "LAMMPS integer sizes when no LAMMPS_DIR is given")

set(lammps_headers ${LAMMPS_HEADER_DIR})
if(NOT lammps_headers AND LAMMPS_SOURCE_DIR)
  if(EXISTS ${LAMMPS_SOURCE_DIR}/src/lammps.h)
    set(lammps_headers ${LAMMPS_SOURCE_DIR}/src)
  elseif(EXISTS ${LAMMPS_SOURCE_DIR}/lammps.h)
    set(lammps_headers ${LAMMPS_SOURCE_DIR})
  else()
    message(FATAL_ERROR "lbspinner plugin: LAMMPS_SOURCE_DIR=${LAMMPS_SOURCE_DIR} is not a LAMMPS "
      "source tree (neither src/lammps.h nor lammps.h is there).")
  endif()
endif()

# The LAMMPS library: the CMake package when one is named (or, without any headers given, the
# one CMake finds, e.g. Debian's); otherwise headers only, as LAMMPS's examples/plugins.
if(LAMMPS_DIR AND NOT EXISTS ${LAMMPS_DIR}/LAMMPSConfig.cmake)
  message(FATAL_ERROR "lbspinner plugin: LAMMPS_DIR=${LAMMPS_DIR} holds no LAMMPSConfig.cmake; "
    "it should be <prefix>/lib/cmake/LAMMPS of a CMake-installed LAMMPS.")
endif()
if(LAMMPS_DIR OR NOT lammps_headers)
  find_package(LAMMPS CONFIG QUIET)
endif()
set(package_headers "")
if(LAMMPS_FOUND)
  get_target_property(package_headers LAMMPS::lammps INTERFACE_INCLUDE_DIRECTORIES)
  # PLUGIN is in the library if it defines LAMMPS_NS::plugin_load
  unset(LBSPINNER_LAMMPS_HAS_PLUGIN CACHE)    # checked anew for whichever LAMMPS_DIR is given
  set(CMAKE_REQUIRED_LIBRARIES LAMMPS::lammps)
  set(CMAKE_REQUIRED_QUIET ON)
  check_cxx_source_compiles("
    namespace LAMMPS_NS { class LAMMPS; void plugin_load(const char *, LAMMPS *); }
    int main(int argc, char **) { if (argc > 99) LAMMPS_NS::plugin_load(nullptr, nullptr); return 0; }"
    LBSPINNER_LAMMPS_HAS_PLUGIN)
  unset(CMAKE_REQUIRED_LIBRARIES)
  if(NOT LBSPINNER_LAMMPS_HAS_PLUGIN)
    message(FATAL_ERROR
      "lbspinner plugin: the LAMMPS found at ${LAMMPS_DIR} has no PLUGIN package (its library "
      "defines no plugin_load), so it cannot 'plugin load' a fix. Debian's LAMMPS is such a "
      "build: use target/release/lmp_spinner, which has fix lb/spinner built in, or Python "
      "(python/lbspinner), or rebuild LAMMPS with -DPKG_PLUGIN=on and point -DLAMMPS_DIR at it.")
  endif()
elseif(NOT lammps_headers)
  message(FATAL_ERROR
    "lbspinner plugin: no LAMMPS given. Pass -DLAMMPS_SOURCE_DIR=/path/to/lammps (the source "
    "tree your PLUGIN-enabled LAMMPS was built from: it has the headers LAMMPS does not install) "
    "and, for a CMake-installed LAMMPS, -DLAMMPS_DIR=/prefix/lib/cmake/LAMMPS.")
endif()

# Every header the fix needs, found only where LAMMPS's own are: LAMMPS's bundled fmt comes
# before any system fmt (Debian's fmt 9 lacks what LAMMPS's headers use).
set(header_dirs ${lammps_headers} ${package_headers})
set(missing "")
foreach(h lammps.h fix.h lammpsplugin.h version.h fmt/format.h)
  string(MAKE_C_IDENTIFIER ${h} id)
  unset(LBSPINNER_HEADER_${id})
  foreach(dir ${header_dirs})
    if(NOT LBSPINNER_HEADER_${id} AND EXISTS ${dir}/${h})
      set(LBSPINNER_HEADER_${id} ${dir}/${h})
    endif()
  endforeach()
  if(NOT LBSPINNER_HEADER_${id})
    list(APPEND missing ${h})
  endif()
endforeach()
if(missing)
  string(REPLACE ";" ", " missing "${missing}")
  string(REPLACE ";" " " header_dirs_text "${header_dirs}")
  message(FATAL_ERROR "lbspinner plugin: missing LAMMPS headers ${missing} (searched: "
    "${header_dirs_text}). LAMMPS does not install them: they are in the src/ directory of the "
    "source tree LAMMPS was built from (10 Mar 2021 or later); pass -DLAMMPS_SOURCE_DIR=/path/to/lammps, "
    "as LAMMPS's own examples/plugins do.")
endif()

# the headers must be those of the library's version
file(STRINGS ${LBSPINNER_HEADER_version_h} version_line REGEX "define LAMMPS_VERSION")
string(REGEX REPLACE ".*\"(.*)\".*" "\\1" LBSPINNER_LAMMPS_HEADER_VERSION "${version_line}")
if(LAMMPS_FOUND AND LAMMPS_VERSION)
  string(REGEX MATCH "^([0-9]+) ([A-Za-z]+) ([0-9]+)$" _ "${LBSPINNER_LAMMPS_HEADER_VERSION}")
  set(months Jan Feb Mar Apr May Jun Jul Aug Sep Oct Nov Dec)
  list(FIND months "${CMAKE_MATCH_2}" m)
  math(EXPR m "${m} + 1")
  math(EXPR header_date "${CMAKE_MATCH_3} * 10000 + ${m} * 100 + ${CMAKE_MATCH_1}")
  if(NOT header_date STREQUAL LAMMPS_VERSION)
    message(FATAL_ERROR "lbspinner plugin: the headers (${LBSPINNER_HEADER_version_h}: "
      "\"${LBSPINNER_LAMMPS_HEADER_VERSION}\") are not those of the LAMMPS at ${LAMMPS_DIR} "
      "(version ${LAMMPS_VERSION}); point LAMMPS_SOURCE_DIR at the tree it was built from.")
  endif()
endif()

add_library(lbspinnerplugin MODULE
  ${LBSPINNER_ROOT}/cpp/lbspinner_plugin.cpp
  ${LBSPINNER_ROOT}/cpp/fix_lb_spinner.cpp)
add_dependencies(lbspinnerplugin lbspinner_rust)
target_include_directories(lbspinnerplugin BEFORE PRIVATE ${lammps_headers})
target_include_directories(lbspinnerplugin PRIVATE ${LBSPINNER_ROOT}/cpp ${LBSPINNER_CXXBRIDGE_INCLUDE})
if(LAMMPS_FOUND)
  target_link_libraries(lbspinnerplugin PRIVATE LAMMPS::lammps)
  set(linked "linked with ${LAMMPS_DIR}")
else()
  set(MPI_CXX_SKIP_MPICXX TRUE)
  find_package(MPI REQUIRED COMPONENTS CXX)
  string(TOUPPER ${LAMMPS_SIZES} sizes)
  target_compile_definitions(lbspinnerplugin PRIVATE LAMMPS_${sizes})
  target_link_libraries(lbspinnerplugin PRIVATE MPI::MPI_CXX)
  set(linked "LAMMPS's symbols resolved when it loads the plugin")
endif()
target_link_libraries(lbspinnerplugin PRIVATE ${LBSPINNER_STATIC} pthread dl)
set_target_properties(lbspinnerplugin PROPERTIES PREFIX "" SUFFIX ".so")
string(REPLACE ";" " " lammps_headers_text "${lammps_headers};${package_headers}")
message(STATUS "lbspinner plugin: LAMMPS \"${LBSPINNER_LAMMPS_HEADER_VERSION}\", headers "
  "${lammps_headers_text}, fmt ${LBSPINNER_HEADER_fmt_format_h}; ${linked}; "
  "build type ${CMAKE_BUILD_TYPE}")
