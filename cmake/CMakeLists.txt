# fix lb/spinner as a LAMMPS plugin, for a LAMMPS built with the PLUGIN package:
#
#   cmake -S cmake -B build/plugin [-DLAMMPS_DIR=/path/to/lib/cmake/LAMMPS]
#   cmake --build build/plugin
#   # in an input:  plugin load /path/to/build/plugin/lbspinnerplugin.so
#
# The Rust solver is built by cargo as a static library (bridge only: the fix itself is compiled
# here against the LAMMPS that loads it). Debian's LAMMPS (29 Sep 2021) has no PLUGIN package;
# there, use target/release/lmp_spinner instead, which has the fix built in.
cmake_minimum_required(VERSION 3.16)
project(lbspinner_plugin LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(LBSPINNER_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/..)

find_package(LAMMPS CONFIG QUIET)
if(NOT LAMMPS_FOUND)
  message(FATAL_ERROR
    "lbspinner plugin: no LAMMPS CMake package found (LAMMPSConfig.cmake). "
    "Install a LAMMPS built with -DPKG_PLUGIN=on and point -DLAMMPS_DIR at its lib/cmake/LAMMPS.")
endif()

get_target_property(LAMMPS_INCLUDE_DIRS LAMMPS::lammps INTERFACE_INCLUDE_DIRECTORIES)
find_file(LAMMPS_PLUGIN_HEADER lammpsplugin.h PATHS ${LAMMPS_INCLUDE_DIRS} NO_DEFAULT_PATH)
if(NOT LAMMPS_PLUGIN_HEADER)
  message(FATAL_ERROR
    "lbspinner plugin: the LAMMPS found at ${LAMMPS_DIR} (headers in ${LAMMPS_INCLUDE_DIRS}) "
    "has no PLUGIN package (lammpsplugin.h not found), so it cannot 'plugin load' a fix. "
    "Debian's LAMMPS is such a build: use target/release/lmp_spinner, which has fix lb/spinner "
    "built in, or rebuild LAMMPS with -DPKG_PLUGIN=on.")
endif()

find_program(CARGO cargo REQUIRED)
set(LBSPINNER_CARGO_TARGET_DIR ${CMAKE_BINARY_DIR}/cargo CACHE PATH "cargo's target directory for the Rust static library")
set(CARGO_TARGET_DIR ${LBSPINNER_CARGO_TARGET_DIR})
set(LBSPINNER_STATIC ${CARGO_TARGET_DIR}/release/liblbspinner.a)
# cargo runs on every build and decides itself what is out of date (the bridge header too)
add_custom_target(lbspinner_rust ALL
  COMMAND ${CMAKE_COMMAND} -E env LBSPINNER_BRIDGE_ONLY=1 CARGO_TARGET_DIR=${CARGO_TARGET_DIR}
          ${CARGO} rustc --release --lib --crate-type staticlib
          --manifest-path ${LBSPINNER_ROOT}/Cargo.toml
  BYPRODUCTS ${LBSPINNER_STATIC}
  WORKING_DIRECTORY ${LBSPINNER_ROOT}
  COMMENT "Building the lbspinner Rust solver (static library)"
  VERBATIM)

add_library(lbspinnerplugin MODULE
  ${LBSPINNER_ROOT}/cpp/lbspinner_plugin.cpp
  ${LBSPINNER_ROOT}/cpp/fix_lb_spinner.cpp)
add_dependencies(lbspinnerplugin lbspinner_rust)
target_include_directories(lbspinnerplugin PRIVATE ${LBSPINNER_ROOT}/cpp ${CARGO_TARGET_DIR}/cxxbridge)
target_link_libraries(lbspinnerplugin PRIVATE LAMMPS::lammps ${LBSPINNER_STATIC} pthread dl)
set_target_properties(lbspinnerplugin PROPERTIES PREFIX "" SUFFIX ".so")
