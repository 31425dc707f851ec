//! Lubrication corrections (Nguyen & Ladd, Phys. Rev. E 66, 046708, 2002): the near-contact
//! resistance a lattice of a few nodes per diameter cannot resolve, added pairwise as the
//! analytic resistance minus its value at the outer cutoff, so the lattice carries the rest.

mod pair;
mod pairs;

pub use pair::{pair_lubrication, LubricationCutoffs, PairLoad};
pub use pairs::lubricate;
