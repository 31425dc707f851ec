//! Partially saturated cells (Noble & Torczynski 1998): the solid fraction of a node from sphere
//! overlap, the mapping of spheres onto the lattice (separate from the sweep), the solid
//! collision operators with their weighting, and the momentum exchange onto the spheres.

mod fraction;
mod mapping;
mod momentum;
mod operator;
mod solid_field;

pub use fraction::solid_fraction;
pub use mapping::{map_spheres, LatticeSphere};
pub use momentum::{momentum_exchange, to_lammps_units, SphereMomentum};
pub use operator::{psm_collide, weighting};
pub use solid_field::{Cover, SolidField, MAX_COVER};
