//! lbspinner: a D3Q19 lattice-Boltzmann fluid with partially saturated cells, coupled to
//! LAMMPS spheres through `fix lb/spinner`.
//!
//! Layout: `params` (the one parameter struct), `units` (lattice units and the setup table),
//! `coupling` (the model trait and the sphere data), `solver` (the object behind the bridge),
//! `bridge` (the cxx bridge), `lammps_sys` (bindgen over LAMMPS's C library header, for the
//! `lmp_spinner` driver).

pub mod bridge;
pub mod coupling;
pub mod decomposition;
pub mod fluid;
pub mod io;
pub mod lattice;
pub mod psm;
#[cfg(lbspinner_driver)]
pub mod lammps_sys;
pub mod params;
pub mod solver;
pub mod units;
