//! Instruction counts of the sweep for valgrind (`valgrind --tool=callgrind`): `steps` sweeps of
//! an `n x n x 12` lattice, with or without spheres (d = 4 dx, phi = 0.4 on a square grid of
//! sites, jittered), in double or single storage.
//!
//!   cargo run --release --example sweep_cost -- N STEPS spheres|fluid double|single

use lbspinner::decomposition::LocalTransport;
use lbspinner::fluid::{Collision, LbFluid};
use lbspinner::lattice::{Grid, Precision, ZBoundary};
use lbspinner::psm::{LatticeSphere, SolidOperator, Weighting};

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let usage = "usage: sweep_cost N STEPS spheres|fluid double|single";
    let n: usize = args.get(1).and_then(|a| a.parse().ok()).expect(usage);
    let steps: usize = args.get(2).and_then(|a| a.parse().ok()).expect(usage);
    let with_spheres = args.get(3).map(String::as_str) == Some("spheres");
    let precision =
        if args.get(4).map(String::as_str) == Some("single") { Precision::Single } else { Precision::Double };
    let collision = Collision {
        tau: 0.68,
        body_force: [0.0; 3],
        solid: SolidOperator::Superposition,
        weighting: Weighting::SolidFraction,
    };
    let grid = Grid::single([n, n, 12], ZBoundary::Walls { top_velocity: [0.0; 2] });
    let mut fluid = LbFluid::with_precision(grid, collision, precision);
    // sites 5.6 dx apart: pi 2^2 / 5.6^2 = 0.40
    let mut spheres = Vec::new();
    let sites = (n as f64 / 5.6) as usize;
    for i in 0..sites * sites * with_spheres as usize {
        let (a, b) = ((i % sites) as f64, (i / sites) as f64);
        let jitter = 0.3 * ((i * 7919 % 13) as f64 / 13.0 - 0.5);
        spheres.push(LatticeSphere {
            centre: [5.6 * a + 2.8 + jitter, 5.6 * b + 2.8 - jitter, 2.0],
            radius: 2.0,
            velocity: [0.0; 3],
            omega: [0.0, 0.0, -3.75e-4],
        });
    }
    fluid.map(&spheres);
    let mut t = LocalTransport;
    for _ in 0..steps {
        fluid.step(&mut t).unwrap();
    }
    println!("{} covered nodes of {}; sweep {:.3} s", fluid.solids.covered_nodes(), n * n * 12, fluid.sweep_seconds);
}
