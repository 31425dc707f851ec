//! `map_tolerance` on a moving sphere (docs/RESULTS.md, "Mapping"; the full table is
//! examples/map_tolerance.rs): the drag moves by about 4e-3 times the tolerance in dx (measured
//! +1.98e-4 at 0.05 dx and +3.91e-4 at 0.1 dx), the torque by at most 9e-4 at 0.1 dx (+2.61e-4
//! and +9.01e-4), and the sphere is mapped again on fewer steps (1.9% and 1.0%). Asserted within
//! a third of each measured value.

mod workload;
use workload::moving_sphere_loads;

#[test]
fn the_tolerance_moves_drag_and_torque_by_the_documented_amounts() {
    let (f0, t0, every) = moving_sphere_loads(0.0, 8000, 1e-3);
    assert_eq!(every, 1.0, "tolerance 0 maps the moving sphere on every step");
    for (tolerance, drag, torque, mapped) in [(0.05, 1.98e-4, 2.61e-4, 0.019), (0.1, 3.91e-4, 9.01e-4, 0.010)] {
        let (f, t, remapped) = moving_sphere_loads(tolerance, 8000, 1e-3);
        let (df, dt) = (f / f0 - 1.0, t / t0 - 1.0);
        println!("tolerance {tolerance}: drag {df:+.3e}, torque {dt:+.3e}, mapped again {remapped:.3}");
        assert!((df - drag).abs() < drag / 3.0, "tolerance {tolerance}: drag {df:+.3e} (measured {drag:+.2e})");
        assert!((dt - torque).abs() < torque / 3.0, "tolerance {tolerance}: torque {dt:+.3e} (measured {torque:+.2e})");
        assert!((remapped - mapped).abs() < mapped / 3.0, "tolerance {tolerance}: mapped again {remapped} ({mapped})");
    }
}
