//! Partially saturated cells (Noble & Torczynski 1998): the solid fraction of a node from sphere
//! overlap, the mapping of spheres onto the lattice (separate from the sweep), the solid
//! collision operators with their weighting, and the momentum exchange onto the spheres.

mod cells;
mod cover_rows;
mod cut_cells;
mod fraction;
mod mapping;
mod momentum;
mod operator;
mod reference_mapping;
mod solid_field;

pub use crate::params::{SolidOperator, Weighting};
pub use cover_rows::{CoverRows, InNodeOrder, RowCovers};
pub use fraction::solid_fraction;
pub use mapping::{map_clipped_spheres, map_spheres, LatticeSphere, NodeClip, RowVelocity};
pub use momentum::{cross, momentum_exchange, MomentumExchange, RowLoad, RowLoads, SphereMomentum};
pub(crate) use operator::superposition_terms;
pub use operator::{add_superposition, psm_collide, weighting};
pub use reference_mapping::{reference_map_spheres, reference_sphere_nodes};
pub use solid_field::{Cover, MappingTimes, SolidField, MAX_COVER};
