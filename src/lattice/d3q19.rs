//! D3Q19 velocity set, weights and the second-order BGK equilibrium (lattice units: dx = dt = 1,
//! c_s^2 = 1/3).
//!
//! Ordering: 0 rest; 1-6 the faces (+x -x +y -y +z -z); 7-18 the edges, in opposite pairs, so
//! `OPPOSITE[i]` is `i + 1` for odd `i` and `i - 1` for even `i > 0`.

/// Number of discrete velocities.
pub const Q: usize = 19;

/// Squared lattice sound speed.
pub const CS2: f64 = 1.0 / 3.0;

/// Discrete velocities c_i.
pub const C: [[i32; 3]; Q] = [
    [0, 0, 0],
    [1, 0, 0],
    [-1, 0, 0],
    [0, 1, 0],
    [0, -1, 0],
    [0, 0, 1],
    [0, 0, -1],
    [1, 1, 0],
    [-1, -1, 0],
    [1, -1, 0],
    [-1, 1, 0],
    [1, 0, 1],
    [-1, 0, -1],
    [1, 0, -1],
    [-1, 0, 1],
    [0, 1, 1],
    [0, -1, -1],
    [0, 1, -1],
    [0, -1, 1],
];

/// Weights w_i: 1/3 rest, 1/18 faces, 1/36 edges.
pub const W: [f64; Q] = [
    1.0 / 3.0,
    1.0 / 18.0,
    1.0 / 18.0,
    1.0 / 18.0,
    1.0 / 18.0,
    1.0 / 18.0,
    1.0 / 18.0,
    1.0 / 36.0,
    1.0 / 36.0,
    1.0 / 36.0,
    1.0 / 36.0,
    1.0 / 36.0,
    1.0 / 36.0,
    1.0 / 36.0,
    1.0 / 36.0,
    1.0 / 36.0,
    1.0 / 36.0,
    1.0 / 36.0,
    1.0 / 36.0,
];

/// Index of -c_i.
pub const OPPOSITE: [usize; Q] = [0, 2, 1, 4, 3, 6, 5, 8, 7, 10, 9, 12, 11, 14, 13, 16, 15, 18, 17];

/// The directions with c_x = +1 and, pair by pair, their opposites (c_x = -1): those that
/// stream across a face normal to x.
pub const PLUS_X: [usize; 5] = [1, 7, 9, 11, 13];
pub const MINUS_X: [usize; 5] = [2, 8, 10, 12, 14];
const _: () = {
    let (mut k, mut along) = (0, 0);
    while k < 5 {
        assert!(C[PLUS_X[k]][0] == 1 && OPPOSITE[PLUS_X[k]] == MINUS_X[k]);
        k += 1;
    }
    k = 0;
    while k < Q {
        along += (C[k][0] == 1) as usize;
        k += 1;
    }
    assert!(along == 5, "PLUS_X lists every direction with c_x = +1");
};

/// Second-order equilibrium f^eq_i(rho, u) = w_i rho (1 + 3 c.u + 9/2 (c.u)^2 - 3/2 u^2).
#[inline(always)]
pub fn equilibrium(rho: f64, u: [f64; 3], feq: &mut [f64; Q]) {
    let usq = 1.5 * (u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
    for i in 0..Q {
        let cu = C[i][0] as f64 * u[0] + C[i][1] as f64 * u[1] + C[i][2] as f64 * u[2];
        feq[i] = W[i] * rho * (1.0 + 3.0 * cu + 4.5 * cu * cu - usq);
    }
}

/// Density and momentum (rho, sum_i c_i f_i) of a set of populations.
#[inline(always)]
pub fn moments(f: &[f64; Q]) -> (f64, [f64; 3]) {
    let mut rho = 0.0;
    let mut j = [0.0; 3];
    for i in 0..Q {
        rho += f[i];
        for k in 0..3 {
            j[k] += C[i][k] as f64 * f[i];
        }
    }
    (rho, j)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn weights_sum_to_one_and_opposites_pair() {
        let sum: f64 = W.iter().sum();
        assert!((sum - 1.0).abs() < 1e-15);
        for i in 0..Q {
            let o = OPPOSITE[i];
            assert_eq!(OPPOSITE[o], i);
            for k in 0..3 {
                assert_eq!(C[o][k], -C[i][k]);
            }
            assert_eq!(W[o], W[i]);
        }
    }

    #[test]
    fn isotropy_moments() {
        // sum w c_a = 0, sum w c_a c_b = cs^2 delta_ab, odd third moments vanish,
        // sum w c_a c_b c_c c_d = cs^4 (delta_ab delta_cd + delta_ac delta_bd + delta_ad delta_bc)
        let d = |a: usize, b: usize| if a == b { 1.0 } else { 0.0 };
        for a in 0..3 {
            let m1: f64 = (0..Q).map(|i| W[i] * C[i][a] as f64).sum();
            assert!(m1.abs() < 1e-15);
            for b in 0..3 {
                let m2: f64 = (0..Q).map(|i| W[i] * (C[i][a] * C[i][b]) as f64).sum();
                assert!((m2 - CS2 * d(a, b)).abs() < 1e-15);
                for c in 0..3 {
                    let m3: f64 = (0..Q).map(|i| W[i] * (C[i][a] * C[i][b] * C[i][c]) as f64).sum();
                    assert!(m3.abs() < 1e-15);
                    for e in 0..3 {
                        let m4: f64 = (0..Q).map(|i| W[i] * (C[i][a] * C[i][b] * C[i][c] * C[i][e]) as f64).sum();
                        let expect = CS2 * CS2 * (d(a, b) * d(c, e) + d(a, c) * d(b, e) + d(a, e) * d(b, c));
                        assert!((m4 - expect).abs() < 1e-15, "4th moment {a}{b}{c}{e}");
                    }
                }
            }
        }
    }

    #[test]
    fn equilibrium_has_the_right_moments() {
        let mut feq = [0.0; Q];
        let u = [0.03, -0.02, 0.01];
        equilibrium(1.2, u, &mut feq);
        let (rho, j) = moments(&feq);
        assert!((rho - 1.2).abs() < 1e-14);
        for k in 0..3 {
            assert!((j[k] - 1.2 * u[k]).abs() < 1e-15);
        }
    }
}
