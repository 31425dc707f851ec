//! Momentum exchange: the force and torque on each sphere from the nodes it covers, and their
//! conversion to LAMMPS units (the one place where sign and units are decided).

use super::{SolidField, MAX_COVER};
use crate::fluid::Grid;
use crate::units::LatticeUnits;

/// Force and torque on one sphere entry in lattice units (torque about its centre).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct SphereMomentum {
    pub force: [f64; 3],
    pub torque: [f64; 3],
}

/// Sum the per-node momentum exchange of one sweep onto the spheres. `centres[j]` is entry j's
/// centre in lattice units. Each node contributes `F` and `(x_node - X) x F`. Runs per sphere
/// (over its own nodes, in mapping order), so the sums do not depend on the thread count.
pub fn momentum_exchange(
    grid: &Grid,
    field: &SolidField,
    exchange: &[[[f64; 3]; MAX_COVER]],
    centres: &[[f64; 3]],
    out: &mut [SphereMomentum],
) {
    let sum_one = |j: usize, m: &mut SphereMomentum| {
        *m = SphereMomentum::default();
        let Some(slots) = field.sphere_slots.get(j) else { return };
        let c = centres[j];
        for &(cover, slot) in slots {
            let (cover, slot) = (cover as usize, slot as usize);
            if field.covers[cover].sphere[slot] as usize != j {
                continue; // evicted from a node shared by more than MAX_COVER spheres
            }
            let (x, y, z) = grid.coords(field.nodes[cover]);
            let pos = grid.position(x, y, z);
            let r = [pos[0] - c[0], pos[1] - c[1], pos[2] - c[2]];
            let f = exchange[cover][slot];
            for k in 0..3 {
                m.force[k] += f[k];
            }
            m.torque[0] += r[1] * f[2] - r[2] * f[1];
            m.torque[1] += r[2] * f[0] - r[0] * f[2];
            m.torque[2] += r[0] * f[1] - r[1] * f[0];
        }
    };
    #[cfg(feature = "parallel")]
    {
        use rayon::prelude::*;
        out.par_iter_mut().enumerate().for_each(|(j, m)| sum_one(j, m));
    }
    #[cfg(not(feature = "parallel"))]
    out.iter_mut().enumerate().for_each(|(j, m)| sum_one(j, m));
}

/// Lattice force and torque to LAMMPS units: F = F_lat rho dx^4 / dt_LB^2, T = T_lat rho dx^5 / dt_LB^2.
/// The lattice values are already the force *on the sphere* (see `psm_collide`), so no sign flip.
pub fn to_lammps_units(m: &SphereMomentum, units: &LatticeUnits) -> ([f64; 3], [f64; 3]) {
    let (fu, tu) = (units.force_unit(), units.torque_unit());
    (m.force.map(|f| f * fu), m.torque.map(|t| t * tu))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fluid::ZBoundary;

    #[test]
    fn lever_arm_and_units() {
        let grid = Grid::single([8, 8, 8], ZBoundary::Periodic);
        let mut field = SolidField::empty(grid.n_nodes());
        let n = grid.index(3, 2, 1); // position (2.5, 1.5, 1.5)
        field.add(n, 0, 1.0);
        let exchange = vec![[[0.0, 2.0, 0.0], [0.0; 3], [0.0; 3], [0.0; 3]]];
        let mut out = [SphereMomentum::default()];
        momentum_exchange(&grid, &field, &exchange, &[[1.5, 1.5, 1.5]], &mut out);
        assert_eq!(out[0].force, [0.0, 2.0, 0.0]);
        // r = (1, 0, 0), F = (0, 2, 0): T = r x F = (0, 0, 2)
        assert_eq!(out[0].torque, [0.0, 0.0, 2.0]);
        let units = LatticeUnits { dx: 0.5, dt_lb: 0.1, nu_lattice: 0.1, tau: 0.8, density: 2.0, nodes: [8; 3] };
        let (f, t) = to_lammps_units(&out[0], &units);
        // rho dx^4 / dt^2 = 2 * 0.0625 / 0.01 = 12.5
        assert!((f[1] - 25.0).abs() < 1e-12);
        assert!((t[2] - 12.5).abs() < 1e-12);
    }
}
