//! `map_bench`: the mapping of lb_bench's monolayer (spheres of d = 4 dx at area fraction phi on
//! an NX x NY x NZ lattice) alone, repeated with every sphere moved by 1e-3 dx each time (so
//! every sphere is mapped again), for timing and callgrind: the best of each path, and of the fast
//! path's two stages (`SolidField::times`: the pass over the entries, and putting its outcome into
//! the field).
//!
//!   cargo run --release --example map_bench [-- NX NY NZ PHI REPEATS]
//!
//! `SORTED=1`: spheres in LAMMPS's spatial order; `COLD=1`: caches flushed before each mapping;
//! `REFERENCE=0` or `1`: only the fast or only the reference path.

#[path = "../tests/workload/mod.rs"]
mod workload;
use lbspinner::lattice::{Grid, ZBoundary};
use lbspinner::psm::{map_spheres, reference_map_spheres, SolidField};
use std::time::Instant;
use workload::random_monolayer;

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let arg = |k: usize, default: f64| args.get(k).map_or(default, |a| a.parse().expect("a number"));
    let size = [arg(0, 480.0) as usize, arg(1, 480.0) as usize, arg(2, 12.0) as usize];
    let (phi, repeats) = (arg(3, 0.4), arg(4, 10.0) as usize);
    let grid = Grid::single(size, ZBoundary::Walls { top_velocity: [0.0; 2] });
    let mut spheres = random_monolayer(size[0], size[1], 2.0, phi, 12345);
    // SORTED=1: in the order of LAMMPS's spatial sort (bins of 2 dx, x fastest)
    if std::env::var("SORTED").is_ok_and(|v| v == "1") {
        spheres.sort_by_key(|s| ((s.centre[1] / 2.0) as usize, (s.centre[0] / 2.0) as usize));
    }
    // REFERENCE=1: only the reference path (for callgrind); else both, interleaved, best of each
    let only_reference = std::env::var("REFERENCE").is_ok_and(|v| v == "1");
    let only_fast = std::env::var("REFERENCE").is_ok_and(|v| v == "0");
    let mut field = SolidField::empty(grid.n_nodes());
    let mut best = [f64::INFINITY; 2];
    // the fast path's stages (`SolidField::times`), best of each
    let (mut pass, mut apply) = (f64::INFINITY, f64::INFINITY);
    // COLD=1: stream 512 MB through the caches before each mapping, as the sweep does between
    // the mappings of a run (else the field stays in the last-level cache)
    let mut evict = if std::env::var("COLD").is_ok_and(|v| v == "1") { vec![0u64; 1 << 26] } else { Vec::new() };
    for _ in 0..=repeats {
        // every sphere moves, so every sphere is mapped again
        spheres.iter_mut().for_each(|s| s.centre[0] += 1e-3);
        for (k, reference) in [(0, false), (1, true)] {
            if (reference && only_fast) || (!reference && only_reference) {
                continue;
            }
            for (i, v) in evict.iter_mut().enumerate() {
                *v = v.wrapping_add(i as u64);
            }
            let a = Instant::now();
            if reference {
                reference_map_spheres(&grid, &spheres, &mut field);
            } else {
                map_spheres(&grid, &spheres, &mut field);
            }
            best[k] = best[k].min(a.elapsed().as_secs_f64());
            if !reference {
                (pass, apply) = (pass.min(field.times.pass), apply.min(field.times.apply));
            }
        }
    }
    std::hint::black_box(&evict);
    for (k, label) in [(0, "map_spheres"), (1, "reference")] {
        println!(
            "{label:>12}: {} spheres, {} covered nodes, {} threads: best {:.3} ms = {:.3} us per sphere",
            spheres.len(),
            field.covered_nodes(),
            rayon::current_num_threads(),
            1e3 * best[k],
            1e6 * best[k] / spheres.len() as f64
        );
    }
    if pass.is_finite() {
        println!(
            "      stages: best pass {:.3} ms, best apply {:.3} ms (shared covers capped, new nodes patched in)",
            1e3 * pass,
            1e3 * apply
        );
    }
}
