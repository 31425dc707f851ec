//! The PSM passes of the row kernel around the chunk's blocks (`row.rs`). With the
//! superposition operator each covered node adds `B_s (f^eq(rho, u_s) - f^eq(rho, u))` per
//! sphere to its relaxed populations: the first sphere of every node inside the blocks, as
//! vectors (its weight and solid velocity gathered here before them, `first_spheres`), further
//! spheres and the momentum exchange node by node after them (`covered_nodes`); the other
//! operators take `collide_node` node by node.

use super::row::{RowScratch, CHUNK};
use super::sweep::Sweep;
use crate::lattice::{Stored, Q};
use crate::psm::{add_superposition, weighting, SolidOperator, MAX_COVER};

/// The weight B and solid velocity of each node's first sphere for nodes `0..len` of the
/// chunk (first node `first`, x offset `x0`), 0 on fluid nodes, and 0 on up to `reach` nodes
/// past the chunk (the last block may compute them). Returns whether the chunk has a covered
/// node.
#[inline(always)]
pub(super) fn first_spheres<T: Stored>(
    sweep: &Sweep<T>,
    s: &mut RowScratch,
    (y, z): (usize, usize),
    (first, x0): (usize, usize),
    len: usize,
    reach: usize,
) -> bool {
    let (solids, collision) = (sweep.solids, sweep.collision);
    let mut covered = false;
    for x in 0..len {
        let (b, us) = match solids.cover_of(first + x) {
            Some(c) => {
                covered = true;
                let cover = &solids.covers[c];
                let velocity = solids.solid_velocities(cover, sweep.grid.position(x0 + x + 1, y, z));
                (weighting(collision.weighting, cover.eps[0], collision.tau), velocity[0])
            }
            None => (0.0, [0.0; 3]),
        };
        s.b[x] = b;
        for k in 0..3 {
            s.us[k][x] = us[k];
        }
    }
    let end = (len + reach).min(CHUNK);
    s.b[len..end].fill(0.0);
    for k in 0..3 {
        s.us[k][len..end].fill(0.0);
    }
    covered
}

/// The covered nodes of the chunk after its blocks (first node `first`, x offset `x0`).
/// With the superposition operator the blocks added each node's first sphere
/// `B_s (f^eq(u_s) - f^eq(u))` to the relaxed populations and left its momentum in the scratch;
/// here each cover's momentum exchange is written and the further spheres of shared nodes are
/// added node by node, in slot order as `psm_collide` adds them. With the other operators each
/// covered node takes `collide_node` from the streamed-in populations. Returns whether those
/// nodes are sound (the blocks checked the rest).
#[inline(always)]
pub(super) fn covered_nodes<T: Stored>(
    sweep: &Sweep<T>,
    s: &mut RowScratch,
    (y, z): (usize, usize),
    first: usize,
    x0: usize,
    len: usize,
) -> bool {
    let (solids, collision) = (sweep.solids, sweep.collision);
    if collision.solid != SolidOperator::Superposition {
        let mut sound = true;
        for x in 0..len {
            if solids.cover_of(first + x).is_some() {
                let f: [f64; Q] = std::array::from_fn(|i| s.f[i][x]);
                let mut post = [0.0; Q];
                sound &= sweep.collide_node(x0 + x + 1, y, z, first + x, &f, &mut post);
                for i in 0..Q {
                    s.post[i][x] = post[i];
                }
            }
        }
        return sound;
    }
    for x in 0..len {
        let Some(c) = solids.cover_of(first + x) else { continue };
        let cover = &solids.covers[c];
        let mut momentum = [[0.0; 3]; MAX_COVER];
        momentum[0] = [s.p[0][x], s.p[1][x], s.p[2][x]];
        if cover.count > 1 {
            let velocity = solids.solid_velocities(cover, sweep.grid.position(x0 + x + 1, y, z));
            let u = [s.u[0][x], s.u[1][x], s.u[2][x]];
            let mut post: [f64; Q] = std::array::from_fn(|i| s.post[i][x]);
            for k in 1..cover.count {
                let b = weighting(collision.weighting, cover.eps[k], collision.tau);
                momentum[k] = add_superposition(b, s.rho[x], u, velocity[k], &mut post);
            }
            for i in 0..Q {
                s.post[i][x] = post[i];
            }
        }
        // SAFETY: cover c belongs to node `first + x` alone, and that node to one row alone.
        unsafe { sweep.exchange.write(c, cover.count, &momentum) };
    }
    true
}
