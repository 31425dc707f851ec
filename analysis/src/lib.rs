//! Analysis of spinner-gel run directories (see the repository's notes on the run-directory
//! contract): LAMMPS text dumps and the fix's fluid slices in, CSV tables and PNG figures out.
//!
//! Everything happens in the monolayer's x-y plane, periodic in x and y. The crate does not
//! depend on the solver.
//!
//! - [`io`] - readers (dump frames, slices, stress curves, run_info.txt, contact `dump local`
//!   files and tilted single-frame dumps, LAMMPS logs)
//! - [`geometry`] - the periodic box and a cell list for pair searches
//! - [`network`] - bond graph, clusters, percolation, loops, chirality, bond angles
//! - [`structure`] - g(r), S(k)
//! - [`dynamics`] - mean squared displacement, cluster rotation
//! - [`fluid`] - energy spectrum of the in-plane flow
//! - [`rheology`] - shear modulus from stress-strain curves
//! - [`plot`], [`report`]: figures and the run-directory report (with force chains and the
//!   single-sphere checks of Fig. 1)

pub mod dynamics;
pub mod fluid;
pub mod geometry;
pub mod io;
pub mod network;
pub mod plot;
pub mod report;
pub mod rheology;
pub mod structure;
pub mod table;
