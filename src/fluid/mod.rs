//! The lattice-Boltzmann fluid: the fused
//! stream-collide sweep (BGK, half-way bounce-back walls, Guo body force, PSM solid operators)
//! and the macroscopic fields.

mod fields;
mod kernel;
pub mod leave_out;
mod row;
mod row_psm;
mod stepper;
mod sweep;

pub use fields::{summarize, total_mass, velocity_field, FluidSummary};
pub use kernel::{Collision, Isa, RowKernel, Unstable, MAX_LATTICE_MACH, PREFETCH_NODES};
pub use stepper::LbFluid;
pub use sweep::{stream_collide, stream_collide_with};
