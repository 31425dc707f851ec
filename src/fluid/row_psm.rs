//! The PSM pass of the row kernel: the covered nodes of one chunk, after the chunk's fluid
//! relaxation (`row.rs`). With the superposition operator each covered node adds
//! `B_s (f^eq(rho, u_s) - f^eq(rho, u))` per sphere to its relaxed populations (the chunk's
//! density and velocity), the first sphere of every node as vectors across the chunk; the other
//! operators take `collide_node` node by node.

use super::row::RowScratch;
use super::sweep::Sweep;
use crate::lattice::{Stored, Q};
use crate::psm::{add_superposition, superposition_terms, weighting, SolidOperator, MAX_COVER};

/// The covered nodes of the chunk (first node `first`, x offset `x0`). With the superposition
/// operator: the relaxed populations plus each sphere's `B_s (f^eq(u_s) - f^eq(u))` from the
/// chunk's density and velocity, in slot order as `psm_collide` adds them; each node's first
/// sphere as vectors across the chunk (B = 0 on the fluid nodes, which adds zero), further
/// spheres node by node. With the other operators `collide_node` from the streamed-in
/// populations. Returns whether those nodes are sound (the chunk's moments checked the rest).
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
    // each node's first sphere: weight and solid velocity per lane
    let mut covered = 0;
    for x in 0..len {
        let (b, us) = match solids.cover_of(first + x) {
            Some(c) => {
                covered += 1;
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
    if covered == 0 {
        return true;
    }
    {
        let RowScratch { post, rho, u, b, us, p, .. } = &mut *s;
        for x in 0..len {
            let (terms, m) =
                superposition_terms(b[x], rho[x], [u[0][x], u[1][x], u[2][x]], [us[0][x], us[1][x], us[2][x]]);
            for i in 0..Q {
                post[i][x] += terms[i];
            }
            for k in 0..3 {
                p[k][x] = m[k];
            }
        }
    }
    // the momentum exchange, and the further spheres of shared nodes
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
