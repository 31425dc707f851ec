//! The D3Q19 lattice model and the lattice data every stage shares: the local grid with its
//! halo and the populations stored on it.

pub(crate) mod bgk;
mod d3q19;
mod grid;
pub(crate) mod lanes;
mod populations;

pub use d3q19::{equilibrium, moments, C, CS2, MINUS_X, OPPOSITE, PLUS_X, Q, W};
pub use grid::{Grid, ZBoundary};
pub use populations::{Arithmetic, Populations, Precision, Storage, Stored};
