//! The measured error of the sphere loads against the relaxation time tau, for the fix's setup
//! table. At fixed d / dx the PSM coupling is a per-step relaxation of the covered nodes towards
//! the solid velocity, while the viscosity per step grows with tau - 1/2: low tau makes a
//! sphere hydrodynamically large, high tau small, by far more than the walls' half-way
//! bounce-back would. Measured by `cargo run --release --example tau_scan` on 2026-12-22
//! (docs/RESULTS.md, "Sphere loads against tau"; tests/tau_dependence.rs re-measures three
//! points), superposition operator, d = 4 dx, Stokes flow:
//! - torque: a sphere turning about the wall normal on the bottom wall (the lone spinner; walls
//!   3 d apart, 4 d x 4 d periodic), alpha = T / (pi eta d^3 omega) against Jeffery's continuum
//!   1.2021 (the paper's alpha is 1.31, +9%);
//! - drag: a sphere held in the flow through a periodic cube of side 4 d, against Sangani &
//!   Acrivos's K = 1.5304.

use crate::params::Weighting;

/// Each row: tau, then the torque and drag errors (load / continuum - 1) with `weighting eps`,
/// then with `weighting nt`; measured by examples/tau_scan.rs, 2026-12-22, d = 4 dx.
pub const MEASURED: [[f64; 5]; 17] = [
    [0.51, 1.7931, 0.3508, -0.2283, -0.1304],
    [0.52, 1.3009, 0.2918, -0.2360, -0.1349],
    [0.55, 0.6988, 0.1904, -0.2606, -0.1487],
    [0.6, 0.3165, 0.0929, -0.3015, -0.1717],
    [0.64, 0.1566, 0.0383, -0.3322, -0.1892],
    [0.66, 0.0969, 0.0152, -0.3469, -0.1976],
    [0.68, 0.0457, -0.0057, -0.3610, -0.2058],
    [0.7, 0.0008, -0.0249, -0.3746, -0.2139],
    [0.72, -0.0392, -0.0427, -0.3878, -0.2218],
    [0.75, -0.0919, -0.0672, -0.4067, -0.2334],
    [0.8, -0.1658, -0.1036, -0.4361, -0.2522],
    [0.9, -0.2794, -0.1651, -0.4876, -0.2879],
    [1.0, -0.3644, -0.2171, -0.5309, -0.3217],
    [1.25, -0.5080, -0.3230, -0.6132, -0.3980],
    [1.5, -0.5982, -0.4065, -0.6709, -0.4632],
    [2.0, -0.7058, -0.5306, -0.7467, -0.5660],
    [2.5, -0.7683, -0.6183, -0.7944, -0.6419],
];

/// The date and resolution the setup table quotes with the numbers.
pub const MEASURED_AT: &str = "d = 4 dx, examples/tau_scan.rs 2026-12-22";

/// The error that the setup table calls accurate: within 5% of the continuum.
pub const ACCURATE: f64 = 0.05;

/// The measured torque and drag errors (relative) at one tau.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LoadError {
    pub torque: f64,
    pub drag: f64,
}

impl LoadError {
    /// The larger of the two errors, in size.
    pub fn worst(&self) -> f64 {
        self.torque.abs().max(self.drag.abs())
    }
}

/// Columns of `MEASURED` for `weighting`.
fn columns(weighting: Weighting) -> (usize, usize) {
    match weighting {
        Weighting::SolidFraction => (1, 2),
        Weighting::NobleTorczynski => (3, 4),
    }
}

/// The interpolation variable: the errors are smooth in ln(tau - 1/2).
fn s(tau: f64) -> f64 {
    (tau - 0.5).ln()
}

/// The measured error at `tau` for `weighting`, interpolated linearly in ln(tau - 1/2) between
/// the rows of `MEASURED`; `None` outside the measured range.
pub fn measured_error(weighting: Weighting, tau: f64) -> Option<LoadError> {
    let (t, d) = columns(weighting);
    let k = MEASURED.windows(2).position(|w| tau >= w[0][0] && tau <= w[1][0])?;
    let (a, b) = (MEASURED[k], MEASURED[k + 1]);
    let f = (s(tau) - s(a[0])) / (s(b[0]) - s(a[0]));
    let at = |c: usize| (1.0 - f) * a[c] + f * b[c]; // the rows' own values at f = 0 and 1
    Some(LoadError { torque: at(t), drag: at(d) })
}

/// The measured range of tau, first and last row.
pub fn measured_range() -> (f64, f64) {
    (MEASURED[0][0], MEASURED[MEASURED.len() - 1][0])
}

/// The range of tau where both errors are below `limit` for `weighting` (the interpolant's
/// crossings, to 1e-6 in tau), or `None` where no measured tau is. The errors fall
/// monotonically with tau in every column, so the range is one interval.
pub fn accurate_range(weighting: Weighting, limit: f64) -> Option<(f64, f64)> {
    let within = |tau: f64| measured_error(weighting, tau).is_some_and(|e| e.worst() < limit);
    let (first, last) = measured_range();
    // the accurate rows, then each end bisected towards its neighbour outside
    let inside: Vec<f64> = MEASURED.iter().map(|r| r[0]).filter(|&t| within(t)).collect();
    let (&lo, &hi) = (inside.first()?, inside.last()?);
    let edge = |mut good: f64, mut bad: f64| {
        while (good - bad).abs() > 1e-6 {
            let mid = 0.5 * (good + bad);
            if within(mid) {
                good = mid;
            } else {
                bad = mid;
            }
        }
        good
    };
    let below = MEASURED.iter().map(|r| r[0]).rfind(|&t| t < lo);
    let above = MEASURED.iter().map(|r| r[0]).find(|&t| t > hi);
    Some((below.map_or(first, |b| edge(lo, b)), above.map_or(last, |a| edge(hi, a))))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn interpolates_the_rows_and_finds_the_accurate_range() {
        // the rows themselves
        let e = measured_error(Weighting::SolidFraction, 0.68).unwrap();
        assert_eq!((e.torque, e.drag), (0.0457, -0.0057));
        let e = measured_error(Weighting::NobleTorczynski, 2.5).unwrap();
        assert_eq!((e.torque, e.drag), (-0.7944, -0.6419));
        // half-way in ln(tau - 1/2) between two rows is their geometric mean in tau - 1/2
        let (a, b) = (MEASURED[4], MEASURED[5]); // 0.64 and 0.66
        let tau = 0.5 + ((a[0] - 0.5) * (b[0] - 0.5)).sqrt();
        let e = measured_error(Weighting::SolidFraction, tau).unwrap();
        assert!((e.torque - 0.5 * (a[1] + b[1])).abs() < 1e-12 && (e.drag - 0.5 * (a[2] + b[2])).abs() < 1e-12);
        assert!(measured_error(Weighting::SolidFraction, 0.505).is_none());
        assert!(measured_error(Weighting::SolidFraction, 2.6).is_none());
        // B = eps: within 5% from where the torque falls through +5% (between 0.66 and 0.68) to
        // where it falls through -5% (between 0.72 and 0.75, before the drag); NT: nowhere
        let (lo, hi) = accurate_range(Weighting::SolidFraction, ACCURATE).unwrap();
        assert!(lo > 0.66 && lo < 0.68 && hi > 0.72 && hi < 0.75, "{lo} to {hi}");
        let at = |tau: f64| measured_error(Weighting::SolidFraction, tau).unwrap();
        assert!((at(lo).torque - 0.05).abs() < 1e-4 && (at(hi).torque + 0.05).abs() < 1e-4, "{lo} {hi}");
        assert!(accurate_range(Weighting::NobleTorczynski, ACCURATE).is_none());
        assert_eq!(accurate_range(Weighting::NobleTorczynski, 1.0), Some(measured_range()));
        // every column falls monotonically with tau (the one-interval claim)
        for w in MEASURED.windows(2) {
            assert!(w[0][0] < w[1][0] && (1..5).all(|c| w[1][c] < w[0][c]), "{w:?}");
        }
    }
}
