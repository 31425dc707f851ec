//! The fluid of all ranks on a range of z planes, in LAMMPS units, gathered onto rank 0 one
//! plane at a time, so no rank holds more than one global plane beyond its own sub-grid (and
//! rank 0 the planes it writes).

use crate::decomposition::Transport;
use crate::fluid::LbFluid;
use crate::lattice::{moments, Q};
use crate::units::LatticeUnits;

/// Global fields on planes `z0..z0+nz` (lattice indices), x fastest, then y, then z.
pub struct GlobalPlanes {
    pub nx: usize,
    pub ny: usize,
    pub z0: usize,
    pub nz: usize,
    /// Density (mass/length^3).
    pub density: Vec<f64>,
    /// Velocity (length/time), 3 per node.
    pub velocity: Vec<f64>,
    /// Total solid fraction of the node.
    pub solid_fraction: Vec<f64>,
}

impl GlobalPlanes {
    #[inline]
    pub fn index(&self, x: usize, y: usize, z: usize) -> usize {
        ((z - self.z0) * self.ny + y) * self.nx + x
    }
}

/// Values per node in a gathered plane: density, velocity, solid fraction.
const PER_NODE: usize = 5;

/// Collect planes `z0..z1` onto rank 0 (collective; `None` on the other ranks). Velocities
/// come from the stored post-collision moments, `u = (j* - F/2) / rho`, as `velocity_field`.
pub fn gather_planes(
    fluid: &LbFluid,
    units: &LatticeUnits,
    transport: &dyn Transport,
    z0: usize,
    z1: usize,
) -> Option<GlobalPlanes> {
    let grid = &fluid.grid;
    let (nx, ny, nz) = (grid.global[0], grid.global[1], z1 - z0);
    let root = transport.rank() == 0;
    let size = |per: usize| if root { per * nx * ny * nz } else { 0 };
    let mut out = GlobalPlanes {
        nx,
        ny,
        z0,
        nz,
        density: vec![0.0; size(1)],
        velocity: vec![0.0; size(3)],
        solid_fraction: vec![0.0; size(1)],
    };
    let vu = units.velocity_unit();
    let force = fluid.collision.body_force;
    let mut plane = vec![0.0; PER_NODE * nx * ny];
    let mut f = [0.0; Q];
    for z in z0..z1 {
        plane.fill(0.0);
        for y in 1..=grid.n[1] {
            for x in 1..=grid.n[0] {
                let n = grid.index(x, y, z);
                for (i, v) in f.iter_mut().enumerate() {
                    *v = fluid.f.get(i, n);
                }
                let (rho, j) = moments(&f);
                let (gx, gy) = grid.global_xy(x, y);
                let p = &mut plane[PER_NODE * (gy * nx + gx)..PER_NODE * (gy * nx + gx + 1)];
                p[0] = rho * units.density;
                for k in 0..3 {
                    p[1 + k] = (j[k] - 0.5 * force[k]) / rho * vu;
                }
                p[4] = fluid.solids.fraction(n);
            }
        }
        // every node of the plane belongs to exactly one rank, so the sum assembles it
        transport.sum_to_root(&mut plane);
        if root {
            for node in 0..nx * ny {
                let g = (z - z0) * nx * ny + node;
                let p = &plane[PER_NODE * node..PER_NODE * (node + 1)];
                out.density[g] = p[0];
                out.velocity[3 * g..3 * g + 3].copy_from_slice(&p[1..4]);
                out.solid_fraction[g] = p[4];
            }
        }
    }
    root.then_some(out)
}

/// The plane at fraction `t` between the first two planes of `planes` (one plane if only one).
pub fn interpolate_plane(planes: &GlobalPlanes, t: f64) -> GlobalPlanes {
    let n = planes.nx * planes.ny;
    let mix = |a: &[f64], per: usize| -> Vec<f64> {
        if planes.nz < 2 {
            return a[..per * n].to_vec();
        }
        (0..per * n).map(|i| (1.0 - t) * a[i] + t * a[per * n + i]).collect()
    };
    GlobalPlanes {
        nx: planes.nx,
        ny: planes.ny,
        z0: 0,
        nz: 1,
        density: mix(&planes.density, 1),
        velocity: mix(&planes.velocity, 3),
        solid_fraction: mix(&planes.solid_fraction, 1),
    }
}
