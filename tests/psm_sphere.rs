//! A sphere in a periodic cubic array (lattice units): drag against Sangani & Acrivos (1982) and
//! torque against Hofmann et al. (1999), at d = 4 and d = 8 nodes, and the momentum balance of
//! the forced array. Measured (docs/RESULTS.md): drag -0.6% at d = 4 and +1.4% at d = 8, torque
//! +4.5% and +4.7% (the partially covered nodes make the sphere a little large at tau = 0.68;
//! neither error shrinks from d = 4 to 8 at this chi). Tolerances are about 2.5 times the
//! measured error (drag) and a band of +-1.5% about the systematic excess (torque).

use lbspinner::decomposition::LocalTransport;
use lbspinner::fluid::{velocity_field, Collision, LbFluid};
use lbspinner::lattice::{Grid, ZBoundary};
use lbspinner::psm::LatticeSphere;
use lbspinner::psm::{SolidOperator, Weighting};
use std::f64::consts::PI;

/// The paper's relaxation time.
const TAU: f64 = 0.68;

fn fluid(l: usize, body_force: [f64; 3], solid: SolidOperator, weighting: Weighting) -> LbFluid {
    let c = Collision { tau: TAU, body_force, solid, weighting };
    LbFluid::new(Grid::single([l, l, l], ZBoundary::Periodic), c)
}

/// Run until the x force (or z torque) on the sphere changes by less than 1e-4 relative over
/// 200 steps; returns (force, torque) of the last step.
fn steady_load(fluid: &mut LbFluid, sphere: LatticeSphere, max_steps: usize) -> ([f64; 3], [f64; 3]) {
    let mut t = LocalTransport;
    fluid.map(&[sphere]);
    fluid.equilibrate_solid_nodes();
    let mut last = f64::NAN;
    for _ in 0..max_steps / 200 {
        for _ in 0..200 {
            fluid.step(&mut t).unwrap();
        }
        let m = fluid.sphere_momentum()[0];
        let probe = if sphere.omega[2] != 0.0 { m.torque[2] } else { m.force[0] };
        if ((probe - last) / probe).abs() < 1e-4 {
            return (m.force, m.torque);
        }
        last = probe;
    }
    panic!("no steady load in {max_steps} steps");
}

/// Sangani & Acrivos drag factor K for chi = d / L.
fn sangani_acrivos(chi: f64) -> f64 {
    match chi {
        c if (c - 0.125).abs() < 1e-9 => 1.2141,
        c if (c - 0.25).abs() < 1e-9 => 1.5304,
        c if (c - 0.5).abs() < 1e-9 => 2.8420,
        _ => unreachable!(),
    }
}

fn drag_error(d: usize, solid: SolidOperator, weighting: Weighting) -> f64 {
    let l = 4 * d; // chi = 0.25
    let g = 1e-6;
    let mut fl = fluid(l, [g, 0.0, 0.0], solid, weighting);
    let c = l as f64 / 2.0;
    let sphere = LatticeSphere { centre: [c, c, c], radius: d as f64 / 2.0, velocity: [0.0; 3], omega: [0.0; 3] };
    let (force, _) = steady_load(&mut fl, sphere, 60_000);
    // mean velocity over the whole cell (the sphere's nodes included, where it is ~0)
    let field = velocity_field(&fl.grid, &fl.f, &fl.collision);
    let u_mean = field.iter().map(|(_, u)| u[0]).sum::<f64>() / field.len() as f64;
    let nu = (TAU - 0.5) / 3.0;
    let k = force[0] / (6.0 * PI * nu * (d as f64 / 2.0) * u_mean);
    let expect = sangani_acrivos(0.25);
    let err = (k - expect) / expect;
    println!("drag d = {d} {solid:?} {weighting:?}: K = {k:.4} vs Sangani-Acrivos {expect} ({:+.1}%)", 100.0 * err);
    // momentum balance: at steady state the sphere takes all the momentum the body force puts
    // in, g per fluid node and less on the covered ones (weighted by 1 - B): between g (N - V)
    // and g N for N nodes of unit density, V the sphere's volume (measured: 0.9973 and 0.9955
    // g N at d = 4 and 8, with V = 0.0082 N)
    let n = lbspinner::fluid::total_mass(&fl.grid, &fl.f);
    let v = PI / 6.0 * (d as f64).powi(3);
    let share = force[0] / (g * n);
    println!("momentum d = {d}: F / (g N) = {share:.5} (bounds {:.5} and 1)", 1.0 - v / n);
    // (the default operator; non-equilibrium bounce-back's exchange is not conservative: 0.9913)
    if solid == SolidOperator::Superposition {
        assert!(share > 1.0 - v / n && share < 1.0, "d = {d}: the sphere takes {share} g N");
    }
    err
}

fn torque_error(d: usize, solid: SolidOperator, weighting: Weighting) -> f64 {
    let l = 4 * d;
    let mut fl = fluid(l, [0.0; 3], solid, weighting);
    let c = l as f64 / 2.0;
    let a = d as f64 / 2.0;
    let w = 1e-3 * 4.0 / d as f64; // surface speed 2e-3 for both resolutions
    let sphere = LatticeSphere { centre: [c, c, c], radius: a, velocity: [0.0; 3], omega: [0.0, 0.0, w] };
    let (_, torque) = steady_load(&mut fl, sphere, 60_000);
    let nu = (TAU - 0.5) / 3.0;
    let phi = PI / 6.0 * 0.25f64.powi(3);
    let expect = -8.0 * PI * nu * a.powi(3) * w / (1.0 - phi - 1.95708 * phi.powf(10.0 / 3.0));
    let err = (torque[2] - expect) / expect;
    println!(
        "torque d = {d} {solid:?} {weighting:?}: T = {:.5e} vs Hofmann {expect:.5e} ({:+.1}%)",
        torque[2],
        100.0 * err
    );
    err
}

/// B = eps with the superposition operator: the paper's scheme (its f_new = (1 - eps) f_fluid
/// + eps f_solid), and the default of fix lb/spinner.
#[test]
fn drag_on_a_periodic_array_of_spheres() {
    for (d, tolerance) in [(4, 0.015), (8, 0.035)] {
        let e = drag_error(d, SolidOperator::Superposition, Weighting::SolidFraction);
        assert!(e.abs() < tolerance, "d = {d}: {:.2}% (measured -0.6% at d = 4, +1.4% at d = 8)", 100.0 * e);
    }
}

#[test]
fn torque_on_a_rotating_sphere() {
    for d in [4, 8] {
        let e = torque_error(d, SolidOperator::Superposition, Weighting::SolidFraction);
        assert!((e - 0.046).abs() < 0.015, "d = {d}: {:.2}% (measured +4.5% at d = 4, +4.7% at d = 8)", 100.0 * e);
    }
}

/// The alternatives, reported for comparison: the Noble-Torczynski weighting couples partially
/// covered nodes weakly at the paper's tau = 0.68 (its B(0.5) = 0.13), so the spheres come out
/// hydrodynamically small, improving with resolution; the non-equilibrium bounce-back operator
/// comes out large at d = 4.
#[test]
fn alternative_operators_and_weightings() {
    let nt4 = torque_error(4, SolidOperator::Superposition, Weighting::NobleTorczynski);
    let nt8 = torque_error(8, SolidOperator::Superposition, Weighting::NobleTorczynski);
    assert!(nt4 < 0.0 && nt8 < 0.0 && nt8.abs() < nt4.abs(), "NT: {nt4} at d = 4, {nt8} at d = 8");
    assert!(nt4.abs() < 0.40);
    let nebb = torque_error(4, SolidOperator::NonEquilibriumBounceBack, Weighting::SolidFraction);
    assert!(nebb.abs() < 0.30, "nebb torque {nebb}");
    let nebb_drag = drag_error(4, SolidOperator::NonEquilibriumBounceBack, Weighting::SolidFraction);
    assert!(nebb_drag.abs() < 0.15, "nebb drag {nebb_drag}");
}
