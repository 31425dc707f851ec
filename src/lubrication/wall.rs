//! One sphere and a plane no-slip wall at rest (the fluid's walls at zlo and zhi): the
//! near-contact resistance of Goldman, Cox & Brenner (Chem. Eng. Sci. 22, 637, 1967; tangential
//! modes) and Cox & Brenner (Chem. Eng. Sci. 22, 1753, 1967; normal mode), gap h, L = ln(h_m/h):
//!
//! | mode | on the sphere | resistance function |
//! |---|---|---|
//! | normal approach | F = -6 pi eta a^2 (1/h - 1/h_c) (U.n) n | 6 pi eta a U (a/h) |
//! | tangential translation | F = -(16/5) pi eta a L U_perp | 6 pi eta a U (8/15) ln(a/h) |
//! | torque from translation | T = -(4/5) pi eta a^2 L n x U | 8 pi eta a^2 U (1/10) ln(a/h) |
//! | force from rotation | F = (4/5) pi eta a^2 L n x w | 6 pi eta a^2 w (2/15) ln(a/h) |
//! | torque from rotation | T = -(16/5) pi eta a^3 L w_perp | 8 pi eta a^3 w (2/5) ln(a/h) |
//!
//! with n the unit normal from the sphere towards the wall, each minus its value at the mode's
//! outer cutoff (the same `LubricationCutoffs` as the pairs). Rotation about the wall normal
//! has no singular term (Jeffery 1915: 1.202 x 8 pi eta a^3 w at contact) and gets none.

use std::f64::consts::PI;

type V3 = nalgebra::Vector3<f64>;

use super::LubricationCutoffs;

/// Force and torque on a sphere of radius `a` at `x` (velocity `u`, angular velocity `w`)
/// from the plane wall at height `wall_z` (z = const), in a fluid of dynamic viscosity `eta`.
/// `None` beyond the outer cutoff. The wall may be below or above the sphere.
#[allow(clippy::too_many_arguments)]
pub fn wall_lubrication(
    a: f64,
    x: [f64; 3],
    u: [f64; 3],
    w: [f64; 3],
    wall_z: f64,
    eta: f64,
    cut: LubricationCutoffs,
) -> Option<([f64; 3], [f64; 3])> {
    let to_wall = wall_z - x[2];
    let gap = to_wall.abs() - a;
    if gap >= cut.outer || to_wall == 0.0 {
        return None;
    }
    let h = gap.max(cut.inner);
    let n = V3::new(0.0, 0.0, to_wall.signum());
    let (u, w) = (V3::from(u), V3::from(w));
    let (slide, spin, couple) = cut.logs(h);
    let u_perp = u - n * u.dot(&n);
    let w_perp = w - n * w.dot(&n);
    let squeeze = -6.0 * PI * eta * a * a * (1.0 / h - 1.0 / cut.outer) * u.dot(&n);
    let force = n * squeeze - u_perp * (3.2 * PI * eta * a * slide) + n.cross(&w) * (0.8 * PI * eta * a * a * couple);
    let torque = n.cross(&u) * (-0.8 * PI * eta * a * a * couple) - w_perp * (3.2 * PI * eta * a.powi(3) * spin);
    Some((force.into(), torque.into()))
}

#[cfg(test)]
mod tests {
    use super::*;

    const ETA: f64 = 1.5;
    const A: f64 = 0.5;

    /// Each mode against its row of the table, on the bottom wall and mirrored on the top one.
    #[test]
    fn modes_match_the_table_on_both_walls() {
        let cut = LubricationCutoffs::new(1e-3, 0.25);
        let h = 0.02;
        let l = (0.25f64 / h).ln();
        let (u, w) = ([0.2, 0.0, -0.1], [0.0, 0.3, 0.7]);
        // bottom wall at z = 0: n = -z; U.n = 0.1 (approaching)
        let (f, t) = wall_lubrication(A, [1.0, 1.0, A + h], u, w, 0.0, ETA, cut).unwrap();
        let squeeze = 6.0 * PI * ETA * A * A * (1.0 / h - 1.0 / 0.25) * 0.1;
        assert!((f[2] - squeeze).abs() < 1e-12 * squeeze, "pushed up, away from the wall");
        // F_x = -(16/5) pi eta a L U_x + (4/5) pi eta a^2 L (n x w)_x, n x w = -z x 0.3 y = 0.3 x
        let fx = -3.2 * PI * ETA * A * l * 0.2 + 0.8 * PI * ETA * A * A * l * 0.3;
        assert!((f[0] - fx).abs() < 1e-12, "{} vs {fx}", f[0]);
        // T_y = -(4/5) pi eta a^2 L (n x U)_y - (16/5) pi eta a^3 L w_y, n x U = -z x 0.2 x = -0.2 y
        let ty = 0.8 * PI * ETA * A * A * l * 0.2 - 3.2 * PI * ETA * A.powi(3) * l * 0.3;
        assert!((t[1] - ty).abs() < 1e-12, "{} vs {ty}", t[1]);
        assert!(t[2].abs() < 1e-15 && f[1].abs() < 1e-15, "no term for spin about the normal");
        // top wall at z = 3, the motion mirrored in z: F_z and the in-plane torque flip
        let (fm, tm) =
            wall_lubrication(A, [1.0, 1.0, 3.0 - A - h], [0.2, 0.0, 0.1], [0.0, -0.3, 0.7], 3.0, ETA, cut).unwrap();
        assert!((fm[2] + f[2]).abs() < 1e-12 && (fm[0] - f[0]).abs() < 1e-12 && (tm[1] + t[1]).abs() < 1e-12);
        assert!(wall_lubrication(A, [1.0, 1.0, A + 0.25], u, w, 0.0, ETA, cut).is_none());
    }

    /// The correction only dissipates: -(F.U + T.w) >= 0 for any motion, also with per-mode
    /// cutoffs, and it vanishes at the outer cutoff.
    #[test]
    fn dissipation_is_non_negative_and_zero_at_the_cutoff() {
        let cut = LubricationCutoffs { inner: 1e-3, outer: 0.25, sliding: 0.1, rotation: 0.05 };
        let mut seed = 12345u64;
        let mut rnd = || {
            seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            (seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        };
        for _ in 0..1000 {
            let h = 10f64.powf(-3.5 + 3.0 * (rnd() + 0.5));
            let u = [rnd(), rnd(), rnd()];
            let w = [rnd(), rnd(), rnd()];
            if let Some((f, t)) = wall_lubrication(A, [0.0, 0.0, A + h], u, w, 0.0, ETA, cut) {
                let power: f64 = (0..3).map(|k| f[k] * u[k] + t[k] * w[k]).sum();
                assert!(power <= 1e-12, "h {h}: power {power}");
            }
        }
        let (f, t) = wall_lubrication(A, [0.0, 0.0, A + 0.25 - 1e-13], [0.1; 3], [0.1; 3], 0.0, ETA, cut).unwrap();
        assert!(f.iter().chain(&t).all(|v| v.abs() < 1e-9));
    }
}
