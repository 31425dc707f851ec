# The Rust solver as a static library (bridge only: no driver, no LAMMPS bindings), shared by the
# plugin (cmake/CMakeLists.txt) and the Python registration library (python/CMakeLists.txt).
# Defines the target lbspinner_rust and the variables LBSPINNER_STATIC (the archive) and
# LBSPINNER_CXXBRIDGE_INCLUDE (the generated bridge header's include directory).
get_filename_component(LBSPINNER_ROOT ${CMAKE_CURRENT_LIST_DIR}/.. ABSOLUTE)

find_program(CARGO cargo HINTS $ENV{HOME}/.cargo/bin)
if(NOT CARGO)
  message(FATAL_ERROR
    "lbspinner: cargo (the Rust toolchain) not found; install it with rustup (https://rustup.rs) "
    "or pass -DCARGO=/path/to/cargo.")
endif()

set(LBSPINNER_CARGO_TARGET_DIR ${CMAKE_BINARY_DIR}/cargo CACHE PATH
  "cargo's target directory for the Rust static library")
set(LBSPINNER_STATIC ${LBSPINNER_CARGO_TARGET_DIR}/release/liblbspinner.a)
set(LBSPINNER_CXXBRIDGE_INCLUDE ${LBSPINNER_CARGO_TARGET_DIR}/cxxbridge)
# cargo runs on every build and decides itself what is out of date (the bridge header too)
add_custom_target(lbspinner_rust ALL
  COMMAND ${CMAKE_COMMAND} -E env LBSPINNER_BRIDGE_ONLY=1 CARGO_TARGET_DIR=${LBSPINNER_CARGO_TARGET_DIR}
          ${CARGO} rustc --release --lib --crate-type staticlib
          --manifest-path ${LBSPINNER_ROOT}/Cargo.toml
  BYPRODUCTS ${LBSPINNER_STATIC}
  WORKING_DIRECTORY ${LBSPINNER_ROOT}
  COMMENT "Building the lbspinner Rust solver (static library)"
  VERBATIM)

# Release unless the user chose otherwise: the fix's C++ glue runs every step.
macro(lbspinner_default_release)
  if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type (Release by default)" FORCE)
  endif()
endmacro()
