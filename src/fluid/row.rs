//! The row kernel of the sweep: one row of nodes along x, without forcing, in chunks of
//! `CHUNK` nodes.
//!
//! Each direction's streamed-in populations of a row are one contiguous run of the source: the
//! row shifted by c_i; through a wall, the opposite direction's run of the row itself (half-way
//! bounce-back); with periodic z, the row of the wrapped plane. The kernel takes a chunk's nodes
//! in blocks of `V::N` (8 with AVX-512, 4 with AVX2, 2 with SSE2; in f32 arithmetic 16, 8 and 4:
//! `lattice::lanes`): a block loads its 19 runs into vector registers (converting
//! single-precision storage to f64, unless the sweep computes in f32), computes density,
//! velocity and the BGK relaxation (`lattice::bgk`, pair by pair of opposite directions), adds
//! a covered node's first-sphere PSM term (blocks with a covered node only), and leaves the
//! post-collision block in an L1-resident scratch. The chunk's further spheres
//! and momentum exchange follow (`row_psm.rs`), then its 19 runs are written out, with streaming
//! (non-temporal) stores for whole cache lines when the populations are far larger than the
//! caches. There, a chunk's blocks in whole lines that nothing after them changes stream
//! straight from their registers instead, a whole line per direction at a time (one block, or
//! two whose first waits in the scratch's halves: `BlockOut`; the values of the row's end nodes
//! that the x halo takes are kept in the scratch too). On such populations
//! each block also asks for its source runs' lines `PREFETCH_NODES` ahead, and each row for the
//! covers and spheres of the rows after it (`prefetch_solids`). The instruction set is chosen at
//! run time.
//!
//! The moments and the relaxation are `collide_node`'s own functions (`lattice::bgk`, written
//! once over `Lane` for every width), and the PSM term is `psm_collide`'s; the IEEE results are
//! the same, so the nodes come out bitwise as node by node (in f32 arithmetic, as the one-node f32
//! lane computes them).

use super::kernel::{Isa, RowKernel, RowScratch, Sweep, CHUNK, PREFETCH_NODES};
use super::leave_out::{left_out, part};
use super::row_psm::{covered_nodes, first_spheres, prefetch_solids, CoveredBits};
use crate::lattice::bgk::{bgk, lane_moments};
use crate::lattice::lanes::Lane;
#[cfg(target_arch = "x86_64")]
use crate::lattice::lanes::{S16, S4, S8, V2, V4, V8};
use crate::lattice::{Stored, ZBoundary, C, MINUS_X, OPPOSITE, PLUS_X, Q, W};
use crate::memory::{fence, prefetch};
use crate::psm::{cross, superposition_terms, RowCovers, SolidOperator};

impl RowKernel {
    /// Stream and collide row (y, z); returns whether every node is sound.
    pub(super) fn run<T: Stored>(self, sweep: &Sweep<T>, y: usize, z: usize, s: &mut RowScratch) -> bool {
        match (self.isa, self.in_f32::<T>()) {
            // SAFETY: x86_64 has SSE2.
            #[cfg(target_arch = "x86_64")]
            (Isa::Baseline, false) => unsafe { row::<T, V2>(sweep, y, z, s, self) },
            #[cfg(target_arch = "x86_64")]
            (Isa::Baseline, true) => unsafe { row::<T, S4>(sweep, y, z, s, self) },
            // SAFETY: `Isa::detect` found the instruction set on this CPU.
            #[cfg(target_arch = "x86_64")]
            (Isa::Avx2, false) => unsafe { row_avx2::<T, V4>(sweep, y, z, s, self) },
            #[cfg(target_arch = "x86_64")]
            (Isa::Avx2, true) => unsafe { row_avx2::<T, S8>(sweep, y, z, s, self) },
            #[cfg(target_arch = "x86_64")]
            (Isa::Avx512, false) => unsafe { row_avx512::<T, V8>(sweep, y, z, s, self) },
            #[cfg(target_arch = "x86_64")]
            (Isa::Avx512, true) => unsafe { row_avx512::<T, S16>(sweep, y, z, s, self) },
            // SAFETY: f64 and f32 need no instruction set.
            #[cfg(not(target_arch = "x86_64"))]
            (_, false) => unsafe { row::<T, f64>(sweep, y, z, s, self) },
            #[cfg(not(target_arch = "x86_64"))]
            (_, true) => unsafe { row::<T, f32>(sweep, y, z, s, self) },
        }
    }
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
unsafe fn row_avx2<T: Stored, V: Lane>(
    sweep: &Sweep<T>,
    y: usize,
    z: usize,
    s: &mut RowScratch,
    kernel: RowKernel,
) -> bool {
    row::<T, V>(sweep, y, z, s, kernel)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f,avx512dq,avx512vl,avx2,fma")]
unsafe fn row_avx512<T: Stored, V: Lane>(
    sweep: &Sweep<T>,
    y: usize,
    z: usize,
    s: &mut RowScratch,
    kernel: RowKernel,
) -> bool {
    row::<T, V>(sweep, y, z, s, kernel)
}

/// Where direction i of a row streams in from.
#[derive(Clone, Copy)]
struct Source {
    /// Index of the row's first node's source value.
    start: usize,
    /// Momentum the moving top wall adds (bounce-back through it), if any.
    wall: Option<f64>,
}

/// Stream and collide row (y, z) in chunks, blocks of `V::N` nodes at a time.
///
/// # Safety
/// The CPU has `V`'s instruction set.
#[inline(always)]
unsafe fn row<T: Stored, V: Lane>(sweep: &Sweep<T>, y: usize, z: usize, s: &mut RowScratch, kernel: RowKernel) -> bool {
    let grid = sweep.grid;
    let nx = grid.n[0];
    let nz = grid.n[2] as isize;
    let stride = sweep.stride;
    let start = grid.index(1, y, z);
    let top_velocity = match grid.z_boundary {
        ZBoundary::Walls { top_velocity } => Some(top_velocity),
        ZBoundary::Periodic => None,
    };
    let mut sources = [Source { start: 0, wall: None }; Q];
    for (i, source) in sources.iter_mut().enumerate() {
        let zs = z as isize - C[i][2] as isize;
        *source = match top_velocity {
            _ if zs >= 0 && zs < nz => {
                Source { start: ((i * stride + start) as isize - sweep.offsets[i]) as usize, wall: None }
            }
            // periodic along z: the row of the wrapped plane
            None => {
                let (xs, ys) = ((1 - C[i][0]) as usize, (y as isize - C[i][1] as isize) as usize);
                Source { start: i * stride + grid.index(xs, ys, zs.rem_euclid(nz) as usize), wall: None }
            }
            Some(top) => {
                let o = OPPOSITE[i];
                let wall = (zs >= nz).then(|| {
                    let cu = C[i][0] as f64 * top[0] + C[i][1] as f64 * top[1];
                    6.0 * W[i] * cu
                });
                Source { start: o * stride + start, wall }
            }
        };
    }
    // chunks: up to the first cache line of the output rows, whole chunks, the rest; streaming
    // stores need every plane's rows at the same offset in a line (`Populations::stride`)
    let streaming = kernel.streaming && (stride * std::mem::size_of::<T>()).is_multiple_of(64);
    let line = 64 / std::mem::size_of::<T>();
    let misaligned = (sweep.out.address(start) % 64) / std::mem::size_of::<T>();
    let head = if misaligned == 0 { 0 } else { (line - misaligned).min(nx) };
    let cover_rows = sweep.cover_rows();
    let row_index = z * grid.n[1] + y - 1;
    let mut covers = cover_rows.row(row_index);
    if kernel.prefetch && !left_out(part::PREFETCH) {
        prefetch_solids(sweep, row_index);
    }
    // the blocks read each source's run of the row unchecked
    assert!(sources.iter().all(|s| s.start + nx <= sweep.src.len()), "a source run leaves the populations");
    // only rows next to a moving wall add its momentum (a variant of the kernel without it)
    let walls = sources.iter().any(|s| s.wall.is_some());
    let mut sound = true;
    let (mut x0, mut len) = (0, 0);
    // the row's post-collision values at x = 1 that its x halo takes (`Sweep::fill_x_halo`)
    let mut first = [0.0; 5];
    while x0 < nx {
        len = if x0 == 0 && head > 0 { head } else { CHUNK.min(nx - x0) };
        // SAFETY: the caller's promise.
        let chunk_covers = cover_rows.take(&mut covers, start + x0 + len);
        // the chunk's values in whole lines of the output, streamed out: all but the head chunk
        // start a line; the row's last chunk may end inside one (that part is stored)
        let in_lines = if streaming && !(x0 == 0 && head > 0) { len - len % line } else { 0 };
        let place = (y, z, &chunk_covers);
        // a macro, not a closure: closures are not inlined into the instruction set's kernels
        macro_rules! chunk_with {
            ($walls:literal, $prefetch:literal) => {
                chunk::<T, V, $walls, $prefetch>(sweep, &sources, place, start, x0, len, s, in_lines)
            };
        }
        // SAFETY: the caller's promise.
        sound &= unsafe {
            match (walls, kernel.prefetch) {
                (true, true) => chunk_with!(true, true),
                (true, false) => chunk_with!(true, false),
                (false, true) => chunk_with!(false, true),
                (false, false) => chunk_with!(false, false),
            }
        };
        if x0 == 0 {
            first = MINUS_X.map(|i| s.post[i][0]);
        }
        x0 += len;
    }
    if sweep.fill_x_halo {
        // x = nx is the last chunk's last node
        let last = PLUS_X.map(|i| s.post[i][len - 1]);
        // SAFETY: this row is written by this thread only (the caller's promise).
        unsafe { sweep.fill_x_halo(y, z, first, last) };
    }
    if streaming {
        fence();
    }
    sound
}

/// Stream and collide nodes `x0 .. x0 + len` (0-based) of the row starting at `start`
/// (`covers`: the covers of these nodes). `WALLS`: some source runs through a moving wall and
/// takes its momentum (`Source::wall`); without, the blocks skip the test. `PREFETCH`: each
/// block asks for its source runs `PREFETCH_NODES` ahead. The first `in_lines` values of each
/// direction (whole cache lines of the output, from the chunk's first node) are streamed out.
///
/// # Safety
/// The CPU has `V`'s instruction set, and each source holds the row's run (`row` checks).
#[inline(always)]
#[allow(clippy::too_many_arguments)]
unsafe fn chunk<T: Stored, V: Lane, const WALLS: bool, const PREFETCH: bool>(
    sweep: &Sweep<T>,
    sources: &[Source; Q],
    (y, z, covers): (usize, usize, &RowCovers),
    start: usize,
    x0: usize,
    len: usize,
    s: &mut RowScratch,
    in_lines: usize,
) -> bool {
    // blocks of V::N nodes; the last may reach past the chunk into the row's next nodes (it
    // computes them from their own sources, and the store below writes `len` nodes only), or
    // start earlier and overlap the one before (it writes the same values again)
    let superposition = sweep.collision.solid == SolidOperator::Superposition;
    let first = start + x0;
    let covered = !covers.is_empty() && !left_out(part::CHUNKS);
    // the nodes with a first sphere (their blocks add the superposition term)
    let bits = if covered && superposition {
        first_spheres(sweep, s, (y, z), covers, (first, x0), len, V::N)
    } else {
        CoveredBits::default()
    };
    let spheres = bits.nodes;
    let pass = Covered { first_sphere: spheres != 0, f: covered && !superposition };
    let term = !left_out(part::TERM);
    // a block whose nodes are all fluid skips the term (it would add zeros); a macro, not a
    // closure: closures are not inlined into the instruction set's kernels
    macro_rules! block_pass {
        ($at:expr, $n:expr) => {
            Covered { first_sphere: term && (spheres >> $at) & ((1 << $n) - 1) != 0, f: pass.f }
        };
    }
    let (data, nx) = (sweep.src, sweep.grid.n[0]);
    let constants = (sweep.omega, sweep.max_u2);
    let stride = sweep.stride;
    // the chunk's whole lines, where nothing after its blocks changes them (no covers, or the
    // superposition operator: its further spheres come after, at shared nodes only), stream
    // their blocks straight out; the row's first and last node's values that the x halo takes
    // are kept in the scratch as well
    let direct = DirectLines::<T, V>::new(
        if !covered || superposition { in_lines } else { 0 },
        sweep.out.address(start + x0) as *mut T,
        stride,
    );
    let (row_first, row_last) = (x0 == 0, x0 + len == nx);
    // bit k: the block at k V::N went straight out
    let mut direct_blocks = 0u64;
    let mut sound = true;
    let mut x = 0;
    while x < len {
        let at = if x0 + x + V::N <= nx {
            x
        } else if len >= V::N {
            len - V::N
        } else {
            break;
        };
        let out = direct.block(at, bits.shared);
        direct_blocks |= (!matches!(out, BlockOut::Scratch) as u64) << (at / V::N);
        let keep = (row_first && at == 0, row_last && (at..at + V::N).contains(&(len - 1)));
        let place = (x0 + at, at, keep);
        // SAFETY: the caller's promises; nodes at..at + V::N are in the row, and in a direct
        // chunk (whole lines of this row's output) the blocks start at multiples of V::N.
        sound &=
            unsafe { block::<T, V, WALLS, PREFETCH>(data, sources, place, (s, out), constants, block_pass!(at, V::N)) };
        x = at + V::N;
    }
    // rows shorter than a block: node by node, in the blocks' arithmetic
    for x in x..len {
        // SAFETY: f64 and f32 need no instruction set; node x is in the row.
        let place = (x0 + x, x, (false, false));
        sound &= unsafe {
            block::<T, V::One, WALLS, false>(data, sources, place, (s, BlockOut::Scratch), constants, block_pass!(x, 1))
        };
    }
    let covered_sound = !(pass.first_sphere || pass.f)
        || left_out(part::LOAD_SUMS)
        || covered_nodes(sweep, s, (y, z), covers, bits, (first, x0));

    // store, but for the blocks that went straight out
    if direct_blocks == (1 << (CHUNK / V::N)) - 1 {
        return sound && covered_sound;
    }
    for i in 0..Q {
        // SAFETY: this row's nodes are written by this row only.
        let out = unsafe { sweep.out.slice_mut(i * stride + start + x0, len) };
        let post = &s.post[i][..len];
        debug_assert!(in_lines == 0 || (out.as_ptr() as usize).is_multiple_of(64));
        for k in (0..in_lines).step_by(V::N) {
            if (direct_blocks >> (k / V::N)) & 1 != 0 {
                continue;
            }
            // SAFETY: `row` aligned these lines to cache lines of the output (`in_lines` whole
            // lines from the chunk's first node), so each block of `V::N` values is aligned to
            // its size; the CPU has V's instruction set.
            unsafe { V::load(post.as_ptr().add(k)).stream(out.as_mut_ptr().add(k)) };
        }
        out[in_lines..].iter_mut().zip(&post[in_lines..]).for_each(|(o, v)| *o = T::from_raw(*v));
    }
    sound && covered_sound
}

/// Where a block's post-collision values go.
#[derive(Clone, Copy)]
enum BlockOut<T> {
    /// The chunk's scratch (the store after the chunk streams them out).
    Scratch,
    /// Straight to the output, a whole cache line per direction (the output at the chunk's first
    /// node of direction 0, and the planes' stride).
    Line(*mut T, usize),
    /// The scratch's halves, as stored values: the first half of each direction's line.
    FirstHalf,
    /// With the halves, the whole line straight to the output (as `Line`).
    SecondHalf(*mut T, usize),
}

/// Which blocks of a chunk stream straight from their registers to the output, a whole cache
/// line per direction at a time: one block where its values are a line (double with AVX-512),
/// or two where they are half of one (single with AVX-512, double with AVX2; streamed one by
/// one, the 19 directions' half-filled lines would occupy more write-combining buffers than the
/// core has), and none where a line holds a shared node.
struct DirectLines<T, V> {
    /// Blocks per line, 0 where the chunk cannot go straight out.
    blocks: usize,
    /// The chunk's values in whole lines, from its first node.
    in_lines: usize,
    /// The output at the chunk's first node of direction 0, and the planes' stride.
    out: (*mut T, usize),
    lanes: std::marker::PhantomData<V>,
}

impl<T: Stored, V: Lane> DirectLines<T, V> {
    /// For a chunk whose first `in_lines` values are whole lines of the output and may go
    /// straight out (0: none may, as where something after its blocks changes them at other
    /// than shared nodes).
    #[inline(always)]
    fn new(in_lines: usize, out: *mut T, stride: usize) -> DirectLines<T, V> {
        let block_bytes = V::N * std::mem::size_of::<T>();
        let per_line = match 64 / block_bytes {
            1 | 2 if 64 % block_bytes == 0 => 64 / block_bytes,
            _ => 0,
        };
        let blocks = if in_lines > 0 { per_line } else { 0 };
        DirectLines { blocks, in_lines, out: (out, stride), lanes: std::marker::PhantomData }
    }

    /// Where the block at chunk offset `at` goes, the chunk's shared nodes being the bits of
    /// `shared`: straight out only from a multiple of V::N, and inside the whole lines.
    #[inline(always)]
    fn block(&self, at: usize, shared: u64) -> BlockOut<T> {
        if self.blocks == 0 || !at.is_multiple_of(V::N) {
            return BlockOut::Scratch;
        }
        let line_start = at - at % (self.blocks * V::N);
        if line_start + self.blocks * V::N > self.in_lines {
            return BlockOut::Scratch;
        }
        let line_nodes = (1u64 << (self.blocks * V::N)) - 1;
        if (shared >> line_start) & line_nodes != 0 {
            return BlockOut::Scratch;
        }
        let (out, stride) = self.out;
        match (self.blocks, at == line_start) {
            (1, _) => BlockOut::Line(out, stride),
            (_, true) => BlockOut::FirstHalf,
            (_, false) => BlockOut::SecondHalf(out, stride),
        }
    }
}

/// What a chunk's blocks keep or add for its covered nodes.
#[derive(Clone, Copy)]
struct Covered {
    /// Add each node's first sphere's superposition term (weights and solid velocities in the
    /// scratch, `first_spheres`), and leave its momentum and the moments in the scratch.
    first_sphere: bool,
    /// Leave the streamed-in f_i in the scratch (the other solid operators).
    f: bool,
}

/// One block of `V::N` nodes at chunk offset `x` (row offset `xr`): the streamed-in f_i
/// straight from the source into registers (with `PREFETCH`, each source run's line
/// `PREFETCH_NODES` on asked for from the same address), density and velocity, the BGK
/// relaxation and (for covered chunks) the first sphere's superposition term, into the
/// scratch's post-collision runs, or as `out` says straight to the output. Returns whether
/// every node is sound.
///
/// # Safety
/// The CPU has `V`'s instruction set, and each source holds the `V::N` values from `xr` on
/// (`row` checks that each holds the row); with `BlockOut::Line`, the `V::N` values from `x` of
/// each direction's output run, and with `SecondHalf` the `2 V::N` from `x - V::N` (whose first
/// half the block before left in the halves), are this thread's to write and one cache line.
#[inline(always)]
unsafe fn block<T: Stored, V: Lane, const WALLS: bool, const PREFETCH: bool>(
    data: &[T],
    sources: &[Source; Q],
    (xr, x, (keep_first, keep_last)): (usize, usize, (bool, bool)),
    (s, out): (&mut RowScratch, BlockOut<T>),
    (omega, max_u2): (f64, f64),
    pass: Covered,
) -> bool {
    let load = |i: usize| {
        let Source { start, wall } = sources[i];
        // SAFETY: the caller's promises.
        let run = unsafe { data.as_ptr().add(start + xr) };
        if PREFETCH {
            // one address for both: a constant displacement from the load's
            prefetch(run.wrapping_add(PREFETCH_NODES));
        }
        // SAFETY: the caller's promises.
        let v = unsafe { V::load(run) };
        match wall {
            Some(wall) if WALLS => v + unsafe { V::splat(wall) },
            _ => v,
        }
    };
    // written out: a loop over the directions would keep f in memory
    let f: [V; Q] = [
        load(0),
        load(1),
        load(2),
        load(3),
        load(4),
        load(5),
        load(6),
        load(7),
        load(8),
        load(9),
        load(10),
        load(11),
        load(12),
        load(13),
        load(14),
        load(15),
        load(16),
        load(17),
        load(18),
    ];
    let (rho, u, u2) = lane_moments(|i| f[i], T::DEVIATIONS);
    let sound = V::sound(rho, u2, max_u2);
    if pass.f {
        for i in 0..Q {
            f[i].store(&mut s.f[i][x..]);
        }
    }
    let mut post = bgk(&f, rho, u, u2, omega, T::DEVIATIONS);
    if pass.first_sphere {
        rho.store(&mut s.rho[x..]);
        for d in 0..3 {
            u[d].store(&mut s.u[d][x..]);
        }
        // a macro, not a closure: closures are not inlined into the instruction set's kernels
        macro_rules! lanes {
            ($v:expr) => {
                V::load($v[x..x + V::N].as_ptr())
            };
        }
        let b = lanes!(s.b);
        let us = [lanes!(s.us[0]), lanes!(s.us[1]), lanes!(s.us[2])];
        let momentum = superposition_terms(b, rho, (u, u2), us, &mut post);
        // its torque about the first sphere's centre, lever x momentum (as `RowLoads::add`)
        let lever = [lanes!(s.lever[0]), lanes!(s.lever[1]), lanes!(s.lever[2])];
        let torque = cross(lever, momentum);
        for d in 0..3 {
            momentum[d].store(&mut s.p[d][x..]);
            torque[d].store(&mut s.t[d][x..]);
        }
    }
    // the values of the row's first and last node that the x halo takes (`Sweep::fill_x_halo`),
    // from a block that goes straight out
    if keep_first && !matches!(out, BlockOut::Scratch) {
        for i in MINUS_X {
            post[i].store(&mut s.post[i][x..]);
        }
    }
    if keep_last && !matches!(out, BlockOut::Scratch) {
        for i in PLUS_X {
            post[i].store(&mut s.post[i][x..]);
        }
    }
    // loops, not closures: closures are not inlined into the instruction set's kernels
    match out {
        BlockOut::Scratch => {
            for i in 0..Q {
                post[i].store(&mut s.post[i][x..]);
            }
        }
        BlockOut::Line(out, stride) => {
            for i in 0..Q {
                // SAFETY: the caller's promise
                unsafe { post[i].stream(out.add(i * stride + x)) };
            }
        }
        BlockOut::FirstHalf => {
            for i in 0..Q {
                // SAFETY: a half line holds V::N stored values and is aligned to a line
                unsafe { post[i].put(s.halves[i].0.as_mut_ptr() as *mut T) };
            }
        }
        BlockOut::SecondHalf(out, stride) => {
            for i in 0..Q {
                let first = s.halves[i].0.as_ptr() as *const T;
                // SAFETY: the caller's promise; the block before put this direction's half
                unsafe { post[i].stream_pair(first, out.add(i * stride + x - V::N)) };
            }
        }
    }
    sound
}
