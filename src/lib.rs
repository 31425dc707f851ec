//! lbspinner: a D3Q19 lattice-Boltzmann fluid with partially saturated cells, coupled to
//! LAMMPS spheres through `fix lb/spinner`.
//!
//! Layout, one module per concern: `lattice` (D3Q19 tables), `fluid` (grid, populations, the
//! stream-collide sweep, fields), `psm` (solid fraction, mapping, solid operators, momentum
//! exchange), `decomposition` (ranks and halo exchange), `io` (slices, VTK), `coupling` (the
//! model trait, the LB and drag models), `params` (the one parameter struct), `units` (lattice
//! units and the setup table), `solver` and `bridge` (the object behind the cxx bridge), and
//! `lammps_sys` (bindgen over LAMMPS's C library header, for the `lmp_spinner` driver).

// The kernels index several per-direction arrays in lock step; index loops say that best.
#![allow(clippy::needless_range_loop)]

pub mod bridge;
pub mod coupling;
pub mod decomposition;
pub mod fluid;
pub mod io;
#[cfg(lbspinner_driver)]
pub mod lammps_sys;
pub mod lattice;
pub mod lubrication;
pub mod params;
pub mod psm;
pub mod solver;
pub mod units;
