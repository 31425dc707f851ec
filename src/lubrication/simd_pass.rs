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

use super::resistance::pair_load;
use super::LubricationCutoffs;
use crate::fluid::Isa;
use crate::spheres::{SphereLoads, Spheres};

/// Pairs per block: the block's arrays (about 30 KB) stay in the first-level cache.
pub(crate) const BLOCK: usize = 128;

type Lane = [f64; BLOCK];

/// Work space of one block, structure of arrays (kept between passes to save allocations).
pub(crate) struct BlockScratch {
    /// The entries of each pair.
    i: [u32; BLOCK],
    j: [u32; BLOCK],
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
            i: [0; BLOCK],
            j: [0; BLOCK],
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

/// The pairs' inputs into the block's arrays: the entry indices first, then one loop per
/// array (on AVX2 and AVX-512 each takes the CPU's gather instructions).
#[inline(always)]
fn gather(block: &[[u32; 2]], spheres: &Spheres, s: &mut BlockScratch) {
    let m = block.len();
    assert!(m <= BLOCK);
    let mut last = 0;
    for (p, &[i, j]) in block.iter().enumerate() {
        s.i[p] = i;
        s.j[p] = j;
        last = last.max(i.max(j));
    }
    let (x, v, w, radius) = (spheres.x, spheres.v, spheres.omega, spheres.radius);
    // every index below is 3 e + k with e <= last < the entry count
    assert!((last as usize) < radius.len() && 3 * radius.len() == x.len() && x.len() == v.len() && v.len() == w.len());
    let (ii, jj) = (&s.i, &s.j);
    // SAFETY: the indices are in bounds by the assertion above.
    let at = |a: &[f64], e: u32, k: usize| unsafe { *a.get_unchecked(3 * e as usize + k) };
    for p in 0..m {
        s.a[p] = unsafe { *radius.get_unchecked(ii[p] as usize) };
    }
    for k in 0..3 {
        for p in 0..m {
            s.r[k][p] = at(x, jj[p], k) - at(x, ii[p], k);
        }
        for p in 0..m {
            s.du[k][p] = at(v, ii[p], k) - at(v, jj[p], k);
        }
        for p in 0..m {
            s.w1[k][p] = at(w, ii[p], k);
        }
        for p in 0..m {
            s.w2[k][p] = at(w, jj[p], k);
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
        let load =
            pair_load(s.a[p], at(&s.n), s.h[p], (slide, spin, couple), at(&s.du), at(&s.w1), at(&s.w2), eta, cut.outer);
        for k in 0..3 {
            s.force[k][p] = load.force[k];
            s.torque1[k][p] = load.torque1[k];
            s.torque2[k][p] = load.torque2[k];
        }
    }
}

/// Add the loads of the block's pairs within the cutoff to the spheres, in the block's order.
/// The force and torque of entry i are held in registers while successive pairs share it (the
/// list is sorted by i) and written back when i changes; a later pair's j can only be an entry
/// already written back (or its i, which is no pair), so each value gets the same additions in
/// the same order as adding pair by pair.
#[inline(always)]
fn scatter(block: &[[u32; 2]], s: &BlockScratch, loads: &mut SphereLoads) {
    let (force, torque) = (&mut *loads.force, &mut *loads.torque);
    const NONE: usize = usize::MAX;
    let (mut held, mut acc) = (NONE, [0.0; 6]);
    for (p, &[i, j]) in block.iter().enumerate() {
        if !s.near[p] {
            continue;
        }
        let (i, j) = (i as usize, j as usize);
        if held != i || i == j {
            if held != NONE {
                force[3 * held..3 * held + 3].copy_from_slice(&acc[..3]);
                torque[3 * held..3 * held + 3].copy_from_slice(&acc[3..]);
            }
            held = i;
            // written out: `map` with a closure is not inlined into the instruction set's kernels
            acc =
                [force[3 * i], force[3 * i + 1], force[3 * i + 2], torque[3 * i], torque[3 * i + 1], torque[3 * i + 2]];
        }
        for k in 0..3 {
            acc[k] += s.force[k][p];
            acc[3 + k] += s.torque1[k][p];
        }
        if i == j {
            // an entry paired with itself (never listed): write back before adding its j part
            force[3 * i..3 * i + 3].copy_from_slice(&acc[..3]);
            torque[3 * i..3 * i + 3].copy_from_slice(&acc[3..]);
            held = NONE;
        }
        for k in 0..3 {
            force[3 * j + k] -= s.force[k][p];
            torque[3 * j + k] += s.torque2[k][p];
        }
    }
    if held != NONE {
        force[3 * held..3 * held + 3].copy_from_slice(&acc[..3]);
        torque[3 * held..3 * held + 3].copy_from_slice(&acc[3..]);
    }
}

/// Whether an entry at `x` (3 values each) lies farther than sqrt(`limit2`) from its place in
/// `built`, or at NaN: the Verlet list's move check, with the kernel of instruction set `isa`.
pub(crate) fn moved_beyond(isa: Isa, x: &[f64], built: &[f64], limit2: f64) -> bool {
    assert_eq!(x.len(), built.len());
    match isa {
        Isa::Baseline => moved(x, built, limit2),
        // SAFETY: the caller's `isa` is one `Isa::detect` found on this CPU.
        #[cfg(target_arch = "x86_64")]
        Isa::Avx2 => unsafe { moved_avx2(x, built, limit2) },
        #[cfg(target_arch = "x86_64")]
        Isa::Avx512 => unsafe { moved_avx512(x, built, limit2) },
        #[cfg(not(target_arch = "x86_64"))]
        _ => moved(x, built, limit2),
    }
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn moved_avx2(x: &[f64], built: &[f64], limit2: f64) -> bool {
    moved(x, built, limit2)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f,avx512dq,avx512vl,avx2")]
unsafe fn moved_avx512(x: &[f64], built: &[f64], limit2: f64) -> bool {
    moved(x, built, limit2)
}

/// Entries in groups of `MOVE_GROUP` without a chain of maxima or early exits (the loop
/// vectorises).
#[inline(always)]
fn moved(x: &[f64], built: &[f64], limit2: f64) -> bool {
    const MOVE_GROUP: usize = 16;
    let group = |x: &[f64], b: &[f64]| -> bool {
        let mut any = false;
        for (x, b) in x.chunks_exact(3).zip(b.chunks_exact(3)) {
            let d = [x[0] - b[0], x[1] - b[1], x[2] - b[2]];
            let d2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
            any |= d2 > limit2 || d2.is_nan();
        }
        any
    };
    let whole = x.len() - x.len() % (3 * MOVE_GROUP);
    let mut any = false;
    for (xg, bg) in x[..whole].chunks_exact(3 * MOVE_GROUP).zip(built[..whole].chunks_exact(3 * MOVE_GROUP)) {
        any |= group(xg, bg);
    }
    any || group(&x[whole..], &built[whole..])
}
