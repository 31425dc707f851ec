//! Lubrication corrections (Nguyen & Ladd, Phys. Rev. E 66, 046708, 2002): the near-contact
//! resistance a lattice of a few nodes per diameter cannot resolve, added pairwise as the
//! analytic resistance minus its value at the outer cutoff, so the lattice carries the rest;
//! optionally also between each sphere and the walls at zlo and zhi. The fix keeps a Verlet list
//! of the near pairs across DEM steps (`NearPairs`); `lubricate` searches afresh (the reference).
//!
//! Files: `resistance.rs` (one pair's loads), `wall.rs` (one sphere and a wall), `cutoffs.rs`,
//! `cell_search.rs` (the pairs within a reach, and the pass over them), `verlet_list.rs`
//! (`NearPairs`), `simd_pass.rs` (the pass over a list in vectorised blocks of pairs).

mod cell_search;
mod cutoffs;
mod resistance;
mod simd_pass;
mod verlet_list;
mod wall;

pub use cell_search::{lubricate, lubricate_walls};
pub use cutoffs::LubricationCutoffs;
pub use resistance::{pair_lubrication, PairLoad};
pub use verlet_list::{NearPairs, SKIN_PER_RADIUS};
pub use wall::wall_lubrication;
