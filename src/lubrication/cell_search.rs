//! The pairs among one rank's spheres within a reach, found with a cell search, and the pass that
//! adds their corrections in (i, j) order; each pair is computed once over all ranks (the fix's
//! reverse communication brings the share of a ghost entry to its owner, so Newton's third law
//! holds exactly). `NearPairs` keeps such a search's pairs across DEM steps.

use crate::error::Result;

use super::simd_pass::{add_pairs_with, BlockScratch};
use super::{wall_lubrication, LubricationCutoffs};
use crate::fluid::Isa;
use crate::spheres::{SphereLoads, Spheres};

/// Should this rank compute the pair of entries `i < j`? Owned-owned: yes. Owned-ghost: only on
/// the rank where the owned sphere has the smaller ID (the other rank sees the mirror case).
/// Ghost-ghost, or a sphere and its own periodic image: no.
pub(crate) fn computes_pair(spheres: &Spheres, i: usize, j: usize) -> bool {
    let (owned_i, owned_j) = (i < spheres.n_owned, j < spheres.n_owned);
    let (ti, tj) = (spheres.tag[i], spheres.tag[j]);
    if ti == tj {
        return false;
    }
    match (owned_i, owned_j) {
        (true, true) => true,
        (true, false) => ti < tj,
        (false, true) => tj < ti,
        (false, false) => false,
    }
}

/// Add the lubrication corrections of every pair of `spheres` (equal radii) closer than the
/// outer cutoff to `loads`, in a fluid of dynamic viscosity `eta`, by a fresh cell search (the
/// reference for `NearPairs`, which keeps its list across DEM steps; both add the pairs in the
/// order (i, j)).
pub fn lubricate(spheres: &Spheres, eta: f64, cut: LubricationCutoffs, loads: &mut SphereLoads) -> Result<()> {
    let pairs = search_pairs(spheres, cut.outer)?;
    add_pairs(&pairs, spheres, eta, cut, loads, &mut PassScratch::default());
    Ok(())
}

/// Add the sphere-wall corrections of every owned sphere within the outer cutoff of the walls at
/// `zlo` and `zhi` (each sphere once, on its owner; ghosts are skipped).
pub fn lubricate_walls(
    spheres: &Spheres,
    eta: f64,
    cut: LubricationCutoffs,
    walls: [f64; 2],
    loads: &mut SphereLoads,
) -> Result<()> {
    for i in 0..spheres.n_owned {
        for wall_z in walls {
            let (a, x) = (spheres.radius[i], spheres.position(i));
            let (u, w) = (spheres.velocity(i), spheres.angular_velocity(i));
            if let Some((f, t)) = wall_lubrication(a, x, u, w, wall_z, eta, cut) {
                for k in 0..3 {
                    loads.force[3 * i + k] += f[k];
                    loads.torque[3 * i + k] += t[k];
                }
            }
        }
    }
    Ok(())
}

/// The pairs i < j this rank computes whose surface gap is below `reach`, sorted, by a cell
/// search (cells of side 2 a_max + reach). Refuses unequal radii within reach.
pub(crate) fn search_pairs(spheres: &Spheres, reach: f64) -> Result<Vec<[u32; 2]>> {
    let n = spheres.len();
    let mut pairs = Vec::new();
    if n < 2 {
        return Ok(pairs);
    }
    if n > u32::MAX as usize {
        return Err(crate::fix_error!("lubrication: {n} sphere entries on one rank is more than the list holds"));
    }
    let a_max = spheres.radius.iter().cloned().fold(0.0, f64::max);
    let cell = 2.0 * a_max + reach;
    let mut lo = [f64::INFINITY; 3];
    let mut hi = [f64::NEG_INFINITY; 3];
    for i in 0..n {
        let x = spheres.position(i);
        for k in 0..3 {
            lo[k] = lo[k].min(x[k]);
            hi[k] = hi[k].max(x[k]);
        }
    }
    let dims: [usize; 3] = [0, 1, 2].map(|k| (((hi[k] - lo[k]) / cell).floor() as usize + 1).max(1));
    let cell_of =
        |x: [f64; 3]| -> [usize; 3] { [0, 1, 2].map(|k| (((x[k] - lo[k]) / cell) as usize).min(dims[k] - 1)) };
    let flat = |c: [usize; 3]| (c[2] * dims[1] + c[1]) * dims[0] + c[0];
    // head of each cell's list, next entry in the same cell
    let mut head = vec![usize::MAX; dims[0] * dims[1] * dims[2]];
    let mut next = vec![usize::MAX; n];
    for i in (0..n).rev() {
        let c = flat(cell_of(spheres.position(i)));
        next[i] = head[c];
        head[c] = i;
    }
    for i in 0..n {
        let xi = spheres.position(i);
        let ci = cell_of(xi);
        let first = pairs.len();
        let span = |c: usize, d: usize| c.saturating_sub(1)..=(c + 1).min(d - 1);
        for cz in span(ci[2], dims[2]) {
            for cy in span(ci[1], dims[1]) {
                for cx in span(ci[0], dims[0]) {
                    let mut j = head[flat([cx, cy, cz])];
                    while j != usize::MAX {
                        if j > i && computes_pair(spheres, i, j) && within(spheres, i, j, reach)? {
                            pairs.push([i as u32, j as u32]);
                        }
                        j = next[j];
                    }
                }
            }
        }
        pairs[first..].sort_unstable();
    }
    debug_assert!(pairs.windows(2).all(|w| w[0] < w[1]));
    Ok(pairs)
}

/// Whether entries `i` and `j` have a surface gap below `reach`; refuses unequal radii there.
fn within(spheres: &Spheres, i: usize, j: usize, reach: f64) -> Result<bool> {
    let (xi, xj) = (spheres.position(i), spheres.position(j));
    let d = [xj[0] - xi[0], xj[1] - xi[1], xj[2] - xi[2]];
    let (ai, aj) = (spheres.radius[i], spheres.radius[j]);
    let near = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt() - ai - aj < reach;
    if near && (ai - aj).abs() > 1e-9 * ai.max(aj) {
        return Err(crate::fix_error!(
            "lubrication supports equal spheres only: spheres {} and {} have radii {ai} and {aj}",
            spheres.tag[i],
            spheres.tag[j]
        ));
    }
    Ok(near)
}

/// Work space of a pass (kept between passes to save the allocations) and the instruction set
/// its kernel runs (the widest this CPU has, unless set).
pub(crate) struct PassScratch {
    pub(crate) isa: Isa,
    block: Box<BlockScratch>,
}

impl Default for PassScratch {
    fn default() -> PassScratch {
        PassScratch::with_isa(Isa::detect())
    }
}

impl PassScratch {
    /// `isa` must be one `Isa::available` lists.
    pub(crate) fn with_isa(isa: Isa) -> PassScratch {
        PassScratch { isa, block: BlockScratch::new() }
    }
}

impl std::fmt::Debug for PassScratch {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "PassScratch {{ isa: {:?} }}", self.isa)
    }
}

/// Add the corrections of the listed pairs (in their order) to `loads`, block by block
/// (`simd_pass.rs`: structure of arrays, vectorised across the pairs of a block).
pub(crate) fn add_pairs(
    pairs: &[[u32; 2]],
    spheres: &Spheres,
    eta: f64,
    cut: LubricationCutoffs,
    loads: &mut SphereLoads,
    scratch: &mut PassScratch,
) {
    add_pairs_with(scratch.isa, pairs, spheres, eta, cut, loads, &mut scratch.block);
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Three spheres on one rank, one of them also present as a periodic image (ghost): every
    /// close pair is computed exactly once, and the loads sum to zero force.
    #[test]
    fn each_pair_once_and_momentum_conserved() {
        // 1 and 2 close; 3 far; a ghost image of 1 (tag 1) close to 3
        let x = [0.0, 0.0, 0.0, 1.01, 0.0, 0.0, 5.0, 0.0, 0.0, 6.02, 0.0, 0.0];
        let v = [0.1, 0.0, 0.0, -0.1, 0.0, 0.0, 0.0, 0.2, 0.0, 0.1, 0.0, 0.0];
        let w = [0.0; 12];
        let r = [0.5; 4];
        let tag = [1, 2, 3, 1];
        let s = Spheres::new(3, &x, &v, &w, &r, &tag).unwrap();
        let (mut f, mut t) = ([0.0; 12], [0.0; 12]);
        let mut loads = SphereLoads::new(4, &mut f, &mut t).unwrap();
        let cut = LubricationCutoffs::new(1e-3, 0.25);
        lubricate(&s, 1.0, cut, &mut loads).unwrap();
        // pair 1-2 approaching along x: pushed apart
        assert!(f[0] < 0.0 && f[3] > 0.0);
        assert_eq!(f[0], -f[3]);
        // pair 3 - image of 1 (tag 3 > 1, ghost): computed on the rank of the smaller tag,
        // which is the owner of 1, where 3 is owned and 1 ... here both ranks are this one:
        // owned 3 with ghost 1 is computed iff 3 < 1: no. Its mirror (owned 1 with a ghost
        // image of 3) is where it lives; so nothing lands on entries 2 and 3 here.
        assert_eq!(&f[6..12], &[0.0; 6]);
        let total: f64 = f.iter().sum();
        assert!(total.abs() < 1e-15);
    }

    #[test]
    fn unequal_radii_are_refused() {
        let x = [0.0, 0.0, 0.0, 1.11, 0.0, 0.0];
        let s = Spheres::new(2, &x, &[0.0; 6], &[0.0; 6], &[0.5, 0.6], &[1, 2]).unwrap();
        let (mut f, mut t) = ([0.0; 6], [0.0; 6]);
        let mut loads = SphereLoads::new(2, &mut f, &mut t).unwrap();
        let err = lubricate(&s, 1.0, LubricationCutoffs::new(1e-3, 0.25), &mut loads).unwrap_err().to_string();
        assert!(err.contains("equal spheres only") && err.contains("0.6"), "{err}");
    }
}
