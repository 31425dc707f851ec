//! The fix's per-atom array (`f_ID[1]`-`f_ID[12]` in dumps) and torques given by variables.

mod common;
use common::*;

/// Rows of a text dump's last frame: the values of each atom line, sorted by id.
fn last_frame(path: &std::path::Path) -> Vec<Vec<f64>> {
    let text = std::fs::read_to_string(path).unwrap();
    let frame = text.rsplit("ITEM: ATOMS").next().unwrap();
    let mut rows: Vec<Vec<f64>> = frame
        .lines()
        .skip(1)
        .filter(|l| !l.trim().is_empty())
        .map(|l| l.split_whitespace().map(|v| v.parse().unwrap()).collect())
        .collect();
    rows.sort_by(|a, b| a[0].partial_cmp(&b[0]).unwrap());
    rows
}

const COLUMNS: &str = "id f_hydro[1] f_hydro[2] f_hydro[3] f_hydro[4] f_hydro[5] f_hydro[6] \
                       f_hydro[7] f_hydro[8] f_hydro[9] f_hydro[10] f_hydro[11] f_hydro[12]";

/// The hydrodynamic columns summed over the spheres are the thermo totals, on 1 and 2 ranks.
#[test]
fn hydrodynamic_columns_sum_to_the_thermo_totals() {
    for np in [0, 2] {
        let fix = "fix hydro all lb/spinner dx 0.25 density 1.0 viscosity 1.0 nevery 10 torque 0 0 -0.41";
        let extra = format!(
            "velocity all set 0.05 -0.02 0.0\n\
             thermo_style custom step f_hydro[1] f_hydro[2] f_hydro[3] f_hydro[4] f_hydro[5] f_hydro[6]\n\
             thermo_modify norm no format float %.17g\nthermo 40\n\
             dump d all custom 40 atoms.dump {COLUMNS}\ndump_modify d format float %.17g"
        );
        let input = granular_input(&[[1.2, 3.0, 0.5], [4.1, 1.9, 0.5], [3.0, 4.6, 0.5]], fix, &extra, 40);
        let dir = scratch(&format!("peratom_sum_{np}"));
        let run = run_lammps(&dir, np, &input, &[]);
        assert!(run.ok, "{}", run.text);
        let totals = thermo(&run.log).last().unwrap().clone();
        let atoms = last_frame(&dir.join("atoms.dump"));
        assert_eq!(atoms.len(), 3);
        for k in 0..6 {
            let sum: f64 = atoms.iter().map(|a| a[1 + k]).sum();
            assert_close(sum, totals[1 + k], 1e-12, &format!("column {} on {np} ranks", k + 1));
            assert!(totals[1 + k].abs() > 0.0 || k == 2, "column {} is zero", k + 1);
        }
        // no lubrication keyword: its columns stay zero
        assert!(atoms.iter().all(|a| a[7..13].iter().all(|v| *v == 0.0)));
    }
}

/// Two spheres closing in with lubrication on: their lubrication forces are equal and opposite.
#[test]
fn a_lubrication_pair_has_equal_and_opposite_columns() {
    let fix = "fix hydro all lb/spinner dx 0.25 density 1.0 viscosity 1.0 model drag 0 0 lubrication 0.001 0.25";
    let extra = format!(
        "pair_style zero 1.2\npair_coeff * *\nset atom 1 vx 0.5\nset atom 2 vy 0.2\n\
         dump d all custom 5 atoms.dump {COLUMNS}\ndump_modify d format float %.17g"
    );
    let input = granular_input(&[[2.0, 3.0, 0.5], [3.1, 3.0, 0.5]], fix, &extra, 5);
    let dir = scratch("peratom_lubrication");
    let run = run_lammps(&dir, 0, &input, &[]);
    assert!(run.ok, "{}", run.text);
    let atoms = last_frame(&dir.join("atoms.dump"));
    let (a, b) = (&atoms[0], &atoms[1]);
    assert!(a[7] < 0.0, "sphere 1 moving towards sphere 2 is held back: {}", a[7]);
    for k in 7..10 {
        assert_close(a[k], -b[k], 1e-12, &format!("lubrication force column {k}"));
    }
    assert!(a[8].abs() > 0.0, "sliding along y gives a y force");
    assert!(a[1..7].iter().chain(&b[1..7]).all(|v| *v == 0.0), "model drag 0 0 gives no hydrodynamic load");
}

/// `torque 0 0 v_tz` with an atom-style variable: a binary mixture of counter-rotating spheres,
/// each spinning its own way. With model drag the spin settles at T / gamma_r exactly.
#[test]
fn torques_from_variables_spin_each_type_its_own_way() {
    let fix = "fix hydro all lb/spinner dx 0.25 density 1.0 viscosity 1.0 torque 0 0 v_tz model drag 0 0.5";
    let extra = "pair_style zero 1.2\npair_coeff * *\nset atom 2 type 2\n\
                 variable tz atom (type==1)*(-0.3)+(type==2)*0.2\n\
                 variable half equal 0.1\n\
                 compute omz all property/atom omegaz\nvariable w1 equal c_omz[1]\nvariable w2 equal c_omz[2]\n\
                 thermo_style custom step v_w1 v_w2\nthermo_modify format float %.17g\nthermo 500";
    let input = granular_input(&[[1.5, 1.5, 0.5], [4.5, 4.5, 0.5]], fix, extra, 4000)
        .replace("create_box 1 box", "create_box 2 box");
    let run = run_lammps(&scratch("torque_variable"), 0, &input, &[]);
    assert!(run.ok, "{}", run.text);
    let end = thermo(&run.log).last().unwrap().clone();
    // I = (2/5) m r^2 = 0.052, relaxation time I / gamma_r = 0.10 << 4 time units
    assert_close(end[1], -0.3 / 0.5, 1e-9, "type 1 spins at -0.3 / gamma_r");
    assert_close(end[2], 0.2 / 0.5, 1e-9, "type 2 spins at +0.2 / gamma_r");
    let equal = input.replace("torque 0 0 v_tz", "torque 0 0 v_half");
    let run = run_lammps(&scratch("torque_equal"), 0, &equal, &[]);
    assert!(run.ok, "{}", run.text);
    let end = thermo(&run.log).last().unwrap().clone();
    assert_close(end[1], 0.2, 1e-9, "equal-style torque");
    let missing = input.replace("torque 0 0 v_tz", "torque 0 0 v_nope");
    let run = run_lammps(&scratch("torque_missing"), 0, &missing, &[]);
    assert!(!run.ok && run.text.contains("Variable nope for fix lb/spinner torque does not exist"), "{}", run.text);
}
