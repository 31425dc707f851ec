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
