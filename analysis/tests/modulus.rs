//! Shear modulus from linear stress-strain curves, one G per direction.

use spinner_analysis::io::stress::parse_stress;
use spinner_analysis::rheology::moduli;

#[test]
fn linear_curves_give_their_moduli_per_direction() {
    let mut s = String::from("direction,strain,sigma_xy\n");
    for k in 0..=40 {
        let g = 0.0005 * k as f64;
        // Linear below |gamma| = 0.01, stiffening beyond (left out of the fit).
        let extra = if g >= 0.01 { 1e3 * (g - 0.01).powi(2) } else { 0.0 };
        s += &format!("+x,{g},{}\n", 3.0 * g + 1e-4 + extra);
        s += &format!("-x,{},{}\n", -g, -1.5 * g - extra);
    }
    let pts = parse_stress("stress.csv", &s).unwrap();
    let m = moduli(&pts, 0.01).unwrap();
    assert_eq!(m.len(), 2);
    assert_eq!(m[0].0, "+x");
    assert!((m[0].1 - 3.0).abs() < 1e-9, "G(+x) = {}", m[0].1);
    assert_eq!(m[0].2, 20, "strains 0 to 0.0095");
    assert_eq!(m[1].0, "-x");
    assert!((m[1].1 - 1.5).abs() < 1e-9, "G(-x) = {}", m[1].1);
}

#[test]
fn too_few_points_is_an_error() {
    let pts = parse_stress("s.csv", "direction,strain,sigma_xy\n+x,0.02,1\n+x,0.03,2\n").unwrap();
    let e = moduli(&pts, 0.01).unwrap_err();
    assert!(e.contains("+x"), "{e}");
}
