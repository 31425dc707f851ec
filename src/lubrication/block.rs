//! The lubrication pass over a list of pairs, in blocks of `BLOCK` pairs held as structure of
//! arrays, so the arithmetic of a block vectorises across its pairs (AVX-512 or AVX2 where the
//! CPU has them, chosen at run time as for the LB row kernel, `crate::fluid::Isa`).
//!
//! Per block: gather the pairs' centre differences, velocity differences and spins (scalar);
//! the geometry of every pair (vector: square root, division); the logarithms (the division
//! vector, `f64::ln` scalar in a loop of its own); the loads by `pair_load` (vector); then add
//! the loads of the pairs within the cutoff to the spheres, in the list's order (scalar). The
//! pairs of the list beyond the cutoff (the skin) are computed and dropped. Every value is
//! `pair_geometry`, `LubricationCutoffs::logs` and `pair_load` with the same operations in the
//! same order and no fused multiply-add (Rust does not contract), so the loads are bitwise
//! those of `pair_lubrication` on every instruction set.

use super::pair::{pair_load, LubricationCutoffs};
use crate::coupling::{SphereLoads, Spheres};
use crate::fluid::Isa;

/// Pairs per block: the block's arrays (about 30 KB) stay in the first-level cache.
pub(crate) const BLOCK: usize = 128;

type Lane = [f64; BLOCK];

/// Work space of one block, structure of arrays (kept between passes to save allocations).
pub(crate) struct BlockScratch {
    /// Radius of sphere i, x_j - x_i, u_i - u_j, w_i, w_j.
    a: Lane,
    r: [Lane; 3],
    du: [Lane; 3],
    w1: [Lane; 3],
    w2: [Lane; 3],
    /// Unit vector, held gap, and whether the gap is below the outer cutoff.
    n: [Lane; 3],
    h: Lane,
    near: [bool; BLOCK],
    /// ln of the sliding and rotation cutoffs over h (zero beyond them).
    slide: Lane,
    spin: Lane,
    /// Force on sphere i, torques on i and j.
    force: [Lane; 3],
    torque1: [Lane; 3],
    torque2: [Lane; 3],
}

impl BlockScratch {
    pub(crate) fn new() -> Box<BlockScratch> {
        const Z: Lane = [0.0; BLOCK];
        Box::new(BlockScratch {
            a: Z,
            r: [Z; 3],
            du: [Z; 3],
            w1: [Z; 3],
            w2: [Z; 3],
            n: [Z; 3],
            h: Z,
            near: [false; BLOCK],
            slide: Z,
            spin: Z,
            force: [Z; 3],
            torque1: [Z; 3],
            torque2: [Z; 3],
        })
    }
}

/// Add the corrections of the listed pairs (in their order) to `loads`, with the kernel of
/// instruction set `isa` (one `Isa::available` lists).
pub(crate) fn add_pairs_with(
    isa: Isa,
    pairs: &[[u32; 2]],
    spheres: &Spheres,
    eta: f64,
    cut: LubricationCutoffs,
    loads: &mut SphereLoads,
    s: &mut BlockScratch,
) {
    match isa {
        Isa::Baseline => pass(pairs, spheres, eta, cut, loads, s),
        // SAFETY: the caller's `isa` is one `Isa::detect` found on this CPU.
        #[cfg(target_arch = "x86_64")]
        Isa::Avx2 => unsafe { pass_avx2(pairs, spheres, eta, cut, loads, s) },
        #[cfg(target_arch = "x86_64")]
        Isa::Avx512 => unsafe { pass_avx512(pairs, spheres, eta, cut, loads, s) },
        #[cfg(not(target_arch = "x86_64"))]
        _ => pass(pairs, spheres, eta, cut, loads, s),
    }
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn pass_avx2(
    pairs: &[[u32; 2]],
    spheres: &Spheres,
    eta: f64,
    cut: LubricationCutoffs,
    loads: &mut SphereLoads,
    s: &mut BlockScratch,
) {
    pass(pairs, spheres, eta, cut, loads, s)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f,avx512dq,avx512vl,avx2")]
unsafe fn pass_avx512(
    pairs: &[[u32; 2]],
    spheres: &Spheres,
    eta: f64,
    cut: LubricationCutoffs,
    loads: &mut SphereLoads,
    s: &mut BlockScratch,
) {
    pass(pairs, spheres, eta, cut, loads, s)
}

#[inline(always)]
fn pass(
    pairs: &[[u32; 2]],
    spheres: &Spheres,
    eta: f64,
    cut: LubricationCutoffs,
    loads: &mut SphereLoads,
    s: &mut BlockScratch,
) {
    for block in pairs.chunks(BLOCK) {
        gather(block, spheres, s);
        let m = block.len();
        geometry(m, &cut, s);
        logs(m, &cut, s);
        block_loads(m, eta, &cut, s);
        scatter(block, s, loads);
    }
}

/// The pairs' inputs into the block's arrays.
#[inline(always)]
fn gather(block: &[[u32; 2]], spheres: &Spheres, s: &mut BlockScratch) {
    let (x, v, w) = (spheres.x, spheres.v, spheres.omega);
    for (p, &[i, j]) in block.iter().enumerate() {
        let (i, j) = (i as usize, j as usize);
        s.a[p] = spheres.radius[i];
        for k in 0..3 {
            s.r[k][p] = x[3 * j + k] - x[3 * i + k];
            s.du[k][p] = v[3 * i + k] - v[3 * j + k];
            s.w1[k][p] = w[3 * i + k];
            s.w2[k][p] = w[3 * j + k];
        }
    }
}

/// `pair_geometry` of the block's pairs (the unit vector and held gap of those beyond the
/// cutoff, or at one point, are not used).
#[inline(always)]
fn geometry(m: usize, cut: &LubricationCutoffs, s: &mut BlockScratch) {
    assert!(m <= BLOCK);
    for p in 0..m {
        let (rx, ry, rz) = (s.r[0][p], s.r[1][p], s.r[2][p]);
        let dist = (rx * rx + ry * ry + rz * rz).sqrt();
        let gap = dist - 2.0 * s.a[p];
        s.near[p] = !(gap >= cut.outer || dist == 0.0);
        let inv = 1.0 / dist;
        s.n[0][p] = rx * inv;
        s.n[1][p] = ry * inv;
        s.n[2][p] = rz * inv;
        s.h[p] = gap.max(cut.inner);
    }
}

/// `LubricationCutoffs::logs` of the block's held gaps: the quotients vectorise, the
/// logarithms are `f64::ln`, one loop for each distinct cutoff.
#[inline(always)]
fn logs(m: usize, cut: &LubricationCutoffs, s: &mut BlockScratch) {
    assert!(m <= BLOCK);
    let log = |cutoff: f64, h: &Lane, out: &mut Lane| {
        for p in 0..m {
            out[p] = cutoff / h[p];
        }
        for q in out[..m].iter_mut() {
            *q = q.ln();
        }
        for q in out[..m].iter_mut() {
            *q = q.max(0.0);
        }
    };
    log(cut.sliding, &s.h, &mut s.slide);
    if cut.rotation != cut.sliding {
        log(cut.rotation, &s.h, &mut s.spin);
    }
}

/// `pair_load` of the block's pairs, into the block's load arrays.
#[inline(always)]
fn block_loads(m: usize, eta: f64, cut: &LubricationCutoffs, s: &mut BlockScratch) {
    assert!(m <= BLOCK);
    let shared = cut.rotation == cut.sliding;
    let couple_is_slide = cut.sliding <= cut.rotation;
    for p in 0..m {
        let slide = s.slide[p];
        let spin = if shared { slide } else { s.spin[p] };
        let couple = if couple_is_slide { slide } else { spin };
        let at = |v: &[Lane; 3]| [v[0][p], v[1][p], v[2][p]];
        let load = pair_load(
            s.a[p],
            at(&s.n),
            s.h[p],
            (slide, spin, couple),
            at(&s.du),
            at(&s.w1),
            at(&s.w2),
            eta,
            cut.outer,
        );
        for k in 0..3 {
            s.force[k][p] = load.force[k];
            s.torque1[k][p] = load.torque1[k];
            s.torque2[k][p] = load.torque2[k];
        }
    }
}

/// Add the loads of the block's pairs within the cutoff to the spheres, in the block's order.
#[inline(always)]
fn scatter(block: &[[u32; 2]], s: &BlockScratch, loads: &mut SphereLoads) {
    for (p, &[i, j]) in block.iter().enumerate() {
        if !s.near[p] {
            continue;
        }
        let (i, j) = (i as usize, j as usize);
        for k in 0..3 {
            loads.force[3 * i + k] += s.force[k][p];
            loads.torque[3 * i + k] += s.torque1[k][p];
        }
        for k in 0..3 {
            loads.force[3 * j + k] -= s.force[k][p];
            loads.torque[3 * j + k] += s.torque2[k][p];
        }
    }
}
