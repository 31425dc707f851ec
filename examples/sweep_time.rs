//! Wall-clock ns per node of the plain sweep on one thread, for lattices from cache-resident to
//! the paper's, in each precision: separates the kernel's compute cost from memory traffic.
//!
//!   RAYON_NUM_THREADS=1 cargo run --release --example sweep_time
//!   REPS=10 cargo run --release --example sweep_time -- spheres     (the paper's spheres)
//!   CHAINS=1 (`spheres` only): chains of touching spheres instead (`workload::touching_chains`,
//!     a gel's contacts: many nodes shared by two spheres)
//!   FAST=1: only the kernel of paper-size lattices (streaming stores and prefetching)
//!   LEAVE_OUT=0,1,3 (with `--features leave-out`, `spheres` only): beside each rep's sweeps, one
//!     that leaves out each set of parts (bits of `lbspinner::fluid::leave_out::part`), in turn;
//!     prints each set's best, as ns per covered node over the plain sweep (its results wrong)

#[path = "../tests/workload/mod.rs"]
mod workload;
use lbspinner::fluid::{stream_collide_with, Collision, LbFluid, RowKernel};
use lbspinner::lattice::{Arithmetic, Grid, Populations, Precision, ZBoundary};
use lbspinner::psm::{SolidOperator, Weighting};
use std::time::Instant;

/// The sweep of the paper's lattice with its 7334 spheres (d = 4 dx, phi = 0.4), spinning:
/// ns per node, per covered node the cost over the plain sweep, and the momentum sums of one
/// sweep (best of `SUM_REPS`, default `REPS`); beside each rep, a sweep leaving out each of
/// `sets` (`LEAVE_OUT`).
fn with_spheres(collision: &Collision, reps: usize, sets: &[u32]) {
    use lbspinner::psm::{MomentumExchange, SolidField};
    let size = [480, 480, 12];
    let grid = Grid::single(size, ZBoundary::Walls { top_velocity: [0.0; 2] });
    let mut spheres = if std::env::var("CHAINS").is_ok_and(|v| v == "1") {
        workload::touching_chains(size[0], size[1], 2.0, 12345)
    } else {
        workload::random_monolayer(size[0], size[1], 2.0, 0.4, 12345)
    };
    for s in &mut spheres {
        s.omega = [0.0, 0.0, 1e-3];
    }
    for precision in [Precision::Double, Precision::Single] {
        let mut fluid = LbFluid::with_precision(grid.clone(), *collision, precision);
        fluid.map(&spheres);
        let covered = fluid.solids.covered_nodes() as f64;
        {
            let (mut seq, mut total, mut prev) = (0, 0, usize::MAX - 1);
            for n in 0..grid.n_nodes() {
                if let Some(c) = fluid.solids.cover_of(n) {
                    total += 1;
                    if c == prev + 1 {
                        seq += 1;
                    }
                    prev = c;
                }
            }
            let shared = fluid.solids.covers().iter().filter(|c| c.count > 1).count();
            println!("covers in node order: {seq} of {total} follow the previous one; {shared} shared by spheres");
        }
        let empty = SolidField::empty(grid.n_nodes());
        let (mut a, mut b) = (Populations::at_rest(&grid, 1.0, precision), Populations::at_rest(&grid, 1.0, precision));
        let kernel = RowKernel::for_populations(a.bytes());
        // single precision in f32 arithmetic too, in turn with f64's
        let f32_kernel = RowKernel { arithmetic: Arithmetic::Single, ..kernel };
        let mut best = [f64::INFINITY; 2];
        let mut f32_best = [f64::INFINITY; 2];
        let mut exchanges = [MomentumExchange::default(), MomentumExchange::default()];
        let mut set_best = vec![f64::INFINITY; sets.len()];
        let mut set_exchanges: Vec<MomentumExchange> = sets.iter().map(|_| MomentumExchange::default()).collect();
        for _ in 0..reps {
            for (k, solids) in [&empty, &fluid.solids].into_iter().enumerate() {
                let t = Instant::now();
                stream_collide_with(Some(kernel), &grid, collision, &a, &mut b, solids, &mut exchanges[k]);
                best[k] = best[k].min(t.elapsed().as_secs_f64());
                std::mem::swap(&mut a, &mut b);
                if precision == Precision::Single {
                    let t = Instant::now();
                    let mut exchange = MomentumExchange::default();
                    stream_collide_with(Some(f32_kernel), &grid, collision, &a, &mut b, solids, &mut exchange);
                    f32_best[k] = f32_best[k].min(t.elapsed().as_secs_f64());
                    std::mem::swap(&mut a, &mut b);
                }
            }
            for (k, &set) in sets.iter().enumerate() {
                leave_out(set);
                let t = Instant::now();
                stream_collide_with(Some(kernel), &grid, collision, &a, &mut b, &fluid.solids, &mut set_exchanges[k]);
                set_best[k] = set_best[k].min(t.elapsed().as_secs_f64());
                leave_out(0);
                std::mem::swap(&mut a, &mut b);
            }
        }
        for (&set, t) in sets.iter().zip(&set_best) {
            println!(
                "{size:?} {precision:?} leaving out {set:2}: {:.1} ms, {:.1} ns per covered node over the plain sweep",
                t * 1e3,
                (t - best[0]) / covered * 1e9
            );
        }
        // the momentum sums of the last sweep (the sweep sums each row's nodes)
        let exchange = &exchanges[1];
        let mut out = vec![lbspinner::psm::SphereMomentum::default(); spheres.len()];
        let mut sums = f64::INFINITY;
        let sum_reps = std::env::var("SUM_REPS").ok().and_then(|r| r.parse().ok()).unwrap_or(reps);
        for _ in 0..sum_reps {
            let t = Instant::now();
            lbspinner::psm::momentum_exchange(exchange, &mut out);
            sums = sums.min(t.elapsed().as_secs_f64());
        }
        println!(
            "{size:?} {precision:?} momentum sums: {:.2} ms, {:.1} ns per covered node",
            sums * 1e3,
            sums / covered * 1e9
        );
        println!(
            "{size:?} {precision:?} spheres: plain {:.1} ms, with {covered} covered nodes {:.1} ms: {:.1} ns per covered node over the plain sweep ({} threads)",
            best[0] * 1e3,
            best[1] * 1e3,
            (best[1] - best[0]) / covered * 1e9,
            rayon::current_num_threads()
        );
        if precision == Precision::Single {
            println!(
                "{size:?} Single spheres in f32 arithmetic: plain {:.1} ms, with {covered} covered nodes {:.1} ms: {:.1} ns per covered node over the plain sweep",
                f32_best[0] * 1e3,
                f32_best[1] * 1e3,
                (f32_best[1] - f32_best[0]) / covered * 1e9,
            );
        }
    }
}

/// The sets of parts `LEAVE_OUT` names (none without it).
fn leave_out_sets() -> Vec<u32> {
    let Ok(sets) = std::env::var("LEAVE_OUT") else { return Vec::new() };
    if cfg!(not(feature = "leave-out")) {
        eprintln!("sweep_time: LEAVE_OUT needs a build with --features leave-out");
        std::process::exit(2);
    }
    sets.split(',')
        .map(|v| {
            v.trim().parse().unwrap_or_else(|_| {
                eprintln!("sweep_time: LEAVE_OUT takes sets of parts as numbers (bits of leave_out::part), not '{v}'");
                std::process::exit(2)
            })
        })
        .collect()
}

/// Leave out the parts `set` from the next sweeps (`leave_out_sets` stops a build without them).
fn leave_out(set: u32) {
    #[cfg(feature = "leave-out")]
    lbspinner::fluid::leave_out::leave_out(set);
    let _ = set;
}

fn main() {
    let collision = Collision {
        tau: 0.68,
        body_force: [0.0; 3],
        solid: SolidOperator::Superposition,
        weighting: Weighting::SolidFraction,
    };
    // the last: paper-length rows whose two single-precision grids fit in L2 (compute cost)
    let all = [[128, 2, 4], [480, 48, 12], [480, 480, 12], [480, 8, 8]];
    if std::env::args().any(|a| a == "spheres") {
        let reps = std::env::var("REPS").ok().and_then(|r| r.parse().ok()).unwrap_or(10);
        return with_spheres(&collision, reps, &leave_out_sets());
    }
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
            // two fresh grids (a clone would not get huge pages)
            let (mut a, mut b) =
                (Populations::at_rest(&grid, 1.0, precision), Populations::at_rest(&grid, 1.0, precision));
            // FAST=1: only the paper-size kernel (streaming stores and prefetching)
            let kernels: &[(bool, bool)] = if std::env::var("FAST").is_ok_and(|v| v == "1") {
                &[(true, true)]
            } else {
                &[(false, false), (true, false), (true, true)]
            };
            for &(streaming, prefetch) in kernels {
                let kernel = RowKernel { streaming, prefetch, ..RowKernel::for_populations(0) };
                let mut best = f64::INFINITY;
                for _ in 0..reps.max(3) {
                    let t = Instant::now();
                    stream_collide_with(Some(kernel), &grid, &collision, &a, &mut b, &solids, &mut Default::default());
                    best = best.min(t.elapsed().as_secs_f64());
                    std::mem::swap(&mut a, &mut b);
                }
                println!(
                    "{size:?} {precision:?} streaming {streaming} prefetch {prefetch}: {:.1} ns per node, {:.1} MLUPS",
                    best / nodes * 1e9,
                    nodes / best / 1e6
                );
            }
        }
    }
}
