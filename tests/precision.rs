//! Single-precision storage (`precision single`: f_i - w_i stored as f32, every computation in
//! double) against double precision: Poiseuille flow against theory, the drag on a periodic
//! sphere array and the torque of a spinner at the wall (alpha), and the fluid mass over 1e5
//! LB steps; and the same storage swept in f32 arithmetic (`arithmetic single`): Couette flow
//! against theory, alpha, the drag on a moving sphere and the mass. The LAMMPS-level
//! equalities (1 vs 2 ranks, restarts) in single precision are in tests/lb_lammps.rs.
//!
//! Why the tolerances: the rounding of a stored value is at most 2^-25 of |f_i - w_i|, which is
//! about w_i (3 c.u + rho - 1) ~ 1e-5 here, i.e. ~3e-13 absolute, against loads and velocities
//! whose relative size per node is ~1e-5: relative effects of ~1e-7. Each check allows 1e-5,
//! which single storage of f_i itself (rounding of 3e-9 per value, 1e-4 relative) would fail.

use lbspinner::decomposition::LocalTransport;
use lbspinner::fluid::{total_mass, velocity_field, Collision, LbFluid};
use lbspinner::lattice::{Arithmetic, Grid, Precision, ZBoundary};
use lbspinner::psm::{LatticeSphere, SolidOperator, Weighting};
use std::f64::consts::PI;

fn collision(tau: f64, body_force: [f64; 3]) -> Collision {
    Collision { tau, body_force, solid: SolidOperator::Superposition, weighting: Weighting::SolidFraction }
}

fn walls() -> ZBoundary {
    ZBoundary::Walls { top_velocity: [0.0; 2] }
}

fn relative(a: f64, b: f64) -> f64 {
    ((a - b) / b).abs()
}

/// Poiseuille flow between the walls at tau = 1/2 + sqrt(3)/4 (where half-way bounce-back is
/// exact): the single-precision profile is the exact parabola to 1e-5 of u_max and the double
/// profile to 1e-5 relative. (Double reaches 1e-6 of u_max, tests/lb_fluid.rs. In single the
/// steady state is a fixed point of a rounded map: the ~1e-12 rounding per step accumulates
/// over the 1 / (nu k^2) ~ 180 steps the slowest mode takes to relax, ~2e-10 = 1e-6 u_max.)
#[test]
fn poiseuille_flow_in_single_precision() {
    let (h, g) = (16usize, 1e-6);
    let tau = 0.5 + 3f64.sqrt() / 4.0;
    let nu = (tau - 0.5) / 3.0;
    let profile = |precision| {
        let mut fluid =
            LbFluid::with_precision(Grid::single([2, 2, h], walls()), collision(tau, [g, 0.0, 0.0]), precision);
        let mut t = LocalTransport;
        for _ in 0..40_000 {
            fluid.step(&mut t).unwrap();
        }
        let field = velocity_field(&fluid.grid, &fluid.f, &fluid.collision);
        (0..h).map(|z| field[z * 4].1[0]).collect::<Vec<f64>>()
    };
    let (single, double) = (profile(Precision::Single), profile(Precision::Double));
    let u_max = g * (h * h) as f64 / (8.0 * nu);
    for (k, (s, d)) in single.iter().zip(&double).enumerate() {
        let z = k as f64 + 0.5;
        let exact = g * z * (h as f64 - z) / (2.0 * nu);
        assert!((s - exact).abs() < 1e-5 * u_max, "z {z}: {s} vs {exact}");
        assert!(relative(*s, *d) < 1e-5, "z {z}: single {s} vs double {d}");
    }
}

/// The drag on a sphere (d = 4) in a periodic array driven by a body force, after 2000 steps
/// (the flow still developing, so every node's history counts): single within 1e-5 of double.
#[test]
fn sphere_array_drag_in_single_precision() {
    let drag = |precision| {
        let grid = Grid::single([16, 16, 16], ZBoundary::Periodic);
        let mut fluid = LbFluid::with_precision(grid, collision(0.68, [1e-6, 0.0, 0.0]), precision);
        let sphere = LatticeSphere { centre: [8.0, 8.0, 8.0], radius: 2.0, velocity: [0.0; 3], omega: [0.0; 3] };
        let mut t = LocalTransport;
        fluid.map(&[sphere]);
        for _ in 0..2000 {
            fluid.step(&mut t).unwrap();
        }
        fluid.sphere_momentum()[0].force[0]
    };
    let (single, double) = (drag(Precision::Single), drag(Precision::Double));
    println!("drag: single {single:.10e}, double {double:.10e}, relative {:.2e}", relative(single, double));
    assert!(double > 1e-6, "the flow pushes the sphere along +x: {double}");
    assert!(relative(single, double) < 1e-5);
}

/// A spinner resting on the bottom wall (d = 4, omega fixed): the torque after 1500 steps, i.e.
/// alpha = |T| / (pi eta d^3 |omega|) in lattice units, single within 1e-5 of double.
#[test]
fn spinner_alpha_in_single_precision() {
    let grid = Grid::single([20, 20, 12], walls());
    let single =
        spinner_alpha(LbFluid::with_precision(grid.clone(), collision(ALPHA_TAU, [0.0; 3]), Precision::Single));
    let double = spinner_alpha(LbFluid::new(grid, collision(ALPHA_TAU, [0.0; 3])));
    println!("alpha: single {single:.10}, double {double:.10}, relative {:.2e}", relative(single, double));
    assert!(double > 1.0 && double < 1.6, "alpha {double}");
    assert!(relative(single, double) < 1e-5);
}

/// The relaxation time of the spinner's fluid (`spinner_alpha`).
const ALPHA_TAU: f64 = 0.68;

/// alpha of a spinner (omega 2e-3) at the bottom wall of `fluid` (tau `ALPHA_TAU`) after 1500
/// steps from rest with its covered nodes moving with it.
fn spinner_alpha(mut fluid: LbFluid) -> f64 {
    let (eta, omega) = ((ALPHA_TAU - 0.5) / 3.0, 2e-3);
    let sphere = LatticeSphere { centre: [10.3, 9.8, 2.0], radius: 2.0, velocity: [0.0; 3], omega: [0.0, 0.0, -omega] };
    let mut t = LocalTransport;
    fluid.map(&[sphere]);
    fluid.equilibrate_solid_nodes();
    for _ in 0..1500 {
        fluid.step(&mut t).unwrap();
    }
    fluid.sphere_momentum()[0].torque[2].abs() / (PI * eta * 64.0 * omega)
}

/// The fluid mass over 1e5 LB steps with a spinning sphere stirring it between the walls. Each
/// stored value is rounded to nearest, so the mass performs a random walk of about
/// sqrt(steps * 19 * nodes) * 2^-25 * |f_i - w_i| ~ 1e-11 of the mass here; double precision
/// drifts by round-off of f_i itself (1e-13). Measured 9.9e-11 (2026-12-22); asserted below 3e-10.
#[test]
fn mass_over_1e5_steps_in_single_precision() {
    let fluid =
        LbFluid::with_precision(Grid::single([12, 12, 8], walls()), collision(0.68, [0.0; 3]), Precision::Single);
    let drift = stirred_mass_drift(fluid);
    println!("single-precision mass drift over 1e5 steps: {drift:.3e}");
    assert!(drift < 3e-10, "drift {drift:.3e}");
}

/// The relative change of `fluid`'s mass over 1e5 LB steps with a sphere spinning at the wall
/// (which stirs it).
fn stirred_mass_drift(mut fluid: LbFluid) -> f64 {
    let sphere = LatticeSphere { centre: [6.0, 6.0, 2.0], radius: 2.0, velocity: [0.0; 3], omega: [0.0, 0.0, -2e-3] };
    let mut t = LocalTransport;
    fluid.map(&[sphere]);
    let m0 = total_mass(&fluid.grid, &fluid.f);
    for _ in 0..100_000 {
        fluid.step(&mut t).unwrap();
    }
    let stirred = velocity_field(&fluid.grid, &fluid.f, &fluid.collision).iter().any(|(_, u)| u[1].abs() > 1e-5);
    assert!(stirred);
    relative(total_mass(&fluid.grid, &fluid.f), m0)
}

// f32 arithmetic (`arithmetic single`: single storage swept in f32, twice the nodes per vector).
// Its rounding, 2^-24 of each intermediate, is that of the stored values themselves but in
// every operation of a node update; each check's bound is about ten times what it measured
// (printed).

/// A single-precision fluid swept in f32 arithmetic.
fn f32_fluid(grid: Grid, collision: Collision) -> LbFluid {
    let mut fluid = LbFluid::with_precision(grid, collision, Precision::Single);
    fluid.set_arithmetic(Arithmetic::Single).unwrap();
    fluid
}

/// Couette flow under the moving top wall (half-way bounce-back: exact for the linear
/// profile): in f32 arithmetic the profile is u_w z / h to 1e-4 of u_w (measured 1.2e-5).
#[test]
fn couette_flow_in_f32_arithmetic() {
    let (h, u_w) = (16usize, 0.01);
    let grid = Grid::single([2, 2, h], ZBoundary::Walls { top_velocity: [u_w, 0.0] });
    let mut fluid = f32_fluid(grid, collision(0.8, [0.0; 3]));
    let mut t = LocalTransport;
    for _ in 0..30_000 {
        fluid.step(&mut t).unwrap();
    }
    let field = velocity_field(&fluid.grid, &fluid.f, &fluid.collision);
    let worst = (0..h).map(|z| (field[z * 4].1[0] - u_w * (z as f64 + 0.5) / h as f64).abs() / u_w).fold(0.0, f64::max);
    println!("Couette in f32 arithmetic: worst {worst:.2e} of u_w");
    assert!(worst < 1e-4, "{worst:.3e} of u_w");
}

/// The spinner at the wall of `spinner_alpha_in_single_precision`, in f32 arithmetic: alpha
/// within 2e-6 of double precision's (measured 1.4e-7).
#[test]
fn spinner_alpha_in_f32_arithmetic() {
    let grid = Grid::single([20, 20, 12], walls());
    let f32_alpha = spinner_alpha(f32_fluid(grid.clone(), collision(ALPHA_TAU, [0.0; 3])));
    let double = spinner_alpha(LbFluid::new(grid, collision(ALPHA_TAU, [0.0; 3])));
    println!(
        "alpha: f32 arithmetic {f32_alpha:.10}, double {double:.10}, relative {:.2e}",
        relative(f32_alpha, double)
    );
    assert!(double > 1.0 && double < 1.6, "alpha {double}");
    assert!(relative(f32_alpha, double) < 2e-6);
}

/// A sphere (d = 4) moving through a periodic box (its surface velocity; the centre held),
/// after 500 steps: the drag in f32 arithmetic within 3e-5 of double precision's (measured
/// 3.5e-6, 2026-12-25). The box's fluid gathers the momentum the sphere gives it, and in f32
/// arithmetic its total drifts from double's by about 1e-8 of itself per step (9.4e-6 after
/// 1000 steps: the relaxation's constants rounded to f32 conserve momentum to their rounding
/// only), so the drag, which falls as the fluid catches up, is compared early.
#[test]
fn moving_sphere_drag_in_f32_arithmetic() {
    let drag = |mut fluid: LbFluid| {
        let sphere =
            LatticeSphere { centre: [8.0, 8.3, 7.9], radius: 2.0, velocity: [2e-3, 0.0, 0.0], omega: [0.0; 3] };
        let mut t = LocalTransport;
        fluid.map(&[sphere]);
        for _ in 0..500 {
            fluid.step(&mut t).unwrap();
        }
        fluid.sphere_momentum()[0].force[0]
    };
    let grid = Grid::single([16, 16, 16], ZBoundary::Periodic);
    let f32_drag = drag(f32_fluid(grid.clone(), collision(0.68, [0.0; 3])));
    let double = drag(LbFluid::new(grid, collision(0.68, [0.0; 3])));
    println!("drag: f32 arithmetic {f32_drag:.10e}, double {double:.10e}, relative {:.2e}", relative(f32_drag, double));
    assert!(double < -1e-3, "the fluid holds the sphere back: {double}");
    assert!(relative(f32_drag, double) < 3e-5);
}

/// The fluid mass over 1e5 LB steps of `mass_over_1e5_steps_in_single_precision`, in f32
/// arithmetic (rho - 1 kept apart from rho, `lattice::bgk`): measured 1.6e-10 against 9.9e-11
/// with f64 arithmetic (2026-12-25); asserted below 2e-9.
#[test]
fn mass_over_1e5_steps_in_f32_arithmetic() {
    let drift = stirred_mass_drift(f32_fluid(Grid::single([12, 12, 8], walls()), collision(0.68, [0.0; 3])));
    println!("f32-arithmetic mass drift over 1e5 steps: {drift:.3e}");
    assert!(drift < 2e-9, "drift {drift:.3e}");
}
