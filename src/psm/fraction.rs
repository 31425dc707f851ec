//! Solid fraction of a lattice cell covered by a sphere.

const HALF_DIAGONAL: f64 = 0.866_025_403_784_438_6;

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
