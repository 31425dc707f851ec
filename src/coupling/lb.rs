//! `model lb`: the lattice-Boltzmann fluid with partially saturated cells, coupled to LAMMPS's
//! spheres. Per coupling call (one LB step): spheres to lattice units, map, halo exchange and
//! sweep, momentum exchange back to LAMMPS units.

use super::{HydroCoupling, SphereLoads, Spheres};
use crate::decomposition::Transport;
use crate::fluid::{summarize, Collision, FluidSummary, Grid, LbFluid};
use crate::io::{gather_planes, interpolate_plane, write_slice_csv, write_vtk};
use crate::lattice::Q;
use crate::params::FixParams;
use crate::psm::{to_lammps_units, LatticeSphere};
use crate::units::LatticeUnits;

pub struct LbCoupling {
    pub fluid: LbFluid,
    units: LatticeUnits,
    /// Box lower corner (length): the lattice origin.
    lo: [f64; 3],
    transport: Box<dyn Transport>,
    lattice_spheres: Vec<LatticeSphere>,
    centres: Vec<[f64; 3]>,
}

impl LbCoupling {
    pub fn new(
        params: &FixParams,
        units: LatticeUnits,
        lo: [f64; 3],
        grid: Grid,
        transport: Box<dyn Transport>,
    ) -> LbCoupling {
        let collision =
            Collision { tau: units.tau, body_force: [0.0; 3], solid: params.solid, weighting: params.weighting };
        LbCoupling {
            fluid: LbFluid::new(grid, collision),
            units,
            lo,
            transport,
            lattice_spheres: Vec::new(),
            centres: Vec::new(),
        }
    }

    pub fn units(&self) -> &LatticeUnits {
        &self.units
    }

    /// Write the slice and VTK outputs due at `step` (collective; rank 0 writes).
    pub fn write_outputs(&self, step: i64, params: &FixParams) -> Result<(), String> {
        let time = step as f64 * self.units.dt_lb / params.nevery as f64;
        let (dx, nz) = (self.units.dx, self.fluid.grid.n[2]);
        if let Some(out) = &params.output {
            if step % out.every as i64 == 0 {
                // linear interpolation between the two lattice planes around z (nodes at (k + 1/2) dx)
                let s = ((out.z - self.lo[2]) / dx - 0.5).clamp(0.0, (nz - 1) as f64);
                let k = (s.floor() as usize).min(nz.saturating_sub(2));
                let planes = gather_planes(&self.fluid, &self.units, self.transport.as_ref(), k, (k + 2).min(nz));
                if self.transport.rank() == 0 {
                    let plane = interpolate_plane(&planes, s - k as f64);
                    write_slice_csv(&format!("{}.{step}.csv", out.prefix), &plane, self.lo, out.z, dx, step, time)?;
                }
            }
        }
        if let Some(out) = &params.vtk {
            if step % out.every as i64 == 0 {
                let planes = gather_planes(&self.fluid, &self.units, self.transport.as_ref(), 0, nz);
                if self.transport.rank() == 0 {
                    write_vtk(&format!("{}.{step}.vtk", out.prefix), &planes, self.lo, dx, step)?;
                }
            }
        }
        Ok(())
    }

    /// The fluid of all ranks as one restart blob (collective; every rank gets it): header
    /// `[nx, ny, nz, steps]`, then the interior populations in global order, population-major,
    /// then z, y, x.
    pub fn restart_blob(&self) -> Vec<f64> {
        let g = &self.fluid.grid;
        let [nx, ny, nz] = g.global;
        let n = nx * ny * nz;
        let mut blob = vec![0.0; 4 + Q * n];
        blob[..4].copy_from_slice(&[nx as f64, ny as f64, nz as f64, self.fluid.steps as f64]);
        let body = &mut blob[4..];
        for (x, y, z, node) in g.interior() {
            let (gx, gy) = g.global_xy(x, y);
            let global = (z * ny + gy) * nx + gx;
            for i in 0..Q {
                body[i * n + global] = self.fluid.f.get(i, node);
            }
        }
        // every global node belongs to exactly one rank, so the sum assembles the field
        self.transport.sum(&mut blob[4..]);
        blob
    }

    /// Load this rank's part of the fluid from a restart blob written by `restart_blob`.
    pub fn restore(&mut self, blob: &[f64]) -> Result<(), String> {
        let g = &self.fluid.grid;
        let [nx, ny, nz] = g.global;
        let n = nx * ny * nz;
        if blob.len() != 4 + Q * n || blob[..3] != [nx as f64, ny as f64, nz as f64] {
            return Err(format!(
                "fix lb/spinner: the restart file's fluid ({} x {} x {} nodes) does not fit this lattice ({nx} x {ny} x {nz})",
                blob.first().copied().unwrap_or(0.0),
                blob.get(1).copied().unwrap_or(0.0),
                blob.get(2).copied().unwrap_or(0.0)
            ));
        }
        let body = &blob[4..];
        let stride = self.fluid.f.n_nodes;
        for (x, y, z, node) in g.interior() {
            let (gx, gy) = g.global_xy(x, y);
            let global = (z * ny + gy) * nx + gx;
            for i in 0..Q {
                self.fluid.f.data[i * stride + node] = body[i * n + global];
            }
        }
        self.fluid.steps = blob[3] as u64;
        Ok(())
    }

    /// Totals over the whole fluid (all ranks), lattice units.
    pub fn summary(&self) -> FluidSummary {
        let local = summarize(&self.fluid.grid, &self.fluid.f, &self.fluid.collision);
        let mut sums = [local.mass, local.kinetic_energy];
        self.transport.sum(&mut sums);
        let mut max = [local.max_speed];
        self.transport.max(&mut max);
        FluidSummary { mass: sums[0], kinetic_energy: sums[1], max_speed: max[0] }
    }

    fn load_spheres(&mut self, spheres: &Spheres) {
        let (dx, dt) = (self.units.dx, self.units.dt_lb);
        self.lattice_spheres.clear();
        self.centres.clear();
        for j in 0..spheres.len() {
            let x = spheres.position(j);
            let v = spheres.velocity(j);
            let w = spheres.angular_velocity(j);
            let centre = [0, 1, 2].map(|k| (x[k] - self.lo[k]) / dx);
            self.lattice_spheres.push(LatticeSphere {
                centre,
                radius: spheres.radius[j] / dx,
                velocity: v.map(|c| c * dt / dx),
                omega: w.map(|c| c * dt),
            });
            self.centres.push(centre);
        }
    }
}

impl HydroCoupling for LbCoupling {
    fn couple(&mut self, spheres: &Spheres, loads: &mut SphereLoads) -> Result<(), String> {
        self.load_spheres(spheres);
        self.fluid.map(&self.lattice_spheres);
        if self.fluid.steps == 0 {
            self.fluid.equilibrate_solid_nodes();
        }
        self.fluid.step(self.transport.as_mut())?;
        let momentum = self.fluid.sphere_momentum(&self.centres);
        for (j, m) in momentum.iter().enumerate() {
            let (f, t) = to_lammps_units(m, &self.units);
            loads.force[3 * j..3 * j + 3].copy_from_slice(&f);
            loads.torque[3 * j..3 * j + 3].copy_from_slice(&t);
        }
        Ok(())
    }
}
