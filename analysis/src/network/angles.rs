//! Bond angles: the angle between two bonds of one sphere, for every pair of its bonds.

use super::BondGraph;

/// All bond angles of the frame, in degrees (0 to 180).
pub fn bond_angles_deg(g: &BondGraph) -> Vec<f64> {
    let mut out = Vec::new();
    for i in 0..g.n {
        let v: Vec<[f64; 2]> = g.adjacency[i].iter().map(|&k| g.neighbour(k, i).1).collect();
        for a in 0..v.len() {
            for b in a + 1..v.len() {
                let dot = v[a][0] * v[b][0] + v[a][1] * v[b][1];
                let cross = v[a][0] * v[b][1] - v[a][1] * v[b][0];
                out.push(cross.abs().atan2(dot).to_degrees());
            }
        }
    }
    out
}

/// Probability density per degree on `bins` bins over [0, 180]: (bin centre, density).
pub fn angle_density(angles: &[f64], bins: usize) -> Vec<(f64, f64)> {
    let w = 180.0 / bins as f64;
    let mut h = vec![0usize; bins];
    for &a in angles {
        h[((a / w) as usize).min(bins - 1)] += 1;
    }
    let total = angles.len().max(1) as f64;
    h.iter().enumerate().map(|(k, &c)| ((k as f64 + 0.5) * w, c as f64 / (total * w))).collect()
}
