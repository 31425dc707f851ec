//! What the sweep's row kernels share (`row.rs`, `row_psm.rs`) and the node-by-node
//! reference (`sweep.rs`): the sweep's inputs and outputs (`Sweep`), the collision of one node
//! (`Sweep::collide_node`), the per-thread scratch of a chunk of a row, and the choice of
//! instruction set. It uses none of them.

use crate::disjoint::Disjoint;
use crate::lattice::bgk::{bgk, lane_moments, squared};
use crate::lattice::lanes::Lane;
use crate::lattice::{Arithmetic, Grid, Precision, Stored, C, MINUS_X, PLUS_X, Q, W};
use crate::psm::{psm_collide, Cover, CoverRows, RowLoads, SolidField, SolidOperator, Weighting, MAX_COVER};

/// Nodes per chunk: a multiple of 16, so full chunks are whole cache lines in either precision.
pub const CHUNK: usize = 64;
const _: () = assert!(CHUNK <= 64, "a chunk's covered nodes are the bits of a u64");

/// Populations (both grids) above this size take streaming stores and prefetches: they cannot
/// stay in cache from one step to the next, so reading the written lines first
/// (write-allocate) is waste, and every source line comes from memory.
pub const STREAMING_BYTES: usize = 64 << 20;

/// Per-thread scratch of the row kernel (about 30 KB: stays in L1).
pub struct RowScratch {
    /// Streamed-in populations of the chunk, direction-major (kept for covered nodes under the
    /// solid operators other than superposition).
    pub(super) f: [[f64; CHUNK]; Q],
    /// Post-collision populations of the chunk.
    pub(super) post: [[f64; CHUNK]; Q],
    /// Density and velocity of covered chunks (for the further spheres).
    pub(super) rho: [f64; CHUNK],
    pub(super) u: [[f64; CHUNK]; 3],
    /// Weight B and solid velocity of each node's first sphere (0 on fluid nodes), and the
    /// momentum it receives.
    pub(super) b: [f64; CHUNK],
    pub(super) us: [[f64; CHUNK]; 3],
    pub(super) p: [[f64; CHUNK]; 3],
    /// The node's position less the first sphere's centre, and the torque about it.
    pub(super) lever: [[f64; CHUNK]; 3],
    pub(super) t: [[f64; CHUNK]; 3],
    /// Each covered node's cover and first sphere.
    pub(super) cover: [u32; CHUNK],
    pub(super) sphere: [u32; CHUNK],
    /// The loads of the row's covered nodes on their spheres.
    pub(super) loads: RowLoads,
    /// A block's stored values of each direction that wait for the next block's to make a whole
    /// cache line (`Lane::put`, `Lane::stream_pair`).
    pub(super) halves: [HalfLine; Q],
}

/// Stored values of one cache line, aligned to it.
#[derive(Clone, Copy)]
#[repr(C, align(64))]
pub(super) struct HalfLine(pub [f64; 8]);

impl RowScratch {
    pub fn new() -> Box<RowScratch> {
        Box::new(RowScratch {
            f: [[0.0; CHUNK]; Q],
            post: [[0.0; CHUNK]; Q],
            rho: [0.0; CHUNK],
            u: [[0.0; CHUNK]; 3],
            b: [0.0; CHUNK],
            us: [[0.0; CHUNK]; 3],
            p: [[0.0; CHUNK]; 3],
            lever: [[0.0; CHUNK]; 3],
            t: [[0.0; CHUNK]; 3],
            cover: [0; CHUNK],
            sphere: [0; CHUNK],
            loads: RowLoads::default(),
            halves: [HalfLine([0.0; 8]); Q],
        })
    }
}

/// The instruction set the row kernel is compiled for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Isa {
    /// The target's baseline (SSE2 on x86_64).
    Baseline,
    /// AVX2 with FMA.
    Avx2,
    Avx512,
}

impl Isa {
    /// The widest this CPU runs.
    pub fn detect() -> Isa {
        #[cfg(target_arch = "x86_64")]
        {
            use std::arch::is_x86_feature_detected as has;
            // the features `row_avx512` is compiled with
            if has!("avx512f") && has!("avx512dq") && has!("avx512vl") && has!("avx2") && has!("fma") {
                return Isa::Avx512;
            }
            if has!("avx2") && has!("fma") {
                return Isa::Avx2;
            }
        }
        Isa::Baseline
    }

    /// Every instruction set this CPU runs (tests compare them).
    pub fn available() -> Vec<Isa> {
        let best = Isa::detect();
        [Isa::Baseline, Isa::Avx2, Isa::Avx512].into_iter().filter(|&i| i as u8 <= best as u8).collect()
    }
}

/// How far ahead of the block it computes a row kernel with `RowKernel::prefetch` asks for
/// each of its 19 source runs, in nodes (the best of 16 to 256 on this project's machine type,
/// `examples/sweep_time.rs`; docs/RESULTS.md, "Prefetching the source runs").
pub const PREFETCH_NODES: usize = 64;

/// How the rows of one sweep run.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct RowKernel {
    pub isa: Isa,
    /// Streaming stores for the whole cache lines of a row.
    pub streaming: bool,
    /// Software prefetches of the source runs `PREFETCH_NODES` ahead: while the core computes a
    /// block, the hardware prefetchers alone do not keep the 19 streams' next lines in flight.
    pub prefetch: bool,
    /// f32 or f64 arithmetic for single-precision populations (double-precision populations
    /// are always swept in f64).
    pub arithmetic: Arithmetic,
}

impl RowKernel {
    /// The best kernel for populations of `bytes` (one grid) on this CPU: streaming stores and
    /// prefetches where the two grids are far larger than the caches; f64 arithmetic.
    pub fn for_populations(bytes: usize) -> RowKernel {
        let large = 2 * bytes > STREAMING_BYTES;
        RowKernel { isa: Isa::detect(), streaming: large, prefetch: large, arithmetic: Arithmetic::Double }
    }

    /// Whether rows of populations stored as `T` are swept in f32.
    #[inline(always)]
    pub(super) fn in_f32<T: Stored>(&self) -> bool {
        T::PRECISION == Precision::Single && self.arithmetic == Arithmetic::Single
    }
}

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

/// Density, velocity and u^2 of a node as the sweep collides it from its values `f` (f_i, or
/// f_i - w_i with `deviations`; `lane_moments`, the row kernel's), with the Guo velocity shift
/// u += F / (2 rho) when `forced`.
#[inline(always)]
pub(super) fn node_velocity(
    f: &[f64; Q],
    collision: &Collision,
    forced: bool,
    deviations: bool,
) -> (f64, [f64; 3], f64) {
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

/// Where the rows leave their loads on the spheres (one entry per row).
pub(super) struct ExchangeOut {
    pub rows: Disjoint<RowLoads>,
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
        loads.add(j, solids.spheres()[j as usize].lever(position), momentum[k]);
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
                let cover = &self.solids.covers()[c];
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
}
