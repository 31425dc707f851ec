//! The measured tau dependence of the sphere loads (src/tau_error.rs, which the fix's setup
//! table quotes; docs/RESULTS.md, "Sphere loads against tau") re-measured at four of its
//! points with `workload::tau_case_load`, the measurement of examples/tau_scan.rs: the lone
//! spinner's torque at tau 0.68 and 1.5 and the drag at 0.68 with B = eps, and the spinner's
//! torque at 0.68 with Noble-Torczynski. A change of the solver that moves an error by more
//! than 5e-4 fails here, so the table cannot go stale: the steadiness criterion (1e-4 over a
//! viscous time) leaves the loads within 3e-5 of a 1e-6 criterion's, and the table rounds the
//! errors to 5e-5.

mod workload;
use lbspinner::psm::Weighting;
use lbspinner::tau_error::MEASURED;
use workload::{tau_case_load, TauCase};

const TOLERANCE: f64 = 5e-4;

#[test]
fn the_measured_table_holds_at_four_points() {
    // (tau, weighting, case, the table's column)
    let points = [
        (0.68, Weighting::SolidFraction, TauCase::SpinAtWall, 1),
        (1.5, Weighting::SolidFraction, TauCase::SpinAtWall, 1),
        (0.68, Weighting::SolidFraction, TauCase::DragPeriodic, 2),
        (0.68, Weighting::NobleTorczynski, TauCase::SpinAtWall, 3),
    ];
    for (tau, weighting, case, column) in points {
        let row = MEASURED.iter().find(|r| r[0] == tau).expect("a row of the table");
        let load = tau_case_load(case, tau, weighting, 4, 20_000);
        println!(
            "tau {tau} {weighting:?} {}: {:.5}, error {:+.4} (table {:+.4}) after {} steps",
            case.name(),
            load.value,
            load.error,
            row[column],
            load.steps
        );
        assert!(load.steady, "tau {tau} {weighting:?} {}: not steady in {} steps", case.name(), load.steps);
        assert!(
            (load.error - row[column]).abs() < TOLERANCE,
            "tau {tau} {weighting:?} {}: error {:+.4}, the table (src/tau_error.rs) says {:+.4}; measure again with \
             examples/tau_scan.rs and update the table and docs/RESULTS.md",
            case.name(),
            load.error,
            row[column]
        );
    }
}
