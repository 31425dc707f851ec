//! lbspinner: a D3Q19 lattice-Boltzmann fluid with partially saturated cells, coupled to
//! LAMMPS spheres through `fix lb/spinner`.
//!
//! Layout, one module per concern: `lattice` (D3Q19 tables, the grid and populations), `fluid`
//! (the stream-collide sweep, fields), `psm` (solid fraction, mapping, solid operators, momentum
//! exchange), `decomposition` (ranks and halo exchange), `io` (slices, VTK), `coupling` (the
//! model trait, the LB and drag models), `params` (the one parameter struct and its parser),
//! `units` (lattice units and every conversion), `setup` (admission checks and the setup table),
//! `error` (the one error type), `solver` (the object behind the fix) and `bridge` (the cxx
//! bridge, the only module that sees the shared structs), `workload` (the benchmark's sphere
//! configurations), and
//! `lammps_sys` (bindgen over LAMMPS's C library header, for the `lmp_spinner` driver).

// The kernels index several per-direction arrays in lock step; index loops say that best.
#![allow(clippy::needless_range_loop)]

pub mod bridge;
pub mod coupling;
pub mod decomposition;
pub mod error;
pub mod fluid;
pub mod io;
#[cfg(lbspinner_driver)]
pub mod lammps_sys;
pub mod lattice;
pub mod lubrication;
pub mod params;
pub mod psm;
pub mod setup;
pub mod solver;
pub mod timing;
pub mod units;
pub mod workload;
