//! The PSM collision of one covered node (Owen, Leonardi & Feng 2011, eqs. 28-33):
//!
//! `f_i* = f_i - (1 - B_n) (f_i - f^eq_i(rho, u)) / tau + sum_s B_s Omega^s_i`, `B_n = sum_s B_s`,
//!
//! with the solid operator chosen by [`SolidOperator`] and the weighting by [`Weighting`].
//! The momentum the node gives sphere s is `-B_s sum_i c_i Omega^s_i`.

use super::{SolidOperator, Weighting};
use crate::lattice::{equilibrium, C, OPPOSITE, Q};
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

/// Collide one covered node whose spheres move at `solid_velocity` there. Writes the
/// post-collision populations to `fpost`, the momentum
/// given to each covering sphere to `momentum` (lattice units), and returns B_n.
#[allow(clippy::too_many_arguments)]
#[inline]
pub fn psm_collide(
    op: SolidOperator,
    kind: Weighting,
    tau: f64,
    f: &[f64; Q],
    rho: f64,
    feq_u: &[f64; Q],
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
    for i in 0..Q {
        fpost[i] = f[i] - (1.0 - b_n) * omega * (f[i] - feq_u[i]);
    }
    let mut feq_s = [0.0; Q];
    let mut omega_s = [0.0; Q];
    for s in 0..cover.count {
        equilibrium(rho, solid_velocity[s], &mut feq_s);
        solid_operator(op, omega, f, feq_u, &feq_s, &mut omega_s);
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
        let (f, rho, _, feq_u) = state();
        let cover = Cover { count: 2, sphere: [0, 1, 0, 0], eps: [0.6, 0.3, 0.0, 0.0] };
        let velocity = [[0.01, 0.0, 0.0], [0.0, -0.02, 0.0], [0.0; 3], [0.0; 3]];
        for op in [SolidOperator::Superposition, SolidOperator::NonEquilibriumBounceBack] {
            for kind in [Weighting::NobleTorczynski, Weighting::SolidFraction] {
                let mut fpost = [0.0; Q];
                let mut m = [[0.0; 3]; MAX_COVER];
                let b_n = psm_collide(op, kind, 0.68, &f, rho, &feq_u, &cover, &velocity, &mut fpost, &mut m);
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
