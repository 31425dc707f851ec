//! lbspinner: a D3Q19 lattice-Boltzmann fluid with partially saturated cells, coupled to
//! LAMMPS spheres through `fix lb/spinner`.
//!
//! Layout, one module per concern, in layers (docs/ARCHITECTURE.md; tests/module_graph.rs
//! checks that every module uses only its own layer or the ones below): `bridge` (the cxx
//! bridge, the only module that sees the shared structs) and `lammps_sys` (bindgen over LAMMPS's
//! C library header, for the `lmp_spinner` driver); `solver` (the object behind the fix);
//! `coupling` (the model trait, the LB and drag models, held loads), `lubrication` (pair and
//! wall corrections), `io` (slices, VTK, restart records), `setup` (admission checks and the
//! setup table); `fluid` (the stream-collide
//! sweep, fields), `psm` (solid fraction, mapping, solid operators, momentum exchange),
//! `decomposition` (ranks and halo exchange), `units` (lattice units and every conversion);
//! `lattice` (D3Q19 tables, the grid and populations), `spheres` (the spheres' arrays in and
//! loads out), `params` (the one parameter struct, its parser and the model choices), `timing`;
//! `error` (the one error type), `random` (a reproducible xorshift stream), `disjoint` (the
//! one view of a slice that threads write at disjoint indices) and `memory` (prefetch and fence
//! hints).

// The kernels index several per-direction arrays in lock step; index loops say that best.
#![allow(clippy::needless_range_loop)]

pub mod bridge;
pub mod coupling;
pub mod decomposition;
pub mod disjoint;
pub mod error;
pub mod fluid;
pub mod io;
#[cfg(lbspinner_driver)]
pub mod lammps_sys;
pub mod lattice;
pub mod lubrication;
pub mod memory;
pub mod params;
pub mod psm;
pub mod random;
pub mod setup;
pub mod solver;
pub mod spheres;
pub mod tau_error;
pub mod timing;
pub mod units;
