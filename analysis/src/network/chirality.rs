//! Structural chirality: the bond-weighted mean of sin 2a over the bonds of clusters of 3 or
//! more spheres that do not wrap the box, a the angle between a bond and the line from its
//! cluster's centre of mass to the bond's midpoint.
//!
//! sin 2a = 2 (r x b)(r . b) / (|r|^2 |b|^2) does not depend on the direction of the bond, is zero
//! for bonds along or across the radial line (straight chains through the centre, rings) and
//! changes sign under a mirror image (r x b does, r . b does not).

use super::{BondGraph, Clusters};

/// The chirality of a frame and the number of bonds it averages over.
pub fn chirality(g: &BondGraph, cl: &Clusters, radius: &[f64]) -> (f64, usize) {
    let centres: Vec<Option<[f64; 2]>> =
        (0..cl.count()).map(|c| (cl.members[c].len() >= 3 && !cl.wraps[c]).then(|| cl.centre(c, radius))).collect();
    let (mut sum, mut count) = (0.0, 0usize);
    for b in &g.bonds {
        let Some(com) = centres[cl.label[b.i]] else { continue };
        let p = cl.unwrapped[b.i];
        let mid = [p[0] + 0.5 * b.d[0] - com[0], p[1] + 0.5 * b.d[1] - com[1]];
        let (r2, b2) = (mid[0] * mid[0] + mid[1] * mid[1], b.d[0] * b.d[0] + b.d[1] * b.d[1]);
        count += 1;
        // A bond centred on the centre of mass has no direction from it: it counts as 0.
        if r2 <= 1e-18 * b2 || b2 == 0.0 {
            continue;
        }
        let cross = mid[0] * b.d[1] - mid[1] * b.d[0];
        let dot = mid[0] * b.d[0] + mid[1] * b.d[1];
        sum += 2.0 * cross * dot / (r2 * b2);
    }
    if count == 0 {
        (0.0, 0)
    } else {
        (sum / count as f64, count)
    }
}
