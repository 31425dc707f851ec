//! The straightforward mapping, kept as the reference the fast one (`map_spheres`) must equal
//! to the bit: per sphere, every cell of its bounding box with `whole_cell` or the shared column
//! chords, sorted into lattice order, then added to the field node by node, serially.

use super::fraction::{column_chords, cut_fraction, whole_cell, SAMPLES};
use super::{LatticeSphere, SolidField};
use crate::lattice::Grid;

/// Nodes of one sphere: (node index, eps), in lattice order.
pub fn reference_sphere_nodes(grid: &Grid, s: &LatticeSphere) -> Vec<(usize, f64)> {
    let mut out = Vec::new();
    let Some([(x0, x1), (y0, y1), (z0, z1)]) = super::mapping::node_box(grid, s) else { return out };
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
    out.sort_unstable_by_key(|&(n, _)| n);
    out
}

/// Map all spheres onto `field` (cleared first), node by node with `SolidField::add`.
pub fn reference_map_spheres(grid: &Grid, spheres: &[LatticeSphere], field: &mut SolidField) {
    field.clear();
    for (j, s) in spheres.iter().enumerate() {
        for (n, eps) in reference_sphere_nodes(grid, s) {
            field.add(n, j as u32, eps);
        }
    }
    field.cap_fractions();
    field.set_spheres(spheres);
}
