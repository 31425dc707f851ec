//! `model lb`: the lattice-Boltzmann fluid with partially saturated cells, coupled to LAMMPS's
//! spheres. Per coupling call (one LB step): spheres to lattice units, map, halo exchange and
//! sweep, momentum exchange back to LAMMPS units, then one collective check that the step is
//! sound (the fluid stable, every load finite) so that all ranks stop together if it is not.

use super::held::HeldParts;
use super::{HydroCoupling, SphereLoads, Spheres};
use crate::decomposition::Transport;
use crate::error::{exact, fmt_g, Error, Result};
use crate::fluid::{summarize, Collision, FluidSummary, LbFluid, Unstable, MAX_LATTICE_MACH};
use crate::io::restart::{check_fluid, FluidConstants, RecordHeader, HEADER_LEN};
use crate::io::{gather_planes, interpolate_plane, write_slice_csv, write_vtk};
use crate::lattice::{Grid, Precision, Q, W};
use crate::params::FixParams;
use crate::psm::LatticeSphere;
use crate::timing::RunTimes;
use crate::units::{LatticeUnits, CS_LATTICE};

pub struct LbCoupling {
    fluid: LbFluid,
    units: LatticeUnits,
    /// Box lower corner (length): the lattice origin.
    lo: [f64; 3],
    transport: Box<dyn Transport>,
    lattice_spheres: Vec<LatticeSphere>,
    /// `held_loads` (the pieces of the entries it cuts), and the held part of each entry of the
    /// last coupling call (LAMMPS units, 3 values each; `held_loads partial` only).
    parts: HeldParts,
    held_force: Vec<f64>,
    held_torque: Vec<f64>,
    /// Seconds mapping the spheres and summing their loads, accumulated over calls.
    map_seconds: f64,
    /// Of those, the seconds of the calls that assembled the whole solid field (how many:
    /// `SolidField::assemblies`).
    full_map_seconds: f64,
    forces_seconds: f64,
}

impl LbCoupling {
    pub fn new(
        params: &FixParams,
        units: LatticeUnits,
        lo: [f64; 3],
        grid: Grid,
        transport: Box<dyn Transport>,
    ) -> Result<LbCoupling> {
        let parts = HeldParts::new(params.held_loads, [units.nodes[0], units.nodes[1]])?;
        let collision =
            Collision { tau: units.tau, body_force: [0.0; 3], solid: params.solid, weighting: params.weighting };
        let mut fluid = LbFluid::with_precision(grid, collision, params.precision);
        fluid.set_arithmetic(params.arithmetic)?;
        fluid.solids.set_map_tolerance(params.map_tolerance);
        Ok(LbCoupling {
            fluid,
            units,
            lo,
            transport,
            lattice_spheres: Vec::new(),
            parts,
            held_force: Vec::new(),
            held_torque: Vec::new(),
            map_seconds: 0.0,
            full_map_seconds: 0.0,
            forces_seconds: 0.0,
        })
    }

    /// Totals over the whole fluid (all ranks), lattice units.
    fn summary(&self) -> FluidSummary {
        let local = summarize(&self.fluid.grid, &self.fluid.f, &self.fluid.collision);
        let mut sums = [local.mass, local.kinetic_energy];
        self.transport.sum(&mut sums);
        let mut max = [local.max_speed];
        self.transport.max(&mut max);
        FluidSummary { mass: sums[0], kinetic_energy: sums[1], max_speed: max[0] }
    }

    /// The entries in lattice units, and with `held_loads partial` on a virtual grid the
    /// pieces of those its blocks cut (`HeldParts::split`).
    fn load_spheres(&mut self, spheres: &Spheres) {
        self.lattice_spheres.clear();
        for j in 0..spheres.len() {
            let s = self.units.sphere_to_lattice(
                self.lo,
                spheres.position(j),
                spheres.radius[j],
                spheres.velocity(j),
                spheres.angular_velocity(j),
            );
            self.lattice_spheres.push(s);
        }
        self.parts.split(spheres.n_owned, &mut self.lattice_spheres);
    }

    /// What is wrong with this rank's step, if anything: an unstable node, an owned sphere
    /// less than 2 dx across, or a sphere entry whose load is not finite.
    fn fault(&self, step: i64, unstable: Option<Unstable>, spheres: &Spheres, loads: &SphereLoads) -> Option<String> {
        if let Some(u) = unstable {
            let [i, j, k] = u.node;
            let dx = self.units.dx;
            return Some(format!(
                "fluid is unstable at step {step}: node (i, j, k) = ({i}, {j}, {k}) at (x, y, z) = ({}, {}, {}) has \
                 lattice density {} and speed {} (Mach {}; the limit is {MAX_LATTICE_MACH}): \
                 reduce the timestep, nevery or the forcing",
                fmt_g(self.lo[0] + (i as f64 + 0.5) * dx),
                fmt_g(self.lo[1] + (j as f64 + 0.5) * dx),
                fmt_g(self.lo[2] + (k as f64 + 0.5) * dx),
                fmt_g(u.density),
                fmt_g(u.speed),
                fmt_g(u.speed / CS_LATTICE),
            ));
        }
        // spheres may shrink during a run (fix adapt): the lattice resolves them down to 2 dx
        let dx = self.units.dx;
        if let Some(j) = (0..spheres.n_owned).find(|&j| spheres.radius[j] < dx) {
            return Some(format!(
                "sphere {} is {} across at step {step}, less than 2 dx = {} (fix lb/spinner needs spheres of \
                 at least 2 dx across; did fix adapt or set shrink it?)",
                spheres.tag[j],
                exact(2.0 * spheres.radius[j]),
                exact(2.0 * dx)
            ));
        }
        let bad = (0..spheres.len()).find(|&j| {
            loads.force[3 * j..3 * j + 3].iter().chain(&loads.torque[3 * j..3 * j + 3]).any(|v| !v.is_finite())
        })?;
        let f = &loads.force[3 * bad..3 * bad + 3];
        let t = &loads.torque[3 * bad..3 * bad + 3];
        Some(format!(
            "hydrodynamic load on sphere {} is not finite at step {step}: force ({}, {}, {}), torque ({}, {}, {})",
            spheres.tag[bad],
            fmt_g(f[0]),
            fmt_g(f[1]),
            fmt_g(f[2]),
            fmt_g(t[0]),
            fmt_g(t[1]),
            fmt_g(t[2])
        ))
    }
}

impl HydroCoupling for LbCoupling {
    fn couple(&mut self, step: i64, spheres: &Spheres, loads: &mut SphereLoads) -> Result<()> {
        let start = std::time::Instant::now();
        self.load_spheres(spheres);
        let assemblies = self.fluid.solids.assemblies;
        self.fluid.map_clipped(&self.lattice_spheres, self.parts.clips());
        if self.fluid.steps == 0 {
            self.fluid.equilibrate_solid_nodes();
        }
        let seconds = start.elapsed().as_secs_f64();
        self.map_seconds += seconds;
        if self.fluid.solids.assemblies > assemblies {
            self.full_map_seconds += seconds;
        }
        let unstable = self.fluid.step(self.transport.as_mut())?;
        let start = std::time::Instant::now();
        let momentum = self.fluid.sphere_momentum();
        debug_assert_eq!(momentum.len(), self.lattice_spheres.len());
        let partial = self.parts.is_partial();
        let held = if partial { 3 * spheres.len() } else { 0 };
        self.held_force.resize(held, 0.0);
        self.held_torque.resize(held, 0.0);
        for j in 0..spheres.len() {
            let (f, t) = self.units.loads_to_lammps(&self.parts.whole(j, &momentum));
            loads.force[3 * j..3 * j + 3].copy_from_slice(&f);
            loads.torque[3 * j..3 * j + 3].copy_from_slice(&t);
            if partial {
                let (f, t) = self.units.loads_to_lammps(&self.parts.held(j, &momentum));
                self.held_force[3 * j..3 * j + 3].copy_from_slice(&f);
                self.held_torque[3 * j..3 * j + 3].copy_from_slice(&t);
            }
        }
        let local = self.fault(step, unstable, spheres, loads);
        let agreed = self.transport.agree_on_fault(local);
        self.forces_seconds += start.elapsed().as_secs_f64();
        match agreed {
            Some(message) => Err(Error::Run(message)),
            None => Ok(()),
        }
    }

    fn has_fluid(&self) -> bool {
        true
    }

    fn lb_time_step(&self) -> Option<f64> {
        Some(self.units.dt_lb)
    }

    fn add_phase_times(&self, t: &mut RunTimes) {
        t.map = self.map_seconds;
        (t.full_maps, t.full_map) = (self.fluid.solids.assemblies, self.full_map_seconds);
        t.halo = self.fluid.halo_seconds;
        t.sweep = self.fluid.sweep_seconds;
        t.forces = self.forces_seconds;
    }

    fn fluid_totals(&self) -> (f64, f64, f64, f64) {
        self.units.totals_to_lammps(&self.summary())
    }

    fn restart_planes(&self) -> usize {
        self.fluid.grid.global[2]
    }

    /// The held part of each entry's load from the last coupling call (`held_loads partial`),
    /// into `force` and `torque`, 3 values per entry; ghosts' parts are summed onto their owners
    /// by the caller, as the whole loads.
    fn held_part(&self, force: &mut [f64], torque: &mut [f64]) -> Result<()> {
        if force.len() != self.held_force.len() || torque.len() != self.held_torque.len() {
            return Err(Error::Internal(format!(
                "held loads of {} entries asked into arrays of {}/{} values",
                self.held_force.len() / 3,
                force.len(),
                torque.len()
            )));
        }
        force.copy_from_slice(&self.held_force);
        torque.copy_from_slice(&self.held_torque);
        Ok(())
    }

    /// Bytes of the fluid on this rank.
    fn memory_bytes(&self) -> usize {
        self.fluid.memory_bytes()
    }

    /// Write the slice and VTK outputs due at `step` (collective; rank 0 writes).
    fn write_outputs(&self, step: i64, params: &FixParams) -> Result<()> {
        let time = step as f64 * self.units.dt_lb / params.nevery as f64;
        let (dx, nz) = (self.units.dx, self.fluid.grid.n[2]);
        if let Some(out) = &params.output {
            if step % out.every as i64 == 0 {
                // linear interpolation between the two lattice planes around z (nodes at (k + 1/2) dx)
                let s = ((out.z - self.lo[2]) / dx - 0.5).clamp(0.0, (nz - 1) as f64);
                let k = (s.floor() as usize).min(nz.saturating_sub(2));
                let planes = gather_planes(&self.fluid, &self.units, self.transport.as_ref(), k, (k + 2).min(nz));
                if let Some(planes) = planes {
                    let plane = interpolate_plane(&planes, s - k as f64);
                    write_slice_csv(&format!("{}.{step}.csv", out.prefix), &plane, self.lo, out.z, dx, step, time)?;
                }
            }
        }
        if let Some(out) = &params.vtk {
            if step % out.every as i64 == 0 {
                if let Some(planes) = gather_planes(&self.fluid, &self.units, self.transport.as_ref(), 0, nz) {
                    write_vtk(&format!("{}.{step}.vtk", out.prefix), &planes, self.lo, dx, step)?;
                }
            }
        }
        Ok(())
    }

    /// The restart header of this fluid (see `io::restart`).
    fn restart_header(&self, last_coupled: Option<i64>) -> RecordHeader {
        RecordHeader {
            has_fluid: true,
            precision: self.fluid.f.precision(),
            last_coupled,
            dt_lb: self.units.dt_lb,
            nodes: self.fluid.grid.global,
            lb_steps: self.fluid.steps,
            constants: true,
        }
    }

    /// The fluid's constants for the restart record (after its checksum).
    fn restart_constants(&self) -> Option<FluidConstants> {
        Some(FluidConstants { density: self.units.density, tau: self.units.tau })
    }

    /// The stored populations of global plane `z`, direction by direction, x fastest, on rank 0
    /// (collective; `None` on the other ranks). One plane at a time keeps a restart write
    /// near each rank's own sub-grid in memory.
    fn restart_plane(&self, z: usize) -> Option<Vec<f64>> {
        let g = &self.fluid.grid;
        let (nx, ny) = (g.global[0], g.global[1]);
        let mut plane = vec![0.0; Q * nx * ny];
        for y in 1..=g.n[1] {
            for x in 1..=g.n[0] {
                let (gx, gy) = g.global_xy(x, y);
                let node = g.index(x, y, z);
                for i in 0..Q {
                    plane[(i * ny + gy) * nx + gx] = self.fluid.f.raw(i, node);
                }
            }
        }
        self.transport.sum_to_root(&mut plane);
        (self.transport.rank() == 0).then_some(plane)
    }

    /// Load this rank's part of the fluid from a whole restart record (checked here first).
    /// A record of the fix's own precision loads exactly; one of the other precision is
    /// converted (f_i = value + w_i from single, rounded to single from double). Returns the
    /// constants of the fluid that wrote it, where the record holds them.
    fn restore(&mut self, header: &RecordHeader, record: &[f64]) -> Result<Option<FluidConstants>> {
        let constants = check_fluid(header, record)?;
        let g = &self.fluid.grid;
        let [nx, ny, _] = g.global;
        let body = &record[HEADER_LEN..];
        let f = &mut self.fluid.f;
        let same = header.precision == f.precision();
        for (x, y, z, node) in g.interior() {
            let (gx, gy) = g.global_xy(x, y);
            for i in 0..Q {
                let value = body[((z * Q + i) * ny + gy) * nx + gx];
                match header.precision {
                    _ if same => f.set_raw(i, node, value),
                    Precision::Single => f.set(i, node, value + W[i]),
                    Precision::Double => f.set(i, node, value),
                }
            }
        }
        self.fluid.steps = header.lb_steps;
        Ok(constants)
    }

    /// The message of the lowest rank that has one, on every rank (collective).
    fn first_of_ranks(&self, local: Option<String>) -> Option<String> {
        self.transport.agree_on_fault(local)
    }

    /// Whether this is rank 0, which prints.
    fn is_root(&self) -> bool {
        self.transport.rank() == 0
    }

    /// The slowest rank's and the average of `values` (collective).
    fn slowest_and_average(&self, values: [f64; 6]) -> ([f64; 6], [f64; 6]) {
        let (mut max, mut sum) = (values, values);
        self.transport.max(&mut max);
        self.transport.sum(&mut sum);
        let ranks = self.transport.size() as f64;
        (max, sum.map(|v| v / ranks))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::decomposition::LocalTransport;
    use crate::lattice::ZBoundary;
    use crate::params::HeldLoads;

    fn coupling() -> LbCoupling {
        let params = FixParams { dx: 0.25, density: 1.0, viscosity: 1.0, nevery: 10, ..FixParams::default() };
        let units =
            LatticeUnits { dx: 0.25, dt_lb: 3.75e-3, nu_lattice: 0.06, tau: 0.68, density: 1.0, nodes: [12; 3] };
        let grid = Grid::single([12, 12, 12], ZBoundary::Walls { top_velocity: [0.0; 2] });
        LbCoupling::new(&params, units, [0.0; 3], grid, Box::new(LocalTransport)).unwrap()
    }

    fn couple(lb: &mut LbCoupling, v: [f64; 3]) -> Result<()> {
        let (x, w, r, tag) = ([1.5, 1.5, 1.5], [0.0; 3], [0.5], [7i64]);
        let spheres = Spheres::new(1, &x, &v, &w, &r, &tag).unwrap();
        let (mut f, mut t) = ([0.0; 3], [0.0; 3]);
        let mut loads = SphereLoads::new(1, &mut f, &mut t).unwrap();
        lb.couple(40, &spheres, &mut loads)
    }

    /// An LB coupling on a 32 x 16 x 12 lattice (8 x 4 x 3 with dx 0.25, walls in z) with
    /// `held_loads` as given.
    fn slab(held_loads: HeldLoads) -> LbCoupling {
        let params =
            FixParams { dx: 0.25, density: 1.0, viscosity: 1.0, nevery: 10, held_loads, ..FixParams::default() };
        let nodes = [32, 16, 12];
        let units = LatticeUnits { dx: 0.25, dt_lb: 3.75e-3, nu_lattice: 0.06, tau: 0.68, density: 1.0, nodes };
        let grid = Grid::single(nodes, ZBoundary::Walls { top_velocity: [0.0; 2] });
        LbCoupling::new(&params, units, [0.0; 3], grid, Box::new(LocalTransport)).unwrap()
    }

    /// `steps` LB steps of one spinner of diameter 1 at (x, y, 1), turning about -z and moving
    /// along +y at `vy`; its whole load and the held part after each.
    fn spin(lb: &mut LbCoupling, x: f64, y: f64, vy: f64, steps: i64) -> Vec<([f64; 6], [f64; 6])> {
        let (centre, v, w, r, tag) = ([x, y, 1.0], [0.0, vy, 0.0], [0.0, 0.0, -2.0], [0.5], [1i64]);
        let spheres = Spheres::new(1, &centre, &v, &w, &r, &tag).unwrap();
        (0..steps)
            .map(|step| {
                let (mut f, mut t) = ([0.0; 3], [0.0; 3]);
                let mut loads = SphereLoads::new(1, &mut f, &mut t).unwrap();
                lb.couple(step, &spheres, &mut loads).unwrap();
                let (mut hf, mut ht) = ([0.0; 3], [0.0; 3]);
                if lb.parts.is_partial() {
                    lb.held_part(&mut hf, &mut ht).unwrap();
                }
                ([f[0], f[1], f[2], t[0], t[1], t[2]], [hf[0], hf[1], hf[2], ht[0], ht[1], ht[2]])
            })
            .collect()
    }

    /// Away from every block edge, `partial` is `whole` to the bit, and holds all of it.
    #[test]
    fn partial_away_from_the_edges_is_whole_bitwise() {
        let whole = spin(&mut slab(HeldLoads::Whole), 2.0, 2.0, 0.2, 5);
        let partial = spin(&mut slab(HeldLoads::Partial(Some([2, 1]))), 2.0, 2.0, 0.2, 5);
        for ((w, _), (p, held)) in whole.iter().zip(&partial) {
            assert_eq!(w.map(f64::to_bits), p.map(f64::to_bits));
            assert_eq!(w.map(f64::to_bits), held.map(f64::to_bits));
        }
        assert!(whole[4].0[5] > 0.0, "the fluid resists the spin: {:?}", whole[4].0);
    }

    /// A spinner centred on the edge x = 16 dx of two blocks (owned by the block x >= 16 dx):
    /// the lattice is symmetric under a half turn about the sphere's vertical axis, which maps
    /// one half of the sphere onto the other, so the held half has half the torque and the
    /// in-plane force of the other half with the opposite sign, where the whole load has none.
    /// That spurious force is the azimuthal traction of a hemisphere, which in steady Stokes
    /// flow (traction 3 eta omega sin theta, torque 8 pi eta a^3 omega) is 3/8 of T/a; measured
    /// 0.385 of T/a here (walls, lattice) after 300 LB steps.
    #[test]
    fn a_spinner_cut_by_a_block_edge_holds_half_its_torque_and_a_spurious_force() {
        let whole = spin(&mut slab(HeldLoads::Whole), 4.0, 2.0, 0.0, 300);
        let partial = spin(&mut slab(HeldLoads::Partial(Some([2, 1]))), 4.0, 2.0, 0.0, 300);
        for ((w, _), (p, held)) in whole.iter().zip(&partial) {
            // the symmetries hold to 1.6e-14 of the torque at most over the 300 steps
            let scale = w[5].abs();
            for k in 0..6 {
                assert!((w[k] - p[k]).abs() <= 5e-14 * scale, "whole load, component {k}: {} vs {}", w[k], p[k]);
            }
            // the other half: whole - held; a half turn maps (F_x, F_y, T_z) onto (-F_x, -F_y, T_z)
            let rest: [f64; 6] = std::array::from_fn(|k| p[k] - held[k]);
            assert!((held[5] - rest[5]).abs() <= 5e-14 * scale, "torques {} and {}", held[5], rest[5]);
            for k in 0..2 {
                assert!((held[k] + rest[k]).abs() <= 5e-14 * scale, "forces {} and {}", held[k], rest[k]);
                assert!(p[k].abs() <= 5e-14 * scale, "the whole load has no in-plane force: {}", p[k]);
            }
        }
        // in the steady flow (300 LB steps, four viscous times a^2 / nu)
        let (p, held) = partial[partial.len() - 1];
        let ratio = held[0].hypot(held[1]) / (p[5] / 0.5);
        assert!((ratio - 0.375).abs() < 0.02, "spurious force: {ratio} of T/a, Stokes 3/8");
    }

    #[test]
    fn a_load_that_is_not_finite_names_the_sphere_and_step() {
        let mut lb = coupling();
        couple(&mut lb, [0.0; 3]).unwrap();
        let err = couple(&mut lb, [f64::NAN, 0.0, 0.0]).unwrap_err();
        assert!(matches!(err, Error::Run(_)), "{err:?}");
        assert!(err.to_string().contains("hydrodynamic load on sphere 7 is not finite at step 40"), "{err}");
    }

    #[test]
    fn a_sphere_that_shrank_below_2_dx_stops_the_run() {
        let mut lb = coupling();
        let (x, v, w, r, tag) = ([1.5, 1.5, 1.5], [0.0; 3], [0.0; 3], [0.2499], [9i64]);
        let spheres = Spheres::new(1, &x, &v, &w, &r, &tag).unwrap();
        let (mut f, mut t) = ([0.0; 3], [0.0; 3]);
        let mut loads = SphereLoads::new(1, &mut f, &mut t).unwrap();
        let err = lb.couple(70, &spheres, &mut loads).unwrap_err().to_string();
        assert!(err.contains("sphere 9 is 0.4998 across at step 70, less than 2 dx = 0.5"), "{err}");
    }

    #[test]
    fn an_unstable_node_is_located() {
        let mut lb = coupling();
        couple(&mut lb, [0.0; 3]).unwrap();
        let g = &lb.fluid.grid;
        let node = g.index(10, 4, 9); // global (9, 3, 9), far from the sphere
        for i in 0..Q {
            lb.fluid.f.set(i, node, f64::NAN);
        }
        let err = couple(&mut lb, [0.0; 3]).unwrap_err().to_string();
        // the first node in sweep order (rows z, y; then x) that pulls from the NaN node
        // (local 10, 4, 9) is local (10, 3, 8), through c = (0, -1, -1): global (9, 2, 8)
        assert!(err.contains("fluid is unstable at step 40: node (i, j, k) = (9, 2, 8)"), "{err}");
        assert!(err.contains("NaN"), "{err}");
    }
}
