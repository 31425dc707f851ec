//! `lb_bench`: the machine's memory copy bandwidth, the sweep's memory traffic alone (its access
//! pattern without the arithmetic), and the LB update rate (MLUPS) of the paper's 480 x 480 x 12
//! lattice, without spheres and with 7334 spheres at area fraction 0.4 (d = 4 dx), and the
//! fraction of the bandwidth limit (and of the traffic alone) each reaches; the node-by-node
//! reference sweep beside the row kernel; the covered nodes' cost over the fluid-only sweep;
//! mapping per sphere; the lubrication pass per DEM step (a cell search every step, and the
//! Verlet list over moving steps with its rebuilds); and the projected time of the paper's
//! 50-lap run, with exact mapping and with `map_tolerance 0.05`. Not a test: run it on a quiet
//! machine.
//!
//!   cargo run --release --bin lb_bench [-- --steps N --size NX NY NZ --phi PHI]
//!
//! Bytes per update of a two-grid D3Q19 sweep in double precision: 304 (read 19 + write 19
//! values) or 456 with write-allocate (the written line is read first).

#[path = "../../tests/workload/mod.rs"]
mod workload;
use lbspinner::decomposition::LocalTransport;
use lbspinner::fluid::{Collision, LbFluid, PREFETCH_NODES};
use lbspinner::lattice::{Arithmetic, Grid, Precision, ZBoundary};
use lbspinner::memory::{fence, prefetch};
use lbspinner::psm::LatticeSphere;
use lbspinner::psm::{SolidOperator, Weighting};
use std::time::Instant;
use workload::random_monolayer;

/// Copies one array into another to measure the copy bandwidth (bytes read + written per
/// second): whole output lines with streaming stores where the CPU has AVX-512 (`copy_run`), as
/// the sweep writes, so that no written line is read first. Both arrays are touched first.
struct CopyMeter {
    src: Vec<f64>,
    dst: Vec<f64>,
    pool: rayon::ThreadPool,
}

impl CopyMeter {
    fn new(n: usize, threads: usize) -> CopyMeter {
        let (src, mut dst) = (vec![1.0f64; n], vec![0.0f64; n]);
        dst.fill(0.5);
        CopyMeter { src, dst, pool: rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap() }
    }

    /// The best of `reps` copies.
    fn best(&mut self, reps: usize) -> f64 {
        use rayon::prelude::*;
        let (n, threads) = (self.src.len(), self.pool.current_num_threads());
        let chunk = n.div_ceil(threads * 8);
        let mut best = f64::INFINITY;
        for _ in 0..reps {
            let (src, dst) = (&self.src, &mut self.dst);
            let t = Instant::now();
            self.pool.install(|| {
                dst.par_chunks_mut(chunk).zip(src.par_chunks(chunk)).for_each(|(d, s)| copy_run(s, d, 8));
            });
            fence();
            best = best.min(t.elapsed().as_secs_f64());
        }
        assert!(self.dst[n / 2] == 1.0);
        2.0 * (n * 8) as f64 / best
    }

    /// The bandwidth of the moment (best of 3 copies of 256 MiB): each measurement's fraction is
    /// of the limit measured just before it, since this host's bandwidth drifts within minutes.
    fn now(&mut self) -> f64 {
        self.best(3)
    }
}

/// The sweep's memory traffic without its arithmetic: each interior row's 19 source runs (the
/// row shifted by c_i, in the populations' layout) copied to the row's 19 output runs, a chunk
/// of 64 nodes at a time across the directions as the row kernel goes, the lines
/// `PREFETCH_NODES` ahead prefetched, whole output cache lines with streaming stores (AVX-512;
/// plain copies without it). Best of `reps`, in node updates per second: the ceiling of this
/// layout's sweep, with its 38 streams per thread.
fn sweep_traffic<T: Copy + Default + Send + Sync>(grid: &Grid, reps: usize) -> f64 {
    use lbspinner::lattice::{C, Q};
    use rayon::prelude::*;
    let stride = grid.n_nodes().next_multiple_of(16);
    let src = vec![T::default(); Q * stride + 64];
    let mut dst = vec![T::default(); Q * stride + 64];
    let rows: Vec<(usize, usize)> = (0..grid.n[2]).flat_map(|z| (1..=grid.n[1]).map(move |y| (y, z))).collect();
    let out = dst.as_mut_ptr() as usize;
    let nx = grid.n[0];
    let size = std::mem::size_of::<T>();
    let mut best = f64::INFINITY;
    for _ in 0..reps {
        let t = Instant::now();
        rows.par_iter().for_each(|&(y, z)| {
            let start = grid.index(1, y, z);
            // the row shifted by c_i; through a z wall, the row itself (as bounce-back reads it)
            let sources: [usize; Q] = std::array::from_fn(|i| {
                let zs = z as isize - C[i][2] as isize;
                let (xs, ys) = ((1 - C[i][0]) as usize, (y as isize - C[i][1] as isize) as usize);
                i * stride + if (0..grid.n[2] as isize).contains(&zs) { grid.index(xs, ys, zs as usize) } else { start }
            });
            let mut x0 = 0;
            while x0 < nx {
                let len = 64.min(nx - x0);
                for i in 0..Q {
                    // the lines PREFETCH_NODES ahead asked for, as the row kernel does
                    for k in (0..len).step_by(64 / size) {
                        prefetch(src.as_ptr().wrapping_add(sources[i] + x0 + PREFETCH_NODES + k));
                    }
                    let from = &src[sources[i] + x0..][..len];
                    // SAFETY: each row's output runs are written by that row only.
                    let to =
                        unsafe { std::slice::from_raw_parts_mut((out as *mut T).add(i * stride + start + x0), len) };
                    copy_run(from, to, size);
                }
                x0 += len;
            }
        });
        fence();
        best = best.min(t.elapsed().as_secs_f64());
    }
    std::hint::black_box(&dst);
    grid.n_interior() as f64 / best
}

/// Copy `from` to `to`: the whole 64-byte lines of `to` with streaming stores where the CPU
/// has AVX-512, the rest with plain stores.
fn copy_run<T: Copy>(from: &[T], to: &mut [T], size: usize) {
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx512f") {
        let head = ((64 - to.as_ptr() as usize % 64) % 64 / size).min(to.len());
        let lines = (to.len() - head) * size / 64;
        let body = lines * 64 / size;
        to[..head].copy_from_slice(&from[..head]);
        // SAFETY: the CPU has AVX-512; `to[head..head + body]` is aligned whole lines.
        unsafe { stream_lines(from[head..].as_ptr() as *const u8, to[head..].as_mut_ptr() as *mut u8, lines) };
        to[head + body..].copy_from_slice(&from[head + body..]);
        return;
    }
    to.copy_from_slice(from);
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f")]
unsafe fn stream_lines(from: *const u8, to: *mut u8, lines: usize) {
    use std::arch::x86_64::{__m512i, _mm512_loadu_si512, _mm512_stream_si512};
    for k in 0..lines {
        let v = _mm512_loadu_si512(from.add(64 * k) as *const __m512i);
        _mm512_stream_si512(to.add(64 * k) as *mut __m512i, v);
    }
}

/// The storage and arithmetic of the sweeps measured, with the bytes per node update.
const CASES: [(Precision, Arithmetic, f64); 3] = [
    (Precision::Double, Arithmetic::Double, 304.0),
    (Precision::Single, Arithmetic::Double, 152.0),
    (Precision::Single, Arithmetic::Single, 152.0),
];

/// The plain sweep (no spheres, no halo exchange) in each of `CASES`, with each
/// instruction set this CPU has, with and without streaming stores: MLUPS and the fraction of
/// the bandwidth limit at the precision's bytes per update (304 B double, 152 B single).
fn kernel_variants(grid: &Grid, collision: &Collision, steps: usize, meter: &mut CopyMeter, traffic: [f64; 2]) {
    use lbspinner::fluid::{stream_collide_with, Isa, RowKernel};
    use lbspinner::lattice::Populations;
    let nodes = grid.n_interior() as f64;
    let solids = lbspinner::psm::SolidField::empty(grid.n_nodes());
    for (precision, arithmetic, bytes) in CASES {
        let traffic = traffic[(precision == Precision::Single) as usize];
        // two fresh grids, as the solver's (a clone would not get huge pages)
        let (mut a, mut b) = (Populations::at_rest(grid, 1.0, precision), Populations::at_rest(grid, 1.0, precision));
        let f32_note = if arithmetic == Arithmetic::Single { " in f32 arithmetic" } else { "" };
        for isa in Isa::available() {
            for (streaming, prefetch) in [(false, false), (true, false), (true, true)] {
                let kernel = RowKernel { isa, streaming, prefetch, arithmetic };
                let bw = meter.now();
                let mut best = f64::INFINITY;
                for _ in 0..steps {
                    let t = Instant::now();
                    stream_collide_with(Some(kernel), grid, collision, &a, &mut b, &solids, &mut Default::default());
                    best = best.min(t.elapsed().as_secs_f64());
                    std::mem::swap(&mut a, &mut b);
                }
                let mlups = nodes / best / 1e6;
                println!(
                    "  sweep {precision:?} {isa:?}{}{}{f32_note}: {mlups:6.2} MLUPS, {:.1}% of the {bytes} B limit at {:.1} GB/s, {:.1}% of the traffic alone (best of {steps})",
                    if streaming { " streaming" } else { "" },
                    if prefetch { " prefetch" } else { "" },
                    100.0 * mlups / (bw / bytes / 1e6),
                    bw / 1e9,
                    100.0 * mlups / (traffic / 1e6)
                );
            }
        }
    }
}

/// The mapping alone, per sphere and LB step, in three cases: every sphere moved (1e-3 dx along
/// x per step: all mapped again, exactly); spheres at rest or turning in place (all kept); and
/// map_tolerance 0.05 dx with each sphere drifting in its own direction at up to 2e-3 dx per
/// step (mapped again once it has moved 0.05 dx), over 200 steps.
/// Returns the mapping's seconds per sphere and LB step with `map_tolerance 0.05`.
fn map_cases(grid: &Grid, spheres: &[LatticeSphere], steps: usize) -> f64 {
    use lbspinner::psm::{map_spheres, SolidField};
    let drift: Vec<[f64; 2]> = (0..spheres.len())
        .map(|j| {
            let (speed, angle) =
                (2e-3 * (j as f64 * 0.618_034).fract(), std::f64::consts::TAU * (j as f64 * 0.754_878).fract());
            [speed * angle.cos(), speed * angle.sin()]
        })
        .collect();
    let (mut line, mut with_tolerance) = (Vec::new(), 0.0);
    for (case, tolerance, moves, n_steps) in [
        ("every sphere moved", 0.0, 1, steps),
        ("at rest", 0.0, 0, steps),
        ("map_tolerance 0.05, drifting", 0.05, 2, 200),
    ] {
        let mut field = SolidField::empty(grid.n_nodes());
        field.set_map_tolerance(tolerance);
        let mut list = spheres.to_vec();
        map_spheres(grid, &list, &mut field);
        let (mut seconds, mut remapped) = (0.0, 0);
        for _ in 0..n_steps {
            for (s, d) in list.iter_mut().zip(&drift) {
                match moves {
                    1 => s.centre[0] += 1e-3,
                    2 => (s.centre[0], s.centre[1]) = (s.centre[0] + d[0], s.centre[1] + d[1]),
                    _ => {}
                }
            }
            let a = Instant::now();
            map_spheres(grid, &list, &mut field);
            seconds += a.elapsed().as_secs_f64();
            remapped += field.remapped;
        }
        let per = n_steps as f64 * spheres.len() as f64;
        if tolerance > 0.0 {
            with_tolerance = seconds / per;
        }
        line.push(format!(
            "{:.2} us ({case}, {:.1}% mapped again)",
            1e6 * seconds / per,
            100.0 * remapped as f64 / per
        ));
    }
    println!("  map per sphere and LB step: {}", line.join("; "));
    with_tolerance
}

/// Command-line options: `--steps N`, `--size NX NY NZ`, `--phi PHI`, `--bandwidth`.
struct Options {
    steps: usize,
    size: [usize; 3],
    phi: f64,
    /// Only the copy bandwidth (for scripts that time something else beside it).
    bandwidth_only: bool,
}

const USAGE: &str = "usage: lb_bench [--steps N] [--size NX NY NZ] [--phi PHI] | lb_bench --bandwidth\n\
                     defaults: 20 steps on the paper's 480 x 480 x 12 lattice, spheres of d = 4 dx at phi = 0.4;\n\
                     --bandwidth: only the copy bandwidth of the moment on the rayon pool's threads";

fn options() -> Result<Options, lexopt::Error> {
    use lexopt::prelude::*;
    let mut o = Options { steps: 20, size: [480, 480, 12], phi: 0.4, bandwidth_only: false };
    let mut parser = lexopt::Parser::from_env();
    while let Some(arg) = parser.next()? {
        match arg {
            Long("steps") => o.steps = parser.value()?.parse()?,
            Long("size") => {
                for k in 0..3 {
                    o.size[k] = parser.value()?.parse()?;
                }
            }
            Long("phi") => o.phi = parser.value()?.parse()?,
            Long("bandwidth") => o.bandwidth_only = true,
            Long("help") | Short('h') => {
                println!("{USAGE}");
                std::process::exit(0);
            }
            _ => return Err(arg.unexpected()),
        }
    }
    Ok(o)
}

fn main() {
    let Options { steps, size, phi, bandwidth_only } = options().unwrap_or_else(|e| {
        eprintln!("lb_bench: {e}\n{USAGE}");
        std::process::exit(2);
    });
    let threads = rayon::current_num_threads();
    if bandwidth_only {
        let bw = CopyMeter::new(32 << 20, threads).best(5);
        println!("lb_bench: copy bandwidth (streaming stores) {:.1} GB/s on {threads} threads", bw / 1e9);
        return;
    }
    println!("lb_bench: {} x {} x {} nodes, {steps} steps, {threads} threads", size[0], size[1], size[2]);

    let bw1 = CopyMeter::new(32 << 20, 1).best(5);
    let mut meter = CopyMeter::new(32 << 20, threads);
    let bw = meter.best(5);
    println!(
        "memory copy bandwidth (streaming stores): {:.1} GB/s on 1 thread, {:.1} GB/s on {threads}",
        bw1 / 1e9,
        bw / 1e9
    );
    println!("  bandwidth limit at 304 B/update: {:.1} MLUPS; at 152 B/update: {:.1} MLUPS", bw / 304e6, bw / 152e6);
    println!("  (every fraction below is of the copy bandwidth measured just before it)");

    let collision = Collision {
        tau: 0.68,
        body_force: [0.0; 3],
        solid: SolidOperator::Superposition,
        weighting: Weighting::SolidFraction,
    };
    let grid = Grid::single(size, ZBoundary::Walls { top_velocity: [0.0; 2] });
    let spheres = random_monolayer(size[0], size[1], 2.0, phi, 12345);
    reference_sweep(&grid, &collision, steps, bw);
    let traffic = [sweep_traffic::<f64>(&grid, 5), sweep_traffic::<f32>(&grid, 5)];
    println!(
        "the sweep's traffic alone (19 shifted runs in, 19 out, streaming stores): {:.1} MLUPS double ({:.1} GB/s at 304 B), {:.1} MLUPS single ({:.1} GB/s at 152 B)",
        traffic[0] / 1e6,
        traffic[0] * 304e-9,
        traffic[1] / 1e6,
        traffic[1] * 152e-9
    );
    kernel_variants(&grid, &collision, steps, &mut meter, traffic);
    let lb_step_with_spheres = lb_steps(&grid, &collision, &spheres, steps, &mut meter);
    let map_with_tolerance = map_cases(&grid, &spheres, steps) * spheres.len() as f64;
    let lubrication = lubrication_passes(&spheres);
    projection(&lb_step_with_spheres, map_with_tolerance, lubrication, threads);
}

/// The node-by-node reference sweep (the row kernel must beat it).
fn reference_sweep(grid: &Grid, collision: &Collision, steps: usize, bw: f64) {
    let (nodes, collision) = (grid.n_interior() as f64, *collision);
    let mut fluid = LbFluid::new(grid.clone(), collision);
    let mut other = fluid.f.clone();
    let solids = lbspinner::psm::SolidField::empty(grid.n_nodes());
    let mut exchange = lbspinner::psm::MomentumExchange::default();
    let a = Instant::now();
    for _ in 0..steps {
        lbspinner::fluid::stream_collide_with(None, grid, &collision, &fluid.f, &mut other, &solids, &mut exchange);
        std::mem::swap(&mut fluid.f, &mut other);
    }
    let mlups = nodes * steps as f64 / a.elapsed().as_secs_f64() / 1e6;
    println!(
        "{:>13}: {mlups:6.2} MLUPS ({:.1}% of the 304 B limit), sweep only",
        "node by node",
        100.0 * mlups / (bw / 304e6)
    );
}

/// The solver's LB step, fluid only and with `spheres` (each moved 1e-3 dx along x per step,
/// so each is mapped again), in both precisions, and single precision in f32 arithmetic:
/// (storage and arithmetic, seconds per LB step with the spheres, of them mapping).
fn lb_steps(
    grid: &Grid,
    collision: &Collision,
    spheres: &[LatticeSphere],
    steps: usize,
    meter: &mut CopyMeter,
) -> Vec<(String, f64, f64)> {
    let nodes = grid.n_interior() as f64;
    let collision = *collision;
    let mut lb_step_with_spheres = Vec::new();
    for (precision, arithmetic, bytes) in CASES {
        let suffix = if arithmetic == Arithmetic::Single { " in f32 arithmetic" } else { "" };
        let name = format!("{precision:?}{suffix}");
        // the fluid-only sweep, seconds (for the covered nodes' cost over it)
        let mut plain = 0.0;
        for (label, with_spheres) in [("fluid only", false), ("with spheres", true)] {
            let mut fluid = LbFluid::with_precision(grid.clone(), collision, precision);
            fluid.set_arithmetic(arithmetic).expect("single storage, superposition, no body force");
            let mut t = LocalTransport;
            // every sphere moves (1e-3 dx per step along x), so every sphere is mapped again
            let mut list: Vec<LatticeSphere> = if with_spheres { spheres.to_vec() } else { Vec::new() };
            for _ in 0..2 {
                fluid.map(&list);
                fluid.step(&mut t).unwrap();
            }
            let bw = meter.now();
            let limit = bw / bytes / 1e6;
            let (halo0, sweep0, steps0) = (fluid.halo_seconds, fluid.sweep_seconds, fluid.steps);
            let (mut t_map, mut t_step, mut t_sum) = (0.0, 0.0, 0.0);
            for _ in 0..steps {
                list.iter_mut().for_each(|s| s.centre[0] += 1e-3);
                let a = Instant::now();
                fluid.map(&list);
                let b = Instant::now();
                fluid.step(&mut t).unwrap();
                let c = Instant::now();
                let m = fluid.sphere_momentum();
                std::hint::black_box(&m);
                t_map += (b - a).as_secs_f64();
                t_step += (c - b).as_secs_f64();
                t_sum += c.elapsed().as_secs_f64();
            }
            let total = t_map + t_step + t_sum;
            let mlups = nodes * steps as f64 / total / 1e6;
            let n = (fluid.steps - steps0) as f64;
            let (halo, sweep) = ((fluid.halo_seconds - halo0) / n, (fluid.sweep_seconds - sweep0) / n);
            let sweep_mlups = nodes / sweep / 1e6;
            let per_sphere = if list.is_empty() { 0.0 } else { 1e6 * t_map / steps as f64 / list.len() as f64 };
            println!(
                "{name} {label}: {mlups:.2} MLUPS per LB step ({} spheres, {} covered nodes = {:.1}%): map {:.1} ms ({per_sphere:.2} us per sphere), halo {:.1} ms, sweep {:.1} ms = {sweep_mlups:.2} MLUPS = {:.1}% of the {bytes} B limit at {:.1} GB/s, forces {:.1} ms",
                list.len(),
                fluid.solids.covered_nodes(),
                100.0 * fluid.solids.covered_nodes() as f64 / nodes,
                1e3 * t_map / steps as f64,
                1e3 * halo,
                1e3 * sweep,
                100.0 * sweep_mlups / limit,
                bw / 1e9,
                1e3 * t_sum / steps as f64
            );
            if with_spheres {
                lb_step_with_spheres.push((
                    format!("{precision:?} storage{suffix}"),
                    total / steps as f64,
                    t_map / steps as f64,
                ));
                let covered = fluid.solids.covered_nodes() as f64;
                println!(
                    "  covered nodes: {:.1} ns each over the fluid-only sweep ({} threads)",
                    1e9 * (sweep - plain) / covered,
                    rayon::current_num_threads()
                );
            } else {
                plain = sweep;
            }
        }
    }
    lb_step_with_spheres
}

/// The lubrication pass per DEM step over `spheres` in LAMMPS units (d = 1, dx = d/4): a cell
/// search every step, and the Verlet list with the spheres drifting; the seconds per DEM step
/// of the list on the best kernel at 1e-4 d per step.
fn lubrication_passes(spheres: &[LatticeSphere]) -> f64 {
    let dx = 0.25;
    let n = spheres.len();
    let x: Vec<f64> = spheres.iter().flat_map(|s| s.centre.map(|c| c * dx)).collect();
    let v = vec![0.01; 3 * n];
    let w: Vec<f64> = spheres.iter().flat_map(|_| [0.0, 0.0, -0.1]).collect();
    let radius = vec![0.5; n];
    let tag: Vec<i64> = (1..=n as i64).collect();
    let cut = lbspinner::lubrication::LubricationCutoffs::new(1e-3, 0.25);
    let spheres_lammps = lbspinner::coupling::Spheres::new(n, &x, &v, &w, &radius, &tag).unwrap();
    let (mut f, mut t) = (vec![0.0; 3 * n], vec![0.0; 3 * n]);
    let reps = 20;
    let a = Instant::now();
    for _ in 0..reps {
        let mut loads = lbspinner::coupling::SphereLoads::new(n, &mut f, &mut t).unwrap();
        lbspinner::lubrication::lubricate(&spheres_lammps, 1.0, cut, &mut loads).unwrap();
    }
    let searched = a.elapsed().as_secs_f64() / reps as f64;
    println!("  lubrication pass, cell search every step: {:.3} ms per DEM step ({n} spheres)", 1e3 * searched);
    // the Verlet list over moving steps: each sphere drifts its own way in the plane by `step`
    // (units of d) per DEM step; best of 3 rounds of 200 steps, each round from the start
    let drift: Vec<[f64; 2]> = (0..n).map(|i| (i as f64 * 2.399963).sin_cos().into()).collect();
    let mut lubrication = 0.0;
    let best_isa = lbspinner::fluid::Isa::detect();
    for step in [0.0, 1e-4, 1e-3] {
        for isa in lbspinner::fluid::Isa::available() {
            let (mut best, mut builds, mut passes) = (f64::INFINITY, 0, 0);
            for _ in 0..3 {
                let mut list = lbspinner::lubrication::NearPairs::with_isa(isa).unwrap();
                let mut xs = x.clone();
                let mut seconds = 0.0;
                for _ in 0..200 {
                    for (p, d) in xs.chunks_exact_mut(3).zip(&drift) {
                        p[0] += step * d[0];
                        p[1] += step * d[1];
                    }
                    let s = lbspinner::coupling::Spheres::new(n, &xs, &v, &w, &radius, &tag).unwrap();
                    let a = Instant::now();
                    let mut loads = lbspinner::coupling::SphereLoads::new(n, &mut f, &mut t).unwrap();
                    list.lubricate(&s, 1.0, cut, &mut loads).unwrap();
                    seconds += a.elapsed().as_secs_f64();
                }
                best = f64::min(best, seconds / 200.0);
                (builds, passes) = (list.builds(), list.passes());
            }
            println!(
                "  lubrication pass, Verlet list (skin {} a), {isa:?} kernel, spheres moving {step:.0e} d per step: {:.3} ms per DEM step, {builds} builds in {passes} steps",
                lbspinner::lubrication::SKIN_PER_RADIUS,
                1e3 * best
            );
            if step == 1e-4 && isa == best_isa {
                lubrication = best;
            }
        }
    }
    lubrication
}

/// The paper's run projected from the LB steps with spheres, the tolerant mapping and the
/// lubrication pass.
fn projection(lb_step_with_spheres: &[(String, f64, f64)], map_with_tolerance: f64, lubrication: f64, threads: usize) {
    // the paper's run: 50 laps at Re = 0.1 are 8.4e5 LB steps; at nevery = 10, 8.4e6 DEM steps
    let (lb_steps, dem_steps) = (8.4e5, 8.4e6);
    for (name, lb_step, map) in lb_step_with_spheres {
        let (lb_step, map) = (*lb_step, *map);
        let hours = (lb_steps * lb_step + dem_steps * lubrication) / 3600.0;
        // the same with the mapping of `map_tolerance 0.05` (drifting spheres) for the exact one
        let tolerant = hours + lb_steps * (map_with_tolerance - map) / 3600.0;
        println!(
            "projected 50-lap paper run, {name}, {threads} thread(s), nevery 10: {:.1} h of LB + {:.1} h of lubrication (Verlet list, 1e-4 d per step) = {hours:.1} h; {tolerant:.1} h with map_tolerance 0.05 (LAMMPS's own DEM not included)",
            lb_steps * lb_step / 3600.0,
            dem_steps * lubrication / 3600.0
        );
    }
}
