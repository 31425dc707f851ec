//! Coupling between LAMMPS's spheres and a hydrodynamic model, as one small trait so each model
//! (and the fluid alone, in tests) runs without LAMMPS.

mod drag;
mod held;
mod lb;
mod model;

pub use crate::spheres::{SphereLoads, Spheres};
pub use drag::Drag;
pub use lb::LbCoupling;
pub use model::HydroCoupling;
