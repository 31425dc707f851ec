# The library that lets Python's LAMMPS module (Debian's python3-lammps, LAMMPS 29 Sep 2021, no
# PLUGIN package) run fix lb/spinner: the fix, compiled against that LAMMPS's installed headers,
# and lbspinner_register_fix (cpp/driver.cpp, the insertion into Modify::fix_map that
# lmp_spinner does), loaded by lbspinner/__init__.py through ctypes.
#
#   cmake -S python -B build/python && cmake --build build/python
#   PYTHONPATH=$PWD/python python3 your_script.py     # import lbspinner; lbspinner.register(lmp)
#
# A LAMMPS that has the PLUGIN package needs none of this: lmp.command("plugin load ...").
cmake_minimum_required(VERSION 3.16)
project(lbspinner_python LANGUAGES CXX)
include(${CMAKE_CURRENT_SOURCE_DIR}/../cmake/lbspinner_rust.cmake)
lbspinner_default_release()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(LBSPINNER_PYTHON_LIBRARY_DIR ${CMAKE_CURRENT_SOURCE_DIR}/lbspinner CACHE PATH
  "where liblbspinner_python.so goes (default: next to lbspinner/__init__.py)")

set(MPI_CXX_SKIP_MPICXX TRUE)
find_package(MPI REQUIRED COMPONENTS CXX)
find_package(LAMMPS CONFIG QUIET)
if(NOT LAMMPS_FOUND)
  message(FATAL_ERROR "lbspinner python: no LAMMPS CMake package found (LAMMPSConfig.cmake): "
    "install Debian's liblammps-dev (the LAMMPS of python3-lammps), or pass "
    "-DLAMMPS_DIR=/prefix/lib/cmake/LAMMPS for the LAMMPS your Python module loads.")
endif()
get_target_property(lammps_headers LAMMPS::lammps INTERFACE_INCLUDE_DIRECTORIES)
if(NOT EXISTS ${lammps_headers}/modify.h)
  message(FATAL_ERROR "lbspinner python: the LAMMPS at ${LAMMPS_DIR} installs no C++ headers "
    "(modify.h not in ${lammps_headers}).")
endif()

add_library(lbspinner_python SHARED
  ${CMAKE_CURRENT_SOURCE_DIR}/lbspinner_python.cpp
  ${LBSPINNER_ROOT}/cpp/driver.cpp
  ${LBSPINNER_ROOT}/cpp/fix_lb_spinner.cpp)
add_dependencies(lbspinner_python lbspinner_rust)
# cpp/compat first: Debian's headers name fmt::make_args_checked, which Debian's fmt 9 lacks
target_include_directories(lbspinner_python BEFORE PRIVATE ${LBSPINNER_ROOT}/cpp/compat)
target_include_directories(lbspinner_python PRIVATE ${LBSPINNER_ROOT}/cpp ${LBSPINNER_CXXBRIDGE_INCLUDE})
target_compile_definitions(lbspinner_python PRIVATE LBSPINNER_LAMMPS_VERSION=${LAMMPS_VERSION})
target_link_libraries(lbspinner_python PRIVATE LAMMPS::lammps MPI::MPI_CXX ${LBSPINNER_STATIC} pthread dl)
set_target_properties(lbspinner_python PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${LBSPINNER_PYTHON_LIBRARY_DIR})
message(STATUS "lbspinner python: LAMMPS ${LAMMPS_VERSION} (${LAMMPS_DIR}); library in "
  "${LBSPINNER_PYTHON_LIBRARY_DIR}; build type ${CMAKE_BUILD_TYPE}")
