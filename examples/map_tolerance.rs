//! `map_tolerance`: what the mapping tolerance does to the loads on a moving sphere. A sphere of
//! d = 4 dx between walls (24 x 24 x 12 nodes, tau = 0.68) translates along x at U and turns
//! about z at 1e-3 rad per step; the drag F_x and torque T_z are averaged over the last half of
//! the run (the sphere crosses 4 lattice cells there), for several tolerances, against
//! tolerance 0 (`workload::moving_sphere_loads`; tests/map_tolerance.rs checks two).
//!
//!   cargo run --release --example map_tolerance [-- STEPS U]

#[path = "../tests/workload/mod.rs"]
mod workload;
use workload::moving_sphere_loads;

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let steps: usize = args.first().map_or(8000, |a| a.parse().expect("STEPS"));
    let speed: f64 = args.get(1).map_or(1e-3, |a| a.parse().expect("U"));
    println!("sphere d = 4 dx, U = {speed} dx/step along x, omega = 1e-3 rad/step about z, {steps} steps");
    let (f0, t0, _) = moving_sphere_loads(0.0, steps, speed);
    for tolerance in [0.0, 0.01, 0.02, 0.05, 0.1] {
        let (f, torque, remapped) = moving_sphere_loads(tolerance, steps, speed);
        println!(
            "tolerance {tolerance:5.2} dx: <F_x> = {f:.6e} ({:+.2e} relative), <T_z> = {torque:.6e} ({:+.2e} relative), mapped again on {:.1}% of the steps",
            f / f0 - 1.0,
            torque / t0 - 1.0,
            100.0 * remapped
        );
    }
}
