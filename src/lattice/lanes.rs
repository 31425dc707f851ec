//! Arithmetic over lanes of nodes for the row kernel and the PSM terms: in f64, `f64` for one
//! node and on x86_64 the vector types of 2 (SSE2), 4 (AVX2 with FMA) and 8 (AVX-512) nodes; in
//! f32 (`Arithmetic::Single`, single-precision populations only), `f32` and the types of 4, 8
//! and 16 nodes. The BGK expressions are written once over `Lane` (`lattice::bgk`), so every
//! width of one arithmetic computes the same IEEE operations in the same order (fused
//! multiply-adds included: one rounding at every width, lane by lane where SSE2 has none) and
//! gives bitwise the results of its one-node lane (`Lane::One`), in f64 the node-by-node
//! sweep's; so do the PSM superposition terms (`psm::superposition_terms`).
//!
//! A vector value can only be made by an `unsafe` constructor (`splat`, `load`), whose caller
//! promises that the CPU has the instruction set; the arithmetic on a value that exists is then
//! safe. The kernels that use them are compiled with the instruction set enabled and inline
//! everything (`#[inline(always)]`).

use super::{Precision, Stored};
use std::ops::{Add, Div, Mul, Neg, Sub};

/// A number or a vector of numbers, one per node.
pub(crate) trait Lane:
    Copy + Add<Output = Self> + Sub<Output = Self> + Mul<Output = Self> + Div<Output = Self> + Neg<Output = Self>
{
    /// Nodes per value.
    const N: usize;
    /// Whether the lanes compute in f32 (`Arithmetic::Single`) rather than f64.
    const F32: bool;
    /// One node in the same arithmetic: the row kernel's nodes past a row's last whole block.
    type One: Lane;
    /// Every lane `v`.
    ///
    /// # Safety
    /// The CPU has the type's instruction set.
    unsafe fn splat(v: f64) -> Self;
    /// The stored values of `N` consecutive nodes at `src`, widened (`Stored::raw`).
    ///
    /// # Safety
    /// The CPU has the type's instruction set, and `src` points to `N` readable values.
    unsafe fn load<T: Stored>(src: *const T) -> Self;
    /// `self * b + c` rounded once (a fused multiply-add), in every lane: the same IEEE result
    /// at every width, so the kernels still agree to the bit with the node-by-node path.
    fn mul_add(self, b: Self, c: Self) -> Self;
    /// Write the lanes to `dst[..N]`.
    fn store(self, dst: &mut [f64]);
    /// Write the lanes as stored values (rounded as `Stored::from_raw` rounds) to the `N`
    /// values at `dst`, with a streaming (non-temporal) store where the width has one.
    ///
    /// # Safety
    /// The CPU has the type's instruction set, and `dst` points to `N` writable values
    /// aligned to their size together.
    unsafe fn stream<T: Stored>(self, dst: *mut T);
    /// Write the lanes as stored values (rounded as `Stored::from_raw` rounds) to the `N`
    /// values at `dst` with an ordinary store (the first half of a line `stream_pair` writes).
    ///
    /// # Safety
    /// The CPU has the type's instruction set, and `dst` points to `N` writable values
    /// aligned to their size together.
    #[inline(always)]
    unsafe fn put<T: Stored>(self, dst: *mut T) {
        let mut lanes = [0.0; 8];
        self.store(&mut lanes[..Self::N]);
        for (k, &v) in lanes[..Self::N].iter().enumerate() {
            *dst.add(k) = T::from_raw(v);
        }
    }
    /// Stream the `N` stored values at `first` (as `put` wrote them) and then these lanes as
    /// stored values to the `2 N` values at `dst`: where that is one cache line, it is written
    /// whole at once.
    ///
    /// # Safety
    /// The CPU has the type's instruction set, `first` points to `N` values aligned to their
    /// size together, and `dst` to `2 N` writable values so aligned.
    #[inline(always)]
    unsafe fn stream_pair<T: Stored>(self, first: *const T, dst: *mut T) {
        Self::load(first).stream(dst);
        self.stream(dst.add(Self::N));
    }
    /// Whether every lane has a positive density and a squared speed within `max_u2`
    /// (false for NaN in either): the sweep's test of a sound node, for one node or a vector.
    fn sound(rho: Self, u2: Self, max_u2: f64) -> bool;
}

impl Lane for f64 {
    const N: usize = 1;
    const F32: bool = false;
    type One = f64;
    #[inline(always)]
    unsafe fn splat(v: f64) -> f64 {
        v
    }
    #[inline(always)]
    unsafe fn load<T: Stored>(src: *const T) -> f64 {
        (*src).raw()
    }
    #[inline(always)]
    fn mul_add(self, b: f64, c: f64) -> f64 {
        f64::mul_add(self, b, c)
    }
    #[inline(always)]
    fn store(self, dst: &mut [f64]) {
        dst[0] = self;
    }
    #[inline(always)]
    unsafe fn stream<T: Stored>(self, dst: *mut T) {
        *dst = T::from_raw(self);
    }
    #[inline(always)]
    fn sound(rho: f64, u2: f64, max_u2: f64) -> bool {
        rho > 0.0 && u2 <= max_u2
    }
}

/// One node in f32 arithmetic (`Arithmetic::Single`): the f32 widths' node-by-node lane.
impl Lane for f32 {
    const N: usize = 1;
    const F32: bool = true;
    type One = f32;
    #[inline(always)]
    unsafe fn splat(v: f64) -> f32 {
        v as f32
    }
    #[inline(always)]
    unsafe fn load<T: Stored>(src: *const T) -> f32 {
        (*src).raw() as f32
    }
    #[inline(always)]
    fn mul_add(self, b: f32, c: f32) -> f32 {
        f32::mul_add(self, b, c)
    }
    #[inline(always)]
    fn store(self, dst: &mut [f64]) {
        dst[0] = self as f64;
    }
    #[inline(always)]
    unsafe fn stream<T: Stored>(self, dst: *mut T) {
        *dst = T::from_raw(self as f64);
    }
    #[inline(always)]
    fn sound(rho: f32, u2: f32, max_u2: f64) -> bool {
        rho > 0.0 && u2 <= max_u2 as f32
    }
}

/// Stored values as f64 or f32 (the two `Stored` types; `T::PRECISION` tells which).
#[inline(always)]
fn stored_ptr<T: Stored, U>(src: *const T) -> *const U {
    debug_assert_eq!(std::mem::size_of::<T>(), std::mem::size_of::<U>());
    src as *const U
}

#[cfg(target_arch = "x86_64")]
pub(crate) use x86::{S16, S4, S8, V2, V4, V8};

#[cfg(target_arch = "x86_64")]
mod x86 {
    use super::*;
    use std::arch::x86_64::*;

    /// Arithmetic operators of a vector type from its intrinsics.
    macro_rules! ops {
        ($v:ident, $add:ident, $sub:ident, $mul:ident, $div:ident, $set1:ident) => {
            impl Neg for $v {
                type Output = $v;
                /// -0 - x: the sign flipped, as f64's negation (also of zeros).
                #[inline(always)]
                fn neg(self) -> $v {
                    // SAFETY: a value exists only where the CPU has the instruction set.
                    $v(unsafe { $sub($set1(-0.0), self.0) })
                }
            }
            impl Add for $v {
                type Output = $v;
                #[inline(always)]
                fn add(self, o: $v) -> $v {
                    // SAFETY: a value exists only where the CPU has the instruction set.
                    $v(unsafe { $add(self.0, o.0) })
                }
            }
            impl Sub for $v {
                type Output = $v;
                #[inline(always)]
                fn sub(self, o: $v) -> $v {
                    // SAFETY: as `add`.
                    $v(unsafe { $sub(self.0, o.0) })
                }
            }
            impl Mul for $v {
                type Output = $v;
                #[inline(always)]
                fn mul(self, o: $v) -> $v {
                    // SAFETY: as `add`.
                    $v(unsafe { $mul(self.0, o.0) })
                }
            }
            impl Div for $v {
                type Output = $v;
                #[inline(always)]
                fn div(self, o: $v) -> $v {
                    // SAFETY: as `add`.
                    $v(unsafe { $div(self.0, o.0) })
                }
            }
        };
    }

    /// 2 nodes, SSE2.
    #[derive(Clone, Copy)]
    pub struct V2(__m128d);
    ops!(V2, _mm_add_pd, _mm_sub_pd, _mm_mul_pd, _mm_div_pd, _mm_set1_pd);

    impl V2 {
        /// The two lanes, low first.
        #[inline(always)]
        fn lanes(self) -> [f64; 2] {
            let mut out = [0.0; 2];
            self.store(&mut out);
            out
        }
    }

    impl Lane for V2 {
        const N: usize = 2;
        const F32: bool = false;
        type One = f64;
        #[inline(always)]
        unsafe fn splat(v: f64) -> V2 {
            V2(_mm_set1_pd(v))
        }
        #[inline(always)]
        unsafe fn load<T: Stored>(src: *const T) -> V2 {
            match T::PRECISION {
                Precision::Double => V2(_mm_loadu_pd(stored_ptr::<T, f64>(src))),
                Precision::Single => {
                    let pair = _mm_loadl_epi64(stored_ptr::<T, f32>(src) as *const __m128i);
                    V2(_mm_cvtps_pd(_mm_castsi128_ps(pair)))
                }
            }
        }
        #[inline(always)]
        fn mul_add(self, b: V2, c: V2) -> V2 {
            // SSE2 has no fused multiply-add: lane by lane (a single rounding, as the others)
            let ([a0, a1], [b0, b1], [c0, c1]) = (self.lanes(), b.lanes(), c.lanes());
            // SAFETY: a value exists only where the CPU has SSE2.
            V2(unsafe { _mm_set_pd(a1.mul_add(b1, c1), a0.mul_add(b0, c0)) })
        }
        #[inline(always)]
        fn store(self, dst: &mut [f64]) {
            assert!(dst.len() >= 2);
            // SAFETY: two values in bounds; a value exists only where the CPU has SSE2.
            unsafe { _mm_storeu_pd(dst.as_mut_ptr(), self.0) }
        }
        #[inline(always)]
        unsafe fn stream<T: Stored>(self, dst: *mut T) {
            match T::PRECISION {
                Precision::Double => _mm_stream_pd(dst as *mut f64, self.0),
                Precision::Single => {
                    let pair = _mm_cvtpd_ps(self.0);
                    _mm_stream_si64(dst as *mut i64, _mm_cvtsi128_si64(_mm_castps_si128(pair)))
                }
            }
        }
        #[inline(always)]
        fn sound(rho: V2, u2: V2, max_u2: f64) -> bool {
            // SAFETY: as `store`.
            unsafe {
                let ok = _mm_and_pd(_mm_cmpgt_pd(rho.0, _mm_setzero_pd()), _mm_cmple_pd(u2.0, _mm_set1_pd(max_u2)));
                _mm_movemask_pd(ok) == 0b11
            }
        }
    }

    /// 4 nodes, AVX2 with FMA.
    #[derive(Clone, Copy)]
    pub struct V4(__m256d);
    ops!(V4, _mm256_add_pd, _mm256_sub_pd, _mm256_mul_pd, _mm256_div_pd, _mm256_set1_pd);

    impl Lane for V4 {
        const N: usize = 4;
        const F32: bool = false;
        type One = f64;
        #[inline(always)]
        unsafe fn splat(v: f64) -> V4 {
            V4(_mm256_set1_pd(v))
        }
        #[inline(always)]
        unsafe fn load<T: Stored>(src: *const T) -> V4 {
            match T::PRECISION {
                Precision::Double => V4(_mm256_loadu_pd(stored_ptr::<T, f64>(src))),
                Precision::Single => V4(_mm256_cvtps_pd(_mm_loadu_ps(stored_ptr::<T, f32>(src)))),
            }
        }
        #[inline(always)]
        fn mul_add(self, b: V4, c: V4) -> V4 {
            // SAFETY: a value exists only where the CPU has AVX2 and FMA (`V4::splat`).
            V4(unsafe { _mm256_fmadd_pd(self.0, b.0, c.0) })
        }
        #[inline(always)]
        fn store(self, dst: &mut [f64]) {
            assert!(dst.len() >= 4);
            // SAFETY: four values in bounds; a value exists only where the CPU has AVX2.
            unsafe { _mm256_storeu_pd(dst.as_mut_ptr(), self.0) }
        }
        #[inline(always)]
        unsafe fn stream<T: Stored>(self, dst: *mut T) {
            match T::PRECISION {
                Precision::Double => _mm256_stream_pd(dst as *mut f64, self.0),
                Precision::Single => _mm_stream_ps(dst as *mut f32, _mm256_cvtpd_ps(self.0)),
            }
        }
        #[inline(always)]
        fn sound(rho: V4, u2: V4, max_u2: f64) -> bool {
            // SAFETY: as `store`.
            unsafe {
                let positive = _mm256_cmp_pd::<_CMP_GT_OQ>(rho.0, _mm256_setzero_pd());
                let slow = _mm256_cmp_pd::<_CMP_LE_OQ>(u2.0, _mm256_set1_pd(max_u2));
                _mm256_movemask_pd(_mm256_and_pd(positive, slow)) == 0b1111
            }
        }
    }

    /// 8 nodes, AVX-512.
    #[derive(Clone, Copy)]
    pub struct V8(__m512d);
    ops!(V8, _mm512_add_pd, _mm512_sub_pd, _mm512_mul_pd, _mm512_div_pd, _mm512_set1_pd);

    impl Lane for V8 {
        const N: usize = 8;
        const F32: bool = false;
        type One = f64;
        #[inline(always)]
        unsafe fn splat(v: f64) -> V8 {
            V8(_mm512_set1_pd(v))
        }
        #[inline(always)]
        unsafe fn load<T: Stored>(src: *const T) -> V8 {
            match T::PRECISION {
                Precision::Double => V8(_mm512_loadu_pd(stored_ptr::<T, f64>(src))),
                Precision::Single => V8(_mm512_cvtps_pd(_mm256_loadu_ps(stored_ptr::<T, f32>(src)))),
            }
        }
        #[inline(always)]
        fn mul_add(self, b: V8, c: V8) -> V8 {
            // SAFETY: a value exists only where the CPU has AVX-512.
            V8(unsafe { _mm512_fmadd_pd(self.0, b.0, c.0) })
        }
        #[inline(always)]
        fn store(self, dst: &mut [f64]) {
            assert!(dst.len() >= 8);
            // SAFETY: eight values in bounds; a value exists only where the CPU has AVX-512.
            unsafe { _mm512_storeu_pd(dst.as_mut_ptr(), self.0) }
        }
        #[inline(always)]
        unsafe fn stream<T: Stored>(self, dst: *mut T) {
            match T::PRECISION {
                Precision::Double => _mm512_stream_pd(dst as *mut f64, self.0),
                Precision::Single => _mm256_stream_ps(dst as *mut f32, _mm512_cvtpd_ps(self.0)),
            }
        }
        #[inline(always)]
        unsafe fn put<T: Stored>(self, dst: *mut T) {
            match T::PRECISION {
                Precision::Double => _mm512_store_pd(dst as *mut f64, self.0),
                Precision::Single => _mm256_store_ps(dst as *mut f32, _mm512_cvtpd_ps(self.0)),
            }
        }
        #[inline(always)]
        unsafe fn stream_pair<T: Stored>(self, first: *const T, dst: *mut T) {
            match T::PRECISION {
                Precision::Double => {
                    _mm512_stream_pd(dst as *mut f64, _mm512_load_pd(first as *const f64));
                    _mm512_stream_pd(dst.add(8) as *mut f64, self.0);
                }
                Precision::Single => {
                    // the first block's 8 values in the low half, these in the high: one line
                    let low = _mm256_castps_pd(_mm256_load_ps(first as *const f32));
                    let high = _mm256_castps_pd(_mm512_cvtpd_ps(self.0));
                    let line = _mm512_insertf64x4::<1>(_mm512_castpd256_pd512(low), high);
                    _mm512_stream_pd(dst as *mut f64, line);
                }
            }
        }
        #[inline(always)]
        fn sound(rho: V8, u2: V8, max_u2: f64) -> bool {
            // SAFETY: as `store`.
            unsafe {
                let positive = _mm512_cmp_pd_mask::<_CMP_GT_OQ>(rho.0, _mm512_setzero_pd());
                let slow = _mm512_cmp_pd_mask::<_CMP_LE_OQ>(u2.0, _mm512_set1_pd(max_u2));
                positive & slow == 0xff
            }
        }
    }

    /// 4 nodes in f32 arithmetic, SSE2 (no fused multiply-add: lane by lane, as `V2`).
    #[derive(Clone, Copy)]
    pub struct S4(__m128);
    ops!(S4, _mm_add_ps, _mm_sub_ps, _mm_mul_ps, _mm_div_ps, _mm_set1_ps);

    impl S4 {
        /// The four lanes, low first.
        #[inline(always)]
        fn lanes(self) -> [f32; 4] {
            let mut out = [0.0; 4];
            // SAFETY: four values in bounds; a value exists only where the CPU has SSE2.
            unsafe { _mm_storeu_ps(out.as_mut_ptr(), self.0) };
            out
        }
    }

    impl Lane for S4 {
        const N: usize = 4;
        const F32: bool = true;
        type One = f32;
        #[inline(always)]
        unsafe fn splat(v: f64) -> S4 {
            S4(_mm_set1_ps(v as f32))
        }
        #[inline(always)]
        unsafe fn load<T: Stored>(src: *const T) -> S4 {
            match T::PRECISION {
                Precision::Single => S4(_mm_loadu_ps(stored_ptr::<T, f32>(src))),
                Precision::Double => {
                    let p = stored_ptr::<T, f64>(src);
                    S4(_mm_movelh_ps(_mm_cvtpd_ps(_mm_loadu_pd(p)), _mm_cvtpd_ps(_mm_loadu_pd(p.add(2)))))
                }
            }
        }
        #[inline(always)]
        fn mul_add(self, b: S4, c: S4) -> S4 {
            let (a, b, c) = (self.lanes(), b.lanes(), c.lanes());
            let r: [f32; 4] = std::array::from_fn(|k| a[k].mul_add(b[k], c[k]));
            // SAFETY: a value exists only where the CPU has SSE2.
            S4(unsafe { _mm_loadu_ps(r.as_ptr()) })
        }
        #[inline(always)]
        fn store(self, dst: &mut [f64]) {
            assert!(dst.len() >= 4);
            // SAFETY: four values in bounds; a value exists only where the CPU has SSE2.
            unsafe {
                _mm_storeu_pd(dst.as_mut_ptr(), _mm_cvtps_pd(self.0));
                _mm_storeu_pd(dst.as_mut_ptr().add(2), _mm_cvtps_pd(_mm_movehl_ps(self.0, self.0)));
            }
        }
        #[inline(always)]
        unsafe fn stream<T: Stored>(self, dst: *mut T) {
            match T::PRECISION {
                Precision::Single => _mm_stream_ps(dst as *mut f32, self.0),
                Precision::Double => {
                    _mm_stream_pd(dst as *mut f64, _mm_cvtps_pd(self.0));
                    _mm_stream_pd((dst as *mut f64).add(2), _mm_cvtps_pd(_mm_movehl_ps(self.0, self.0)));
                }
            }
        }
        #[inline(always)]
        fn sound(rho: S4, u2: S4, max_u2: f64) -> bool {
            // SAFETY: as `store`.
            unsafe {
                let ok =
                    _mm_and_ps(_mm_cmpgt_ps(rho.0, _mm_setzero_ps()), _mm_cmple_ps(u2.0, _mm_set1_ps(max_u2 as f32)));
                _mm_movemask_ps(ok) == 0b1111
            }
        }
    }

    /// 8 nodes in f32 arithmetic, AVX2 with FMA.
    #[derive(Clone, Copy)]
    pub struct S8(__m256);
    ops!(S8, _mm256_add_ps, _mm256_sub_ps, _mm256_mul_ps, _mm256_div_ps, _mm256_set1_ps);

    impl Lane for S8 {
        const N: usize = 8;
        const F32: bool = true;
        type One = f32;
        #[inline(always)]
        unsafe fn splat(v: f64) -> S8 {
            S8(_mm256_set1_ps(v as f32))
        }
        #[inline(always)]
        unsafe fn load<T: Stored>(src: *const T) -> S8 {
            match T::PRECISION {
                Precision::Single => S8(_mm256_loadu_ps(stored_ptr::<T, f32>(src))),
                Precision::Double => {
                    let p = stored_ptr::<T, f64>(src);
                    let (lo, hi) = (_mm256_cvtpd_ps(_mm256_loadu_pd(p)), _mm256_cvtpd_ps(_mm256_loadu_pd(p.add(4))));
                    S8(_mm256_insertf128_ps::<1>(_mm256_castps128_ps256(lo), hi))
                }
            }
        }
        #[inline(always)]
        fn mul_add(self, b: S8, c: S8) -> S8 {
            // SAFETY: a value exists only where the CPU has AVX2 and FMA (`S8::splat`).
            S8(unsafe { _mm256_fmadd_ps(self.0, b.0, c.0) })
        }
        #[inline(always)]
        fn store(self, dst: &mut [f64]) {
            assert!(dst.len() >= 8);
            // SAFETY: eight values in bounds; a value exists only where the CPU has AVX2.
            unsafe {
                _mm256_storeu_pd(dst.as_mut_ptr(), _mm256_cvtps_pd(_mm256_castps256_ps128(self.0)));
                _mm256_storeu_pd(dst.as_mut_ptr().add(4), _mm256_cvtps_pd(_mm256_extractf128_ps::<1>(self.0)));
            }
        }
        #[inline(always)]
        unsafe fn stream<T: Stored>(self, dst: *mut T) {
            match T::PRECISION {
                Precision::Single => _mm256_stream_ps(dst as *mut f32, self.0),
                Precision::Double => {
                    _mm256_stream_pd(dst as *mut f64, _mm256_cvtps_pd(_mm256_castps256_ps128(self.0)));
                    _mm256_stream_pd((dst as *mut f64).add(4), _mm256_cvtps_pd(_mm256_extractf128_ps::<1>(self.0)));
                }
            }
        }
        #[inline(always)]
        unsafe fn put<T: Stored>(self, dst: *mut T) {
            match T::PRECISION {
                Precision::Single => _mm256_store_ps(dst as *mut f32, self.0),
                Precision::Double => {
                    let mut lanes = [0.0; 8];
                    self.store(&mut lanes);
                    _mm256_store_pd(dst as *mut f64, _mm256_loadu_pd(lanes.as_ptr()));
                    _mm256_store_pd((dst as *mut f64).add(4), _mm256_loadu_pd(lanes.as_ptr().add(4)));
                }
            }
        }
        #[inline(always)]
        fn sound(rho: S8, u2: S8, max_u2: f64) -> bool {
            // SAFETY: as `store`.
            unsafe {
                let positive = _mm256_cmp_ps::<_CMP_GT_OQ>(rho.0, _mm256_setzero_ps());
                let slow = _mm256_cmp_ps::<_CMP_LE_OQ>(u2.0, _mm256_set1_ps(max_u2 as f32));
                _mm256_movemask_ps(_mm256_and_ps(positive, slow)) == 0xff
            }
        }
    }

    /// 16 nodes in f32 arithmetic, AVX-512 (F and DQ).
    #[derive(Clone, Copy)]
    pub struct S16(__m512);
    ops!(S16, _mm512_add_ps, _mm512_sub_ps, _mm512_mul_ps, _mm512_div_ps, _mm512_set1_ps);

    impl Lane for S16 {
        const N: usize = 16;
        const F32: bool = true;
        type One = f32;
        #[inline(always)]
        unsafe fn splat(v: f64) -> S16 {
            S16(_mm512_set1_ps(v as f32))
        }
        #[inline(always)]
        unsafe fn load<T: Stored>(src: *const T) -> S16 {
            match T::PRECISION {
                Precision::Single => S16(_mm512_loadu_ps(stored_ptr::<T, f32>(src))),
                Precision::Double => {
                    let p = stored_ptr::<T, f64>(src);
                    let (lo, hi) = (_mm512_cvtpd_ps(_mm512_loadu_pd(p)), _mm512_cvtpd_ps(_mm512_loadu_pd(p.add(8))));
                    S16(_mm512_insertf32x8::<1>(_mm512_castps256_ps512(lo), hi))
                }
            }
        }
        #[inline(always)]
        fn mul_add(self, b: S16, c: S16) -> S16 {
            // SAFETY: a value exists only where the CPU has AVX-512.
            S16(unsafe { _mm512_fmadd_ps(self.0, b.0, c.0) })
        }
        #[inline(always)]
        fn store(self, dst: &mut [f64]) {
            assert!(dst.len() >= 16);
            // SAFETY: sixteen values in bounds; a value exists only where the CPU has AVX-512.
            unsafe {
                _mm512_storeu_pd(dst.as_mut_ptr(), _mm512_cvtps_pd(_mm512_castps512_ps256(self.0)));
                _mm512_storeu_pd(dst.as_mut_ptr().add(8), _mm512_cvtps_pd(_mm512_extractf32x8_ps::<1>(self.0)));
            }
        }
        #[inline(always)]
        unsafe fn stream<T: Stored>(self, dst: *mut T) {
            match T::PRECISION {
                Precision::Single => _mm512_stream_ps(dst as *mut f32, self.0),
                Precision::Double => {
                    _mm512_stream_pd(dst as *mut f64, _mm512_cvtps_pd(_mm512_castps512_ps256(self.0)));
                    _mm512_stream_pd((dst as *mut f64).add(8), _mm512_cvtps_pd(_mm512_extractf32x8_ps::<1>(self.0)));
                }
            }
        }
        #[inline(always)]
        unsafe fn put<T: Stored>(self, dst: *mut T) {
            match T::PRECISION {
                Precision::Single => _mm512_store_ps(dst as *mut f32, self.0),
                Precision::Double => {
                    _mm512_store_pd(dst as *mut f64, _mm512_cvtps_pd(_mm512_castps512_ps256(self.0)));
                    _mm512_store_pd((dst as *mut f64).add(8), _mm512_cvtps_pd(_mm512_extractf32x8_ps::<1>(self.0)));
                }
            }
        }
        #[inline(always)]
        fn sound(rho: S16, u2: S16, max_u2: f64) -> bool {
            // SAFETY: as `store`.
            unsafe {
                let positive = _mm512_cmp_ps_mask::<_CMP_GT_OQ>(rho.0, _mm512_setzero_ps());
                let slow = _mm512_cmp_ps_mask::<_CMP_LE_OQ>(u2.0, _mm512_set1_ps(max_u2 as f32));
                positive & slow == 0xffff
            }
        }
    }
}
