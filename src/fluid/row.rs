//! The row kernel of the sweep: one row of nodes along x, without forcing, in chunks of
//! `CHUNK` nodes.
//!
//! Each direction's streamed-in populations of a row are one contiguous run of the source: the
//! row shifted by c_i; through a wall, the opposite direction's run of the row itself (half-way
//! bounce-back); with periodic z, the row of the wrapped plane. Per chunk the kernel loads the
//! 19 runs into an L1-resident block (converting single-precision storage to f64), computes
//! density and velocity in one pass and the BGK relaxation direction pair by direction pair
//! (f^eq of -c_i shares all but the sign of 3 c_i.u with f^eq of c_i), then adds the covered
//! nodes' PSM terms and writes the 19 runs out, with streaming (non-temporal) stores for whole
//! cache lines when the populations are far larger than the caches. The loops run over x with
//! the velocity components written out per direction, so they vectorise (AVX-512 or AVX2 where
//! the CPU has them, chosen at run time) and skip the zero components of c_i.
//!
//! Every expression is `moments`, `equilibrium` and `collide_node` with the terms of c_i = 0
//! left out and +-1 products written as sums and differences, in the same order; the IEEE
//! results are the same, so the nodes come out bitwise as node by node.

use super::row_psm::covered_nodes;
use super::sweep::Sweep;
use crate::lattice::{Stored, ZBoundary, C, OPPOSITE, Q, W};

/// Nodes per chunk: a multiple of 16, so full chunks are whole cache lines in either precision.
pub const CHUNK: usize = 64;

/// Populations (both grids) above this size take streaming stores: they cannot stay in cache
/// from one step to the next, so reading the written lines first (write-allocate) is waste.
pub const STREAMING_BYTES: usize = 64 << 20;

/// Per-thread scratch of the row kernel (about 26 KB: stays in L1).
pub struct RowScratch {
    /// Streamed-in populations of the chunk, direction-major.
    pub(super) f: [[f64; CHUNK]; Q],
    /// Post-collision populations of the chunk.
    pub(super) post: [[f64; CHUNK]; Q],
    pub(super) rho: [f64; CHUNK],
    pub(super) u: [[f64; CHUNK]; 3],
    pub(super) usq: [f64; CHUNK],
    /// Weight B and solid velocity of each node's first sphere (0 on fluid nodes), and the
    /// momentum it receives.
    pub(super) b: [f64; CHUNK],
    pub(super) us: [[f64; CHUNK]; 3],
    pub(super) p: [[f64; CHUNK]; 3],
}

impl RowScratch {
    pub fn new() -> Box<RowScratch> {
        Box::new(RowScratch {
            f: [[0.0; CHUNK]; Q],
            post: [[0.0; CHUNK]; Q],
            rho: [0.0; CHUNK],
            u: [[0.0; CHUNK]; 3],
            usq: [0.0; CHUNK],
            b: [0.0; CHUNK],
            us: [[0.0; CHUNK]; 3],
            p: [[0.0; CHUNK]; 3],
        })
    }
}

/// The instruction set the row kernel is compiled for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Isa {
    /// The target's baseline (SSE2 on x86_64).
    Baseline,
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
            if has!("avx512f") && has!("avx512dq") && has!("avx512vl") && has!("avx2") {
                return Isa::Avx512;
            }
            if has!("avx2") {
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

/// How the rows of one sweep run.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct RowKernel {
    pub isa: Isa,
    /// Streaming stores for the whole cache lines of a row.
    pub streaming: bool,
}

impl RowKernel {
    /// The best kernel for populations of `bytes` (one grid) on this CPU.
    pub fn for_populations(bytes: usize) -> RowKernel {
        RowKernel { isa: Isa::detect(), streaming: 2 * bytes > STREAMING_BYTES }
    }

    /// Stream and collide row (y, z); returns whether every node is sound.
    pub(super) fn run<T: Stored>(self, sweep: &Sweep<T>, y: usize, z: usize, s: &mut RowScratch) -> bool {
        match self.isa {
            Isa::Baseline => row(sweep, y, z, s, self.streaming),
            // SAFETY: `Isa::detect` found the instruction set on this CPU.
            #[cfg(target_arch = "x86_64")]
            Isa::Avx2 => unsafe { row_avx2(sweep, y, z, s, self.streaming) },
            #[cfg(target_arch = "x86_64")]
            Isa::Avx512 => unsafe { row_avx512(sweep, y, z, s, self.streaming) },
            #[cfg(not(target_arch = "x86_64"))]
            _ => row(sweep, y, z, s, self.streaming),
        }
    }
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn row_avx2<T: Stored>(sweep: &Sweep<T>, y: usize, z: usize, s: &mut RowScratch, streaming: bool) -> bool {
    row(sweep, y, z, s, streaming)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f,avx512dq,avx512vl,avx2")]
unsafe fn row_avx512<T: Stored>(sweep: &Sweep<T>, y: usize, z: usize, s: &mut RowScratch, streaming: bool) -> bool {
    row(sweep, y, z, s, streaming)
}

/// Where direction i of a row streams in from.
#[derive(Clone, Copy)]
struct Source {
    /// Index of the row's first node's source value.
    start: usize,
    /// Weight used to load the stored value (that of the direction stored there).
    w: f64,
    /// Momentum the moving top wall adds (bounce-back through it), if any.
    wall: Option<f64>,
}

#[inline(always)]
fn row<T: Stored>(sweep: &Sweep<T>, y: usize, z: usize, s: &mut RowScratch, streaming: bool) -> bool {
    let grid = sweep.grid;
    let nx = grid.n[0];
    let nz = grid.n[2] as isize;
    let stride = sweep.stride;
    let start = grid.index(1, y, z);
    let top_velocity = match grid.z_boundary {
        ZBoundary::Walls { top_velocity } => Some(top_velocity),
        ZBoundary::Periodic => None,
    };
    let mut sources = [Source { start: 0, w: 0.0, wall: None }; Q];
    for (i, source) in sources.iter_mut().enumerate() {
        let zs = z as isize - C[i][2] as isize;
        *source = match top_velocity {
            _ if zs >= 0 && zs < nz => {
                Source { start: ((i * stride + start) as isize - sweep.offsets[i]) as usize, w: W[i], wall: None }
            }
            // periodic along z: the row of the wrapped plane
            None => {
                let (xs, ys) = ((1 - C[i][0]) as usize, (y as isize - C[i][1] as isize) as usize);
                Source { start: i * stride + grid.index(xs, ys, zs.rem_euclid(nz) as usize), w: W[i], wall: None }
            }
            Some(top) => {
                let o = OPPOSITE[i];
                let wall = (zs >= nz).then(|| {
                    let cu = C[i][0] as f64 * top[0] + C[i][1] as f64 * top[1];
                    6.0 * W[i] * cu
                });
                Source { start: o * stride + start, w: W[o], wall }
            }
        };
    }
    // chunks: up to the first cache line of the output rows, whole chunks, the rest; streaming
    // stores need every plane's rows at the same offset in a line (`Populations::stride`)
    let streaming = streaming && (stride * std::mem::size_of::<T>()).is_multiple_of(64);
    let line = 64 / std::mem::size_of::<T>();
    let misaligned = (sweep.out.address(start) % 64) / std::mem::size_of::<T>();
    let head = if misaligned == 0 { 0 } else { (line - misaligned).min(nx) };
    let covered = sweep.covered_rows[z * grid.n[1] + y - 1];
    let mut sound = true;
    let mut x0 = 0;
    while x0 < nx {
        let len = if x0 == 0 && head > 0 { head } else { CHUNK.min(nx - x0) };
        sound &= chunk(sweep, &sources, (y, z, covered), start, x0, len, s, streaming && len == CHUNK);
        x0 += len;
    }
    if streaming {
        fence();
    }
    sound
}

/// Stream and collide nodes `x0 .. x0 + len` (0-based) of the row starting at `start`
/// (`covered`: whether the row has covered nodes).
#[inline(always)]
#[allow(clippy::too_many_arguments)]
fn chunk<T: Stored>(
    sweep: &Sweep<T>,
    sources: &[Source; Q],
    (y, z, covered): (usize, usize, bool),
    start: usize,
    x0: usize,
    len: usize,
    s: &mut RowScratch,
    whole_lines: bool,
) -> bool {
    let data = sweep.src;
    // load
    for i in 0..Q {
        let src = &data[sources[i].start + x0..sources[i].start + x0 + len];
        let (w, dst) = (sources[i].w, &mut s.f[i][..len]);
        match sources[i].wall {
            None => dst.iter_mut().zip(src).for_each(|(d, v)| *d = v.load(w)),
            Some(wall) => dst.iter_mut().zip(src).for_each(|(d, v)| *d = v.load(w) + wall),
        }
    }
    let sound = moments(s, len, sweep.max_u2);
    relax(s, len, sweep.omega);

    let covered_sound = !covered || covered_nodes(sweep, s, (y, z), start + x0, x0, len);

    // store
    let stride = sweep.stride;
    for i in 0..Q {
        // SAFETY: this row's nodes are written by this row only.
        let out = unsafe { sweep.out.slice_mut(i * stride + start + x0, len) };
        let post = &s.post[i][..len];
        if whole_lines {
            let mut buf = [T::default(); CHUNK];
            buf.iter_mut().zip(post).for_each(|(b, v)| *b = T::store(*v, W[i]));
            // SAFETY: `row` aligned whole chunks to cache lines of the output.
            unsafe { stream_lines(out, &buf) };
        } else {
            out.iter_mut().zip(post).for_each(|(o, v)| *o = T::store(*v, W[i]));
        }
    }
    sound && covered_sound
}

/// Density, velocity and 3/2 u^2 of the chunk, as `moments` and `collide_node` compute them:
/// j = sum_i c_i f_i in direction order with the zero terms left out. Returns whether every
/// node is sound (positive density, speed within the limit).
#[inline(always)]
fn moments(s: &mut RowScratch, len: usize, max_u2: f64) -> bool {
    let f = &s.f;
    let [ux, uy, uz] = &mut s.u;
    let mut sound = true;
    for x in 0..len {
        let v = |i: usize| f[i][x];
        let mut rho = v(0);
        for i in 1..Q {
            rho += v(i);
        }
        let jx = v(1) - v(2) + v(7) - v(8) + v(9) - v(10) + v(11) - v(12) + v(13) - v(14);
        let jy = v(3) - v(4) + v(7) - v(8) - v(9) + v(10) + v(15) - v(16) + v(17) - v(18);
        let jz = v(5) - v(6) + v(11) - v(12) - v(13) + v(14) + v(15) - v(16) - v(17) + v(18);
        let (vx, vy, vz) = (jx / rho, jy / rho, jz / rho);
        let u2 = vx * vx + vy * vy + vz * vz;
        sound &= rho > 0.0 && u2 <= max_u2;
        s.rho[x] = rho;
        ux[x] = vx;
        uy[x] = vy;
        uz[x] = vz;
        s.usq[x] = 1.5 * u2;
    }
    sound
}

/// BGK relaxation of the chunk towards the equilibrium, direction pair by direction pair.
#[inline(always)]
fn relax(s: &mut RowScratch, len: usize, omega: f64) {
    let RowScratch { f, post, rho, u, usq, .. } = s;
    let [ux, uy, uz] = &*u;
    // rest: c.u = 0
    let w0 = W[0];
    for x in 0..len {
        let feq = w0 * rho[x] * (1.0 - usq[x]);
        post[0][x] = f[0][x] - omega * (f[0][x] - feq);
    }
    // the pair (i, i + 1) = (c, -c), with c.u written out
    macro_rules! pair {
        ($i:literal, [$cx:literal, $cy:literal, $cz:literal], |$x:ident| $cu:expr) => {{
            const _: () = assert!(C[$i][0] == $cx && C[$i][1] == $cy && C[$i][2] == $cz && OPPOSITE[$i] == $i + 1);
            let w = W[$i];
            let (fi, fo) = (&f[$i], &f[$i + 1]);
            let (lo, hi) = post.split_at_mut($i + 1);
            let (pi, po) = (&mut lo[$i], &mut hi[0]);
            for $x in 0..len {
                let cu = $cu;
                let wr = w * rho[$x];
                let (three, sq) = (3.0 * cu, 4.5 * cu * cu);
                let feq_i = wr * (1.0 + three + sq - usq[$x]);
                let feq_o = wr * (1.0 - three + sq - usq[$x]);
                pi[$x] = fi[$x] - omega * (fi[$x] - feq_i);
                po[$x] = fo[$x] - omega * (fo[$x] - feq_o);
            }
        }};
    }
    pair!(1, [1, 0, 0], |x| ux[x]);
    pair!(3, [0, 1, 0], |x| uy[x]);
    pair!(5, [0, 0, 1], |x| uz[x]);
    pair!(7, [1, 1, 0], |x| ux[x] + uy[x]);
    pair!(9, [1, -1, 0], |x| ux[x] - uy[x]);
    pair!(11, [1, 0, 1], |x| ux[x] + uz[x]);
    pair!(13, [1, 0, -1], |x| ux[x] - uz[x]);
    pair!(15, [0, 1, 1], |x| uy[x] + uz[x]);
    pair!(17, [0, 1, -1], |x| uy[x] - uz[x]);
}

/// Copy `buf` to `out` (whole cache lines, `out` aligned to 64 bytes) with streaming stores.
///
/// # Safety
/// `out` must start on a 64-byte boundary and `buf` fill whole cache lines.
#[inline(always)]
unsafe fn stream_lines<T: Copy>(out: &mut [T], buf: &[T; CHUNK]) {
    #[cfg(target_arch = "x86_64")]
    {
        use std::arch::x86_64::{__m128i, _mm_loadu_si128, _mm_stream_si128};
        let bytes = std::mem::size_of_val(buf);
        debug_assert!(out.len() == CHUNK && (out.as_ptr() as usize).is_multiple_of(64) && bytes.is_multiple_of(64));
        let (d, s) = (out.as_mut_ptr() as *mut __m128i, buf.as_ptr() as *const __m128i);
        for k in 0..bytes / 16 {
            _mm_stream_si128(d.add(k), _mm_loadu_si128(s.add(k)));
        }
    }
    #[cfg(not(target_arch = "x86_64"))]
    out.copy_from_slice(buf);
}

/// Order the row's streaming stores before anything the thread does next.
#[inline(always)]
fn fence() {
    #[cfg(target_arch = "x86_64")]
    // SAFETY: sfence has no preconditions.
    unsafe {
        std::arch::x86_64::_mm_sfence()
    };
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::lattice::moments as node_moments;

    /// The chunk's moments are `moments` to the bit (the order of the sums is the same).
    #[test]
    fn chunk_moments_are_the_node_moments_bitwise() {
        let mut s = RowScratch::new();
        let mut state = 0x9e3779b97f4a7c15u64;
        for x in 0..CHUNK {
            for i in 0..Q {
                state ^= state << 13;
                state ^= state >> 7;
                state ^= state << 17;
                s.f[i][x] = W[i] * (1.0 + 0.1 * ((state >> 11) as f64 / (1u64 << 53) as f64 - 0.5));
            }
        }
        assert!(moments(&mut s, CHUNK, 1.0));
        for x in 0..CHUNK {
            let f: [f64; Q] = std::array::from_fn(|i| s.f[i][x]);
            let (rho, j) = node_moments(&f);
            assert_eq!(rho.to_bits(), s.rho[x].to_bits());
            for k in 0..3 {
                assert_eq!((j[k] / rho).to_bits(), s.u[k][x].to_bits(), "x {x} k {k}");
            }
        }
    }
}
