//! The PSM collision of one covered node (Owen, Leonardi & Feng 2011, eqs. 28-33):
//!
//! `f_i* = f_i - (1 - B_n) (f_i - f^eq_i(rho, u)) / tau + sum_s B_s Omega^s_i`, `B_n = sum_s B_s`,
//!
//! with the solid operator chosen by [`SolidOperator`] and the weighting by [`Weighting`].
//! The momentum the node gives sphere s is `-B_s sum_i c_i Omega^s_i`.

use super::{SolidOperator, Weighting};
use crate::lattice::bgk::{bgk, squared};
use crate::lattice::lanes::Lane;
use crate::lattice::{equilibrium, C, OPPOSITE, Q, W};
use crate::psm::{Cover, MAX_COVER};

/// Weighting B(eps, tau): Noble & Torczynski (1998) eq. 8
/// `B = eps (tau - 1/2) / ((1 - eps) + (tau - 1/2))`, or `B = eps`.
#[inline(always)]
pub fn weighting(kind: Weighting, eps: f64, tau: f64) -> f64 {
    match kind {
        Weighting::NobleTorczynski => eps * (tau - 0.5) / ((1.0 - eps) + (tau - 0.5)),
        Weighting::SolidFraction => eps,
    }
}

/// Solid operator Omega^s_i of one sphere.
#[inline(always)]
fn solid_operator(op: SolidOperator, omega: f64, f: &[f64; Q], feq_u: &[f64; Q], feq_s: &[f64; Q], out: &mut [f64; Q]) {
    match op {
        // Omega^s_i = f^eq_i(rho, u_s) - f_i + (1 - 1/tau)(f_i - f^eq_i(rho, u))
        SolidOperator::Superposition => {
            for i in 0..Q {
                out[i] = feq_s[i] - f[i] + (1.0 - omega) * (f[i] - feq_u[i]);
            }
        }
        // Omega^s_i = f_{-i} - f^eq_{-i}(rho, u) + f^eq_i(rho, u_s) - f_i
        SolidOperator::NonEquilibriumBounceBack => {
            for i in 0..Q {
                let o = OPPOSITE[i];
                out[i] = f[o] - feq_u[o] + feq_s[i] - f[i];
            }
        }
    }
}

/// Collide one covered node with values `f` (f_i, or d_i = f_i - w_i with `deviations`),
/// density `rho`, velocity `u`, `u2 = u.u` (as `lane_moments` gives them), whose spheres move
/// at `solid_velocity` there. Writes the post-collision values (of the same kind) to `fpost`,
/// the momentum given to each covering sphere to `momentum` (lattice units), and returns B_n.
/// The solid operators and the superposition terms are differences of populations of equal
/// weight, the same for f_i and d_i; only the fluid's relaxation takes the weights out.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
pub fn psm_collide(
    op: SolidOperator,
    kind: Weighting,
    tau: f64,
    (f, deviations): (&[f64; Q], bool),
    (rho, u, u2): (f64, [f64; 3], f64),
    cover: &Cover,
    solid_velocity: &[[f64; 3]; MAX_COVER],
    fpost: &mut [f64; Q],
    momentum: &mut [[f64; 3]; MAX_COVER],
) -> f64 {
    let omega = 1.0 / tau;
    let mut b = [0.0; MAX_COVER];
    let mut b_n = 0.0;
    for s in 0..cover.count {
        b[s] = weighting(kind, cover.eps[s], tau);
        b_n += b[s];
    }
    if op == SolidOperator::Superposition {
        // eq. 28 with the superposition Omega^s (eq. 30): the f_i terms cancel, leaving BGK
        // plus sum_s B_s (f^eq(rho, u_s) - f^eq(rho, u))
        *fpost = bgk(f, rho, u, u2, omega, deviations);
        for s in 0..cover.count {
            momentum[s] = add_superposition(b[s], rho, (u, u2), solid_velocity[s], fpost);
        }
        return b_n;
    }
    let mut feq_u = [0.0; Q];
    equilibrium(rho, u, &mut feq_u);
    for i in 0..Q {
        let feq = if deviations { feq_u[i] - W[i] } else { feq_u[i] };
        fpost[i] = f[i] - (1.0 - b_n) * omega * (f[i] - feq);
    }
    let mut feq_s = [0.0; Q];
    let mut omega_s = [0.0; Q];
    for s in 0..cover.count {
        equilibrium(rho, solid_velocity[s], &mut feq_s);
        solid_operator(op, omega, f, &feq_u, &feq_s, &mut omega_s);
        let mut p = [0.0; 3];
        for i in 0..Q {
            fpost[i] += b[s] * omega_s[i];
            for k in 0..3 {
                p[k] += C[i][k] as f64 * omega_s[i];
            }
        }
        momentum[s] = [-b[s] * p[0], -b[s] * p[1], -b[s] * p[2]];
    }
    b_n
}

/// Add one sphere's superposition term `B (f^eq_i(rho, u_s) - f^eq_i(rho, u))` to `post` and
/// return the momentum the sphere receives (see `superposition_terms`); `u2 = u.u` as
/// `lane_moments` gives it.
#[inline(always)]
pub fn add_superposition(b: f64, rho: f64, (u, u2): ([f64; 3], f64), us: [f64; 3], post: &mut [f64; Q]) -> [f64; 3] {
    superposition_terms(b, rho, (u, u2), us, post)
}

/// Add one sphere's superposition term `B (f^eq_i(rho, u_s) - f^eq_i(rho, u))` of each
/// direction to `post`, and return the momentum the sphere receives, `-B rho (u_s - u)`
/// (= `-B sum_i c_i (f^eq_i(rho, u_s) - f^eq_i(rho, u))`). With Delta = u_s - u and
/// Sigma = u_s + u,
/// `f^eq_i(u_s) - f^eq_i(u) = w_i rho (3 c_i.Delta + 9/2 (c_i.Delta)(c_i.Sigma) - 3/2 (u_s^2 - u^2))`,
/// and -c_i flips only the first term, so the directions go by opposite pairs, with the
/// factors of each weight formed once and the even part a fused multiply-add. Branch-free
/// straight-line arithmetic: the row kernel runs it across the nodes of a chunk as vectors.
#[inline(always)]
pub(crate) fn superposition_terms<V: Lane>(
    b: V,
    rho: V,
    (u, u2): ([V; 3], V),
    us: [V; 3],
    post: &mut [V; Q],
) -> [V; 3] {
    // SAFETY: values of V exist, so the CPU has its instruction set (a macro, not a closure:
    // closures are not inlined into the kernels compiled for the instruction set).
    macro_rules! c {
        ($v:expr) => {
            unsafe { V::splat($v) }
        };
    }
    let [dx, dy, dz] = [us[0] - u[0], us[1] - u[1], us[2] - u[2]];
    let [sx, sy, sz] = [us[0] + u[0], us[1] + u[1], us[2] + u[2]];
    let br = b * rho;
    // B rho (u_s^2 - u^2); the rest direction takes -3/2 w_0 of it
    let bq = br * (squared(us) - u2);
    post[0] = c!(-1.5 * W[0]).mul_add(bq, post[0]);
    // per weight (faces, edges): 9/2 w B rho, -3/2 w B rho (u_s^2 - u^2), 3 w B rho
    let [k1, k7] = [br * c!(4.5 * W[1]), br * c!(4.5 * W[7])];
    let [q1, q7] = [c!(-1.5 * W[1]) * bq, c!(-1.5 * W[7]) * bq];
    let [o1, o7] = [br * c!(3.0 * W[1]), br * c!(3.0 * W[7])];
    // the pair (i, i + 1) = (c, -c): c.Delta and c.Sigma written out
    macro_rules! pair {
        ($i:literal, $a:expr, $s:expr) => {{
            let (a, s) = ($a, $s);
            let (k, q, o) = if $i < 7 { (k1, q1, o1) } else { (k7, q7, o7) };
            let even = k.mul_add(a * s, q);
            let odd = o * a;
            post[$i] = post[$i] + (even + odd);
            post[$i + 1] = post[$i + 1] + (even - odd);
        }};
    }
    pair!(1, dx, sx);
    pair!(3, dy, sy);
    pair!(5, dz, sz);
    pair!(7, dx + dy, sx + sy);
    pair!(9, dx - dy, sx - sy);
    pair!(11, dx + dz, sx + sz);
    pair!(13, dx - dz, sx - sz);
    pair!(15, dy + dz, sy + sz);
    pair!(17, dy - dz, sy - sz);
    let nbr = -br;
    [nbr * dx, nbr * dy, nbr * dz]
}

/// The directions `add_superposition` writes out, as the pairs (c, -c) of the table.
#[cfg(test)]
const PAIRS: [[i32; 3]; 9] =
    [[1, 0, 0], [0, 1, 0], [0, 0, 1], [1, 1, 0], [1, -1, 0], [1, 0, 1], [1, 0, -1], [0, 1, 1], [0, 1, -1]];

#[cfg(test)]
mod tests {
    use super::*;
    use crate::lattice::moments;

    fn state() -> ([f64; Q], f64, [f64; 3], [f64; Q]) {
        // a non-equilibrium node: equilibrium at some u plus a deterministic perturbation
        let mut f = [0.0; Q];
        equilibrium(1.05, [0.02, -0.01, 0.005], &mut f);
        for (i, fi) in f.iter_mut().enumerate() {
            *fi += 1e-3 * ((i * 7 % 5) as f64 - 2.0) / 19.0;
        }
        let (rho, j) = moments(&f);
        let u = [j[0] / rho, j[1] / rho, j[2] / rho];
        let mut feq = [0.0; Q];
        equilibrium(rho, u, &mut feq);
        (f, rho, u, feq)
    }

    /// For both operators sum_i c_i Omega^s_i = rho (u_s - u), and sum_i Omega^s_i = 0.
    #[test]
    fn solid_operators_exchange_rho_times_velocity_difference() {
        let (f, rho, u, feq_u) = state();
        let u_s = [-0.03, 0.04, 0.01];
        let mut feq_s = [0.0; Q];
        equilibrium(rho, u_s, &mut feq_s);
        for op in [SolidOperator::Superposition, SolidOperator::NonEquilibriumBounceBack] {
            let mut out = [0.0; Q];
            solid_operator(op, 1.0 / 0.68, &f, &feq_u, &feq_s, &mut out);
            let (mass, p) = moments(&out);
            assert!(mass.abs() < 1e-15, "{op:?} mass {mass}");
            for k in 0..3 {
                let expect = rho * (u_s[k] - u[k]);
                assert!((p[k] - expect).abs() < 1e-14, "{op:?} axis {k}: {} vs {expect}", p[k]);
            }
        }
    }

    #[test]
    fn covered_node_conserves_mass_and_momentum_with_its_spheres() {
        let (f, rho, u, _) = state();
        let cover = Cover { count: 2, sphere: [0, 1, 0, 0], eps: [0.6, 0.3, 0.0, 0.0] };
        let velocity = [[0.01, 0.0, 0.0], [0.0, -0.02, 0.0], [0.0; 3], [0.0; 3]];
        for op in [SolidOperator::Superposition, SolidOperator::NonEquilibriumBounceBack] {
            for kind in [Weighting::NobleTorczynski, Weighting::SolidFraction] {
                let mut fpost = [0.0; Q];
                let mut m = [[0.0; 3]; MAX_COVER];
                let u2 = u[0] * u[0] + u[1] * u[1] + u[2] * u[2];
                let b_n = psm_collide(op, kind, 0.68, (&f, false), (rho, u, u2), &cover, &velocity, &mut fpost, &mut m);
                assert!(b_n > 0.0 && b_n <= 0.9 + 1e-15);
                let (m0, p0) = moments(&f);
                let (m1, p1) = moments(&fpost);
                assert!((m1 - m0).abs() < 1e-14);
                // fluid momentum gained = minus what the spheres received
                for k in 0..3 {
                    let spheres = m[0][k] + m[1][k];
                    assert!(((p1[k] - p0[k]) + spheres).abs() < 1e-14);
                }
            }
        }
    }

    /// From the deviations d_i = f_i - w_i (what single precision stores) a covered node
    /// relaxes to the post-collision f_i - w_i of the populations, to round-off, and gives its
    /// spheres the same momentum, with either operator.
    #[test]
    fn covered_node_from_deviations_is_the_populations_less_the_weights() {
        let (f, rho, u, _) = state();
        let d: [f64; Q] = std::array::from_fn(|i| f[i] - W[i]);
        let cover = Cover { count: 2, sphere: [0, 1, 0, 0], eps: [0.6, 0.3, 0.0, 0.0] };
        let velocity = [[0.01, 0.0, 0.0], [0.0, -0.02, 0.0], [0.0; 3], [0.0; 3]];
        let u2 = u[0] * u[0] + u[1] * u[1] + u[2] * u[2];
        for op in [SolidOperator::Superposition, SolidOperator::NonEquilibriumBounceBack] {
            let (mut post, mut post_d) = ([0.0; Q], [0.0; Q]);
            let (mut m, mut m_d) = ([[0.0; 3]; MAX_COVER], [[0.0; 3]; MAX_COVER]);
            let kind = Weighting::NobleTorczynski;
            let b = psm_collide(op, kind, 0.68, (&f, false), (rho, u, u2), &cover, &velocity, &mut post, &mut m);
            let b_d = psm_collide(op, kind, 0.68, (&d, true), (rho, u, u2), &cover, &velocity, &mut post_d, &mut m_d);
            assert_eq!(b, b_d);
            for i in 0..Q {
                let expect = post[i] - W[i];
                assert!((post_d[i] - expect).abs() < 4e-16, "{op:?} direction {i}: {} vs {expect}", post_d[i]);
            }
            for s in 0..2 {
                for k in 0..3 {
                    assert!((m_d[s][k] - m[s][k]).abs() < 1e-16, "{op:?} sphere {s} axis {k}");
                }
            }
        }
    }

    /// `add_superposition` adds B (f^eq(rho, u_s) - f^eq(rho, u)) and returns minus its momentum.
    #[test]
    fn superposition_term_is_the_equilibrium_difference() {
        for (k, c) in PAIRS.iter().enumerate() {
            assert_eq!(C[2 * k + 1], *c);
            assert_eq!(OPPOSITE[2 * k + 1], 2 * k + 2);
        }
        let (rho, u, us, b) = (1.03, [0.02, -0.01, 0.005], [-0.03, 0.04, 0.01], 0.7);
        let (mut a, mut e, mut post) = ([0.0; Q], [0.0; Q], [0.0; Q]);
        equilibrium(rho, us, &mut a);
        equilibrium(rho, u, &mut e);
        let u2 = u[0] * u[0] + u[1] * u[1] + u[2] * u[2];
        let m = add_superposition(b, rho, (u, u2), us, &mut post);
        for i in 0..Q {
            assert!((post[i] - b * (a[i] - e[i])).abs() < 2e-16, "direction {i}");
        }
        for k in 0..3 {
            let p: f64 = (0..Q).map(|i| C[i][k] as f64 * post[i]).sum();
            assert!((m[k] + p).abs() < 1e-17 && (m[k] + b * rho * (us[k] - u[k])).abs() < 1e-15);
        }
    }

    #[test]
    fn weighting_limits() {
        for kind in [Weighting::NobleTorczynski, Weighting::SolidFraction] {
            assert_eq!(weighting(kind, 0.0, 0.68), 0.0);
            assert!((weighting(kind, 1.0, 0.68) - 1.0).abs() < 1e-15);
        }
        // B <= eps for Noble-Torczynski
        assert!(weighting(Weighting::NobleTorczynski, 0.5, 0.68) < 0.5);
    }
}
