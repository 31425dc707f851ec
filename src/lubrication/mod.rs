//! Lubrication corrections (Nguyen & Ladd, Phys. Rev. E 66, 046708, 2002): the near-contact
//! resistance a lattice of a few nodes per diameter cannot resolve, added pairwise as the
//! analytic resistance minus its value at the outer cutoff, so the lattice carries the rest;
//! optionally also between each sphere and the walls at zlo and zhi. The fix keeps a Verlet list
//! of the near pairs across DEM steps (`NearPairs`); `lubricate` searches afresh (the reference).

mod block;
mod near_pairs;
mod pair;
mod pairs;
mod wall;

pub use crate::params::LubricationCutoffs;
pub use near_pairs::{NearPairs, SKIN_PER_RADIUS};
pub use pair::{pair_lubrication, PairLoad};
pub use pairs::{lubricate, lubricate_walls};
pub use wall::wall_lubrication;
