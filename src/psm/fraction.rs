//! Solid fraction of a lattice cell covered by a sphere.

pub(super) const HALF_DIAGONAL: f64 = 0.866_025_403_784_438_6;

/// Columns per axis in a cell cut by a sphere surface (see `solid_fraction`): 8 x 8 give the
/// volume of spheres of d = 4 to 8 dx to 0.2% at worst, and the spinner's alpha within 0.1% of
/// 16 x 16 columns.
pub const SAMPLES: usize = 8;

/// Whether a cell at distance `d` from the centre is wholly inside (`Some(1.0)`), wholly
/// outside (`Some(0.0)`) or cut by the surface (`None`).
#[inline(always)]
pub fn whole_cell(d: f64, radius: f64) -> Option<f64> {
    if d <= radius - HALF_DIAGONAL {
        Some(1.0)
    } else if d >= radius + HALF_DIAGONAL {
        Some(0.0)
    } else {
        None
    }
}

/// Half-chords `h = sqrt(r^2 - px^2 - py^2)` of the sphere along the `samples^2` column centre
/// lines of a cell whose centre is at (`ox`, `oy`) in x and y from the sphere centre, for the
/// lines that hit the sphere, in column order, into `chords`; returns how many. Shared by all
/// cells of one column.
pub fn column_chords(ox: f64, oy: f64, radius: f64, samples: usize, chords: &mut [f64]) -> usize {
    let r2 = radius * radius;
    let step = 1.0 / samples as f64;
    let mut hits = 0;
    for a in 0..samples {
        let px = ox - 0.5 + (a as f64 + 0.5) * step;
        for b in 0..samples {
            let py = oy - 0.5 + (b as f64 + 0.5) * step;
            let h2 = r2 - px * px - py * py;
            if h2 > 0.0 {
                chords[hits] = h2.sqrt();
                hits += 1;
            }
        }
    }
    hits
}

/// The half-chords of one column's `SAMPLES`^2 sample lines that hit the sphere, in column order
/// (as `column_chords`): `root[..hits]`.
pub struct ColumnChords {
    /// padded for row_roots, which writes a whole row from any place
    pub root: [f64; SAMPLES * SAMPLES + SAMPLES],
    pub hits: usize,
}

impl Default for ColumnChords {
    fn default() -> ColumnChords {
        ColumnChords { root: [0.0; SAMPLES * SAMPLES + SAMPLES], hits: 0 }
    }
}

/// `column_chords` with `SAMPLES` by rows, bitwise (with AVX-512 where `wide`): the squares of
/// the line offsets are taken once per axis, and along a row the lines that hit are one run
/// (py^2 falls, then rises), so only their roots are taken: `(r2 - px^2) - py^2`, the same
/// operations in the same order.
///
/// # Safety
/// `wide` only where the CPU has AVX-512F.
pub(super) unsafe fn sampled_column_chords(ox: f64, oy: f64, radius: f64, wide: bool, chords: &mut ColumnChords) {
    #[cfg(target_arch = "x86_64")]
    if wide {
        // SAFETY: the caller's promise
        unsafe { sampled_column_chords_avx512(ox, oy, radius, chords) };
        return;
    }
    let _ = wide;
    row_by_row_chords(ox, oy, radius, chords)
}

/// The squares px^2 and py^2 of the sample lines' offsets from the sphere's centre in a column
/// whose centre is at (`ox`, `oy`), as `column_chords` forms them.
#[inline(always)]
fn sample_squares(ox: f64, oy: f64) -> ([f64; SAMPLES], [f64; SAMPLES]) {
    let step = 1.0 / SAMPLES as f64;
    let (mut px2, mut py2) = ([0.0; SAMPLES], [0.0; SAMPLES]);
    for a in 0..SAMPLES {
        let px = ox - 0.5 + (a as f64 + 0.5) * step;
        let py = oy - 0.5 + (a as f64 + 0.5) * step;
        px2[a] = px * px;
        py2[a] = py * py;
    }
    (px2, py2)
}

/// `sampled_column_chords` without AVX-512: two roots at a time.
fn row_by_row_chords(ox: f64, oy: f64, radius: f64, chords: &mut ColumnChords) {
    let r2 = radius * radius;
    let (px2, squares) = sample_squares(ox, oy);
    // py2 is padded for row_roots, which reads a whole row from any first line
    let mut py2 = [0.0; 2 * SAMPLES];
    py2[..SAMPLES].copy_from_slice(&squares);
    let mut hits = 0usize;
    for a in 0..SAMPLES {
        // a line hits where r2 - px^2 - py^2 > 0, that is where py^2 < r2 - px^2 (the sign of a
        // difference is exact): a run of b
        let reach = r2 - px2[a];
        let row = hit_mask(&py2, reach);
        let (first, end) =
            if row == 0 { (0, 0) } else { (row.trailing_zeros() as usize, 32 - row.leading_zeros() as usize) };
        debug_assert!(row >> first == (1 << (end - first)) - 1, "the hits of a row are one run");
        row_roots(reach, &py2, first, end, &mut chords.root[hits..]);
        hits += end - first;
    }
    chords.hits = hits;
}

/// `sampled_column_chords` with AVX-512, bitwise: a row's 8 lines at once (`(r2 - px^2) -
/// py^2` and its root, the hits one run of lanes), the hits written after the last row's with a
/// masked store.
///
/// # Safety
/// The CPU must have AVX-512F.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f")]
unsafe fn sampled_column_chords_avx512(ox: f64, oy: f64, radius: f64, chords: &mut ColumnChords) {
    use std::arch::x86_64::*;
    const { assert!(SAMPLES == 8) };
    let r2 = radius * radius;
    let (px2, py2) = sample_squares(ox, oy);
    let py2 = _mm512_loadu_pd(py2.as_ptr());
    let root = chords.root.as_mut_ptr();
    let mut hits = 0usize;
    for a in 0..SAMPLES {
        let reach = _mm512_set1_pd(r2 - px2[a]);
        // a line hits where py^2 < r2 - px^2: lanes first..end
        let row = _mm512_cmp_pd_mask::<_CMP_LT_OQ>(py2, reach);
        if row == 0 {
            continue;
        }
        let first = row.trailing_zeros() as usize;
        debug_assert!((row as u32) >> first == (1u32 << row.count_ones()) - 1, "the hits of a row are one run");
        // lane b to root[hits + b - first]; the lanes outside the run are not written (nor
        // touched: a masked store suppresses them)
        let h = _mm512_maskz_sqrt_pd(row, _mm512_sub_pd(reach, py2));
        _mm512_mask_storeu_pd(root.wrapping_add(hits).wrapping_sub(first), row, h);
        hits += row.count_ones() as usize;
    }
    chords.hits = hits;
}

/// `out[b - first] = sqrt(reach - py2[b])` for b in first..end (more of `out` may be written).
#[inline(always)]
fn row_roots(reach: f64, py2: &[f64; 2 * SAMPLES], first: usize, end: usize, out: &mut [f64]) {
    #[cfg(target_arch = "x86_64")]
    {
        use std::arch::x86_64::*;
        assert!(first <= SAMPLES && out.len() >= SAMPLES);
        // SAFETY: SSE2 is part of x86_64; py2[first..first + SAMPLES] and out[..SAMPLES] are in
        // bounds (asserted)
        unsafe {
            let reach = _mm_set1_pd(reach);
            for p in 0..(end - first).div_ceil(2) {
                let py2 = _mm_loadu_pd(py2.as_ptr().add(first + 2 * p));
                _mm_storeu_pd(out.as_mut_ptr().add(2 * p), _mm_sqrt_pd(_mm_sub_pd(reach, py2)));
            }
        }
    }
    #[cfg(not(target_arch = "x86_64"))]
    for b in first..end {
        out[b - first] = (reach - py2[b]).sqrt();
    }
}

/// Bit b set where `py2[b] < reach`.
#[inline(always)]
fn hit_mask(py2: &[f64; 2 * SAMPLES], reach: f64) -> u32 {
    #[cfg(target_arch = "x86_64")]
    {
        use std::arch::x86_64::*;
        // SAFETY: SSE2 is part of x86_64; the loads stay inside py2.
        unsafe {
            let reach = _mm_set1_pd(reach);
            let mut mask = 0u32;
            for p in 0..SAMPLES / 2 {
                let lanes = _mm_cmplt_pd(_mm_loadu_pd(py2[2 * p..].as_ptr()), reach);
                mask |= (_mm_movemask_pd(lanes) as u32) << (2 * p);
            }
            mask
        }
    }
    #[cfg(not(target_arch = "x86_64"))]
    (0..SAMPLES).fold(0u32, |m, b| m | (((py2[b] < reach) as u32) << b))
}

/// `cut_fraction` of several cut cells of one column at once, bitwise: the cells at heights
/// `oz` go four to a group, and each chord is clipped to every cell of the group (in SIMD
/// lanes); a chord that misses a cell adds +0 to it, which leaves its sum unchanged.
pub fn column_cut_fractions(chords: &ColumnChords, columns: usize, oz: &[f64], eps: &mut [f64]) {
    let mut done = 0;
    while done < oz.len() {
        let group = (oz.len() - done).min(4);
        // lanes past the last cell clip every chord to [0, 0]: nothing
        let (mut z_lo, mut z_hi) = ([0.0; 4], [0.0; 4]);
        for k in 0..group {
            z_lo[k] = oz[done + k] - 0.5;
            z_hi[k] = oz[done + k] + 0.5;
        }
        let covered = if group <= 2 {
            clip_chords::<1>(chords, z_lo, z_hi)
        } else {
            #[cfg(target_arch = "x86_64")]
            if std::arch::is_x86_feature_detected!("avx") {
                // SAFETY: the CPU has AVX
                unsafe { clip_chords_avx(chords, z_lo, z_hi) }
            } else {
                clip_chords::<2>(chords, z_lo, z_hi)
            }
            #[cfg(not(target_arch = "x86_64"))]
            clip_chords::<2>(chords, z_lo, z_hi)
        };
        for k in 0..group {
            eps[done + k] = covered[k] / columns as f64;
        }
        done += group;
    }
}

/// Sums over a column's chords of each chord clipped to cells [z_lo, z_hi] (the first
/// `2 * PAIRS` of them), in chord order: `if top > bottom { covered += top - bottom }` as
/// `covered += max(top - bottom, 0)`, two cells to an SSE2 register.
#[cfg(target_arch = "x86_64")]
#[inline(always)]
fn clip_chords<const PAIRS: usize>(chords: &ColumnChords, z_lo: [f64; 4], z_hi: [f64; 4]) -> [f64; 4] {
    use std::arch::x86_64::*;
    // SAFETY: SSE2 is part of x86_64. _mm_min_pd(a, b) is `a < b ? a : b` and _mm_max_pd(a, b)
    // is `a > b ? a : b`, lane by lane: the comparisons of the scalar code.
    unsafe {
        let zero = _mm_setzero_pd();
        let sign = _mm_set1_pd(-0.0);
        let mut lo = [zero; 2];
        let mut hi = [zero; 2];
        let mut covered = [zero; 2];
        for p in 0..PAIRS {
            lo[p] = _mm_loadu_pd(z_lo[2 * p..].as_ptr());
            hi[p] = _mm_loadu_pd(z_hi[2 * p..].as_ptr());
        }
        for &h in &chords.root[..chords.hits] {
            let h = _mm_set1_pd(h);
            let minus_h = _mm_xor_pd(h, sign);
            for p in 0..PAIRS {
                let top = _mm_min_pd(h, hi[p]);
                let bottom = _mm_max_pd(minus_h, lo[p]);
                covered[p] = _mm_add_pd(covered[p], _mm_max_pd(_mm_sub_pd(top, bottom), zero));
            }
        }
        let mut out = [0.0; 4];
        for p in 0..PAIRS {
            _mm_storeu_pd(out[2 * p..].as_mut_ptr(), covered[p]);
        }
        out
    }
}

/// `clip_chords::<2>` with the four cells in one AVX register: the same operations lane by lane.
///
/// # Safety
/// The CPU must have AVX.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx")]
unsafe fn clip_chords_avx(chords: &ColumnChords, z_lo: [f64; 4], z_hi: [f64; 4]) -> [f64; 4] {
    use std::arch::x86_64::*;
    let zero = _mm256_setzero_pd();
    let sign = _mm256_set1_pd(-0.0);
    let lo = _mm256_loadu_pd(z_lo.as_ptr());
    let hi = _mm256_loadu_pd(z_hi.as_ptr());
    let mut covered = zero;
    for h in &chords.root[..chords.hits] {
        let h = _mm256_broadcast_sd(h);
        let top = _mm256_min_pd(h, hi);
        let bottom = _mm256_max_pd(_mm256_xor_pd(h, sign), lo);
        covered = _mm256_add_pd(covered, _mm256_max_pd(_mm256_sub_pd(top, bottom), zero));
    }
    let mut out = [0.0; 4];
    _mm256_storeu_pd(out.as_mut_ptr(), covered);
    out
}

/// The clip of `clip_chords_avx` for up to eight cells of two columns in one AVX-512 register:
/// lanes in `b_lanes` take the half-chords of column `b`, the others those of `a`, the first
/// `n` of each (a column's chords past its hits must be -inf, which adds +0 to every cell). Lane
/// by lane the same operations in the same order as `clip_chords`.
///
/// # Safety
/// The CPU must have AVX-512F, and `n` is at most `SAMPLES * SAMPLES`.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f")]
pub(super) unsafe fn clip_two_columns(
    (a, b): (&ColumnChords, &ColumnChords),
    b_lanes: u8,
    n: usize,
    z_lo: &[f64; 8],
    z_hi: &[f64; 8],
) -> [f64; 8] {
    use std::arch::x86_64::*;
    assert!(n <= SAMPLES * SAMPLES);
    let zero = _mm512_setzero_pd();
    let lo = _mm512_loadu_pd(z_lo.as_ptr());
    let hi = _mm512_loadu_pd(z_hi.as_ptr());
    let mut covered = zero;
    for t in 0..n {
        let h = _mm512_mask_blend_pd(b_lanes, _mm512_set1_pd(a.root[t]), _mm512_set1_pd(b.root[t]));
        let top = _mm512_min_pd(h, hi);
        let bottom = _mm512_max_pd(
            _mm512_castsi512_pd(_mm512_xor_si512(_mm512_castpd_si512(h), _mm512_castpd_si512(_mm512_set1_pd(-0.0)))),
            lo,
        );
        covered = _mm512_add_pd(covered, _mm512_max_pd(_mm512_sub_pd(top, bottom), zero));
    }
    let mut out = [0.0; 8];
    _mm512_storeu_pd(out.as_mut_ptr(), covered);
    out
}

#[cfg(not(target_arch = "x86_64"))]
#[inline(always)]
fn clip_chords<const PAIRS: usize>(chords: &ColumnChords, z_lo: [f64; 4], z_hi: [f64; 4]) -> [f64; 4] {
    let mut covered = [0.0; 4];
    for &h in &chords.root[..chords.hits] {
        for k in 0..2 * PAIRS {
            let top = if h < z_hi[k] { h } else { z_hi[k] };
            let bottom = if -h > z_lo[k] { -h } else { z_lo[k] };
            let length = top - bottom;
            covered[k] += if length > 0.0 { length } else { 0.0 };
        }
    }
    covered
}

/// Covered fraction of a cut cell at height `oz` from the sphere centre, from the half-chords
/// of its column (`columns` lines in all): each chord clipped to the cell, averaged.
#[inline]
pub fn cut_fraction(chords: &[f64], columns: usize, oz: f64) -> f64 {
    let (z_lo, z_hi) = (oz - 0.5, oz + 0.5);
    // plain comparisons rather than f64::min/max (which spend instructions on NaN, absent here)
    let mut covered = 0.0;
    for &h in chords {
        let top = if h < z_hi { h } else { z_hi };
        let bottom = if -h > z_lo { -h } else { z_lo };
        if top > bottom {
            covered += top - bottom;
        }
    }
    covered / columns as f64
}

/// Fraction of the unit cell centred at `offset` (node position minus sphere centre, lattice
/// units) that lies inside a sphere of radius `radius`. Cells wholly inside or outside are
/// decided from the distance; a cell cut by the surface is split into `samples^2` columns along
/// z, and each column's covered length is exact (the chord of the sphere through the column's
/// centre line, clipped to the cell): midpoint rule in x and y, exact in z.
pub fn solid_fraction(offset: [f64; 3], radius: f64, samples: usize) -> f64 {
    let d = (offset[0] * offset[0] + offset[1] * offset[1] + offset[2] * offset[2]).sqrt();
    if let Some(eps) = whole_cell(d, radius) {
        return eps;
    }
    let mut chords = vec![0.0; samples * samples];
    let hits = column_chords(offset[0], offset[1], radius, samples, &mut chords);
    cut_fraction(&chords[..hits], samples * samples, offset[2])
}

#[cfg(test)]
mod tests {
    use super::*;

    /// sum of eps dx^3 over the lattice equals the sphere volume pi d^3 / 6 within 1% (the
    /// requirement; 8 x 8 columns give 0.2% at worst), for the paper's d = 4 dx and larger, at
    /// arbitrary sub-lattice offsets of the centre.
    #[test]
    fn fractions_add_up_to_the_sphere_volume() {
        for &d in &[4.0f64, 5.3, 8.0] {
            let r = 0.5 * d;
            for &shift in &[[0.0, 0.0, 0.0], [0.5, 0.5, 0.5], [0.13, 0.71, 0.37], [0.31, 0.07, 0.93]] {
                let mut volume = 0.0;
                let reach = (r + 2.0) as i32;
                for i in -reach..=reach {
                    for j in -reach..=reach {
                        for k in -reach..=reach {
                            let o = [i as f64 - shift[0], j as f64 - shift[1], k as f64 - shift[2]];
                            volume += solid_fraction(o, r, SAMPLES);
                        }
                    }
                }
                let exact = std::f64::consts::PI * d * d * d / 6.0;
                let err = (volume - exact).abs() / exact;
                assert!(err < 0.003, "d = {d}, shift {shift:?}: volume {volume} vs {exact} ({:.3}%)", 100.0 * err);
            }
        }
    }

    /// The row-wise chords (two roots at a time, and eight with AVX-512) are `column_chords`'
    /// to the bit, in the same order, for columns across a sphere, at its rim and just off it.
    #[test]
    fn sampled_column_chords_equal_the_plain_ones() {
        let mut plain = [0.0; SAMPLES * SAMPLES];
        let mut sampled = ColumnChords::default();
        let radius = 2.0;
        type Chords = fn(f64, f64, f64, &mut ColumnChords);
        let mut paths: Vec<(&str, Chords)> = vec![("row by row", row_by_row_chords)];
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx512f") {
            // SAFETY: the CPU has AVX-512F
            paths.push(("AVX-512", |ox, oy, r, c| unsafe { sampled_column_chords_avx512(ox, oy, r, c) }));
        } else {
            eprintln!("sampled_column_chords_equal_the_plain_ones: no AVX-512 on this CPU, its path is not checked");
        }
        for i in -24..=24 {
            for j in -24..=24 {
                // offsets on a 1/8-ish grid plus an irrational shift: rims hit at odd places
                let (ox, oy) = (i as f64 * 0.1197 + 0.0131, j as f64 * 0.1203 - 0.0077);
                let hits = column_chords(ox, oy, radius, SAMPLES, &mut plain);
                for &(path, chords) in &paths {
                    chords(ox, oy, radius, &mut sampled);
                    assert_eq!(sampled.hits, hits, "{path}: ({ox}, {oy})");
                    for k in 0..hits {
                        assert_eq!(sampled.root[k].to_bits(), plain[k].to_bits(), "{path}: ({ox}, {oy}), chord {k}");
                    }
                }
            }
        }
    }

    #[test]
    fn inside_and_outside_cells() {
        assert_eq!(solid_fraction([0.0; 3], 2.0, 4), 1.0);
        assert_eq!(solid_fraction([3.0, 0.0, 0.0], 2.0, 4), 0.0);
        // a cell centred on a large sphere's surface is about half covered
        let half = solid_fraction([50.0, 0.0, 0.0], 50.0, 16);
        assert!((half - 0.5).abs() < 0.02, "{half}");
    }
}
