//! E(k) of the in-plane velocity (ux, uy) over fluid nodes only: nodes with solid fraction > 0
//! are set to zero velocity, the field is Fourier transformed (rustfft, 2D by rows and columns),
//! and 1/2 |u_k|^2 is summed over shells of width dk = 2 pi / max(Lx, Ly). Normalised so that
//! sum_k E(k) dk = 1/2 <|u|^2>, the mean over all nodes of the slice (solid ones counting 0).

use crate::io::slice::Slice;
use rustfft::{num_complex::Complex64, FftPlanner};

fn fft2(data: &mut [Complex64], nx: usize, ny: usize, planner: &mut FftPlanner<f64>) {
    let fx = planner.plan_fft_forward(nx);
    for row in data.chunks_mut(nx) {
        fx.process(row);
    }
    let fy = planner.plan_fft_forward(ny);
    let mut col = vec![Complex64::new(0.0, 0.0); ny];
    for x in 0..nx {
        for y in 0..ny {
            col[y] = data[x + nx * y];
        }
        fy.process(&mut col);
        for y in 0..ny {
            data[x + nx * y] = col[y];
        }
    }
}

/// (k, E) for the shells k = dk, 2 dk, ... up to the largest |k| of the lattice.
pub fn energy_spectrum(s: &Slice) -> Vec<(f64, f64)> {
    let (nx, ny) = (s.nx, s.ny);
    let nn = (nx * ny) as f64;
    let mut planner = FftPlanner::new();
    let mut comps = Vec::new();
    for c in 0..2 {
        let mut f: Vec<Complex64> = (0..nx * ny)
            .map(|i| Complex64::new(if s.solid_fraction[i] > 0.0 { 0.0 } else { s.u[i][c] }, 0.0))
            .collect();
        fft2(&mut f, nx, ny, &mut planner);
        comps.push(f);
    }
    let (lx, ly) = (nx as f64 * s.dx, ny as f64 * s.dx);
    let dk = 2.0 * std::f64::consts::PI / lx.max(ly);
    let wrapped = |m: usize, n: usize| if m <= n / 2 { m as f64 } else { m as f64 - n as f64 };
    let kmax = std::f64::consts::PI / s.dx * std::f64::consts::SQRT_2;
    let nb = (kmax / dk).ceil() as usize + 2;
    let mut e = vec![0.0; nb];
    for my in 0..ny {
        for mx in 0..nx {
            let kx = 2.0 * std::f64::consts::PI * wrapped(mx, nx) / lx;
            let ky = 2.0 * std::f64::consts::PI * wrapped(my, ny) / ly;
            let b = ((kx * kx + ky * ky).sqrt() / dk).round() as usize;
            let i = mx + nx * my;
            e[b.min(nb - 1)] += 0.5 * (comps[0][i].norm_sqr() + comps[1][i].norm_sqr()) / (nn * nn);
        }
    }
    // Shell 0 (the mean flow) is left out of the spectrum.
    (1..nb).map(|b| (b as f64 * dk, e[b] / dk)).collect()
}
