//! One pair of equal spheres: force and torque of the near-contact resistance functions of
//! Jeffrey & Onishi (1984) in the form of waLBerla's lubrication kernel (after Simeonov &
//! Calantoni 2012), minus their values at the outer cutoff h_c (PHYSICS.md):
//!
//! | mode | on sphere 1 |
//! |---|---|
//! | normal squeeze | F = -(3/2) pi eta a^2 (1/h - 1/h_c) [(U1 - U2).n] n |
//! | tangential sliding | F = -pi eta a L (U1 - U2)_perp |
//! | torque from sliding | T = -pi eta a^2 L n x (U1 - U2) |
//! | force from rotation | F = pi eta a^2 L n x (w1 + w2) |
//! | torque from rotation | T = -(8/5) pi eta a^3 L (w1 + w2/4)_perp |
//!
//! with n the unit vector from 1 to 2, h the surface gap (held at h_in below the inner
//! cutoff) and L = ln(h_c / h), h_c the mode's outer cutoff (`LubricationCutoffs`: by default
//! one h_c for all; the two coupling rows take the smaller of the sliding and rotation ones). Sphere 2 gets -F, the same sliding torque, and the rotation
//! torque with 1 and 2 exchanged; together with the lever arms the pair conserves momentum
//! and (to O(h)) angular momentum.

use super::LubricationCutoffs;
use std::f64::consts::PI;

/// Force on sphere 1 (sphere 2 gets its opposite) and the torques on both.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PairLoad {
    pub force: [f64; 3],
    pub torque1: [f64; 3],
    pub torque2: [f64; 3],
}

/// a . b
#[inline(always)]
fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// a x b
#[inline(always)]
fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
}

/// The unit vector from sphere 1 to sphere 2 and the (held) gap h = max(gap, inner) of two
/// spheres of radius `a` at `x1`, `x2`; `None` when the gap is at or beyond the outer cutoff.
#[inline(always)]
pub(crate) fn pair_geometry(a: f64, x1: [f64; 3], x2: [f64; 3], cut: &LubricationCutoffs) -> Option<([f64; 3], f64)> {
    let r = [x2[0] - x1[0], x2[1] - x1[1], x2[2] - x1[2]];
    let dist = dot(r, r).sqrt();
    let gap = dist - 2.0 * a;
    if gap >= cut.outer || dist == 0.0 {
        return None;
    }
    let inv = 1.0 / dist;
    Some(([r[0] * inv, r[1] * inv, r[2] * inv], gap.max(cut.inner)))
}

/// The load of a pair at the unit vector `n` and held gap `h`, given the mode logarithms
/// `(slide, spin, couple)` of `LubricationCutoffs::logs` at `h`, the velocity difference
/// `du = u1 - u2` and the spins.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
pub(crate) fn pair_load(
    a: f64,
    n: [f64; 3],
    h: f64,
    (slide, spin, couple): (f64, f64, f64),
    du: [f64; 3],
    w1: [f64; 3],
    w2: [f64; 3],
    eta: f64,
    outer: f64,
) -> PairLoad {
    // pi eta a, pi eta a^2, pi eta a^3
    let k1 = PI * eta * a;
    let (k2, k3) = (k1 * a, k1 * a * a);
    let du_n = dot(du, n);
    let squeeze = -1.5 * k2 * (1.0 / h - 1.0 / outer) * du_n;
    let (c_slide, c_couple, rot) = (k1 * slide, k2 * couple, -1.6 * k3 * spin);
    let (n_x_ws, n_x_du) = (cross(n, [w1[0] + w2[0], w1[1] + w2[1], w1[2] + w2[2]]), cross(n, du));
    // F = n squeeze - (du - n du.n) c_slide + (n x ws) c_couple; the torques take the parts of
    // s1 = w1 + w2 / 4 and s2 = w2 + w1 / 4 perpendicular to n
    let f_n = squeeze + du_n * c_slide;
    let (s1, s2) = (
        [w1[0] + 0.25 * w2[0], w1[1] + 0.25 * w2[1], w1[2] + 0.25 * w2[2]],
        [w2[0] + 0.25 * w1[0], w2[1] + 0.25 * w1[1], w2[2] + 0.25 * w1[2]],
    );
    let (s1_n, s2_n) = (dot(s1, n), dot(s2, n));
    let mut load = PairLoad::default();
    for k in 0..3 {
        load.force[k] = n[k] * f_n - du[k] * c_slide + n_x_ws[k] * c_couple;
        let slide_torque = -n_x_du[k] * c_couple;
        load.torque1[k] = slide_torque + (s1[k] - n[k] * s1_n) * rot;
        load.torque2[k] = slide_torque + (s2[k] - n[k] * s2_n) * rot;
    }
    load
}

/// Lubrication between two spheres of radius `a`, centres `x1`, `x2`, velocities `u1`, `u2`,
/// angular velocities `w1`, `w2`, in a fluid of dynamic viscosity `eta`. `None` when the gap is
/// at or beyond the outer cutoff. Plain f64 arithmetic; the logarithm is taken once when the
/// modes share their cutoff. (The pass over many pairs, `NearPairs`, runs the same two steps
/// over all pairs in turn, with the same arithmetic.)
#[allow(clippy::too_many_arguments)]
pub fn pair_lubrication(
    a: f64,
    x1: [f64; 3],
    x2: [f64; 3],
    u1: [f64; 3],
    u2: [f64; 3],
    w1: [f64; 3],
    w2: [f64; 3],
    eta: f64,
    cut: LubricationCutoffs,
) -> Option<PairLoad> {
    let (n, h) = pair_geometry(a, x1, x2, &cut)?;
    let du = [u1[0] - u2[0], u1[1] - u2[1], u1[2] - u2[2]];
    Some(pair_load(a, n, h, cut.logs(h), du, w1, w2, eta, cut.outer))
}

#[cfg(test)]
mod tests {
    use super::*;

    type V3 = nalgebra::Vector3<f64>;

    fn perp(v: V3, n: V3) -> V3 {
        v - n * v.dot(&n)
    }

    const CUT: LubricationCutoffs = LubricationCutoffs { inner: 1e-3, outer: 0.25, sliding: 0.25, rotation: 0.25 };
    const ETA: f64 = 2.0;
    const A: f64 = 0.5;

    fn at_gap(h: f64) -> ([f64; 3], [f64; 3]) {
        ([0.0; 3], [2.0 * A + h, 0.0, 0.0])
    }

    #[test]
    fn normal_squeeze_matches_the_formula_and_resists_approach() {
        let h = 0.01;
        let (x1, x2) = at_gap(h);
        let p = pair_lubrication(A, x1, x2, [0.3, 0.0, 0.0], [-0.1, 0.0, 0.0], [0.0; 3], [0.0; 3], ETA, CUT).unwrap();
        let expect = -1.5 * PI * ETA * A * A * (1.0 / h - 1.0 / 0.25) * 0.4;
        assert!((p.force[0] - expect).abs() < 1e-12 * expect.abs());
        assert!(p.force[0] < 0.0, "sphere 1 approaching from -x is pushed back");
        assert_eq!(p.torque1, [0.0; 3]);
    }

    #[test]
    fn sliding_and_rotation_modes() {
        let h = 0.02;
        let (x1, x2) = at_gap(h);
        let log = (0.25f64 / h).ln();
        // sliding along y
        let p = pair_lubrication(A, x1, x2, [0.0, 0.2, 0.0], [0.0; 3], [0.0; 3], [0.0; 3], ETA, CUT).unwrap();
        assert!((p.force[1] + PI * ETA * A * log * 0.2).abs() < 1e-12);
        // T = -pi eta a^2 L n x dU, n = x, dU = 0.2 y: n x y = z
        assert!((p.torque1[2] + PI * ETA * A * A * log * 0.2).abs() < 1e-12);
        assert_eq!(p.torque1, p.torque2);
        // rotation about z of sphere 1 only
        let w = [0.0, 0.0, 0.4];
        let p = pair_lubrication(A, x1, x2, [0.0; 3], [0.0; 3], w, [0.0; 3], ETA, CUT).unwrap();
        // F = pi eta a^2 L n x w: x cross z = -y
        assert!((p.force[1] + PI * ETA * A * A * log * 0.4).abs() < 1e-12);
        assert!((p.torque1[2] + 1.6 * PI * ETA * A.powi(3) * log * 0.4).abs() < 1e-12);
        assert!((p.torque2[2] + 1.6 * PI * ETA * A.powi(3) * log * 0.1).abs() < 1e-12);
        // rotation about the line of centres has no lubrication term
        let p = pair_lubrication(A, x1, x2, [0.0; 3], [0.0; 3], [0.5, 0.0, 0.0], [0.0; 3], ETA, CUT).unwrap();
        assert!(p.force.iter().chain(&p.torque1).all(|v| v.abs() < 1e-15));
    }

    #[test]
    fn vanishes_at_the_outer_cutoff_and_holds_below_the_inner() {
        let u = [0.3, 0.1, -0.2];
        let w = [0.1, 0.2, 0.3];
        let (x1, x2) = at_gap(0.25 - 1e-12);
        let p = pair_lubrication(A, x1, x2, u, [0.0; 3], w, [0.0; 3], ETA, CUT).unwrap();
        assert!(p.force.iter().chain(&p.torque1).all(|v| v.abs() < 1e-9), "{p:?}");
        assert!(pair_lubrication(A, x1, [0.25 + 1.0, 0.0, 0.0], u, [0.0; 3], w, [0.0; 3], ETA, CUT).is_none());
        let (x1, x2) = at_gap(1e-4);
        let (y1, y2) = at_gap(1e-3);
        let (y1b, _) = (y1, y2);
        let below = pair_lubrication(A, x1, x2, u, [0.0; 3], w, [0.0; 3], ETA, CUT).unwrap();
        let at = pair_lubrication(A, y1b, y2, u, [0.0; 3], w, [0.0; 3], ETA, CUT).unwrap();
        for k in 0..3 {
            assert!((below.force[k] - at.force[k]).abs() < 1e-12 * at.force[k].abs().max(1.0));
        }
        // overlapping spheres are held at the inner cutoff too
        let over = pair_lubrication(A, [0.0; 3], [0.99, 0.0, 0.0], u, [0.0; 3], w, [0.0; 3], ETA, CUT).unwrap();
        assert!((over.force[0] - at.force[0]).abs() < 1e-9 * at.force[0].abs());
    }

    /// Per-mode cutoffs: each term takes its own logarithm (the coupling rows the smaller
    /// cutoff), and the pair only dissipates, -(F1.(U1 - U2) + T1.w1 + T2.w2) >= 0.
    #[test]
    fn per_mode_cutoffs_and_non_negative_dissipation() {
        let cut = LubricationCutoffs { inner: 1e-3, outer: 0.25, sliding: 0.12, rotation: 0.07 };
        let h = 0.02;
        let (x1, x2) = at_gap(h);
        let (ls, lr) = ((0.12f64 / h).ln(), (0.07f64 / h).ln());
        let p = pair_lubrication(A, x1, x2, [0.0, 0.2, 0.0], [0.0; 3], [0.0; 3], [0.0; 3], ETA, cut).unwrap();
        assert!((p.force[1] + PI * ETA * A * ls * 0.2).abs() < 1e-12);
        assert!((p.torque1[2] + PI * ETA * A * A * lr * 0.2).abs() < 1e-12, "coupling takes the smaller cutoff");
        let p = pair_lubrication(A, x1, x2, [0.0; 3], [0.0; 3], [0.0, 0.0, 0.4], [0.0; 3], ETA, cut).unwrap();
        assert!((p.torque1[2] + 1.6 * PI * ETA * A.powi(3) * lr * 0.4).abs() < 1e-12);
        // between the rotation and the sliding cutoff only sliding acts
        let (x1, x2) = at_gap(0.1);
        let p = pair_lubrication(A, x1, x2, [0.0, 0.2, 0.0], [0.0; 3], [0.0, 0.0, 0.4], [0.0; 3], ETA, cut).unwrap();
        assert!((p.force[1] + PI * ETA * A * (1.2f64).ln() * 0.2).abs() < 1e-12 && p.torque1[2] == 0.0);
        let mut seed = 99u64;
        let mut rnd = || {
            seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            (seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        };
        for _ in 0..1000 {
            let gap = 10f64.powf(-3.5 + 3.0 * (rnd() + 0.5));
            let n = V3::new(rnd(), rnd(), rnd()).normalize();
            let x2: [f64; 3] = (n * (2.0 * A + gap)).into();
            let v: Vec<[f64; 3]> = (0..4).map(|_| [rnd(), rnd(), rnd()]).collect();
            if let Some(p) = pair_lubrication(A, [0.0; 3], x2, v[0], v[1], v[2], v[3], ETA, cut) {
                let power: f64 = (0..3)
                    .map(|k| p.force[k] * (v[0][k] - v[1][k]) + p.torque1[k] * v[2][k] + p.torque2[k] * v[3][k])
                    .sum();
                assert!(power <= 1e-12, "gap {gap}: power {power}");
            }
        }
    }

    /// Swapping the labels gives the opposite force and the torques exchanged (Newton's third
    /// law), and the pair's total torque about the origin, T1 + T2 + (x1 - x2) x F1, is exactly
    /// the O(h) remainder h pi eta a L [n x (U1 - U2) + a (w1 + w2)_perp] of the lever arm
    /// 2a + h the resistance functions leave out.
    #[test]
    fn pair_symmetry_and_angular_momentum_balance() {
        let (x1, x2) = ([0.1, 0.2, 0.3], [0.1 + 0.606, 0.2 + 0.808, 0.3]); // gap 0.01
        let (u1, u2) = ([0.1, -0.2, 0.3], [-0.05, 0.1, 0.02]);
        let (w1, w2) = ([0.3, 0.1, -0.2], [0.0, -0.4, 0.1]);
        let p = pair_lubrication(A, x1, x2, u1, u2, w1, w2, ETA, CUT).unwrap();
        let q = pair_lubrication(A, x2, x1, u2, u1, w2, w1, ETA, CUT).unwrap();
        for k in 0..3 {
            assert!((p.force[k] + q.force[k]).abs() < 1e-12 * p.force[k].abs().max(1e-3));
            assert!((p.torque1[k] - q.torque2[k]).abs() < 1e-12);
            assert!((p.torque2[k] - q.torque1[k]).abs() < 1e-12);
        }
        let r = V3::from(x2) - V3::from(x1);
        let dist = r.norm();
        let gap = dist - 2.0 * A;
        let n = r / dist;
        let log = (0.25 / gap).ln();
        let du = V3::from(u1) - V3::from(u2);
        let ws = perp(V3::from(w1) + V3::from(w2), n);
        let lever = (-r).cross(&V3::from(p.force));
        let nxdu = n.cross(&du);
        for k in 0..3 {
            let total = p.torque1[k] + p.torque2[k] + lever[k];
            let remainder = gap * PI * ETA * A * log * (nxdu[k] + A * ws[k]);
            assert!((total - remainder).abs() < 1e-12, "axis {k}: {total} vs {remainder}");
        }
    }
}
