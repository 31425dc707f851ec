//! Populations f_i of every node, structure of arrays: plane `i` holds f_i of all nodes, at
//! `i * stride + node`. Planes are padded to whole 64-byte cache lines (`stride` is a multiple
//! of 16 values), so the rows of all 19 planes start at the same offset within a line and the
//! sweep can write them with streaming stores.
//!
//! Storage is double precision, or single precision of `f_i - w_i` (`Precision::Single`): the
//! deviation from the rest equilibrium keeps its relative precision where f_i itself would lose
//! three digits to the weight. Every computation is in double either way (only the stored
//! values are rounded), unless the sweep of single-precision populations is told to compute in
//! f32 (`Arithmetic::Single`). The sweep computes with the stored values as they are, widened
//! (`Stored::raw`, `Stored::DEVIATIONS`): f_i in double, f_i - w_i in single, so that single
//! precision adds and subtracts no weight per value (`lattice::bgk`).

use super::{equilibrium, Grid, Q, W};

/// How the populations are stored (keyword `precision`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Precision {
    /// f_i as f64: 304 B read and written per node update.
    #[default]
    Double,
    /// f_i - w_i as f32: 152 B per node update.
    Single,
}

/// The arithmetic of the row kernel's sweep of single-precision populations (keyword
/// `arithmetic`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Arithmetic {
    /// In f64: the stored values widened, every operation in double (also for single storage).
    #[default]
    Double,
    /// In f32, twice the nodes per vector (single storage only; `lattice::lanes`): the stored
    /// deviations f_i - w_i as they are, and the density's deviation rho - 1 kept apart from
    /// rho, so that f32's rounding near 1 never takes the small deviations' digits.
    Single,
}

/// A stored population value: f64 holds f_i, f32 holds f_i - w_i.
pub trait Stored: Copy + Default + Send + Sync + 'static {
    const PRECISION: Precision;
    /// Whether the stored values are f_i - w_i (the sweep's density and equilibrium then take
    /// the weights out, `lattice::bgk`) rather than f_i.
    const DEVIATIONS: bool;
    /// f_i from the stored value of a direction of weight `w`.
    fn load(self, w: f64) -> f64;
    /// The stored value of f_i.
    fn store(f: f64, w: f64) -> Self;
    /// The stored value itself, widened (exact): what the sweep computes with and a restart
    /// record holds.
    fn raw(self) -> f64;
    /// A stored value from `raw` (exact for values `raw` gave; otherwise rounded as `store`
    /// rounds).
    fn from_raw(raw: f64) -> Self;
}

impl Stored for f64 {
    const PRECISION: Precision = Precision::Double;
    const DEVIATIONS: bool = false;
    #[inline(always)]
    fn load(self, _w: f64) -> f64 {
        self
    }
    #[inline(always)]
    fn store(f: f64, _w: f64) -> f64 {
        f
    }
    #[inline(always)]
    fn raw(self) -> f64 {
        self
    }
    #[inline(always)]
    fn from_raw(raw: f64) -> f64 {
        raw
    }
}

impl Stored for f32 {
    const PRECISION: Precision = Precision::Single;
    const DEVIATIONS: bool = true;
    #[inline(always)]
    fn load(self, w: f64) -> f64 {
        self as f64 + w
    }
    #[inline(always)]
    fn store(f: f64, w: f64) -> f32 {
        (f - w) as f32
    }
    #[inline(always)]
    fn raw(self) -> f64 {
        self as f64
    }
    #[inline(always)]
    fn from_raw(raw: f64) -> f32 {
        raw as f32
    }
}

/// The stored values of all planes.
#[derive(Clone, Debug, PartialEq)]
pub enum Storage {
    Double(Vec<f64>),
    Single(Vec<f32>),
}

#[derive(Clone, Debug)]
pub struct Populations {
    /// Nodes of the grid, halo included.
    pub n_nodes: usize,
    /// Distance between planes i and i + 1, in values (`n_nodes` rounded up to 16).
    pub stride: usize,
    pub data: Storage,
    /// The x halo columns already hold this grid's own periodic copies of its interior: the
    /// sweep that wrote these populations filled them (a grid periodic along x on one rank,
    /// `Grid::wraps_x`), so the halo exchange skips x. Every write through `set` or `set_raw`
    /// clears it.
    pub(crate) x_halo_filled: bool,
}

/// `v`, a fresh allocation not yet touched, with Linux asked to back it with transparent huge
/// pages (2 MB) as it is first written (`madvise(MADV_HUGEPAGE)`; this machine type's kernel
/// gives them only where asked). The sweep reads 19 and writes 19 runs per thread far apart in
/// memory, each crossing a 4 KB page every 1024 single-precision values; with 2 MB pages it
/// misses the TLB about 500 times less often. A hint only: where the kernel has no huge pages
/// to give, the allocation stays as it is.
fn huge_pages<T>(v: Vec<T>) -> Vec<T> {
    #[cfg(target_os = "linux")]
    {
        extern "C" {
            fn madvise(addr: *mut std::ffi::c_void, len: usize, advice: i32) -> i32;
        }
        const MADV_HUGEPAGE: i32 = 14;
        const PAGE: usize = 4096;
        let (start, bytes) = (v.as_ptr() as usize, std::mem::size_of_val(v.as_slice()));
        let (first, end) = (start.next_multiple_of(PAGE), (start + bytes) / PAGE * PAGE);
        if end > first {
            // SAFETY: the range lies inside `v`'s allocation, and this advice changes only how
            // its pages are backed, never their contents; a refusal leaves the pages as they are.
            unsafe { madvise(first as *mut std::ffi::c_void, end - first, MADV_HUGEPAGE) };
        }
    }
    v
}

/// Apply `$body` to the storage vector whatever its type (bound to `$v`).
#[macro_export]
macro_rules! with_storage {
    ($storage:expr, $v:ident => $body:expr) => {
        match $storage {
            $crate::lattice::Storage::Double($v) => $body,
            $crate::lattice::Storage::Single($v) => $body,
        }
    };
}

impl Populations {
    /// Every node at rest at density `rho` (storage on huge pages where Linux gives them).
    pub fn at_rest(grid: &Grid, rho: f64, precision: Precision) -> Populations {
        let n_nodes = grid.n_nodes();
        let stride = n_nodes.next_multiple_of(16);
        let len = Q * stride;
        let data = match precision {
            Precision::Double => Storage::Double(huge_pages(vec![0.0; len])),
            Precision::Single => Storage::Single(huge_pages(vec![0.0; len])),
        };
        let mut f = Populations { n_nodes, stride, data, x_halo_filled: false };
        let mut feq = [0.0; Q];
        equilibrium(rho, [0.0; 3], &mut feq);
        with_storage!(&mut f.data, v => {
            for i in 0..Q {
                v[i * stride..(i + 1) * stride].fill(Stored::store(feq[i], W[i]));
            }
        });
        f
    }

    pub fn precision(&self) -> Precision {
        match self.data {
            Storage::Double(_) => Precision::Double,
            Storage::Single(_) => Precision::Single,
        }
    }

    /// f_i of node `node`.
    #[inline(always)]
    pub fn get(&self, i: usize, node: usize) -> f64 {
        let k = i * self.stride + node;
        with_storage!(&self.data, v => v[k].load(W[i]))
    }

    /// Set f_i of node `node` (rounded to the storage precision).
    #[inline(always)]
    pub fn set(&mut self, i: usize, node: usize, f: f64) {
        let k = i * self.stride + node;
        self.x_halo_filled = false;
        with_storage!(&mut self.data, v => v[k] = Stored::store(f, W[i]))
    }

    /// The stored value of direction i of node `node`, widened exactly (restart records).
    pub fn raw(&self, i: usize, node: usize) -> f64 {
        let k = i * self.stride + node;
        with_storage!(&self.data, v => v[k].raw())
    }

    /// Set the stored value from `raw` (the inverse of `raw`).
    pub fn set_raw(&mut self, i: usize, node: usize, raw: f64) {
        let k = i * self.stride + node;
        self.x_halo_filled = false;
        with_storage!(&mut self.data, v => v[k] = Stored::from_raw(raw))
    }

    /// Bytes of the stored values.
    pub fn bytes(&self) -> usize {
        with_storage!(&self.data, v => std::mem::size_of_val(v.as_slice()))
    }

    /// Set node `node` to the equilibrium at (rho, u).
    pub fn set_equilibrium(&mut self, node: usize, rho: f64, u: [f64; 3]) {
        let mut feq = [0.0; Q];
        equilibrium(rho, u, &mut feq);
        for (i, f) in feq.iter().enumerate() {
            self.set(i, node, *f);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::lattice::ZBoundary;

    #[test]
    fn single_precision_keeps_the_deviation_from_the_weight() {
        let grid = Grid::single([3, 3, 3], ZBoundary::Periodic);
        let mut f = Populations::at_rest(&grid, 1.0, Precision::Single);
        assert_eq!(f.stride % 16, 0);
        // at rest the stored deviations are exactly zero and f_i = w_i exactly
        for i in 0..Q {
            assert_eq!(f.get(i, 5), W[i]);
        }
        // a deviation of 1e-7 of f_1 keeps 7 digits (f32 of f_1 itself would keep 1)
        let value = W[1] * (1.0 + 1e-7);
        f.set(1, 5, value);
        assert!(((f.get(1, 5) - W[1]) / (W[1] * 1e-7) - 1.0).abs() < 1e-6);
        // raw values round-trip exactly
        let raw = f.raw(1, 5);
        f.set_raw(1, 6, raw);
        assert_eq!(f.get(1, 6).to_bits(), f.get(1, 5).to_bits());
    }
}
