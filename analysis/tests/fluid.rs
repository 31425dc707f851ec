//! Energy spectrum of analytic velocity fields.

mod common;
use common::*;
use spinner_analysis::fluid::spectrum::energy_spectrum;
use spinner_analysis::io::slice::parse_slice;
use std::f64::consts::PI;

#[test]
fn two_shear_waves_give_two_lines_with_their_energies() {
    let (n, dx) = (64, 0.5);
    let l = n as f64 * dx;
    let (a, b) = (0.3, 0.2);
    let text = slice_text(
        n,
        n,
        dx,
        100,
        |x, y| [a * (2.0 * PI * 3.0 * y / l).sin(), b * (2.0 * PI * 7.0 * x / l).cos()],
        |_, _| 0.0,
    );
    let s = parse_slice("test.csv", &text).unwrap();
    assert_eq!((s.nx, s.ny, s.step), (n, n, Some(100)));
    let e = energy_spectrum(&s);
    let dk = 2.0 * PI / l;
    for (k, ek) in &e {
        let m = (k / dk).round() as i64;
        let expect = match m {
            3 => a * a / 4.0,
            7 => b * b / 4.0,
            _ => 0.0,
        };
        assert!((ek * dk - expect).abs() < 1e-12, "E({k}) dk = {} expected {expect}", ek * dk);
    }
    // Parseval: sum E dk = <|u|^2> / 2.
    let total: f64 = e.iter().map(|p| p.1 * dk).sum();
    assert!((total - (a * a + b * b) / 4.0).abs() < 1e-12);
}

#[test]
fn solid_nodes_are_left_out() {
    let (n, dx) = (32, 1.0);
    let l = n as f64 * dx;
    let solid = |x: f64, y: f64| {
        if (x - 10.0).powi(2) + (y - 12.0).powi(2) < 9.0 {
            1.0
        } else if (x - 10.0).abs() < 4.0 && (y - 12.0).abs() < 4.0 {
            0.3
        } else {
            0.0
        }
    };
    let wave = |x: f64, y: f64| [(2.0 * PI * 2.0 * y / l).sin() + 0.1 * (2.0 * PI * x / l).cos(), 0.05];
    // With huge velocities on every node that holds solid, and with zero there: same spectrum.
    let t1 = slice_text(n, n, dx, 0, |x, y| if solid(x, y) > 0.0 { [100.0, -50.0] } else { wave(x, y) }, solid);
    let t2 = slice_text(n, n, dx, 0, |x, y| if solid(x, y) > 0.0 { [0.0, 0.0] } else { wave(x, y) }, solid);
    let e1 = energy_spectrum(&parse_slice("a.csv", &t1).unwrap());
    let e2 = energy_spectrum(&parse_slice("b.csv", &t2).unwrap());
    assert_eq!(e1.len(), e2.len());
    for (p, q) in e1.iter().zip(&e2) {
        assert!((p.1 - q.1).abs() <= 1e-12 * q.1.abs().max(1e-12));
    }
}
