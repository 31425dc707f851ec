//! Surface gaps between near spheres: per frame the smallest gap |r_ij| - (a_i + a_j) in the box,
//! the median over spheres of each sphere's gap to its nearest neighbour, and how many pairs are
//! closer than a given gap (the squeeze a bond needs, e.g. below zeta_a).

use crate::geometry::pairs_within;
use crate::io::dump::Frame;

/// The gaps of one frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FrameGaps {
    pub step: i64,
    /// The smallest surface gap of any pair (negative where spheres overlap).
    pub min_gap: f64,
    /// The median of each sphere's smallest gap to another (NaN where no sphere has a
    /// neighbour within `reach` of its surface).
    pub median_nearest_gap: f64,
    /// Pairs whose gap is below `close`.
    pub pairs_closer: usize,
}

/// CSV header of `FrameGaps::csv_row`.
pub const GAPS_HEADER: &str = "step,min_gap,median_nearest_gap,pairs_closer";

impl FrameGaps {
    pub fn csv_row(&self) -> String {
        format!("{},{},{},{}", self.step, self.min_gap, self.median_nearest_gap, self.pairs_closer)
    }
}

/// The gaps of `frame` among pairs whose surfaces are within `reach` (at least `close`; a
/// sphere without a neighbour that near has no nearest gap), under the minimum image.
pub fn frame_gaps(frame: &Frame, close: f64, reach: f64) -> FrameGaps {
    let reach = reach.max(close);
    let rmax = frame.radius.iter().cloned().fold(0.0, f64::max);
    let mut nearest = vec![f64::INFINITY; frame.len()];
    let (mut min_gap, mut pairs_closer) = (f64::INFINITY, 0);
    pairs_within(&frame.bx, &frame.pos, 2.0 * rmax + reach, |i, j, _, r2| {
        let gap = r2.sqrt() - frame.radius[i] - frame.radius[j];
        if gap >= reach {
            return;
        }
        min_gap = min_gap.min(gap);
        pairs_closer += (gap < close) as usize;
        nearest[i] = nearest[i].min(gap);
        nearest[j] = nearest[j].min(gap);
    });
    let mut found: Vec<f64> = nearest.into_iter().filter(|g| g.is_finite()).collect();
    found.sort_by(f64::total_cmp);
    let median = match found.len() {
        0 => f64::NAN,
        n if n % 2 == 1 => found[n / 2],
        n => 0.5 * (found[n / 2 - 1] + found[n / 2]),
    };
    FrameGaps {
        step: frame.step,
        min_gap: if min_gap.is_finite() { min_gap } else { f64::NAN },
        median_nearest_gap: median,
        pairs_closer,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::PeriodicBox;

    fn frame(pos: Vec<[f64; 2]>) -> Frame {
        let n = pos.len();
        Frame {
            step: 7,
            bx: PeriodicBox::new([0.0, 0.0], [10.0, 10.0]),
            id: (1..=n as i64).collect(),
            pos,
            unwrapped: false,
            radius: vec![0.5; n],
            vel: None,
        }
    }

    /// Three spheres in a row at centre distances 1.03 and 1.2, and one across the periodic
    /// boundary from the first at 1.1: gaps 0.03, 0.2 and 0.1; nearest gaps 0.03, 0.03, 0.2,
    /// 0.1, median (0.03 + 0.1) / 2.
    #[test]
    fn gaps_of_a_row_and_across_the_boundary() {
        let f = frame(vec![[0.5, 5.0], [1.53, 5.0], [2.73, 5.0], [9.4, 5.0]]);
        let g = frame_gaps(&f, 0.05, 0.5);
        assert!((g.min_gap - 0.03).abs() < 1e-12, "{g:?}");
        assert!((g.median_nearest_gap - 0.065).abs() < 1e-12, "{g:?}");
        assert_eq!(g.pairs_closer, 1);
        assert_eq!(g.step, 7);
        // nothing within reach: no gaps
        let far = frame_gaps(&frame(vec![[1.0, 1.0], [6.0, 6.0]]), 0.05, 0.5);
        assert!(far.min_gap.is_nan() && far.median_nearest_gap.is_nan() && far.pairs_closer == 0, "{far:?}");
        // overlap: a negative gap, and closer than any positive threshold
        let o = frame_gaps(&frame(vec![[1.0, 1.0], [1.9, 1.0]]), 0.01, 0.5);
        assert!((o.min_gap + 0.1).abs() < 1e-12 && o.pairs_closer == 1, "{o:?}");
    }
}
