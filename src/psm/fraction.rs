//! Solid fraction of a lattice cell covered by a sphere.

/// Fraction of the unit cell centred at `offset` (node position minus sphere centre, lattice
/// units) that lies inside a sphere of radius `radius`. Cells wholly inside or outside are
/// decided from the distance; a cell cut by the surface is split into `samples^2` columns along
/// z, and each column's covered length is exact (the chord of the sphere through the column's
/// centre line, clipped to the cell): midpoint rule in x and y, exact in z.
pub fn solid_fraction(offset: [f64; 3], radius: f64, samples: usize) -> f64 {
    const HALF_DIAGONAL: f64 = 0.866_025_403_784_438_6;
    let d2 = offset[0] * offset[0] + offset[1] * offset[1] + offset[2] * offset[2];
    let d = d2.sqrt();
    if d <= radius - HALF_DIAGONAL {
        return 1.0;
    }
    if d >= radius + HALF_DIAGONAL {
        return 0.0;
    }
    let r2 = radius * radius;
    let step = 1.0 / samples as f64;
    let (z_lo, z_hi) = (offset[2] - 0.5, offset[2] + 0.5);
    let mut covered = 0.0;
    for a in 0..samples {
        let px = offset[0] - 0.5 + (a as f64 + 0.5) * step;
        for b in 0..samples {
            let py = offset[1] - 0.5 + (b as f64 + 0.5) * step;
            let h2 = r2 - px * px - py * py;
            if h2 > 0.0 {
                let h = h2.sqrt();
                covered += (h.min(z_hi) - (-h).max(z_lo)).max(0.0);
            }
        }
    }
    covered / (samples * samples) as f64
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
                            volume += solid_fraction(o, r, crate::psm::mapping::SAMPLES);
                        }
                    }
                }
                let exact = std::f64::consts::PI * d * d * d / 6.0;
                let err = (volume - exact).abs() / exact;
                assert!(err < 0.003, "d = {d}, shift {shift:?}: volume {volume} vs {exact} ({:.3}%)", 100.0 * err);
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
