//! The fused stream-collide sweep (pull scheme): each interior node gathers f_i from
//! `x - c_i` (post-collision values of the last step, halo included), collides and stores its
//! post-collision populations. Walls at z are half-way bounce-back inside the gather.

use super::row::RowScratch;
pub use super::row::{Isa, RowKernel};
use crate::disjoint::Disjoint;
use crate::lattice::bgk::{bgk, lane_moments, squared};
use crate::lattice::lanes::Lane;
use crate::lattice::{Grid, Populations, Storage, Stored, ZBoundary};
use crate::lattice::{C, CS2, MINUS_X, OPPOSITE, PLUS_X, Q, W};
use crate::psm::{
    psm_collide, Cover, CoverRows, MomentumExchange, RowLoads, SolidField, SolidOperator, Weighting, MAX_COVER,
};

/// Fastest lattice speed a node may have before the sweep reports it unstable: Mach 0.5
/// (`|u| / c_s`). Spinner runs stay below Mach 0.02; past 0.5 BGK is meaningless.
pub const MAX_LATTICE_MACH: f64 = 0.5;

/// A node the sweep found unstable: NaN, a density that is not positive, or a speed past
/// `MAX_LATTICE_MACH`, from the populations streamed into it (lattice units).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Unstable {
    /// Global lattice indices (i, j, k) of the node.
    pub node: [usize; 3],
    pub density: f64,
    pub speed: f64,
}

/// Collision parameters of one sweep (lattice units).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Collision {
    /// BGK relaxation time.
    pub tau: f64,
    /// Uniform body force density (Guo et al. 2002 forcing); zero for none.
    pub body_force: [f64; 3],
    pub solid: SolidOperator,
    pub weighting: Weighting,
}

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

/// Density, velocity and u^2 of a node as the sweep collides it from its values `f` (f_i, or
/// f_i - w_i with `deviations`; `lane_moments`, the row kernel's), with the Guo velocity shift
/// u += F / (2 rho) when `forced`.
#[inline(always)]
fn node_velocity(f: &[f64; Q], collision: &Collision, forced: bool, deviations: bool) -> (f64, [f64; 3], f64) {
    let (rho, mut u, u2) = lane_moments(|i| f[i], deviations);
    if !forced {
        return (rho, u, u2);
    }
    for k in 0..3 {
        u[k] += 0.5 * collision.body_force[k] / rho;
    }
    (rho, u, squared(u))
}

/// Guo forcing source term and the velocity shift: u = (j + F/2) / rho.
#[inline(always)]
fn guo_source(tau: f64, force: [f64; 3], u: [f64; 3], s: &mut [f64; Q]) {
    let pref = 1.0 - 0.5 / tau;
    for i in 0..Q {
        let c = [C[i][0] as f64, C[i][1] as f64, C[i][2] as f64];
        let cu = c[0] * u[0] + c[1] * u[1] + c[2] * u[2];
        let mut sum = 0.0;
        for k in 0..3 {
            sum += (3.0 * (c[k] - u[k]) + 9.0 * cu * c[k]) * force[k];
        }
        s[i] = pref * W[i] * sum;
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

/// Where the rows leave their loads on the spheres (one entry per row).
pub(super) struct ExchangeOut {
    rows: Disjoint<RowLoads>,
}

impl ExchangeOut {
    /// Swap the loads of row `row` with `loads` (the row's old list comes back to be reused).
    ///
    /// # Safety
    /// Row `row` must be written by one thread only.
    #[inline(always)]
    pub unsafe fn swap(&self, row: usize, loads: &mut RowLoads) {
        std::mem::swap(&mut self.rows.slice_mut(row, 1)[0], loads);
    }
}

/// Add the momentum `momentum[k]` a covered node at `position` gives each of its spheres to
/// its row's loads, in slot order.
#[inline(always)]
pub(super) fn add_node_loads(
    solids: &SolidField,
    cover: &Cover,
    position: [f64; 3],
    momentum: &[[f64; 3]; MAX_COVER],
    loads: &mut RowLoads,
) {
    for k in 0..cover.count {
        let j = cover.sphere[k];
        loads.add(j, solids.spheres[j as usize].lever(position), momentum[k]);
    }
}

/// What every row of one sweep shares; `T` is the storage type of the populations.
pub(super) struct Sweep<'a, T> {
    pub grid: &'a Grid,
    pub collision: &'a Collision,
    pub src: &'a [T],
    pub stride: usize,
    pub solids: &'a SolidField,
    pub offsets: [isize; Q],
    pub out: Disjoint<T>,
    pub exchange: ExchangeOut,
    pub max_u2: f64,
    /// 1 / tau, and whether a body force acts (computed once per sweep).
    pub omega: f64,
    pub forced: bool,
    /// The covers of each row (row kernel only): rows without skip the PSM passes, which
    /// visit the covered nodes only.
    pub cover_rows: Option<CoverRows<'a>>,
    /// Each row writes its own periodic x halo (`Grid::wraps_x`; `fill_x_halo`).
    pub fill_x_halo: bool,
}

impl<'a, T: Stored> Sweep<'a, T> {
    /// The covers of the rows (the row kernel's sweep has them).
    #[inline(always)]
    pub fn cover_rows(&self) -> &CoverRows<'a> {
        self.cover_rows.as_ref().expect("the row kernel's sweep has the rows' covers")
    }

    /// Write row (y, z)'s x halo as the halo exchange would copy it on a grid periodic along x
    /// on one rank: into x = 0 the post-collision values at x = nx of the directions with
    /// c_x = +1 (`last`, in `PLUS_X` order), into x = nx + 1 those at x = 1 with c_x = -1
    /// (`first`, in `MINUS_X` order).
    ///
    /// # Safety
    /// Row (y, z) is written by one thread only.
    #[inline(always)]
    pub unsafe fn fill_x_halo(&self, y: usize, z: usize, first: [f64; 5], last: [f64; 5]) {
        let (stride, nx) = (self.stride, self.grid.n[0]);
        for k in 0..5 {
            // SAFETY: the caller's promise; the halo nodes of a row belong to that row.
            unsafe {
                self.out.write(PLUS_X[k] * stride + self.grid.index(0, y, z), T::from_raw(last[k]));
                self.out.write(MINUS_X[k] * stride + self.grid.index(nx + 1, y, z), T::from_raw(first[k]));
            }
        }
    }

    /// Collide node `n` at (x, y, z) from its streamed-in values `f` (f_i, or f_i - w_i for
    /// `T::DEVIATIONS`) into `fpost`, values of the same kind (and,
    /// for a covered node, add its momentum exchange to the row's `loads`). Returns whether the
    /// node is sound.
    #[inline(always)]
    #[allow(clippy::too_many_arguments)]
    pub fn collide_node(
        &self,
        x: usize,
        y: usize,
        z: usize,
        n: usize,
        f: &[f64; Q],
        fpost: &mut [f64; Q],
        loads: &mut RowLoads,
    ) -> bool {
        let collision = self.collision;
        let (forced, omega) = (self.forced, self.omega);
        let mut source = [0.0; Q];
        let (rho, u, u2) = node_velocity(f, collision, forced, T::DEVIATIONS);
        if forced {
            guo_source(collision.tau, collision.body_force, u, &mut source);
        }
        let sound = f64::sound(rho, u2, self.max_u2);
        match self.solids.cover_of(n) {
            None => {
                *fpost = bgk(f, rho, u, u2, omega, T::DEVIATIONS);
                if forced {
                    for i in 0..Q {
                        fpost[i] += source[i];
                    }
                }
            }
            Some(c) => {
                let mut momentum = [[0.0; 3]; MAX_COVER];
                let cover = &self.solids.covers[c];
                let position = self.grid.position(x, y, z);
                let solid_velocity = self.solids.solid_velocities(cover, position);
                let b_n = psm_collide(
                    collision.solid,
                    collision.weighting,
                    collision.tau,
                    (f, T::DEVIATIONS),
                    (rho, u, u2),
                    cover,
                    &solid_velocity,
                    fpost,
                    &mut momentum,
                );
                if forced {
                    for i in 0..Q {
                        fpost[i] += (1.0 - b_n) * source[i];
                    }
                }
                add_node_loads(self.solids, cover, position, &momentum, loads);
            }
        }
        sound
    }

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
    src: &Populations,
    dst: &mut Populations,
    solids: &SolidField,
    exchange: &mut MomentumExchange,
) -> Option<Unstable> {
    let by_rows = collision.body_force == [0.0; 3];
    let kernel = by_rows.then(|| RowKernel::for_populations(src.bytes()));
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
