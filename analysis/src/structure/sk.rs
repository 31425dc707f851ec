//! S(k) = |sum_j exp(-i k . r_j)|^2 / N on the box's reciprocal lattice k = 2 pi (nx/Lx, ny/Ly),
//! summed directly (exact at every k; the exponentials factor into x and y parts).

use crate::io::dump::Frame;
use rustfft::num_complex::Complex64;

/// S on the half plane of wavevectors (ny > 0, or ny = 0 and nx > 0) with |k| <= kmax.
pub struct SkGrid {
    pub mx: i64,
    pub my: i64,
    pub dk: [f64; 2],
    /// S at (nx, ny), nx in -mx..=mx, ny in 0..=my; index (nx + mx) + (2 mx + 1) ny.
    pub s: Vec<f64>,
    pub kmax: f64,
}

impl SkGrid {
    pub fn at(&self, nx: i64, ny: i64) -> Option<f64> {
        let (nx, ny) = if ny < 0 || (ny == 0 && nx < 0) { (-nx, -ny) } else { (nx, ny) };
        if nx.abs() > self.mx || ny > self.my {
            return None;
        }
        Some(self.s[(nx + self.mx) as usize + (2 * self.mx + 1) as usize * ny as usize])
    }
    fn k(&self, nx: i64, ny: i64) -> f64 {
        ((nx as f64 * self.dk[0]).powi(2) + (ny as f64 * self.dk[1]).powi(2)).sqrt()
    }
}

pub fn sk_grid(frame: &Frame, kmax: f64) -> SkGrid {
    let dk = [2.0 * std::f64::consts::PI / frame.bx.len[0], 2.0 * std::f64::consts::PI / frame.bx.len[1]];
    let mx = (kmax / dk[0]).floor() as i64;
    let my = (kmax / dk[1]).floor() as i64;
    let wx = (2 * mx + 1) as usize;
    let mut rho = vec![Complex64::new(0.0, 0.0); wx * (my as usize + 1)];
    let mut ex = vec![Complex64::new(0.0, 0.0); wx];
    let mut ey = vec![Complex64::new(0.0, 0.0); my as usize + 1];
    // Rows of ny whose |k| can stay below kmax, and for each row the nx range.
    let row_mx: Vec<i64> = (0..=my)
        .map(|ny| {
            let ky = ny as f64 * dk[1];
            if ky > kmax {
                -1
            } else {
                ((kmax * kmax - ky * ky).sqrt() / dk[0]).floor() as i64
            }
        })
        .collect();
    for p in &frame.pos {
        let sx = Complex64::from_polar(1.0, -dk[0] * p[0]);
        let sy = Complex64::from_polar(1.0, -dk[1] * p[1]);
        ex[mx as usize] = Complex64::new(1.0, 0.0);
        for k in 1..=mx as usize {
            ex[mx as usize + k] = ex[mx as usize + k - 1] * sx;
            ex[mx as usize - k] = ex[mx as usize + k].conj();
        }
        ey[0] = Complex64::new(1.0, 0.0);
        for k in 1..=my as usize {
            ey[k] = ey[k - 1] * sy;
        }
        for ny in 0..=my as usize {
            let m = row_mx[ny];
            if m < 0 {
                continue;
            }
            let e = ey[ny];
            let row = &mut rho[wx * ny..wx * (ny + 1)];
            let (a, b) = ((mx - m) as usize, (mx + m) as usize);
            for (r, x) in row[a..=b].iter_mut().zip(&ex[a..=b]) {
                *r += *x * e;
            }
        }
    }
    let n = frame.len().max(1) as f64;
    let s = rho.iter().map(|r| r.norm_sqr() / n).collect();
    SkGrid { mx, my, dk, s, kmax }
}

/// Radial average on shells of width 2 pi / min(Lx, Ly): (mean |k| of the shell, mean S).
pub fn radial(g: &SkGrid) -> Vec<(f64, f64)> {
    let w = g.dk[0].max(g.dk[1]);
    let nb = (g.kmax / w).floor() as usize + 1;
    let mut acc = vec![(0.0, 0.0, 0usize); nb + 1];
    for ny in 0..=g.my {
        for nx in -g.mx..=g.mx {
            if ny == 0 && nx <= 0 {
                continue;
            }
            let k = g.k(nx, ny);
            if k > g.kmax {
                continue;
            }
            let b = (k / w).round() as usize;
            let s = g.at(nx, ny).unwrap_or(0.0);
            acc[b].0 += k;
            acc[b].1 += s;
            acc[b].2 += 1;
        }
    }
    acc.iter().filter(|a| a.2 > 0).map(|a| (a.0 / a.2 as f64, a.1 / a.2 as f64)).collect()
}

/// The peak of the radial S(k) for k <= kcut: (k_peak, xi = 2 pi / k_peak).
pub fn peak_length(radial: &[(f64, f64)], kcut: f64) -> Option<(f64, f64)> {
    radial
        .iter()
        .filter(|p| p.0 <= kcut && p.0 > 0.0)
        .max_by(|a, b| a.1.total_cmp(&b.1))
        .map(|p| (p.0, 2.0 * std::f64::consts::PI / p.0))
}

/// The full-plane map S(kx, ky) on [-kmax, kmax]^2 from the half-plane grid (S(-k) = S(k)),
/// as a square map with bins of the finer of the two k spacings.
pub fn map(g: &SkGrid) -> crate::structure::gr::Map2 {
    let m = g.mx.min((g.kmax / g.dk[1]).floor() as i64);
    let nbin = (2 * m + 1) as usize;
    let mut v = vec![0.0; nbin * nbin];
    for iy in 0..nbin {
        for ix in 0..nbin {
            let (nx, ny) = (ix as i64 - m, iy as i64 - m);
            v[ix + nbin * iy] = g.at(nx, ny).filter(|_| g.k(nx, ny) <= g.kmax).unwrap_or(0.0);
        }
    }
    crate::structure::gr::Map2 { half: (m as f64 + 0.5) * g.dk[0], nbin, value: v }
}
