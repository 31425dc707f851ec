//! `map_tolerance`: what the mapping tolerance does to the loads on a moving sphere. A sphere of
//! d = 4 dx between walls (24 x 24 x 12 nodes, tau = 0.68) translates along x at U and turns
//! about z at omega; the drag F_x and torque T_z are averaged over the last half of the run
//! (the sphere crosses 4 lattice cells there), for several tolerances, against tolerance 0.
//!
//!   cargo run --release --example map_tolerance [-- STEPS U]

use lbspinner::decomposition::LocalTransport;
use lbspinner::fluid::{Collision, LbFluid};
use lbspinner::lattice::{Grid, ZBoundary};
use lbspinner::psm::{LatticeSphere, SolidOperator, Weighting};

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let steps: usize = args.first().map_or(8000, |a| a.parse().expect("STEPS"));
    let speed: f64 = args.get(1).map_or(1e-3, |a| a.parse().expect("U"));
    let omega = 1e-3;
    let collision = Collision {
        tau: 0.68,
        body_force: [0.0; 3],
        solid: SolidOperator::Superposition,
        weighting: Weighting::SolidFraction,
    };
    println!("sphere d = 4 dx, U = {speed} dx/step along x, omega = {omega} rad/step about z, {steps} steps");
    let mut reference: Option<(f64, f64)> = None;
    for tolerance in [0.0, 0.01, 0.02, 0.05, 0.1] {
        let grid = Grid::single([24, 24, 12], ZBoundary::Walls { top_velocity: [0.0; 2] });
        let mut fluid = LbFluid::new(grid, collision);
        fluid.solids.set_map_tolerance(tolerance);
        let mut sphere = LatticeSphere {
            centre: [8.3, 12.1, 6.0],
            radius: 2.0,
            velocity: [speed, 0.0, 0.0],
            omega: [0.0, 0.0, omega],
        };
        let mut t = LocalTransport;
        let (mut f_sum, mut t_sum, mut n, mut remapped, mut f_min, mut f_max) =
            (0.0, 0.0, 0, 0, f64::INFINITY, f64::NEG_INFINITY);
        for step in 0..steps {
            fluid.map(&[sphere]);
            if step == 0 {
                fluid.equilibrate_solid_nodes();
            }
            fluid.step(&mut t).unwrap();
            let m = fluid.sphere_momentum()[0];
            if step >= steps / 2 {
                f_sum += m.force[0];
                t_sum += m.torque[2];
                f_min = f_min.min(m.force[0]);
                f_max = f_max.max(m.force[0]);
                n += 1;
                remapped += fluid.solids.remapped;
            }
            sphere.centre[0] += speed;
        }
        let (f, torque) = (f_sum / n as f64, t_sum / n as f64);
        let (f0, t0) = *reference.get_or_insert((f, torque));
        println!(
            "tolerance {tolerance:5.2} dx: <F_x> = {f:.6e} ({:+.2e} relative), <T_z> = {torque:.6e} ({:+.2e} relative), F_x over the window {f_min:.4e} to {f_max:.4e}, mapped again on {:.1}% of the steps",
            f / f0 - 1.0,
            torque / t0 - 1.0,
            100.0 * remapped as f64 / n as f64
        );
    }
}
