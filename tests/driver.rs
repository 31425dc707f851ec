//! `lmp_spinner` as a LAMMPS executable: runs inputs with fix lb/spinner on 1 and 2 ranks, takes
//! LAMMPS's command-line flags, and the fix's active torque and data round trip are exact.

mod common;
use common::*;

const TORQUE_THERMO: &str = "compute omz all property/atom omegaz\n\
    variable w1 equal c_omz[1]\nvariable vx1 equal vx[1]\nvariable vx2 equal vx[2]\n\
    thermo_style custom step v_vx1 v_vx2 v_w1\nthermo_modify format float %.17g\nthermo 1";

#[test]
fn tiny_granular_run_on_one_and_two_ranks() {
    let atoms = [[1.0, 1.0, 0.5], [2.05, 1.0, 0.5], [5.6, 5.6, 0.5], [3.0, 3.0, 0.5]];
    let fix = "fix hydro all lb/spinner dx 0.25 density 1.0 viscosity 1.0 nevery 5 torque 0 0 -0.2 model drag 0.5 0.05";
    let input = granular_input(&atoms, fix, "velocity all set 0.3 -0.1 0.0\n".to_owned().as_str(), 0)
        .replace("run 0", "")
        + TORQUE_THERMO
        + "\nrun 40\n";
    let one = run_lammps(&scratch("tiny1"), 1, &input, &[]);
    assert!(one.ok, "1 rank failed:\n{}", one.text);
    let two = run_lammps(&scratch("tiny2"), 2, &input, &["-var", "unused", "1"]);
    assert!(two.ok, "2 ranks failed:\n{}", two.text);
    assert!(two.log.contains("1 by 2 by 1") || two.log.contains("2 by 1 by 1"), "not split over 2 ranks");
    let (t1, t2) = (thermo(&one.log), thermo(&two.log));
    assert_eq!(t1.len(), 41);
    assert_eq!(t1.len(), t2.len());
    for (a, b) in t1.iter().zip(&t2) {
        for (x, y) in a.iter().zip(b) {
            assert_close(*x, *y, 1e-12, "1 vs 2 ranks");
        }
    }
    // the setup table is printed once, by rank 0
    assert_eq!(two.log.matches("fix lb/spinner lattice and dimensionless groups").count(), 1);
}

/// A lone sphere with an active torque and no other load: I d omega/dt = T, so after n steps of
/// dt omega_z = n dt T / I with I = (2/5) m r^2 (velocity-Verlet is exact for a constant torque).
#[test]
fn active_torque_spins_up_as_torque_over_inertia() {
    let fix = "fix hydro all lb/spinner dx 0.25 density 1.0 viscosity 1.0 torque 0 0 -0.7 model drag 0 0";
    let input = granular_input(&[[3.0, 3.0, 0.5], [5.0, 5.0, 0.5]], fix, TORQUE_THERMO, 25);
    let run = run_lammps(&scratch("spinup"), 0, &input, &[]);
    assert!(run.ok, "{}", run.text);
    let rows = thermo(&run.log);
    assert_eq!(rows.len(), 26);
    let mass = std::f64::consts::PI / 6.0;
    let inertia = 0.4 * mass * 0.25;
    for row in &rows {
        let expected = row[0] * 0.001 * -0.7 / inertia;
        assert!(
            (row[3] - expected).abs() <= 1e-12 * expected.abs().max(1e-12),
            "step {}: {} vs {}",
            row[0],
            row[3],
            expected
        );
    }
    assert!(rows[25][3] < -0.3, "the sphere did not spin up");
}

/// The data round trip: model drag returns F = -gamma v and T = -gamma_r omega, computed in Rust
/// from the velocities LAMMPS handed over, every nevery steps and held in between. The velocity
/// of each sphere must follow the velocity-Verlet recurrence with that held force to round-off.
fn drag_round_trip(np: usize) {
    let (gamma, gamma_r, torque, nevery, dt) = (0.4, 0.03, -0.2, 3, 0.001);
    let fix = format!(
        "fix hydro all lb/spinner dx 0.25 density 1.0 viscosity 1.0 nevery {nevery} torque 0 0 {torque} model drag {gamma} {gamma_r}"
    );
    // sphere 1 sits across the periodic x boundary (it has ghost images), sphere 2 mid-box
    let extra = format!("velocity all set 0.5 0.0 0.0\nset atom 2 vx -1.5\n{TORQUE_THERMO}");
    let input = granular_input(&[[0.2, 1.0, 0.5], [3.0, 4.0, 0.5]], &fix, &extra, 30);
    let run = run_lammps(&scratch(&format!("drag{np}")), np, &input, &[]);
    assert!(run.ok, "{}", run.text);
    let rows = thermo(&run.log);
    assert_eq!(rows.len(), 31);

    let mass = std::f64::consts::PI / 6.0;
    let inertia = 0.4 * mass * 0.25;
    let h = 0.5 * dt;
    for (col, v0) in [(1usize, 0.5f64), (2, -1.5)] {
        let (mut v, mut f) = (v0, -gamma * v0);
        let (mut w, mut t) = (0.0f64, 0.0f64);
        for (n, row) in rows.iter().enumerate().skip(1) {
            let v_half = v + h * f / mass;
            let w_half = w + h * (t + torque) / inertia;
            if n % nevery == 0 {
                f = -gamma * v_half;
                t = -gamma_r * w_half;
            }
            v = v_half + h * f / mass;
            w = w_half + h * (t + torque) / inertia;
            assert_close(row[col], v, 1e-12, &format!("vx of sphere {col} at step {n}"));
            if col == 1 {
                assert_close(row[3], w, 1e-12, &format!("omega_z at step {n}"));
            }
        }
        // the drag really acted: the no-drag velocity would still be v0
        assert!((v - v0).abs() > 1e-4 * v0.abs());
    }
}

#[test]
fn drag_round_trip_one_rank() {
    drag_round_trip(0);
}

#[test]
fn drag_round_trip_two_ranks() {
    drag_round_trip(2);
}

#[test]
fn takes_lammps_command_line_flags() {
    let dir = scratch("flags");
    let fix = "fix hydro all lb/spinner dx 0.25 density 1.0 viscosity 1.0 torque 0 0 v_tz model drag 0 0";
    // -var sets a variable the input uses, -echo screen echoes commands, -screen none is quiet
    let input = granular_input(&[[3.0, 3.0, 0.5]], &fix.replace("v_tz", "${tz}"), "print \"TZ=${tz}\"", 2);
    let run = run_lammps(&dir, 0, &input, &["-var", "tz", "-0.5", "-echo", "log"]);
    assert!(run.ok, "{}", run.text);
    assert!(run.log.contains("TZ=-0.5"));
    assert!(run.log.contains("fix hydro all lb/spinner"), "-echo log did not echo");
    let quiet = run_lammps(&dir, 0, &input, &["-var", "tz", "-0.5", "-screen", "none"]);
    assert!(quiet.ok);
    assert!(!quiet.stdout.contains("LAMMPS ("), "-screen none still printed");
}
