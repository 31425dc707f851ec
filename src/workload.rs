//! Reproducible workloads for the benchmark and the examples: a xorshift random stream and the
//! paper's monolayer of spheres (random sequential addition), so `lb_bench`, `map_bench` and the
//! tests measure the same configurations.

use crate::psm::LatticeSphere;
pub use crate::random::XorShift;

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

/// A sphere of d = 4 dx between walls (24 x 24 x 12 nodes, tau = 0.68) translating along x at
/// `speed` dx per step and turning about z at 1e-3 rad per step, mapped with `tolerance`: its
/// drag F_x and torque T_z averaged over the second half of `steps`, and the fraction of those
/// steps on which it was mapped again (examples/map_tolerance.rs, tests/map_tolerance.rs).
pub fn moving_sphere_loads(tolerance: f64, steps: usize, speed: f64) -> (f64, f64, f64) {
    use crate::decomposition::LocalTransport;
    use crate::fluid::{Collision, LbFluid};
    use crate::lattice::{Grid, ZBoundary};
    use crate::psm::{SolidOperator, Weighting};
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
