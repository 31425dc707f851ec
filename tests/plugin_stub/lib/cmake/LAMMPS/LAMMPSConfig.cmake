# Test stand-in for the CMake package of a LAMMPS with the PLUGIN package: Debian's liblammps and
# headers plus the stub plugin header of tests/plugin_stub/include. Used by tests/plugin.rs to
# build cmake/ end to end where no such LAMMPS is installed.
find_package(MPI REQUIRED COMPONENTS CXX)
get_filename_component(_stub_root "${CMAKE_CURRENT_LIST_DIR}/../../.." ABSOLUTE)
get_filename_component(_project_root "${_stub_root}/../.." ABSOLUTE)
find_library(_liblammps lammps REQUIRED)
add_library(LAMMPS::lammps SHARED IMPORTED)
set_target_properties(LAMMPS::lammps PROPERTIES
  IMPORTED_LOCATION "${_liblammps}"
  INTERFACE_INCLUDE_DIRECTORIES "${_stub_root}/include;${_project_root}/cpp/compat;/usr/include/lammps"
  INTERFACE_COMPILE_DEFINITIONS "LAMMPS_SMALLBIG;OMPI_SKIP_MPICXX"
  INTERFACE_LINK_LIBRARIES "MPI::MPI_CXX")
set(LAMMPS_FOUND TRUE)
