//! Coupling between LAMMPS's spheres and a hydrodynamic model, as one small trait so each model
//! (and the fluid alone, in tests) runs without LAMMPS.

use crate::error::Result;

mod drag;
mod held;
mod lb;

pub use crate::spheres::{SphereLoads, Spheres};
pub use drag::Drag;
pub use lb::LbCoupling;

/// A hydrodynamic model: sphere kinematics in, force and torque on every sphere entry out.
pub trait HydroCoupling: Send {
    /// Advance the model by one coupling interval and return the force and torque on each entry
    /// of `spheres` (owned and ghost), in LAMMPS units. Contributions landing on ghost entries
    /// are summed onto their owners by the caller. `step` is LAMMPS's timestep, for messages.
    fn couple(&mut self, step: i64, spheres: &Spheres, loads: &mut SphereLoads) -> Result<()>;
}
