//! Lubrication corrections through LAMMPS (no fluid: model drag 0 0, so the only load is the
//! correction): the normal, sliding and rotation modes at known gaps against the formulas of
//! PHYSICS.md, for pairs inside a rank, across the periodic boundary and across the rank
//! boundary, on 1 and 2 ranks, with Newton's third law exact.

mod common;
use common::*;
use std::f64::consts::PI;

const ETA: f64 = 2.0;
const A: f64 = 0.5;
const H_C: f64 = 0.25;
const H_IN: f64 = 1e-3;

/// Pairs along x at y = 2, 5, 8, 11: (x of sphere 1, gap, velocities and spins set on them).
struct Pair {
    x1: f64,
    y: f64,
    gap: f64,
    set1: &'static str,
    set2: &'static str,
}

fn pairs() -> Vec<Pair> {
    vec![
        // normal approach inside the box
        Pair { x1: 2.0, y: 2.0, gap: 0.01, set1: "vx 0.3", set2: "vx -0.1" },
        // sliding along y, straddling the rank boundary at x = 6
        Pair { x1: 4.99, y: 5.0, gap: 0.02, set1: "vy 0.2", set2: "vy 0.0" },
        // sphere 1 spinning about z, straddling the periodic boundary at x = 0 = 12
        Pair { x1: 11.3, y: 8.0, gap: 0.05, set1: "omega 0 0 0.4", set2: "omega 0 0 0" },
        // normal approach below the inner cutoff (gap held at 1e-3)
        Pair { x1: 8.0, y: 11.0, gap: 0.0002, set1: "vx 0.05", set2: "vx -0.05" },
    ]
}

fn input(processors: &str) -> String {
    let mut s = format!(
        "units lj\natom_style sphere\natom_modify map array\nboundary p p f\ncomm_modify vel yes cutoff 1.5\n\
         {processors}\nregion box block 0 12 0 12 0 3\ncreate_box 1 box\n"
    );
    for p in pairs() {
        let x2 = (p.x1 + 2.0 * A + p.gap) % 12.0;
        s.push_str(&format!("create_atoms 1 single {} {} 1.5\ncreate_atoms 1 single {x2} {} 1.5\n", p.x1, p.y, p.y));
    }
    s.push_str("set type 1 diameter 1.0 density 1.0\nvelocity all set 0 0 0\n");
    for (k, p) in pairs().iter().enumerate() {
        s.push_str(&format!("set atom {} {}\nset atom {} {}\n", 2 * k + 1, p.set1, 2 * k + 2, p.set2));
    }
    s.push_str(&format!(
        "pair_style zero 1.0\npair_coeff * *\nfix nve all nve/sphere\n\
         fix hydro all lb/spinner dx 0.25 density 1.0 viscosity {ETA} model drag 0 0 lubrication {H_IN} {H_C}\n\
         compute t all property/atom tqx tqy tqz\n"
    ));
    let mut cols = String::from("thermo_style custom step");
    for i in 1..=8 {
        s.push_str(&format!(
            "variable fx{i} equal fx[{i}]\nvariable fy{i} equal fy[{i}]\nvariable tz{i} equal c_t[{i}][3]\n"
        ));
        cols.push_str(&format!(" v_fx{i} v_fy{i} v_tz{i}"));
    }
    s.push_str(&cols);
    s.push_str("\nthermo_modify format float %.17g\nrun 0\n");
    s
}

fn loads(np: usize) -> Vec<f64> {
    let procs = if np == 2 { "processors 2 1 1" } else { "" };
    let run = run_lammps(&scratch(&format!("lubrication{np}")), np, &input(procs), &[]);
    assert!(run.ok, "{}", run.text);
    let rows = thermo(&run.log);
    rows[0][1..].to_vec()
}

#[test]
fn modes_match_the_formulas_on_one_and_two_ranks() {
    let one = loads(0);
    let get = |v: &[f64], atom: usize, what: usize| v[3 * (atom - 1) + what];
    let (fx, fy, tz) = (0, 1, 2);
    // normal squeeze, gap 0.01, U1 - U2 = 0.4 along n = +x
    let squeeze = |h: f64, du: f64| -1.5 * PI * ETA * A * A * (1.0 / h - 1.0 / H_C) * du;
    assert_close(get(&one, 1, fx), squeeze(0.01, 0.4), 1e-9, "normal force on 1");
    assert_eq!(get(&one, 2, fx), -get(&one, 1, fx), "Newton's third law");
    // sliding, gap 0.02: F = -pi eta a L dU, T = -pi eta a^2 L (n x dU)_z on both
    let l = (H_C / 0.02f64).ln();
    assert_close(get(&one, 3, fy), -PI * ETA * A * l * 0.2, 1e-9, "sliding force");
    assert_eq!(get(&one, 4, fy), -get(&one, 3, fy));
    assert_close(get(&one, 3, tz), -PI * ETA * A * A * l * 0.2, 1e-9, "sliding torque on 1");
    assert_close(get(&one, 4, tz), -PI * ETA * A * A * l * 0.2, 1e-9, "sliding torque on 2");
    // rotation of sphere 1 about z at 0.4, gap 0.05, across the periodic boundary
    let l = (H_C / 0.05f64).ln();
    assert_close(get(&one, 5, fy), -PI * ETA * A * A * l * 0.4, 1e-9, "force from rotation");
    assert_eq!(get(&one, 6, fy), -get(&one, 5, fy));
    assert_close(get(&one, 5, tz), -1.6 * PI * ETA * A.powi(3) * l * 0.4, 1e-9, "rotation torque on 1");
    assert_close(get(&one, 6, tz), -1.6 * PI * ETA * A.powi(3) * l * 0.1, 1e-9, "rotation torque on 2");
    // below the inner cutoff the gap is held at it
    assert_close(get(&one, 7, fx), squeeze(H_IN, 0.1), 1e-9, "held below the inner cutoff");
    // two ranks: the same loads (pairs 2 and 3 cross the rank boundary), Newton still exact
    let two = loads(2);
    for (k, (a, b)) in one.iter().zip(&two).enumerate() {
        assert_close(*a, *b, 1e-12, &format!("column {k}, 1 vs 2 ranks"));
    }
    assert_eq!(get(&two, 4, fy), -get(&two, 3, fy));
    assert_eq!(get(&two, 6, fy), -get(&two, 5, fy));
}

#[test]
fn unequal_spheres_are_refused() {
    let input = input("")
        .replace("set type 1 diameter 1.0 density 1.0", "set type 1 diameter 1.0 density 1.0\nset atom 3 diameter 1.2");
    let run = run_lammps(&scratch("lubrication_unequal"), 0, &input, &[]);
    assert!(!run.ok);
    let error = run.text.lines().find(|l| l.contains("ERROR")).unwrap_or("");
    assert!(error.contains("lubrication supports equal spheres only"), "{error}");
}

/// `lubrication/tangential`: the sliding and rotation corrections take their own outer cutoffs
/// (the coupling rows the smaller one), the squeeze keeps the outer cutoff; 1e-9 of the formulas.
#[test]
fn per_mode_cutoffs_through_lammps() {
    let (hs, hr) = (0.12, 0.07);
    let input = input("").replace(
        &format!("lubrication {H_IN} {H_C}"),
        &format!("lubrication {H_IN} {H_C} lubrication/tangential {hs} {hr}"),
    );
    let run = run_lammps(&scratch("lubrication_tangential"), 0, &input, &[]);
    assert!(run.ok, "{}", run.text);
    let v = thermo(&run.log)[0][1..].to_vec();
    let get = |atom: usize, what: usize| v[3 * (atom - 1) + what];
    let squeeze = -1.5 * PI * ETA * A * A * (1.0 / 0.01 - 1.0 / H_C) * 0.4;
    assert_close(get(1, 0), squeeze, 1e-9, "squeeze keeps the outer cutoff");
    let (ls, lr) = ((hs / 0.02f64).ln(), (hr / 0.02f64).ln());
    assert_close(get(3, 1), -PI * ETA * A * ls * 0.2, 1e-9, "sliding force, sliding cutoff");
    assert_close(get(3, 2), -PI * ETA * A * A * lr * 0.2, 1e-9, "sliding torque, the smaller cutoff");
    // the rotating pair's gap 0.05 is inside the rotation cutoff 0.07
    let l = (hr / 0.05f64).ln();
    assert_close(get(5, 2), -1.6 * PI * ETA * A.powi(3) * l * 0.4, 1e-9, "rotation torque, rotation cutoff");
    assert_close(get(5, 1), -PI * ETA * A * A * l * 0.4, 1e-9, "force from rotation, the smaller cutoff");
}

/// Sphere-wall corrections (`lubrication/wall yes`; model drag 0 0, no fluid): a sphere above
/// zlo and one below zhi, far apart, against the table of src/lubrication/wall.rs (Goldman, Cox &
/// Brenner 1967; Cox & Brenner 1967) to 1e-9; the same on 2 ranks; none without the keyword.
#[test]
fn wall_corrections_match_the_formulas_and_are_off_by_default() {
    let (h1, h2) = (0.02, 0.05);
    let text = |wall: &str, procs: &str| {
        format!(
            "units lj\natom_style sphere\natom_modify map array\nboundary p p f\ncomm_modify vel yes cutoff 1.5\n\
             {procs}\nregion box block 0 12 0 6 0 3\ncreate_box 1 box\n\
             create_atoms 1 single 3 3 {}\ncreate_atoms 1 single 9 3 {}\n\
             set type 1 diameter 1.0 density 1.0\nvelocity all set 0 0 0\n\
             set atom 1 vx 0.2 vz -0.1 omega 0 0.3 0.7\nset atom 2 vy 0.1 vz 0.05 omega 0.4 0 0\n\
             pair_style zero 1.0\npair_coeff * *\nfix nve all nve/sphere\n\
             fix hydro all lb/spinner dx 0.25 density 1.0 viscosity {ETA} model drag 0 0 lubrication {H_IN} {H_C} {wall}\n\
             compute t all property/atom tqx tqy tqz\n\
             variable fx1 equal fx[1]\nvariable fz1 equal fz[1]\nvariable ty1 equal c_t[1][2]\nvariable tz1 equal c_t[1][3]\n\
             variable fy2 equal fy[2]\nvariable fz2 equal fz[2]\nvariable tx2 equal c_t[2][1]\n\
             thermo_style custom step v_fx1 v_fz1 v_ty1 v_tz1 v_fy2 v_fz2 v_tx2\nthermo_modify format float %.17g\nrun 0\n",
            A + h1,
            3.0 - A - h2
        )
    };
    let loads = |name: &str, np: usize, wall: &str| {
        let procs = if np == 2 { "processors 2 1 1" } else { "" };
        let run = run_lammps(&scratch(name), np, &text(wall, procs), &[]);
        assert!(run.ok, "{}", run.text);
        thermo(&run.log)[0][1..].to_vec()
    };
    let on = loads("lubrication_wall", 0, "lubrication/wall yes");
    // sphere 1 on zlo, n = -z: approaching at 0.1, sliding along x at 0.2, rolling w_y = 0.3
    let l1 = (H_C / h1).ln();
    assert_close(on[1], 6.0 * PI * ETA * A * A * (1.0 / h1 - 1.0 / H_C) * 0.1, 1e-9, "normal force on 1");
    let fx = -3.2 * PI * ETA * A * l1 * 0.2 + 0.8 * PI * ETA * A * A * l1 * 0.3;
    assert_close(on[0], fx, 1e-9, "tangential force on 1 (translation + rotation)");
    let ty = 0.8 * PI * ETA * A * A * l1 * 0.2 - 3.2 * PI * ETA * A.powi(3) * l1 * 0.3;
    assert_close(on[2], ty, 1e-9, "torque on 1 (translation + rotation)");
    assert_eq!(on[3], 0.0, "spin about the wall normal has no correction");
    // sphere 2 under zhi, n = +z: approaching at 0.05, sliding along y at 0.1, w_x = 0.4
    let l2 = (H_C / h2).ln();
    assert_close(on[5], -6.0 * PI * ETA * A * A * (1.0 / h2 - 1.0 / H_C) * 0.05, 1e-9, "normal force on 2");
    // n x w = z x 0.4 x = 0.4 y; n x U = z x 0.1 y = -0.1 x
    let fy = -3.2 * PI * ETA * A * l2 * 0.1 + 0.8 * PI * ETA * A * A * l2 * 0.4;
    assert_close(on[4], fy, 1e-9, "tangential force on 2");
    let tx = 0.8 * PI * ETA * A * A * l2 * 0.1 - 3.2 * PI * ETA * A.powi(3) * l2 * 0.4;
    assert_close(on[6], tx, 1e-9, "torque on 2");
    let two = loads("lubrication_wall2", 2, "lubrication/wall yes");
    for (k, (a, b)) in on.iter().zip(&two).enumerate() {
        assert_close(*a, *b, 1e-12, &format!("column {k}, 1 vs 2 ranks"));
    }
    let off = loads("lubrication_wall_off", 0, "");
    assert!(off.iter().all(|v| *v == 0.0), "no wall corrections by default: {off:?}");
}

/// Two rows of spheres sliding past each other at gap 0.1 (a row of 10 along x at y = 2 moving at
/// vx = 1, a row at rest at y = 3.1, spacing 1.2, viscosity 0.05), 600 DEM steps: pairs come within and leave the
/// cutoff, the moving row crosses the periodic and the rank boundary, LAMMPS reneighbours and
/// sorts its atoms, and the fix's list of near pairs is rebuilt many times. The group `all`
/// (the shim hands Rust LAMMPS's own arrays) and a group of the same spheres under another name
/// (the shim packs copies) give the same trajectory to the bit, and 2 ranks agree with 1 to
/// 1e-12.
#[test]
fn a_sliding_run_is_the_same_through_either_path_and_on_two_ranks() {
    let text = |group: &str, procs: &str| {
        let mut s = format!(
            "units lj\natom_style sphere\natom_modify map array sort 20 1.0\nboundary p p f\n\
             comm_modify vel yes cutoff 1.5\n{procs}\nregion box block 0 12 0 12 0 3\ncreate_box 1 box\n"
        );
        for k in 0..10 {
            let x = 0.3 + 1.2 * k as f64;
            s.push_str(&format!("create_atoms 1 single {x} 2.0 1.5\ncreate_atoms 1 single {} 3.1 1.5\n", x + 0.35));
        }
        s.push_str(&format!(
            "set type 1 diameter 1.0 density 1.0\nvelocity all set 0 0 0\ngroup moving id <= 20\n\
             group slider id 1:19:2\nvelocity slider set 1.0 0.05 0.0\ngroup spheres type 1\n\
             pair_style zero 1.0\npair_coeff * *\nneighbor 0.1 bin\nneigh_modify every 1 delay 0 check yes\n\
             fix nve all nve/sphere\n\
             fix hydro {group} lb/spinner dx 0.25 density 1.0 viscosity 0.05 model drag 0 0 lubrication {H_IN} {H_C}\n\
             thermo 600\n"
        ));
        let mut cols = String::from("thermo_style custom step");
        for (k, q) in ["x[1]", "y[1]", "vx[1]", "vy[1]", "x[2]", "vx[2]", "vy[2]", "x[19]", "vy[19]", "x[20]", "vy[20]"]
            .iter()
            .enumerate()
        {
            s.push_str(&format!("variable q{k} equal {q}\n"));
            cols.push_str(&format!(" v_q{k}"));
        }
        s + &cols + "\nthermo_modify format float %.17g\nrun 600\n"
    };
    let run = |name: &str, np: usize, group: &str| {
        let procs = if np == 2 { "processors 2 1 1" } else { "" };
        let run = run_lammps(&scratch(name), np, &text(group, procs), &[]);
        assert!(run.ok, "{}", run.text);
        let rows = thermo(&run.log);
        (rows.last().unwrap()[1..].to_vec(), run.log)
    };
    let (all, log) = run("lubrication_slide_all", 0, "all");
    let (copied, _) = run("lubrication_slide_group", 0, "spheres");
    assert_eq!(all, copied, "group all vs a named group of the same spheres");
    // the moving row was slowed by the sliding corrections and pulled the row at rest along
    assert!(all[2] < 1.0 && all[5] > 0.0, "vx of 1 and 2: {all:?}");
    // and slid more than one spacing past it: pairs came within the cutoff and left it
    let slid = (all[0] - all[4]) - (0.3 - 0.65);
    assert!(slid > 1.2, "sphere 1 slid {slid} past sphere 2: {all:?}");
    assert!(log.contains("Neighbor list builds"), "{log}");
    let (two, _) = run("lubrication_slide_2", 2, "all");
    for (k, (a, b)) in all.iter().zip(&two).enumerate() {
        assert_close(*a, *b, 1e-12, &format!("column {k}, 1 vs 2 ranks"));
    }
}
