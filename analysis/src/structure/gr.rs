//! g(r) in 2D: pairs at distance r per annulus area, over N rho; and the 2D map g(x, y).

use crate::geometry::pairs_within;
use crate::io::dump::Frame;

/// Radial g(r) on bins of width `dr` up to `rmax` (at most half the shorter box side):
/// (bin centre, g).
pub fn radial(frame: &Frame, rmax: f64, dr: f64) -> Vec<(f64, f64)> {
    let rmax = rmax.min(0.5 * frame.bx.len[0].min(frame.bx.len[1]));
    let nb = (rmax / dr).floor().max(1.0) as usize;
    let mut h = vec![0.0f64; nb];
    pairs_within(&frame.bx, &frame.pos, rmax, |_, _, _, r2| {
        let k = (r2.sqrt() / dr) as usize;
        if k < nb {
            h[k] += 2.0;
        }
    });
    let n = frame.len() as f64;
    let rho = n / frame.bx.area();
    (0..nb)
        .map(|k| {
            let (r0, r1) = (k as f64 * dr, (k + 1) as f64 * dr);
            let ideal = n * rho * std::f64::consts::PI * (r1 * r1 - r0 * r0);
            ((k as f64 + 0.5) * dr, if ideal > 0.0 { h[k] / ideal } else { 0.0 })
        })
        .collect()
}

/// A square map on [-half, half]^2, `nbin` bins a side, row-major with x fastest.
#[derive(Clone, Debug)]
pub struct Map2 {
    pub half: f64,
    pub nbin: usize,
    pub value: Vec<f64>,
}

impl Map2 {
    pub fn centre(&self, k: usize) -> f64 {
        -self.half + (k as f64 + 0.5) * 2.0 * self.half / self.nbin as f64
    }
    /// CSV with header `xname,yname,vname`.
    pub fn to_csv(&self, names: [&str; 3]) -> String {
        let mut s = format!("{},{},{}\n", names[0], names[1], names[2]);
        for iy in 0..self.nbin {
            for ix in 0..self.nbin {
                s += &format!("{},{},{}\n", self.centre(ix), self.centre(iy), self.value[ix + self.nbin * iy]);
            }
        }
        s
    }
}

/// The 2D g(x, y) over displacements in [-rmax, rmax]^2 on bins of side `h`.
pub fn map(frame: &Frame, rmax: f64, h: f64) -> Map2 {
    let rmax = rmax.min(0.5 * frame.bx.len[0].min(frame.bx.len[1]));
    let nbin = ((2.0 * rmax / h).round() as usize).max(1);
    let h = 2.0 * rmax / nbin as f64;
    let mut v = vec![0.0f64; nbin * nbin];
    let cut = rmax * std::f64::consts::SQRT_2;
    let mut add = |d: [f64; 2]| {
        let ix = ((d[0] + rmax) / h).floor();
        let iy = ((d[1] + rmax) / h).floor();
        if ix >= 0.0 && iy >= 0.0 && (ix as usize) < nbin && (iy as usize) < nbin {
            v[ix as usize + nbin * iy as usize] += 1.0;
        }
    };
    pairs_within(&frame.bx, &frame.pos, cut, |_, _, d, _| {
        add(d);
        add([-d[0], -d[1]]);
    });
    let n = frame.len() as f64;
    let rho = n / frame.bx.area();
    for x in v.iter_mut() {
        *x /= n * rho * h * h;
    }
    Map2 { half: rmax, nbin, value: v }
}
