//! The lattice-Boltzmann fluid: the local grid with its halo, the populations, the fused
//! stream-collide sweep (BGK, half-way bounce-back walls, Guo body force, PSM solid operators)
//! and the macroscopic fields.

mod fields;
mod grid;
mod populations;
mod shared;
mod stepper;
mod sweep;

pub use fields::{summarize, total_mass, velocity_field, FluidSummary};
pub use grid::{Grid, ZBoundary};
pub use populations::Populations;
pub use stepper::LbFluid;
pub use sweep::{stream_collide, Collision};
