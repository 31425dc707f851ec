//! The PSM passes of the row kernel around the chunk's blocks (`row.rs`). With the
//! superposition operator each covered node adds `B_s (f^eq(rho, u_s) - f^eq(rho, u))` per
//! sphere to its relaxed populations: the first sphere of every node inside the blocks, as
//! vectors (its weight and solid velocity gathered here before them, `first_spheres`), further
//! spheres and the loads on the spheres node by node after them (`covered_nodes`); the other
//! operators take `collide_node` node by node. Both passes visit only the chunk's covers
//! (`CoverRows`).

use super::kernel::{RowScratch, Sweep, CHUNK};
use super::leave_out::{left_out, part};
use crate::lattice::bgk::squared;
use crate::lattice::{Stored, Q};
use crate::memory::{prefetch, prefetch_all};
use crate::psm::{add_superposition, weighting, LatticeSphere, RowCovers, RowVelocity, SolidOperator};

/// A chunk's covered nodes as bits (bit x: node x of the chunk), and those of them that more
/// than one sphere covers.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub(super) struct CoveredBits {
    pub nodes: u64,
    pub shared: u64,
}

/// Ask for what the PSM passes of the rows after row `row` will read, a row ahead of them: the
/// covers of row `row + 2` and the spheres of row `row + 1` (whose covers the row before asked
/// for). Between mappings the covers come from memory in node order, but too few per row for
/// the hardware prefetchers, and a sphere's entry is wherever the coupling put it; read cold,
/// each is a stall in `first_spheres`. A thread's rows run in order, so these are its next.
#[inline(always)]
pub(super) fn prefetch_solids<T: Stored>(sweep: &Sweep<T>, row: usize) {
    let rows = sweep.cover_rows();
    if let Some(covers) = rows.run_of(row + 2) {
        prefetch_all(covers);
    }
    if let Some(covers) = rows.run_of(row + 1) {
        // every cover's first sphere, also where it is the cover before's (a prefetch of a line
        // in cache costs less than the branch that would skip it, which the CPU mispredicts at
        // each change of sphere); a tombstone's (count 0) names no sphere, and its prefetch of
        // whatever address it makes does not fault
        let spheres = sweep.solids.spheres().as_ptr() as *const u8;
        for cover in covers {
            let entry = spheres.wrapping_add(cover.sphere[0] as usize * std::mem::size_of::<LatticeSphere>());
            // its first and last byte: an entry may straddle two lines
            prefetch(entry);
            prefetch(entry.wrapping_add(std::mem::size_of::<LatticeSphere>() - 1));
        }
    }
}

/// The weight B and solid velocity of each node's first sphere for nodes `0..len` of the
/// chunk (first node `first`, x offset `x0`; its covers `covers`), 0 on fluid nodes, and 0 on
/// up to `reach` nodes past the chunk (the last block may compute them); and each covered
/// node's cover, first sphere and lever arm from that sphere's centre (for its torque).
/// Returns the chunk's covered nodes as bits.
#[inline(always)]
pub(super) fn first_spheres<T: Stored>(
    sweep: &Sweep<T>,
    s: &mut RowScratch,
    (y, z): (usize, usize),
    covers: &RowCovers,
    (first, x0): (usize, usize),
    len: usize,
    reach: usize,
) -> CoveredBits {
    let (solids, collision) = (sweep.solids, sweep.collision);
    let end = (len + reach).min(CHUNK);
    s.b[..end].fill(0.0);
    for k in 0..3 {
        s.us[k][..end].fill(0.0);
    }
    let mut bits = CoveredBits::default();
    // the first sphere of the latest node: its centre's x, the lever arm's y and z, and its
    // surface velocity along the row (`SolidField::solid_velocities`' values, to the bit)
    let [px, py, pz] = sweep.grid.position(x0 + 1, y, z);
    let (mut current, mut cx, mut lyz, mut row) = (u32::MAX, 0.0, [0.0; 2], RowVelocity::default());
    for (n, c) in sweep.cover_rows().in_node_order(covers) {
        let cover = &solids.covers()[c];
        let x = n - first;
        bits.nodes |= 1 << x;
        bits.shared |= ((cover.count > 1) as u64) << x;
        s.cover[x] = c as u32;
        s.sphere[x] = cover.sphere[0];
        if left_out(part::SET_UP) {
            continue;
        }
        if cover.sphere[0] != current {
            current = cover.sphere[0];
            let sphere = &solids.spheres()[current as usize];
            let [_, ly, lz] = sphere.lever([0.0, py, pz]);
            (cx, lyz, row) = (sphere.centre[0], [ly, lz], sphere.along_row(ly, lz));
        }
        // node x's position, exactly (integers and halves are exact)
        let lx = (px + x as i32 as f64) - cx;
        let (lever, velocity) = ([lx, lyz[0], lyz[1]], row.at(lx));
        s.b[x] = weighting(collision.weighting, cover.eps[0], collision.tau);
        for k in 0..3 {
            s.us[k][x] = velocity[k];
            s.lever[k][x] = lever[k];
        }
    }
    bits
}

/// The covered nodes of the chunk after its blocks (first node `first`, x offset `x0`; its
/// covers `covers`, and with the superposition operator their bits from `first_spheres`).
/// With the superposition operator the blocks added each node's first sphere
/// `B_s (f^eq(u_s) - f^eq(u))` to the relaxed populations and left its momentum and torque in
/// the scratch;
/// here the further spheres of shared nodes are added node by node, in slot order as
/// `psm_collide` adds them, and each node's momentum exchange goes to the row's loads. With the
/// other operators each covered node takes `collide_node` from the streamed-in populations.
/// Returns whether those nodes are sound (the blocks checked the rest).
#[inline(always)]
pub(super) fn covered_nodes<T: Stored>(
    sweep: &Sweep<T>,
    s: &mut RowScratch,
    (y, z): (usize, usize),
    covers: &RowCovers,
    bits: CoveredBits,
    (first, x0): (usize, usize),
) -> bool {
    let (solids, collision) = (sweep.solids, sweep.collision);
    let rows = sweep.cover_rows();
    // in node order: the order in which each sphere's loads are summed
    if collision.solid != SolidOperator::Superposition {
        let mut sound = true;
        for (n, _) in rows.in_node_order(covers) {
            let x = n - first;
            let f: [f64; Q] = std::array::from_fn(|i| s.f[i][x]);
            let mut post = [0.0; Q];
            sound &= sweep.collide_node(x0 + x + 1, y, z, n, &f, &mut post, &mut s.loads);
            for i in 0..Q {
                s.post[i][x] = post[i];
            }
        }
        return sound;
    }
    // the first sphere's loads: each run of nodes of one first sphere (and no other before its
    // last) sums onto its entry in registers, adding node by node as `RowLoads::add` would
    let mut nodes = bits.nodes;
    while nodes != 0 {
        let mut x = nodes.trailing_zeros() as usize;
        let sphere = s.sphere[x];
        let (k, mut load) = s.loads.latest(sphere);
        loop {
            nodes &= nodes - 1;
            load.add([s.p[0][x], s.p[1][x], s.p[2][x]], [s.t[0][x], s.t[1][x], s.t[2][x]]);
            let next = nodes.trailing_zeros() as usize;
            if (bits.shared >> x) & 1 != 0 || nodes == 0 || s.sphere[next] != sphere {
                break;
            }
            x = next;
        }
        s.loads.put(k, sphere, load);
        if (bits.shared >> x) & 1 == 0 {
            continue;
        }
        // a shared node: its further spheres, in slot order as `psm_collide` adds them
        let cover = &solids.covers()[s.cover[x] as usize];
        let position = sweep.grid.position(x0 + x + 1, y, z);
        let velocity = solids.solid_velocities(cover, position);
        let u = [s.u[0][x], s.u[1][x], s.u[2][x]];
        let u2 = squared(u);
        let mut post: [f64; Q] = std::array::from_fn(|i| s.post[i][x]);
        for k in 1..cover.count {
            let b = weighting(collision.weighting, cover.eps[k], collision.tau);
            let further = add_superposition(b, s.rho[x], (u, u2), velocity[k], &mut post);
            let j = cover.sphere[k];
            s.loads.add(j, solids.spheres()[j as usize].lever(position), further);
        }
        for i in 0..Q {
            s.post[i][x] = post[i];
        }
    }
    true
}
