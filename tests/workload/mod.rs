//! Reproducible workloads for the benchmark and the examples: a xorshift random stream and the
//! paper's monolayer of spheres (random sequential addition), so `lb_bench`, `map_bench` and the
//! tests measure the same configurations. Not part of the library: the tests include it as
//! `mod workload`, the examples and `lb_bench` by path (each uses a part of it).
#![allow(dead_code)]

use lbspinner::psm::LatticeSphere;
pub use lbspinner::random::XorShift;

/// Random non-overlapping spheres of radius `r` (lattice units) at z = r above the wall,
/// area fraction `phi` of an `nx` x `ny` periodic plane, by random sequential addition with a
/// cell list; each spins at -3.75e-4 rad per step about z (Re 0.1 at d = 4 dx, tau 0.68).
pub fn random_monolayer(nx: usize, ny: usize, r: f64, phi: f64, seed: u64) -> Vec<LatticeSphere> {
    let count = (phi * (nx * ny) as f64 / (std::f64::consts::PI * r * r)).round() as usize;
    let mut rand = XorShift::new(seed);
    let cell = 2.0 * r;
    let (cx, cy) = ((nx as f64 / cell) as usize, (ny as f64 / cell) as usize);
    let mut cells: Vec<Vec<usize>> = vec![Vec::new(); cx * cy];
    let mut out: Vec<LatticeSphere> = Vec::with_capacity(count);
    let mut tries = 0usize;
    while out.len() < count && tries < 200 * count {
        tries += 1;
        let p = [rand.next_f64() * nx as f64, rand.next_f64() * ny as f64];
        let (ix, iy) = ((p[0] / cell) as usize % cx, (p[1] / cell) as usize % cy);
        let free = [cx - 1, 0, 1].iter().all(|&dx| {
            [cy - 1, 0, 1].iter().all(|&dy| {
                cells[((ix + dx) % cx) * cy + (iy + dy) % cy].iter().all(|&j| {
                    let q = out[j].centre;
                    let (ddx, ddy) = ((p[0] - q[0]).abs(), (p[1] - q[1]).abs());
                    let (ddx, ddy) = (ddx.min(nx as f64 - ddx), ddy.min(ny as f64 - ddy));
                    ddx * ddx + ddy * ddy >= 4.0 * r * r
                })
            })
        });
        if free {
            cells[ix * cy + iy].push(out.len());
            out.push(LatticeSphere {
                centre: [p[0], p[1], r],
                radius: r,
                velocity: [0.0; 3],
                omega: [0.0, 0.0, -3.75e-4],
            });
        }
    }
    out
}

/// A gel-like monolayer: chains of touching spheres of radius `r` along x (centres 2 r apart,
/// so each sphere has two contacts and shares the nodes around them with its neighbours), the
/// chains 4 r apart in y (area fraction pi / 8 = 0.39), each chain at a random sub-lattice
/// offset in x and y, at z = r above the wall, spinning as `random_monolayer`'s. For `nx` and
/// `ny` multiples of 2 r and 4 r (periodic).
pub fn touching_chains(nx: usize, ny: usize, r: f64, seed: u64) -> Vec<LatticeSphere> {
    let mut rand = XorShift::new(seed);
    let (per_chain, chains) = ((nx as f64 / (2.0 * r)) as usize, (ny as f64 / (4.0 * r)) as usize);
    let mut out = Vec::with_capacity(per_chain * chains);
    for c in 0..chains {
        let (x0, y) = (rand.next_f64(), (c as f64 + 0.5) * 4.0 * r + rand.next_f64());
        for k in 0..per_chain {
            out.push(LatticeSphere {
                centre: [x0 + k as f64 * 2.0 * r, y, r],
                radius: r,
                velocity: [0.0; 3],
                omega: [0.0, 0.0, -3.75e-4],
            });
        }
    }
    out
}

/// A sphere of d = 4 dx between walls (24 x 24 x 12 nodes, tau = 0.68) translating along x at
/// `speed` dx per step and turning about z at 1e-3 rad per step, mapped with `tolerance`: its
/// drag F_x and torque T_z averaged over the second half of `steps`, and the fraction of those
/// steps on which it was mapped again (examples/map_tolerance.rs, tests/map_tolerance.rs).
pub fn moving_sphere_loads(tolerance: f64, steps: usize, speed: f64) -> (f64, f64, f64) {
    use lbspinner::decomposition::LocalTransport;
    use lbspinner::fluid::{Collision, LbFluid};
    use lbspinner::lattice::{Grid, ZBoundary};
    use lbspinner::psm::{SolidOperator, Weighting};
    let collision = Collision {
        tau: 0.68,
        body_force: [0.0; 3],
        solid: SolidOperator::Superposition,
        weighting: Weighting::SolidFraction,
    };
    let grid = Grid::single([24, 24, 12], ZBoundary::Walls { top_velocity: [0.0; 2] });
    let mut fluid = LbFluid::new(grid, collision);
    fluid.solids.set_map_tolerance(tolerance);
    let mut sphere =
        LatticeSphere { centre: [8.3, 12.1, 6.0], radius: 2.0, velocity: [speed, 0.0, 0.0], omega: [0.0, 0.0, 1e-3] };
    let mut t = LocalTransport;
    let (mut f_sum, mut t_sum, mut n, mut remapped) = (0.0, 0.0, 0usize, 0usize);
    for step in 0..steps {
        fluid.map(&[sphere]);
        if step == 0 {
            fluid.equilibrate_solid_nodes();
        }
        fluid.step(&mut t).expect("a stable fluid");
        let m = fluid.sphere_momentum()[0];
        if step >= steps / 2 {
            f_sum += m.force[0];
            t_sum += m.torque[2];
            n += 1;
            remapped += fluid.solids.remapped;
        }
        sphere.centre[0] += speed;
    }
    (f_sum / n as f64, t_sum / n as f64, remapped as f64 / n as f64)
}

/// A steady load measured against tau (examples/tau_scan.rs, tests/tau_dependence.rs): one
/// sphere of diameter `d` dx held at a lattice cell corner, in lattice units at Reynolds
/// number 0.01 (the drive scales with nu, so every tau runs the same Stokes flow).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TauCase {
    /// The lone spinner: turning about z on the bottom wall (centre at z = d/2, gap 0), walls at
    /// z = 0 and 3 d, periodic 4 d x 4 d in x and y (the protocol inputs' slit). The load is
    /// alpha = T / (pi eta d^3 omega), against Jeffery's 1.2021 at contact (continuum; the
    /// second wall and the images change it by about 0.1%).
    SpinAtWall,
    /// Turning about z in a periodic cube of side 4 d: T / (8 pi eta a^3 omega) against Hofmann
    /// et al.'s 1 / (1 - phi - 1.95708 phi^(10/3)), phi = pi / 384.
    SpinPeriodic,
    /// Held in a periodic cube of side 4 d, in a flow along x: the drag factor
    /// K = F / (6 pi eta a <u>), <u> the mean velocity over the cube, against Sangani &
    /// Acrivos's 1.5304 (chi = 0.25). The fluid starts at <u> and a body force puts back each
    /// step the momentum the sphere took in the last (a fixed force would relax <u> over
    /// N / (6 pi eta a K), some 20 viscous times a^2 / nu).
    DragPeriodic,
}

impl TauCase {
    pub const ALL: [TauCase; 3] = [TauCase::SpinAtWall, TauCase::SpinPeriodic, TauCase::DragPeriodic];

    /// A short name for tables and CSV columns.
    pub fn name(self) -> &'static str {
        match self {
            TauCase::SpinAtWall => "spin_wall",
            TauCase::SpinPeriodic => "spin_periodic",
            TauCase::DragPeriodic => "drag_periodic",
        }
    }

    /// The tau-independent (continuum) value the load is compared with.
    pub fn reference(self) -> f64 {
        match self {
            TauCase::SpinAtWall => 1.2021,
            TauCase::SpinPeriodic => {
                let phi = std::f64::consts::PI / 384.0;
                1.0 / (1.0 - phi - 1.95708 * phi.powf(10.0 / 3.0))
            }
            TauCase::DragPeriodic => 1.5304,
        }
    }
}

/// The steady load of a [`TauCase`], how long it took and whether it settled.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SteadyLoad {
    /// The dimensionless load (alpha, T / T_Stokes or K).
    pub value: f64,
    /// value / reference - 1.
    pub error: f64,
    pub steps: usize,
    /// The viscous time a^2 / nu in LB steps, the window of the steadiness check.
    pub window: usize,
    /// Whether the load changed by less than `TAU_SCAN_STEADY` relative over the last two
    /// windows (else the run hit `max_steps`).
    pub steady: bool,
}

/// Relative change of the load over one viscous time a^2 / nu below which it is steady.
pub const TAU_SCAN_STEADY: f64 = 1e-4;

/// Measure a [`TauCase`] at `tau` with `weighting` (superposition operator) for a sphere of `d`
/// dx, stepping until the load changes by less than [`TAU_SCAN_STEADY`] relative over each of
/// two consecutive viscous times a^2 / nu (at least 50 steps), or `max_steps`.
pub fn tau_case_load(
    case: TauCase,
    tau: f64,
    weighting: lbspinner::psm::Weighting,
    d: usize,
    max_steps: usize,
) -> SteadyLoad {
    use lbspinner::decomposition::LocalTransport;
    use lbspinner::fluid::{velocity_field, Collision, LbFluid};
    use lbspinner::lattice::{Grid, ZBoundary};
    use lbspinner::psm::SolidOperator;
    use std::f64::consts::PI;
    const REYNOLDS: f64 = 0.01;
    let (a, nu) = (d as f64 / 2.0, (tau - 0.5) / 3.0);
    let side = 4 * d;
    let (n, z_boundary, centre_z) = match case {
        TauCase::SpinAtWall => ([side, side, 3 * d], ZBoundary::Walls { top_velocity: [0.0; 2] }, a),
        _ => ([side; 3], ZBoundary::Periodic, side as f64 / 2.0),
    };
    let omega = REYNOLDS * nu / (a * a);
    let collision = Collision { tau, body_force: [0.0; 3], solid: SolidOperator::Superposition, weighting };
    let mut fluid = LbFluid::new(Grid::single(n, z_boundary), collision);
    let drag = case == TauCase::DragPeriodic;
    let spin = if drag { 0.0 } else { omega };
    if drag {
        let u = [REYNOLDS * nu / d as f64, 0.0, 0.0];
        for (_, _, _, node) in fluid.grid.clone().interior() {
            fluid.f.set_equilibrium(node, 1.0, u);
        }
    }
    let nodes = (n[0] * n[1] * n[2]) as f64;
    let c = side as f64 / 2.0;
    let sphere = LatticeSphere { centre: [c, c, centre_z], radius: a, velocity: [0.0; 3], omega: [0.0, 0.0, spin] };
    fluid.map(&[sphere]);
    fluid.equilibrate_solid_nodes();
    let window = ((a * a / nu).ceil() as usize).max(50);
    let mut t = LocalTransport;
    let (mut last, mut calm, mut steps) = (f64::NAN, 0, 0);
    let mut value = f64::NAN;
    while steps < max_steps && calm < 2 {
        for _ in 0..window {
            fluid.step(&mut t).expect("a stable fluid");
            if drag {
                fluid.collision.body_force[0] = fluid.sphere_momentum()[0].force[0] / nodes;
            }
        }
        steps += window;
        let m = fluid.sphere_momentum()[0];
        value = match case {
            TauCase::SpinAtWall => -m.torque[2] / (PI * nu * (2.0 * a).powi(3) * omega),
            TauCase::SpinPeriodic => -m.torque[2] / (8.0 * PI * nu * a.powi(3) * omega),
            TauCase::DragPeriodic => {
                let field = velocity_field(&fluid.grid, &fluid.f, &fluid.collision);
                let mean = field.iter().map(|(_, v)| v[0]).sum::<f64>() / field.len() as f64;
                m.force[0] / (6.0 * PI * nu * a * mean)
            }
        };
        calm = if ((value - last) / value).abs() < TAU_SCAN_STEADY { calm + 1 } else { 0 };
        last = value;
    }
    SteadyLoad { value, error: value / case.reference() - 1.0, steps, window, steady: calm >= 2 }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_monolayer_has_its_area_fraction_and_no_overlaps() {
        let spheres = random_monolayer(60, 60, 2.0, 0.4, 12345);
        let phi = spheres.len() as f64 * std::f64::consts::PI * 4.0 / 3600.0;
        assert!((phi - 0.4).abs() < 0.01, "phi {phi}");
        for (a, s) in spheres.iter().enumerate() {
            for t in &spheres[a + 1..] {
                let d = |k: usize| {
                    let v = (s.centre[k] - t.centre[k]).abs();
                    v.min(60.0 - v)
                };
                assert!(d(0).hypot(d(1)) >= 4.0 - 1e-12);
            }
        }
        let mut x = XorShift::new(7);
        assert!((0..1000).map(|_| x.next_f64()).all(|v| (0.0..1.0).contains(&v)));
    }
}
