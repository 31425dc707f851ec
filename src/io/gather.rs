//! The fluid of all ranks on a range of z planes, in LAMMPS units, on every rank.

use crate::decomposition::Transport;
use crate::fluid::{velocity_field, LbFluid};
use crate::units::LatticeUnits;

/// Global fields on planes `z0..z1` (lattice indices), x fastest, then y, then z.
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

/// Collect planes `z0..z1` from every rank (a sum over ranks of their own nodes; collective).
pub fn gather_planes(
    fluid: &LbFluid,
    units: &LatticeUnits,
    transport: &dyn Transport,
    z0: usize,
    z1: usize,
) -> GlobalPlanes {
    let grid = &fluid.grid;
    let (nx, ny, nz) = (grid.global[0], grid.global[1], z1 - z0);
    let mut out = GlobalPlanes {
        nx,
        ny,
        z0,
        nz,
        density: vec![0.0; nx * ny * nz],
        velocity: vec![0.0; 3 * nx * ny * nz],
        solid_fraction: vec![0.0; nx * ny * nz],
    };
    let field = velocity_field(grid, &fluid.f, &fluid.collision);
    let vu = units.velocity_unit();
    for ((x, y, z, n), (rho, u)) in grid.interior().zip(field) {
        if z < z0 || z >= z1 {
            continue;
        }
        let (gx, gy) = grid.global_xy(x, y);
        let g = out.index(gx, gy, z);
        out.density[g] = rho * units.density;
        for k in 0..3 {
            out.velocity[3 * g + k] = u[k] * vu;
        }
        out.solid_fraction[g] = fluid.solids.fraction(n);
    }
    transport.sum(&mut out.density);
    transport.sum(&mut out.velocity);
    transport.sum(&mut out.solid_fraction);
    out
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
