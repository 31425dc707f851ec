//! The fused stream-collide sweep (pull scheme): each interior node gathers f_i from
//! `x - c_i` (post-collision values of the last step, halo included), collides and stores its
//! post-collision populations. Walls at z are half-way bounce-back inside the gather.

use super::kernel::{node_velocity, Collision, ExchangeOut, RowKernel, RowScratch, Sweep, Unstable, MAX_LATTICE_MACH};
use crate::disjoint::Disjoint;
use crate::lattice::lanes::Lane;
use crate::lattice::{Arithmetic, Grid, Populations, Storage, Stored, ZBoundary};
use crate::lattice::{C, CS2, MINUS_X, OPPOSITE, PLUS_X, Q, W};
use crate::psm::{CoverRows, MomentumExchange, RowLoads, SolidField};

/// Per-direction linear offset of the source node `x - c_i`.
fn source_offsets(grid: &Grid) -> [isize; Q] {
    let mut off = [0isize; Q];
    for i in 0..Q {
        off[i] = C[i][0] as isize + C[i][1] as isize * grid.sx() as isize + C[i][2] as isize * grid.sz() as isize;
    }
    off
}

/// Gather the values streaming into interior node `(x, y, z)` (linear index `n`): the stored
/// values widened, f_i or f_i - w_i (`Stored::DEVIATIONS`).
#[inline(always)]
#[allow(clippy::too_many_arguments)]
fn gather<T: Stored>(
    grid: &Grid,
    data: &[T],
    stride: usize,
    offsets: &[isize; Q],
    x: usize,
    y: usize,
    z: usize,
    n: usize,
    f: &mut [f64; Q],
) {
    let nz = grid.n[2] as isize;
    for i in 0..Q {
        let zs = z as isize - C[i][2] as isize;
        if zs >= 0 && zs < nz {
            f[i] = data[i * stride + (n as isize - offsets[i]) as usize].raw();
            continue;
        }
        match grid.z_boundary {
            ZBoundary::Walls { top_velocity } => {
                let o = OPPOSITE[i];
                let mut value = data[o * stride + n].raw();
                if zs >= nz {
                    let cu = C[i][0] as f64 * top_velocity[0] + C[i][1] as f64 * top_velocity[1];
                    value += 6.0 * W[i] * cu;
                }
                f[i] = value;
            }
            ZBoundary::Periodic => {
                let wrapped = (zs + nz) % nz;
                let xs = (x as isize - C[i][0] as isize) as usize;
                let ys = (y as isize - C[i][1] as isize) as usize;
                let source = grid.index(xs, ys, wrapped as usize);
                f[i] = data[i * stride + source].raw();
            }
        }
    }
}

/// Run `body(scratch, row)` for every row, in parallel, each thread with its own scratch.
#[cfg(feature = "parallel")]
fn for_each_row<S: Send>(rows: usize, init: impl Fn() -> S + Sync + Send, body: impl Fn(&mut S, usize) + Sync + Send) {
    use rayon::prelude::*;
    (0..rows).into_par_iter().for_each_init(init, body);
}

#[cfg(not(feature = "parallel"))]
fn for_each_row<S>(rows: usize, init: impl Fn() -> S, body: impl Fn(&mut S, usize)) {
    let mut scratch = init();
    (0..rows).for_each(|row| body(&mut scratch, row));
}

impl<T: Stored> Sweep<'_, T> {
    /// One row, node by node (forcing, periodic z): returns whether every node is sound.
    fn scalar_row(&self, y: usize, z: usize, loads: &mut RowLoads) -> bool {
        let grid = self.grid;
        let stride = self.stride;
        // rows away from the z boundaries stream without any wall or wrap test
        let bulk = z > 0 && z + 1 < grid.n[2];
        let mut f = [0.0; Q];
        let mut fpost = [0.0; Q];
        let (mut first, mut last) = ([0.0; 5], [0.0; 5]);
        let mut sound = true;
        for x in 1..=grid.n[0] {
            let n = grid.index(x, y, z);
            if bulk {
                for i in 0..Q {
                    f[i] = self.src[i * stride + (n as isize - self.offsets[i]) as usize].raw();
                }
            } else {
                gather(grid, self.src, stride, &self.offsets, x, y, z, n, &mut f);
            }
            sound &= self.collide_node(x, y, z, n, &f, &mut fpost, loads);
            for i in 0..Q {
                // SAFETY: node n is written by its row only.
                unsafe { self.out.write(i * stride + n, T::from_raw(fpost[i])) };
            }
            if x == 1 {
                first = MINUS_X.map(|i| fpost[i]);
            }
            if x == grid.n[0] {
                last = PLUS_X.map(|i| fpost[i]);
            }
        }
        if self.fill_x_halo {
            // SAFETY: this row is written by this thread only.
            unsafe { self.fill_x_halo(y, z, first, last) };
        }
        sound
    }
}

/// One LB step of every interior node: `src` (post-collision, halo filled) -> `dst`.
/// The momentum exchange of each covered node with each covering sphere (lattice units,
/// `-B_s sum_i c_i Omega^s_i`), and its torque about the sphere's centre, are summed onto the
/// spheres row by row (`exchange.rows`, in node order within a row). Returns the first unstable
/// node (see `Unstable`), if any; the check costs two comparisons per node.
///
/// Rows without forcing (every fix run) take the row kernel of `row.rs`, which
/// computes the fluid nodes of a row with loops over x that vectorise, in the same arithmetic
/// order as `collide_node`, so the result is the same to the bit; covered nodes and the other
/// cases go node by node.
pub fn stream_collide(
    grid: &Grid,
    collision: &Collision,
    (src, arithmetic): (&Populations, Arithmetic),
    dst: &mut Populations,
    solids: &SolidField,
    exchange: &mut MomentumExchange,
) -> Option<Unstable> {
    let by_rows = collision.body_force == [0.0; 3];
    let kernel = by_rows.then(|| RowKernel { arithmetic, ..RowKernel::for_populations(src.bytes()) });
    stream_collide_with(kernel, grid, collision, src, dst, solids, exchange)
}

/// `stream_collide` with the rows computed by `kernel`, or node by node everywhere for `None`
/// (the reference the row kernel is checked against in tests and `lb_bench`). The row kernel
/// has no body force.
pub fn stream_collide_with(
    kernel: Option<RowKernel>,
    grid: &Grid,
    collision: &Collision,
    src: &Populations,
    dst: &mut Populations,
    solids: &SolidField,
    exchange: &mut MomentumExchange,
) -> Option<Unstable> {
    assert_eq!(src.n_nodes, grid.n_nodes());
    assert_eq!((dst.n_nodes, dst.stride), (src.n_nodes, src.stride));
    if kernel.is_some() {
        assert!(collision.body_force == [0.0; 3], "the row kernel has no forcing");
    }
    let stride = src.stride;
    let unstable = match (&src.data, &mut dst.data) {
        (Storage::Double(s), Storage::Double(d)) => sweep_rows(grid, collision, s, d, stride, solids, exchange, kernel),
        (Storage::Single(s), Storage::Single(d)) => sweep_rows(grid, collision, s, d, stride, solids, exchange, kernel),
        _ => panic!("the sweep's source and destination populations differ in precision"),
    };
    // every row wrote its x halo (`Sweep::fill_x_halo`)
    dst.x_halo_filled = grid.wraps_x();
    unstable
}

#[allow(clippy::too_many_arguments)]
fn sweep_rows<T: Stored>(
    grid: &Grid,
    collision: &Collision,
    src: &[T],
    dst: &mut [T],
    stride: usize,
    solids: &SolidField,
    exchange: &mut MomentumExchange,
    kernel: Option<RowKernel>,
) -> Option<Unstable> {
    exchange.resize(grid.n[1] * grid.n[2]);
    assert!(src.len() >= Q * stride && dst.len() >= Q * stride);
    let offsets = source_offsets(grid);
    let max_u2 = (MAX_LATTICE_MACH * MAX_LATTICE_MACH) * CS2;
    let sweep = Sweep {
        grid,
        collision,
        src,
        stride,
        solids,
        offsets,
        out: Disjoint::new(dst),
        exchange: ExchangeOut { rows: Disjoint::new(&mut exchange.rows) },
        max_u2,
        omega: 1.0 / collision.tau,
        forced: collision.body_force != [0.0; 3],
        // only the row kernel reads it
        cover_rows: kernel.map(|_| CoverRows::new(grid, solids)),
        fill_x_halo: grid.wraps_x(),
    };
    let (ny, nz) = (grid.n[1], grid.n[2]);
    let mut row_flags = vec![false; nz * ny];
    let flags = Disjoint::new(&mut row_flags);
    for_each_row(nz * ny, RowScratch::new, |scratch, row| {
        let (z, y) = (row / ny, row % ny + 1);
        scratch.loads.clear();
        let sound = match kernel {
            Some(kernel) => kernel.run(&sweep, y, z, scratch),
            None => sweep.scalar_row(y, z, &mut scratch.loads),
        };
        // SAFETY: each row writes its own loads.
        unsafe { sweep.exchange.swap(row, &mut scratch.loads) };
        // SAFETY: each row writes its own flag.
        unsafe { flags.write(row, !sound) };
    });
    let row = row_flags.iter().position(|&bad| bad)?;
    Some(locate_unstable(grid, collision, src, stride, &offsets, row, max_u2))
}

/// The first unstable node of `row` (rare: only when the sweep flagged the row).
fn locate_unstable<T: Stored>(
    grid: &Grid,
    collision: &Collision,
    src: &[T],
    stride: usize,
    offsets: &[isize; Q],
    row: usize,
    max_u2: f64,
) -> Unstable {
    let (z, y) = (row / grid.n[1], row % grid.n[1] + 1);
    let mut f = [0.0; Q];
    let mut first = None;
    let forced = collision.body_force != [0.0; 3];
    for x in 1..=grid.n[0] {
        let n = grid.index(x, y, z);
        gather(grid, src, stride, offsets, x, y, z, n, &mut f);
        let (rho, _, u2) = node_velocity(&f, collision, forced, T::DEVIATIONS);
        let (gx, gy) = grid.global_xy(x, y);
        let here = Unstable { node: [gx, gy, grid.offset[2] + z], density: rho, speed: u2.sqrt() };
        first.get_or_insert(here);
        if !f64::sound(rho, u2, max_u2) {
            return here;
        }
    }
    first.expect("a row has nodes")
}
