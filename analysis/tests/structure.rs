//! g(r) and S(k) of a triangular lattice of touching spheres (lattice constant d = 1).

mod common;
use common::*;
use spinner_analysis::structure::{gr, sk};

fn local_peak(g: &[(f64, f64)], lo: f64, hi: f64) -> (f64, f64) {
    g.iter().filter(|p| p.0 >= lo && p.0 <= hi).cloned().max_by(|a, b| a.1.total_cmp(&b.1)).unwrap()
}

#[test]
fn triangular_lattice_gr_peaks_at_1_sqrt3_2() {
    let f = triangular(30, 34);
    let dr = 0.02;
    let g = gr::radial(&f, 3.0, dr);
    for expect in [1.0, 3f64.sqrt(), 2.0] {
        let (r, v) = local_peak(&g, expect - 0.15, expect + 0.15);
        assert!((r - expect).abs() <= dr, "peak near {expect} found at {r}");
        assert!(v > 10.0, "peak at {expect} is sharp: g = {v}");
    }
    // Nothing between the shells.
    for (r, v) in &g {
        if (*r > 0.1 && *r < 0.97) || (*r > 1.03 && *r < 1.7) || (*r > 1.76 && *r < 1.97) {
            assert_eq!(*v, 0.0, "no pairs at r = {r}");
        }
    }
    // Six neighbours in the first shell: integral of rho g 2 pi r dr over it.
    let rho = f.len() as f64 / f.bx.area();
    let z: f64 =
        g.iter().filter(|p| p.0 > 0.9 && p.0 < 1.1).map(|p| rho * p.1 * 2.0 * std::f64::consts::PI * p.0 * dr).sum();
    assert!((z - 6.0).abs() < 0.05, "first shell holds {z} neighbours");
}

#[test]
fn triangular_lattice_first_bragg_peak_at_4pi_over_sqrt3() {
    let f = triangular(30, 34);
    let n = f.len() as f64;
    let g = sk::sk_grid(&f, 10.0);
    // The reciprocal lattice vector (0, 4 pi / sqrt 3) sits on the box's k grid at ny = 34: S = N.
    let s = g.at(0, 34).unwrap();
    assert!((s / n - 1.0).abs() < 1e-9, "S at the Bragg vector is N: {s} vs {n}");
    // Between Bragg peaks S vanishes (perfect lattice).
    assert!(g.at(3, 5).unwrap() < 1e-12 * n);
    let r = sk::radial(&g);
    let (kp, _) = r.iter().cloned().max_by(|a, b| a.1.total_cmp(&b.1)).unwrap();
    let expect = 4.0 * std::f64::consts::PI / 3f64.sqrt();
    let dk = 2.0 * std::f64::consts::PI / f.bx.len[0].min(f.bx.len[1]);
    assert!((kp - expect).abs() <= dk, "first Bragg peak at k = {kp}, expected {expect}");
    let (kpeak, xi) = sk::peak_length(&r, 10.0).unwrap();
    assert!((xi - 2.0 * std::f64::consts::PI / kpeak).abs() < 1e-12);
}

#[test]
fn ideal_gas_has_s_near_one_and_g_near_one() {
    let mut rng = Rng(3);
    let l = 60.0;
    let p: Vec<[f64; 2]> = (0..4000).map(|_| [rng.next() * l, rng.next() * l]).collect();
    let mut f = frame(p, [l, l]);
    f.radius = vec![0.0; f.len()];
    let r = sk::radial(&sk::sk_grid(&f, 8.0));
    let high: Vec<f64> = r.iter().filter(|p| p.0 > 2.0).map(|p| p.1).collect();
    let mean = high.iter().sum::<f64>() / high.len() as f64;
    assert!((mean - 1.0).abs() < 0.05, "uncorrelated points: <S(k)> = {mean}");
    let g = gr::radial(&f, 5.0, 0.25);
    let mean_g =
        g.iter().filter(|p| p.0 > 1.0).map(|p| p.1).sum::<f64>() / g.iter().filter(|p| p.0 > 1.0).count() as f64;
    assert!((mean_g - 1.0).abs() < 0.03, "uncorrelated points: <g> = {mean_g}");
    let m = gr::map(&f, 4.0, 0.5);
    let mm = m.value.iter().sum::<f64>() / m.value.len() as f64;
    assert!((mm - 1.0).abs() < 0.05, "uncorrelated points: <g(x, y)> = {mm}");
}
