//! A sphere's cells decided by their distance from its centre, a column at a time: wholly
//! inside (fraction 1), wholly outside (0), or cut by the surface (left to the chords,
//! `cut_cells.rs`), each decision `whole_cell`'s own. With AVX-512 the column's layers (up to
//! eight) are decided in one register.

use super::cut_cells::CutCell;
use super::fraction::{whole_cell, HALF_DIAGONAL};

/// The layers a register of layers holds.
const LANES: usize = 8;

/// Whether a layer at height `oz` from the centre is at or past the radius in z: no half-chord
/// (at most the radius long: sqrt(fl(r^2)) = r) reaches into it, and a cut cell there has
/// fraction +0.
#[inline(always)]
fn beyond_radius(oz: f64, radius: f64) -> bool {
    oz - 0.5 >= radius || oz + 0.5 <= -radius
}

/// The squared distance from the centre's plane (or axis) of a cell's nearest face, for a cell
/// centre at offset `o` along one axis: 0 for a cell across it.
#[inline(always)]
pub(super) fn nearest_face2(o: f64) -> f64 {
    let gap = (o.abs() - 0.5).max(0.0);
    gap * gap
}

/// One sphere's bounds on the squared distance of a cell's centre, and its layers' heights.
pub(super) struct ColumnCells<'a> {
    radius: f64,
    heights: &'a [f64],
    /// `nearest_face2` of each of the first eight layers' heights
    near_z2: [f64; LANES],
    /// above this, a cell's nearest point (`apart`): no sample line's chord reaches into it,
    /// and its fraction is +0 (a margin far above the chords' rounding)
    apart2: f64,
    /// below: whole (safely inside `whole_cell`'s bound: it would say 1 too)
    inner2: f64,
    /// above: outside
    outer2: f64,
    /// strictly between these two: cut (safely between the bounds: no root needed)
    cut_from: f64,
    cut_to: f64,
    /// Bit k (of the first eight): layer k is `beyond_radius`.
    beyond: u32,
    /// Decide the layers in one AVX-512 register (the CPU has it, and there are at most eight).
    wide: bool,
}

impl<'a> ColumnCells<'a> {
    /// The bounds of a sphere of radius `radius` whose layers are at heights `heights` from
    /// its centre; `wide` where the layers may be decided with AVX-512 (only where the CPU has
    /// it).
    pub fn new(radius: f64, heights: &'a [f64], wide: bool) -> ColumnCells<'a> {
        let (inner, outer) = (radius - HALF_DIAGONAL, radius + HALF_DIAGONAL);
        let beyond = heights
            .iter()
            .take(LANES)
            .enumerate()
            .filter(|&(_, &oz)| beyond_radius(oz, radius))
            .fold(0u32, |m, (k, _)| m | 1 << k);
        let mut near_z2 = [0.0; LANES];
        for (n, &oz) in near_z2.iter_mut().zip(heights) {
            *n = nearest_face2(oz);
        }
        ColumnCells {
            radius,
            heights,
            near_z2,
            apart2: radius * radius * (1.0 + 1e-12),
            inner2: if inner > 0.0 { inner * inner * (1.0 - 1e-12) } else { -1.0 },
            outer2: outer * outer * (1.0 + 1e-12),
            cut_from: if inner > 0.0 { inner * inner * (1.0 + 1e-12) } else { 0.0 },
            cut_to: outer * outer * (1.0 - 1e-12),
            beyond,
            wide: wide && heights.len() <= LANES,
        }
    }

    /// Whether a column at squared distance `rho2` from the centre (in x and y) lies wholly
    /// outside.
    #[inline(always)]
    pub fn outside(&self, rho2: f64) -> bool {
        rho2 > self.outer2
    }

    /// Decide the cells of the column at squared distance `rho2` (its cells' nearest faces at
    /// `near_xy2` in x and y): 1 into `fractions[k]` for a whole cell of layer k (the others
    /// are left as they are, +0), and each cut cell that a chord may reach to `cut`, its slot
    /// `first + k`. A cell between `whole_cell`'s bounds whose nearest point lies outside the
    /// sphere (with a margin) is left at +0, the sum its chords would give.
    #[inline(always)]
    pub fn decide(&self, (rho2, near_xy2): (f64, f64), fractions: &mut [f64], first: usize, cut: &mut Vec<CutCell>) {
        #[cfg(target_arch = "x86_64")]
        if self.wide {
            // SAFETY: `wide` only where the CPU has AVX-512F, and there are at most LANES layers
            unsafe { self.decide_avx512((rho2, near_xy2), fractions, first, cut) };
            return;
        }
        for (k, &oz) in self.heights.iter().enumerate() {
            match self.decide_cell(rho2 + oz * oz) {
                Some(e) => fractions[first + k] = e,
                None if beyond_radius(oz, self.radius) || near_xy2 + nearest_face2(oz) > self.apart2 => {}
                None => cut.push(CutCell { slot: (first + k) as u32, oz }),
            }
        }
    }

    /// `whole_cell` of a cell at squared distance `d2`, with a root only near its bounds.
    #[inline(always)]
    fn decide_cell(&self, d2: f64) -> Option<f64> {
        if d2 < self.inner2 {
            Some(1.0)
        } else if d2 > self.outer2 {
            Some(0.0)
        } else if d2 > self.cut_from && d2 < self.cut_to {
            None
        } else {
            whole_cell(d2.sqrt(), self.radius)
        }
    }

    /// `decide` with the layers in one register: the same squared distances (`rho2 + oz^2`,
    /// oz^2 rounded as the scalar product), the same comparisons lane by lane, and a lane near
    /// a bound decided by `decide_cell` itself.
    ///
    /// # Safety
    /// The CPU must have AVX-512F, and there are at most `LANES` layers.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx512f")]
    unsafe fn decide_avx512(
        &self,
        (rho2, near_xy2): (f64, f64),
        fractions: &mut [f64],
        first: usize,
        cut: &mut Vec<CutCell>,
    ) {
        use std::arch::x86_64::*;
        let layers = self.heights.len();
        assert!(layers <= LANES && first + layers <= fractions.len());
        let valid = ((1u32 << layers) - 1) as u8;
        let oz = _mm512_maskz_loadu_pd(valid, self.heights.as_ptr());
        let d2 = _mm512_add_pd(_mm512_set1_pd(rho2), _mm512_mul_pd(oz, oz));
        let inside = _mm512_mask_cmp_pd_mask::<_CMP_LT_OQ>(valid, d2, _mm512_set1_pd(self.inner2));
        let outside = _mm512_mask_cmp_pd_mask::<_CMP_GT_OQ>(valid, d2, _mm512_set1_pd(self.outer2));
        let above = _mm512_mask_cmp_pd_mask::<_CMP_GT_OQ>(valid, d2, _mm512_set1_pd(self.cut_from));
        let cut_sure = _mm512_mask_cmp_pd_mask::<_CMP_LT_OQ>(above, d2, _mm512_set1_pd(self.cut_to));
        _mm512_mask_storeu_pd(fractions.as_mut_ptr().add(first), inside, _mm512_set1_pd(1.0));
        // the lanes near a bound, one by one (rare)
        let mut near = valid & !(inside | outside | cut_sure);
        let mut cut_lanes = cut_sure;
        while near != 0 {
            let k = near.trailing_zeros() as usize;
            near &= near - 1;
            let oz = self.heights[k];
            match self.decide_cell(rho2 + oz * oz) {
                Some(e) => fractions[first + k] = e,
                None => cut_lanes |= 1 << k,
            }
        }
        let near2 = _mm512_add_pd(_mm512_set1_pd(near_xy2), _mm512_loadu_pd(self.near_z2.as_ptr()));
        let apart = _mm512_cmp_pd_mask::<_CMP_GT_OQ>(near2, _mm512_set1_pd(self.apart2));
        let mut reached = cut_lanes as u32 & !self.beyond & !(apart as u32);
        while reached != 0 {
            let k = reached.trailing_zeros() as usize;
            reached &= reached - 1;
            cut.push(CutCell { slot: (first + k) as u32, oz: self.heights[k] });
        }
    }
}
