//! The cut cells of a sphere's columns, clipped to their columns' half-chords: one column's
//! cells at a time without AVX-512 (`column_cut_fractions`), and with it two columns' cells
//! together where they fit in one register of eight, so that the two sums along the chords run
//! as one chain of additions instead of two (a chain is as long as its column's chords, and
//! its additions wait on each other). Every cell's fraction is the same to the bit either way.

use super::fraction::{column_cut_fractions, ColumnChords, SAMPLES};

/// A cut cell waiting for its fraction: its place in the sphere's table of fractions, its
/// height from the sphere's centre.
#[derive(Clone, Copy, Debug)]
pub(super) struct CutCell {
    pub slot: u32,
    pub oz: f64,
}

/// A column's half-chords and cut cells.
#[derive(Default)]
struct Column {
    chords: ColumnChords,
    cells: Vec<CutCell>,
}

/// Columns of cut cells as they come: the column at hand, and with AVX-512 the one before it
/// while it waits for a partner (two columns' buffers, kept).
pub(super) struct CutColumns {
    /// Whether columns are clipped in pairs (the CPU has AVX-512F).
    pairs: bool,
    columns: [Column; 2],
    current: usize,
    waiting: Option<usize>,
    no_cells: Column,
    eps: Vec<f64>,
    heights: Vec<f64>,
}

/// Cells two columns may have together to be clipped in one register.
const LANES: usize = 8;

impl CutColumns {
    /// Columns clipped in pairs or not (`pairs` only where the CPU has AVX-512F; the mapping's
    /// scratch chooses, and tests take the other path with false).
    pub fn with_pairs(pairs: bool) -> CutColumns {
        CutColumns {
            pairs,
            columns: Default::default(),
            current: 0,
            waiting: None,
            no_cells: Column::default(),
            eps: Vec::new(),
            heights: Vec::new(),
        }
    }

    /// The column at hand: its chords to fill, its cut cells to list (none yet).
    pub fn start(&mut self) -> (&mut ColumnChords, &mut Vec<CutCell>) {
        let column = &mut self.columns[self.current];
        column.cells.clear();
        (&mut column.chords, &mut column.cells)
    }

    /// The column at hand is complete: its cells' fractions into their slots of `fractions`
    /// (+0 where no chord covers any of it), now or with the next column's.
    pub fn finish(&mut self, fractions: &mut [f64]) {
        let cur = self.current;
        let cells = self.columns[cur].cells.len();
        if cells == 0 {
            return;
        }
        #[cfg(target_arch = "x86_64")]
        if self.pairs && cells <= LANES {
            let [first, second] = &mut self.columns;
            let (waiting, current) = if cur == 0 { (second, first) } else { (first, second) };
            match self.waiting {
                None => {
                    self.waiting = Some(cur);
                    self.current = 1 - cur;
                }
                Some(_) if waiting.cells.len() + cells <= LANES => {
                    // SAFETY: the CPU has AVX-512F (`pairs`)
                    unsafe { clip_pair(waiting, current, fractions) };
                    self.waiting = None;
                }
                Some(w) => {
                    // SAFETY: the CPU has AVX-512F (`pairs`)
                    unsafe { clip_pair(waiting, &mut self.no_cells, fractions) };
                    (self.waiting, self.current) = (Some(cur), w);
                }
            }
            return;
        }
        clip_one(&self.columns[cur], &mut self.heights, &mut self.eps, fractions);
    }

    /// The column that waits for a partner, clipped alone (after a sphere's last column).
    pub fn flush(&mut self, fractions: &mut [f64]) {
        #[cfg(target_arch = "x86_64")]
        if let Some(w) = self.waiting.take() {
            // SAFETY: a column waits only in pairs, where the CPU has AVX-512F
            unsafe { clip_pair(&mut self.columns[w], &mut self.no_cells, fractions) };
        }
    }
}

/// One column's cells clipped by `column_cut_fractions`.
fn clip_one(column: &Column, heights: &mut Vec<f64>, eps: &mut Vec<f64>, fractions: &mut [f64]) {
    heights.clear();
    heights.extend(column.cells.iter().map(|c| c.oz));
    eps.resize(heights.len(), 0.0);
    column_cut_fractions(&column.chords, SAMPLES * SAMPLES, heights, eps);
    for (cell, &e) in column.cells.iter().zip(eps.iter()) {
        fractions[cell.slot as usize] = e;
    }
}

/// The cells of columns `a` and `b` (together at most `LANES`; `b` may have none) clipped in
/// one register, `a`'s in the first lanes.
///
/// # Safety
/// The CPU must have AVX-512F.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f")]
unsafe fn clip_pair(a: &mut Column, b: &mut Column, fractions: &mut [f64]) {
    let (na, nb) = (a.cells.len(), b.cells.len());
    debug_assert!(na + nb <= LANES);
    // lanes past the last cell clip every chord to [0, 0]: nothing
    let (mut z_lo, mut z_hi) = ([0.0; LANES], [0.0; LANES]);
    for (k, cell) in a.cells.iter().chain(&b.cells).enumerate() {
        z_lo[k] = cell.oz - 0.5;
        z_hi[k] = cell.oz + 0.5;
    }
    // the shorter column's chords padded to the longer's with -inf (each adds +0)
    let n = if nb == 0 { a.chords.hits } else { a.chords.hits.max(b.chords.hits) };
    for column in [&mut *a, &mut *b] {
        let hits = column.chords.hits;
        if hits < n && !column.cells.is_empty() {
            column.chords.root[hits..n].fill(f64::NEG_INFINITY);
        }
    }
    let b_lanes = (((1u32 << nb) - 1) << na) as u8;
    let covered = super::fraction::clip_two_columns((&a.chords, &b.chords), b_lanes, n, &z_lo, &z_hi);
    for (cell, &c) in a.cells.iter().chain(&b.cells).zip(&covered) {
        fractions[cell.slot as usize] = c / (SAMPLES * SAMPLES) as f64;
    }
}
