//! Shear modulus from stress-strain curves: G = slope of sigma_xy against gamma for
//! |gamma| < max_strain, per shear direction.

use crate::io::stress::StressPoint;

/// Least-squares line y = a x + b: Some((a, b)) with at least 2 distinct x.
pub fn linear_fit(p: &[(f64, f64)]) -> Option<(f64, f64)> {
    let n = p.len() as f64;
    if p.len() < 2 {
        return None;
    }
    let mx = p.iter().map(|q| q.0).sum::<f64>() / n;
    let my = p.iter().map(|q| q.1).sum::<f64>() / n;
    let sxx: f64 = p.iter().map(|q| (q.0 - mx).powi(2)).sum();
    let sxy: f64 = p.iter().map(|q| (q.0 - mx) * (q.1 - my)).sum();
    if sxx <= 0.0 {
        return None;
    }
    let a = sxy / sxx;
    Some((a, my - a * mx))
}

/// (direction, G, points used) for each direction in order of first appearance.
pub fn moduli(points: &[StressPoint], max_strain: f64) -> Result<Vec<(String, f64, usize)>, String> {
    let mut dirs: Vec<String> = Vec::new();
    for p in points {
        if !dirs.contains(&p.direction) {
            dirs.push(p.direction.clone());
        }
    }
    dirs.iter()
        .map(|d| {
            let pts: Vec<(f64, f64)> = points
                .iter()
                .filter(|p| &p.direction == d && p.strain.abs() < max_strain)
                .map(|p| (p.strain, p.sigma_xy))
                .collect();
            let (g, _) = linear_fit(&pts).ok_or_else(|| {
                format!("direction {d}: fewer than 2 distinct strains with |strain| < {max_strain} to fit")
            })?;
            Ok((d.clone(), g, pts.len()))
        })
        .collect()
}

/// The fit of one stress-strain curve over a strain window, and the curve's peak.
#[derive(Clone, Debug, PartialEq)]
pub struct ShearFit {
    /// Slope of sigma against gamma over lo < gamma < hi.
    pub g: f64,
    /// Its intercept (a constant viscous stress, say).
    pub intercept: f64,
    pub points: usize,
    pub peak_sigma: f64,
    pub strain_at_peak: f64,
}

/// Fit sigma = G gamma + c over lo < gamma < hi of `curve` (gamma, sigma); the peak over all of it.
pub fn shear_fit(curve: &[(f64, f64)], lo: f64, hi: f64) -> Result<ShearFit, String> {
    let window: Vec<(f64, f64)> = curve.iter().cloned().filter(|p| lo < p.0 && p.0 < hi).collect();
    let (g, intercept) =
        linear_fit(&window).ok_or_else(|| format!("fewer than 2 distinct strains between {lo} and {hi} to fit"))?;
    let peak = curve.iter().cloned().fold((f64::NAN, f64::NEG_INFINITY), |a, p| if p.1 > a.1 { p } else { a });
    Ok(ShearFit { g, intercept, points: window.len(), peak_sigma: peak.1, strain_at_peak: peak.0 })
}
