//! Wall-clock ns per node of the plain sweep on one thread, for lattices from cache-resident to
//! the paper's, in each precision: separates the kernel's compute cost from memory traffic.
//!
//!   RAYON_NUM_THREADS=1 cargo run --release --example sweep_time

use lbspinner::fluid::{stream_collide_with, Collision, Isa, LbFluid, RowKernel};
use lbspinner::lattice::{Grid, Precision, ZBoundary};
use lbspinner::psm::{SolidOperator, Weighting};
use std::time::Instant;

fn main() {
    let collision = Collision {
        tau: 0.68,
        body_force: [0.0; 3],
        solid: SolidOperator::Superposition,
        weighting: Weighting::SolidFraction,
    };
    let all = [[128, 2, 4], [480, 48, 12], [480, 480, 12]];
    let which: Vec<usize> = std::env::args().skip(1).filter_map(|a| a.parse().ok()).collect();
    for (k, &size) in all.iter().enumerate() {
        if !which.is_empty() && !which.contains(&k) {
            continue;
        }
        let grid = Grid::single(size, ZBoundary::Walls { top_velocity: [0.0; 2] });
        let nodes = grid.n_interior() as f64;
        let reps = std::env::var("REPS").ok().and_then(|r| r.parse().ok()).unwrap_or((2e8 / nodes) as usize);
        let solids = lbspinner::psm::SolidField::empty(grid.n_nodes());
        for precision in [Precision::Double, Precision::Single] {
            let fluid = LbFluid::with_precision(grid.clone(), collision, precision);
            let (mut a, mut b) = (fluid.f.clone(), fluid.f.clone());
            for streaming in [false, true] {
                let kernel = RowKernel { isa: Isa::detect(), streaming };
                let mut best = f64::INFINITY;
                for _ in 0..reps.max(3) {
                    let t = Instant::now();
                    stream_collide_with(Some(kernel), &grid, &collision, &a, &mut b, &solids, &mut Default::default());
                    best = best.min(t.elapsed().as_secs_f64());
                    std::mem::swap(&mut a, &mut b);
                }
                println!(
                    "{size:?} {precision:?} streaming {streaming}: {:.1} ns per node, {:.1} MLUPS",
                    best / nodes * 1e9,
                    nodes / best / 1e6
                );
            }
        }
    }
}
