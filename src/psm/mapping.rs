//! Mapping spheres onto the lattice: for each sphere, the nodes of this rank's interior it
//! covers, with its solid fraction. A pass of its own, before the sweep; the solid velocity of
//! a node is computed from the sphere where the sweep needs it.

use super::fraction::{column_chords, cut_fraction, whole_cell};
use super::SolidField;
use crate::lattice::Grid;
use nalgebra::Vector3;

/// A sphere in lattice units: position from the global lattice origin (box lo), velocity in
/// dx per LB step, angular velocity in radians per LB step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LatticeSphere {
    pub centre: [f64; 3],
    pub radius: f64,
    pub velocity: [f64; 3],
    pub omega: [f64; 3],
}

impl LatticeSphere {
    /// Solid velocity u_s = v + omega x r at offset r from the centre.
    #[inline(always)]
    pub fn surface_velocity(&self, r: [f64; 3]) -> [f64; 3] {
        let (v, w, r) = (Vector3::from(self.velocity), Vector3::from(self.omega), Vector3::from(r));
        (v + w.cross(&r)).into()
    }
}

/// Columns per axis in a cell cut by a sphere surface (see `solid_fraction`): 8 x 8 give the
/// volume of spheres of d = 4 to 8 dx to 0.2% at worst, and the spinner's alpha within 0.1% of
/// 16 x 16 columns.
pub const SAMPLES: usize = 8;

/// Nodes of one sphere: (node index, eps).
fn sphere_nodes(grid: &Grid, s: &LatticeSphere) -> Vec<(usize, f64)> {
    let mut out = Vec::new();
    // local node x (halo counting) has global centre offset + x - 1/2
    let range = |k: usize, lo_local: usize, hi_local: usize| {
        let base = if k == 2 { grid.offset[k] as f64 + 0.5 } else { grid.offset[k] as f64 - 0.5 };
        let first = ((s.centre[k] - s.radius - 1.0 - base).floor().max(lo_local as f64)) as usize;
        let last = (s.centre[k] + s.radius + 1.0 - base).ceil();
        if last < lo_local as f64 {
            return (1, 0);
        }
        (first, (last as usize).min(hi_local))
    };
    let (x0, x1) = range(0, 1, grid.n[0]);
    let (y0, y1) = range(1, 1, grid.n[1]);
    let (z0, z1) = range(2, 0, grid.n[2] - 1);
    if x0 > x1 || y0 > y1 || z0 > z1 {
        return out;
    }
    // column by column: the cut cells of one (x, y) column share their chords
    let mut chords = [0.0; SAMPLES * SAMPLES];
    for y in y0..=y1 {
        for x in x0..=x1 {
            let mut hits = None;
            for z in z0..=z1 {
                let p = grid.position(x, y, z);
                let r = [p[0] - s.centre[0], p[1] - s.centre[1], p[2] - s.centre[2]];
                let d = (r[0] * r[0] + r[1] * r[1] + r[2] * r[2]).sqrt();
                let eps = match whole_cell(d, s.radius) {
                    Some(eps) => eps,
                    None => {
                        let n = *hits.get_or_insert_with(|| column_chords(r[0], r[1], s.radius, SAMPLES, &mut chords));
                        cut_fraction(&chords[..n], SAMPLES * SAMPLES, r[2])
                    }
                };
                if eps > 0.0 {
                    out.push((grid.index(x, y, z), eps));
                }
            }
        }
    }
    // the field adds the nodes in lattice order (z, y, x), as before
    out.sort_unstable_by_key(|&(n, _)| n);
    out
}

/// Map all spheres onto `field` (cleared first). Sphere `j` of `spheres` is entry `j`.
pub fn map_spheres(grid: &Grid, spheres: &[LatticeSphere], field: &mut SolidField) {
    field.clear();
    #[cfg(feature = "parallel")]
    let per_sphere: Vec<Vec<(usize, f64)>> = {
        use rayon::prelude::*;
        spheres.par_iter().map(|s| sphere_nodes(grid, s)).collect()
    };
    #[cfg(not(feature = "parallel"))]
    let per_sphere: Vec<Vec<(usize, f64)>> = spheres.iter().map(|s| sphere_nodes(grid, s)).collect();
    for (j, nodes) in per_sphere.into_iter().enumerate() {
        for (n, eps) in nodes {
            field.add(n, j as u32, eps);
        }
    }
    field.cap_fractions();
    field.spheres.clear();
    field.spheres.extend_from_slice(spheres);
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::lattice::ZBoundary;

    #[test]
    fn mapped_volume_is_the_sphere_volume_and_velocity_rigid() {
        let grid = Grid::single([16, 16, 12], ZBoundary::Walls { top_velocity: [0.0; 2] });
        let s = LatticeSphere {
            centre: [7.3, 8.1, 2.0],
            radius: 2.0,
            velocity: [0.01, 0.0, 0.0],
            omega: [0.0, 0.0, -0.002],
        };
        let mut field = SolidField::empty(grid.n_nodes());
        map_spheres(&grid, &[s], &mut field);
        let volume: f64 = field.nodes.iter().map(|&n| field.fraction(n)).sum();
        let exact = 4.0 / 3.0 * std::f64::consts::PI * 8.0;
        assert!((volume - exact).abs() < 0.01 * exact, "{volume} vs {exact}");
        // a node on the +x side of the centre moves with v + omega x r: u_y = -0.002 * r_x
        for (c, &n) in field.covers.iter().zip(&field.nodes) {
            let (x, y, z) = grid.coords(n);
            let p = grid.position(x, y, z);
            let u = field.solid_velocities(c, p)[0];
            assert!((u[0] - (0.01 + 0.002 * (p[1] - 8.1))).abs() < 1e-15);
            assert!((u[1] - (-0.002 * (p[0] - 7.3))).abs() < 1e-15);
        }
    }

    /// Column by column with shared chords gives each node bitwise the fraction of the cell on
    /// its own, in the same order.
    #[test]
    fn shared_chords_give_the_cell_fractions_exactly() {
        use crate::psm::solid_fraction;
        let grid = Grid::single([16, 16, 12], ZBoundary::Walls { top_velocity: [0.0; 2] });
        for centre in [[7.3, 8.1, 2.0], [0.2, 15.9, 5.55], [8.0, 8.0, 6.0]] {
            let s = LatticeSphere { centre, radius: 2.0, velocity: [0.0; 3], omega: [0.0; 3] };
            let mapped = sphere_nodes(&grid, &s);
            let mut direct = Vec::new();
            for (x, y, z, n) in grid.interior() {
                let p = grid.position(x, y, z);
                let eps = solid_fraction([p[0] - centre[0], p[1] - centre[1], p[2] - centre[2]], 2.0, SAMPLES);
                if eps > 0.0 {
                    direct.push((n, eps));
                }
            }
            // the lattice is not periodic here: nodes near the edges are those of this rank only
            assert_eq!(mapped.len(), direct.len(), "centre {centre:?}");
            for (a, b) in mapped.iter().zip(&direct) {
                assert_eq!(a.0, b.0);
                assert_eq!(a.1.to_bits(), b.1.to_bits());
            }
        }
    }

    #[test]
    fn touching_spheres_share_nodes_with_fractions_capped() {
        let grid = Grid::single([16, 8, 8], ZBoundary::Walls { top_velocity: [0.0; 2] });
        let a = LatticeSphere { centre: [6.0, 4.0, 4.0], radius: 2.0, velocity: [0.0; 3], omega: [0.0; 3] };
        let b = LatticeSphere { centre: [9.9, 4.0, 4.0], ..a };
        let mut field = SolidField::empty(grid.n_nodes());
        map_spheres(&grid, &[a, b], &mut field);
        assert!(field.covers.iter().any(|c| c.count == 2));
        for &n in &field.nodes {
            assert!(field.fraction(n) <= 1.0 + 1e-12);
        }
    }
}
