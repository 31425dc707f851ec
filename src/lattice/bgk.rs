//! The BGK collision of a lane of nodes (`Lane`: one node as `f64`, or a vector of nodes):
//! density, velocity and the relaxation, written once so that the node-by-node path and the
//! row kernel's vector blocks compute the same IEEE operations in the same order and agree to
//! the bit.
//!
//! The relaxation is `f_i* = (1 - omega) f_i + omega f^eq_i(rho, u)`, with the equilibrium
//! split into the part even in c_i and the part odd in it,
//!
//! `omega f^eq_{+-c} = omega w rho (1 - 3/2 u^2 + 9/2 (c.u)^2) +- 3 omega w rho (c.u)`,
//!
//! so that a pair of opposite directions shares all but one addition (Krüger et al., *The
//! Lattice Boltzmann Method*, 2017, sections 3.4 and 13.3: equilibrium moments by symmetry). The
//! factors `omega w rho` and `3 omega w rho` are formed once per node for each weight, and the
//! products that are added go through fused multiply-adds (`Lane::mul_add`).
//!
//! The values may be the populations f_i or their deviations d_i = f_i - w_i from the rest
//! equilibrium (`deviations`; what single-precision storage holds, `Stored::DEVIATIONS`). The
//! deviations relax as `d_i* = (1 - omega) d_i + omega (f^eq_i - w_i)`, with
//! `f^eq_i - w_i = w (rho - 1) + w rho (9/2 (c.u)^2 - 3/2 u^2) +- 3 w rho (c.u)` and
//! rho = 1 + sum_i d_i: the same operations per pair as for f_i, with no weight added to a
//! value on its way in or taken off on its way out.

use super::lanes::Lane;
use super::{OPPOSITE, Q, W};

/// Density, velocity and u^2 of a lane of nodes from its values `v(i)` (f_i, or d_i = f_i -
/// w_i with `deviations`): rho = sum_i f_i (= 1 + sum_i d_i), j = sum_i c_i v(i) (the
/// weights' part is zero), u = j (1 / rho) (one division), u^2 with fused multiply-adds. The
/// sums go by the pairs (c, -c): the pair's sum enters rho and its difference j, each sum a
/// shallow tree, so the additions of one lane do not wait on each other in one long chain.
#[inline(always)]
pub(crate) fn lane_moments<V: Lane>(v: impl Fn(usize) -> V, deviations: bool) -> (V, [V; 3], V) {
    // SAFETY: a value of V exists, so the CPU has its instruction set.
    let one = unsafe { V::splat(1.0) };
    // the pair (i, i + 1) = (c, -c): the sum and the difference of its values
    let d = |i: usize| v(i) - v(i + 1);
    let sum = pair_sum(&v);
    let rho = if deviations { one + sum } else { sum };
    // c_7 = (1, 1, 0), c_9 = (1, -1, 0), c_11 = (1, 0, 1), c_13 = (1, 0, -1), c_15 = (0, 1, 1),
    // c_17 = (0, 1, -1)
    let (d7, d9, d11, d13, d15, d17) = (d(7), d(9), d(11), d(13), d(15), d(17));
    let jx = ((d(1) + d7) + (d9 + d11)) + d13;
    let jy = ((d(3) + d7) + (d15 - d9)) + d17;
    let jz = ((d(5) + d11) + (d15 - d13)) - d17;
    let r = one / rho;
    let u = [jx * r, jy * r, jz * r];
    (rho, u, squared(u))
}

/// The sum of a lane's 19 values by the pairs (c, -c), a shallow tree (`lane_moments`'s).
#[inline(always)]
fn pair_sum<V: Lane>(v: &impl Fn(usize) -> V) -> V {
    let s = |i: usize| v(i) + v(i + 1);
    (((v(0) + s(1)) + (s(3) + s(5))) + ((s(7) + s(9)) + (s(11) + s(13)))) + (s(15) + s(17))
}

/// rho - 1 = sum_i d_i of a lane's deviations, as `lane_moments` sums them.
#[inline(always)]
fn deviation_sum<V: Lane>(d: &[V; Q]) -> V {
    pair_sum(&|i: usize| d[i])
}

/// `u.u` with fused multiply-adds, as `lane_moments` computes it.
#[inline(always)]
pub(crate) fn squared<V: Lane>([ux, uy, uz]: [V; 3]) -> V {
    ux.mul_add(ux, uy.mul_add(uy, uz * uz))
}

/// The BGK post-collision values of a lane of nodes with values `f` (f_i, or d_i = f_i - w_i
/// with `deviations`, and then post-collision d_i* returned), density `rho`, velocity `u` and
/// `u2 = u.u` (as `lane_moments` gives them), relaxation rate `omega = 1/tau`.
#[inline(always)]
pub(crate) fn bgk<V: Lane>(f: &[V; Q], rho: V, u: [V; 3], u2: V, omega: f64, deviations: bool) -> [V; Q] {
    // a macro, not a closure: closures are not inlined into the instruction set's kernels
    macro_rules! c {
        ($v:expr) => {
            // SAFETY: values of V exist, so the CPU has its instruction set.
            unsafe { V::splat($v) }
        };
    }
    let keep = c!(1.0 - omega);
    // omega w rho for the rest, face and edge weights; 3 omega w rho for faces and edges
    let owr = [c!(omega * W[0]) * rho, c!(omega * W[1]) * rho, c!(omega * W[7]) * rho];
    let three_owr = [c!(3.0 * omega * W[1]) * rho, c!(3.0 * omega * W[7]) * rho];
    // the part of omega f^eq even in c with (c.u)^2 = cu2 for weight k: omega w rho
    // (1 - 3/2 u^2 + 9/2 cu2) for f_i; for d_i, omega w (rho - 1) + omega w rho (9/2 cu2 - 3/2 u^2)
    let (even, owd) = if deviations {
        let owd = if V::F32 {
            // rho - 1 from the deviations themselves: f32's rho = 1 + sum d_i rounds away the
            // sum's low digits (2^-24 of 1), which omega w rho - omega w would then be left with.
            // The same additions of the same values as `lane_moments`' sum: where both are inlined
            // (the row kernel's blocks) the compiler computes them once (the AVX-512 f32 kernel
            // has 350 vector additions, a build taking rho - 1 here instead 354; 2026-12-25)
            let drho = deviation_sum(f);
            [c!(omega * W[0]) * drho, c!(omega * W[1]) * drho, c!(omega * W[7]) * drho]
        } else {
            [owr[0] - c!(omega * W[0]), owr[1] - c!(omega * W[1]), owr[2] - c!(omega * W[7])]
        };
        (c!(-1.5) * u2, owd)
    } else {
        (c!(-1.5).mul_add(u2, c!(1.0)), [c!(0.0); 3])
    };
    // omega w rho e, plus omega w (rho - 1) for d_i, of weight k
    macro_rules! even_part {
        ($k:expr, $e:expr) => {{
            let e = $e;
            if deviations {
                owr[$k].mul_add(e, owd[$k])
            } else {
                owr[$k] * e
            }
        }};
    }
    let mut post = [c!(0.0); Q];
    post[0] = keep.mul_add(f[0], even_part!(0, even));
    macro_rules! pair {
        ($i:literal) => {{
            let cu = pair_cu::<$i, V>(u);
            // faces (1..6), then edges
            let k = if $i < 7 { 0 } else { 1 };
            let sym = even_part!(1 + k, c!(4.5).mul_add(cu * cu, even));
            let odd = three_owr[k] * cu;
            post[$i] = keep.mul_add(f[$i], sym + odd);
            post[$i + 1] = keep.mul_add(f[$i + 1], sym - odd);
        }};
    }
    pair!(1);
    pair!(3);
    pair!(5);
    pair!(7);
    pair!(9);
    pair!(11);
    pair!(13);
    pair!(15);
    pair!(17);
    post
}

/// c_i . u of the pair (i, i + 1) = (c, -c), written out (no products by 0 or +-1).
#[inline(always)]
fn pair_cu<const I: usize, V: Lane>([ux, uy, uz]: [V; 3]) -> V {
    const { assert!(OPPOSITE[I] == I + 1 && W[I] == W[I + 1]) };
    match I {
        1 => ux,
        3 => uy,
        5 => uz,
        7 => ux + uy,
        9 => ux - uy,
        11 => ux + uz,
        13 => ux - uz,
        15 => uy + uz,
        17 => uy - uz,
        _ => unreachable!("direction {I} does not start a pair"),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::lattice::{equilibrium, moments, C};

    fn state(seed: u64) -> [f64; Q] {
        let mut s = seed;
        std::array::from_fn(|i| {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            W[i] * (1.0 + 0.2 * ((s >> 11) as f64 / (1u64 << 53) as f64 - 0.5))
        })
    }

    /// The moments are `moments`' to round-off (the sums in another order), u = j (1 / rho) and
    /// u^2 = `squared(u)`.
    #[test]
    fn lane_moments_are_the_node_moments() {
        for seed in 1..200 {
            let f = state(0x9e3779b97f4a7c15 ^ seed);
            let (rho, u, u2) = lane_moments(|i| f[i], false);
            let (rho_node, j) = moments(&f);
            assert!((rho - rho_node).abs() < 1e-15, "rho {rho} vs {rho_node}");
            for k in 0..3 {
                let expect = j[k] / rho_node;
                assert!((u[k] - expect).abs() < 1e-16, "u_{k} {} vs {expect}", u[k]);
            }
            assert_eq!(u2.to_bits(), squared(u).to_bits());
        }
    }

    /// `bgk` is f - omega (f - f^eq) to round-off, conserves mass and momentum to round-off,
    /// and gives f^eq at tau = 1.
    #[test]
    fn bgk_is_the_relaxation_to_the_equilibrium() {
        for seed in 1..200 {
            let f = state(0x2545f4914f6cdd1d ^ seed);
            let (rho, u, u2) = lane_moments(|i| f[i], false);
            let mut feq = [0.0; Q];
            equilibrium(rho, u, &mut feq);
            for omega in [1.0, 1.0 / 0.68, 1.9] {
                let post = bgk(&f, rho, u, u2, omega, false);
                for i in 0..Q {
                    let direct = f[i] - omega * (f[i] - feq[i]);
                    assert!((post[i] - direct).abs() < 4e-16, "i {i} omega {omega}: {} vs {direct}", post[i]);
                }
                let (rho_post, j_post) = moments(&post);
                assert!((rho_post - rho).abs() < 1e-15 * rho);
                for k in 0..3 {
                    assert!((j_post[k] - rho * u[k]).abs() < 1e-16, "momentum {k}");
                }
            }
            // omega = 1: keep = 0, post = f^eq
            let post = bgk(&f, rho, u, u2, 1.0, false);
            for i in 0..Q {
                assert!((post[i] - feq[i]).abs() < 1e-16, "i {i} c {:?}", C[i]);
            }
        }
    }

    /// With the deviations d_i = f_i - w_i as the values, the moments are those of f_i and
    /// the post-collision values are bgk's f_i* - w_i, to round-off; mass and momentum are
    /// conserved to round-off.
    #[test]
    fn deviations_relax_as_the_populations() {
        for seed in 1..200 {
            let f = state(0x853c49e6748fea9b ^ seed);
            let d: [f64; Q] = std::array::from_fn(|i| f[i] - W[i]);
            let (rho, u, u2) = lane_moments(|i| f[i], false);
            let (rho_d, u_d, u2_d) = lane_moments(|i| d[i], true);
            assert!((rho_d - rho).abs() < 1e-15, "rho {rho_d} vs {rho}");
            for k in 0..3 {
                assert!((u_d[k] - u[k]).abs() < 1e-16, "u_{k} {} vs {}", u_d[k], u[k]);
            }
            assert!((u2_d - u2).abs() < 1e-17);
            for omega in [1.0, 1.0 / 0.68, 1.9] {
                let post = bgk(&f, rho, u, u2, omega, false);
                let post_d = bgk(&d, rho_d, u_d, u2_d, omega, true);
                for i in 0..Q {
                    let expect = post[i] - W[i];
                    assert!((post_d[i] - expect).abs() < 4e-16, "i {i} omega {omega}: {} vs {expect}", post_d[i]);
                }
                let (mass_in, _) = moments(&d);
                let (mass_out, j_out) = moments(&post_d);
                assert!((mass_out - mass_in).abs() < 1e-15, "mass {mass_out} vs {mass_in}");
                for k in 0..3 {
                    assert!((j_out[k] - rho_d * u_d[k]).abs() < 1e-16, "momentum {k}");
                }
            }
        }
    }
}
