//! The D3Q19 lattice model.

mod d3q19;

pub use d3q19::{equilibrium, moments, C, CS2, OPPOSITE, Q, W};
