//! The fluid through LAMMPS: a sphere at rest feels no force, a spinner at the wall gives the
//! paper's torque factor, spheres are carried by their neighbours' flow, and 1 and 2 ranks
//! (split along x or y) give the same trajectories and fluid mass.

mod common;
use common::*;

/// Spheres of diameter 1 (density 10) at z = 0.5 in an L x L x 3 box with the paper's lattice:
/// dx = 0.25, tau = 0.68 (eta = rho = 1, nevery 10, dt = 3.75e-4). Only the fix moves them
/// (pair_style zero), confined to the plane.
fn lb_input(l: f64, atoms: &[[f64; 2]], torque: f64, extra: &str, thermo: &str, steps: usize) -> String {
    let mut s = format!(
        "units lj\natom_style sphere\natom_modify map array\nboundary p p f\ncomm_modify vel yes cutoff 1.5\n\
         {extra}\nregion box block 0 {l} 0 {l} 0 3\ncreate_box 1 box\n"
    );
    for a in atoms {
        s.push_str(&format!("create_atoms 1 single {} {} 0.5\n", a[0], a[1]));
    }
    s.push_str(&format!(
        "set type 1 diameter 1.0 density 10.0\npair_style zero 1.0\npair_coeff * *\nfix nve all nve/sphere\n\
         fix hydro all lb/spinner dx 0.25 density 1.0 viscosity 1.0 nevery 10 torque 0 0 {torque}\n\
         fix plane all setforce NULL NULL 0.0\ncompute omz all property/atom omegaz\n\
         {thermo}\nthermo_modify format float %.17g\ntimestep 0.000375\nrun {steps}\n"
    ));
    s
}

#[test]
fn sphere_at_rest_in_quiescent_fluid_feels_no_force() {
    let spec = "thermo_style custom step f_hydro[1] f_hydro[2] f_hydro[3] f_hydro[4] f_hydro[5] f_hydro[6] f_hydro[7]\nthermo 50";
    let input = lb_input(6.0, &[[2.0, 2.0], [4.3, 3.1]], 0.0, "", spec, 500);
    let run = run_lammps(&scratch("lb_rest"), 0, &input, &[]);
    assert!(run.ok, "{}", run.text);
    let rows = thermo(&run.log);
    assert_eq!(rows.len(), 11);
    for row in &rows {
        for v in &row[1..] {
            assert!(v.abs() < 1e-13, "force, torque or fluid speed {v} at step {}", row[0]);
        }
    }
}

/// Paper Fig. 1e: a spinner resting on the bottom wall, T_a = alpha pi eta d^3 omega (paper 1.31
/// at 4 nodes per diameter, continuum 1.20). Measured here 1.255866 between lattice nodes, its
/// spin changing by 3.8e-5 over the last 1000 steps (asserted below 1e-4): every protocol input
/// that turns a spin rate into a torque must carry this alpha, so a solver change that moves it
/// cannot leave the inputs silently off. The inputs' 1.256 is 1.3e-4 from it; tolerance 6e-4,
/// the inputs' four digits (5e-4) and the run's steadiness (1e-4 of alpha).
#[test]
fn spinner_at_the_wall_reaches_the_papers_torque_factor() {
    let spec = "variable w equal c_omz[1]\nthermo_style custom step v_w\nthermo 1000";
    let input = lb_input(12.0, &[[6.0, 6.0]], -0.41, "", spec, 8000);
    let run = run_lammps(&scratch("lb_alpha"), 0, &input, &[]);
    assert!(run.ok, "{}", run.text);
    let rows = thermo(&run.log);
    let (w_end, w_before) = (rows[rows.len() - 1][1], rows[rows.len() - 2][1]);
    assert!(((w_end - w_before) / w_end).abs() < 1e-4, "not steady: {w_before} -> {w_end}");
    let alpha = 0.41 / (std::f64::consts::PI * w_end.abs());
    println!(
        "alpha = {alpha:.6} (paper 1.31, continuum 1.20), last change of omega {:.1e}",
        (w_end - w_before) / w_end
    );
    assert!(w_end < 0.0, "the spinner turns with its torque (-z)");
    let root = env!("CARGO_MANIFEST_DIR");
    let inputs = [
        "spinner_gel.in",
        "counter_spinners.in",
        "spinner_pair.in",
        "peer/spinner_gel_peer.in",
        "peer/single_spinner_peer.in",
    ];
    for input in inputs {
        let text = std::fs::read_to_string(format!("{root}/lammps-inputs/{input}")).unwrap();
        let line =
            text.lines().find(|l| l.starts_with("variable alpha")).unwrap_or_else(|| panic!("{input}: no alpha"));
        let value: f64 = line.split_whitespace().nth(3).unwrap().parse().unwrap();
        assert!((alpha - value).abs() < 6e-4, "{input} has alpha {value}, the lattice gives {alpha:.6}");
    }
}

/// Two spinners side by side, nothing but the fluid to move them: each is carried by the
/// other's rotational flow (u = omega x r), so the pair orbits clockwise: the sphere at larger
/// x moves to -y, the other to +y.
#[test]
fn spheres_are_carried_by_their_neighbours_flow() {
    let spec = "variable y1 equal y[1]\nvariable y2 equal y[2]\nvariable x1 equal x[1]\nvariable x2 equal x[2]\n\
                  thermo_style custom step v_x1 v_y1 v_x2 v_y2\nthermo 1000";
    let input = lb_input(12.0, &[[5.2, 6.0], [6.8, 6.0]], -0.41, "", spec, 6000);
    let run = run_lammps(&scratch("lb_carried"), 2, &input, &[]);
    assert!(run.ok, "{}", run.text);
    let rows = thermo(&run.log);
    let last = &rows[rows.len() - 1];
    let (dy1, dy2) = (last[2] - 6.0, last[4] - 6.0);
    println!("displacements: dy1 = {dy1:.3e}, dy2 = {dy2:.3e}");
    assert!(dy1 > 1e-3 && dy2 < -1e-3, "sphere 1 should move +y and sphere 2 -y: {dy1}, {dy2}");
    assert!((dy1 + dy2).abs() < 1e-6 * dy1.abs().max(1e-3) + 1e-9, "the pair is symmetric: {dy1} {dy2}");
}

/// The same run on 1 rank and on 2 ranks split along x and along y: the same trajectories to
/// 1e-10 and the same fluid mass (round-off). Spheres sit across the periodic edges and the
/// sub-domain boundaries.
#[test]
fn one_and_two_ranks_agree() {
    let atoms = [[0.3, 3.0], [2.9, 1.2], [3.1, 4.6], [5.6, 5.7], [4.4, 2.8], [1.5, 5.0]];
    let mut spec = String::new();
    let mut cols = String::from("thermo_style custom step f_hydro[9]");
    for i in 1..=atoms.len() {
        spec.push_str(&format!("variable x{i} equal x[{i}]\nvariable y{i} equal y[{i}]\nvariable u{i} equal vx[{i}]\nvariable w{i} equal c_omz[{i}]\n"));
        cols.push_str(&format!(" v_x{i} v_y{i} v_u{i} v_w{i}"));
    }
    spec.push_str(&cols);
    spec.push_str("\nthermo 100");
    let run_with = |name: &str, np: usize, procs: &str| {
        let input = lb_input(6.0, &atoms, -0.41, procs, &spec, 600);
        let run = run_lammps(&scratch(name), np, &input, &[]);
        assert!(run.ok, "{name}: {}", run.text);
        thermo(&run.log)
    };
    let one = run_with("ranks1", 0, "");
    let x_split = run_with("ranks2x", 2, "processors 2 1 1");
    let y_split = run_with("ranks2y", 2, "processors 1 2 1");
    assert_eq!(one.len(), 7);
    for other in [&x_split, &y_split] {
        assert_same_trajectories(&one, other, 4);
    }
    // and something happened: the spheres spun up and moved
    let (first, last) = (&one[0], &one[one.len() - 1]);
    assert!(last[5].abs() > 1e-2, "sphere 1 did not spin up");
    let moved = (last[2] - first[2]).hypot(last[3] - first[3]);
    assert!(moved > 1e-5, "sphere 1 did not move: {moved}");
}

/// Fluid output on 2 ranks: the CSV slice through a spinner covers the whole plane, shows the
/// sphere's cross-section in the solid fraction and a clockwise swirl (torque along -z); the
/// VTK file has the full lattice.
#[test]
fn fluid_slice_and_vtk_output() {
    let dir = scratch("lb_output");
    let thermo = "thermo_style custom step f_hydro[7] f_hydro[8]\nthermo 500";
    let input = lb_input(6.0, &[[3.0, 3.0]], -0.41, "", thermo, 1000)
        .replace("torque 0 0 -0.41", "torque 0 0 -0.41 output 500 slice 0.4 vtk 1000 field");
    let run = run_lammps(&dir, 2, &input, &[]);
    assert!(run.ok, "{}", run.text);
    let text = std::fs::read_to_string(dir.join("slice.1000.csv")).expect("slice file");
    let mut lines = text.lines();
    assert!(lines.next().unwrap().starts_with("# fix lb/spinner fluid slice: step 1000"));
    assert_eq!(lines.next().unwrap(), "x,y,z,ux,uy,uz,speed,vorticity_z,solid_fraction");
    let rows: Vec<Vec<f64>> = lines.map(|l| l.split(',').map(|v| v.parse().unwrap()).collect()).collect();
    assert_eq!(rows.len(), 24 * 24);
    // z = 0.4 interpolates planes 0.375 and 0.625 (weights 0.9, 0.1); their cross-sections
    // have radius 0.484 (11.8 cells) and the sums of eps there match them
    let covered: f64 = rows.iter().map(|r| r[8]).sum();
    assert!((covered - 11.78).abs() < 0.6, "solid fraction sum {covered}");
    for r in &rows {
        assert!((r[2] - 0.4).abs() < 1e-12);
        let (dx, dy) = (r[0] - 3.0, r[1] - 3.0);
        let dist = dx.hypot(dy);
        if r[8] == 0.0 && dist > 0.7 && dist < 1.5 {
            // clockwise: u . (z x r) < 0
            let swirl = -dy * r[3] + dx * r[4];
            assert!(swirl < 0.0, "not clockwise at ({}, {})", r[0], r[1]);
        }
    }
    let vtk = std::fs::read(dir.join("field.1000.vtk")).expect("vtk file");
    let head = String::from_utf8_lossy(&vtk[..200]);
    assert!(head.contains("DIMENSIONS 24 24 12") && head.contains("POINT_DATA 6912"), "{head}");
    assert!(vtk.len() > 6912 * 5 * 4);
}

/// write_restart / read_restart: a run of 2 x 300 steps with a restart in between ends where the
/// 600-step run ends: the fluid, the held loads and the coupling step come back from the restart
/// file. Written and read on 1 rank the continuation is exact; written on 2 ranks and read on 1
/// it agrees to the 1e-10 of rank changes.
#[test]
fn restarted_run_continues_exactly() {
    let atoms = [[1.2, 3.0], [2.9, 1.4], [4.0, 4.5]];
    let mut spec = String::from(
        "variable x1 equal x[1]\nvariable y1 equal y[1]\nvariable u2 equal vy[2]\nvariable w3 equal c_omz[3]\n",
    );
    spec.push_str("thermo_style custom step v_x1 v_y1 v_u2 v_w3 f_hydro[9]\nthermo 300");
    let whole = run_lammps(&scratch("restart_whole"), 0, &lb_input(6.0, &atoms, -0.41, "", &spec, 600), &[]);
    assert!(whole.ok, "{}", whole.text);
    let a = thermo(&whole.log);
    let end_a = &a[a.len() - 1];
    assert_eq!(end_a[0], 600.0);

    for (name, np_write, tol) in [("restart_1to1", 0, 0.0), ("restart_2to1", 2, 1e-10)] {
        let dir = scratch(name);
        let first = lb_input(6.0, &atoms, -0.41, "", &spec, 300) + "write_restart state.restart\n";
        let run1 = run_lammps(&dir, np_write, &first, &[]);
        assert!(run1.ok, "{}", run1.text);
        let second = format!(
            "read_restart state.restart\ncomm_modify vel yes cutoff 1.5\n\
             pair_style zero 1.0\npair_coeff * *\nfix nve all nve/sphere\n\
             fix hydro all lb/spinner dx 0.25 density 1.0 viscosity 1.0 nevery 10 torque 0 0 -0.41\n\
             fix plane all setforce NULL NULL 0.0\ncompute omz all property/atom omegaz\n{spec}\n\
             thermo_modify format float %.17g\ntimestep 0.000375\nrun 300\n"
        );
        let run2 = run_lammps(&dir, 0, &second, &[]);
        assert!(run2.ok, "{}", run2.text);
        assert!(run2.log.contains("Resetting global fix info from restart file"));
        let b = thermo(&run2.log);
        let end_b = &b[b.len() - 1];
        assert_eq!(end_b[0], 600.0);
        for (k, (p, q)) in end_a.iter().zip(end_b).enumerate().skip(1) {
            assert!((p - q).abs() <= tol * p.abs(), "{name}, column {k}: {p} (one run) vs {q} (restarted)");
        }
    }
}

/// `precision single`, swept in f64 and in f32 (`arithmetic single`): 1 and 2 ranks (split
/// along x) give the same trajectories to 1e-10 and the same fluid mass, and a restart written
/// and read on 1 rank continues exactly, as in double precision (the stored f_i - w_i travel
/// through the halo and the restart file as they are; in f32 every node's update is the same
/// whatever its place in a row's vectors).
#[test]
fn single_precision_keeps_the_rank_and_restart_equalities() {
    for arithmetic in ["double", "single"] {
        single_precision_equalities(arithmetic);
    }
}

fn single_precision_equalities(arithmetic: &str) {
    let keywords = format!("nevery 10 precision single arithmetic {arithmetic} torque");
    let single = |input: String| input.replace("nevery 10 torque", &keywords);
    let atoms = [[0.3, 3.0], [2.9, 1.2], [3.1, 4.6], [4.4, 2.8]];
    let mut spec = String::new();
    let mut cols = String::from("thermo_style custom step f_hydro[9]");
    for i in 1..=atoms.len() {
        spec.push_str(&format!(
            "variable x{i} equal x[{i}]\nvariable y{i} equal y[{i}]\nvariable w{i} equal c_omz[{i}]\n"
        ));
        cols.push_str(&format!(" v_x{i} v_y{i} v_w{i}"));
    }
    spec.push_str(&cols);
    spec.push_str("\nthermo 300");
    let one = run_lammps(
        &scratch(&format!("single_{arithmetic}_ranks1")),
        0,
        &single(lb_input(6.0, &atoms, -0.41, "", &spec, 600)),
        &[],
    );
    let two = run_lammps(
        &scratch(&format!("single_{arithmetic}_ranks2")),
        2,
        &single(lb_input(6.0, &atoms, -0.41, "processors 2 1 1", &spec, 600)),
        &[],
    );
    assert!(one.ok && two.ok, "{}\n{}", one.text, two.text);
    assert!(one.log.contains("single (f_i - w_i as f32"), "the setup table names the storage");
    let named = if arithmetic == "single" { "single: f32" } else { "double (keyword arithmetic)" };
    assert!(one.log.contains(named), "the setup table names the arithmetic {arithmetic}");
    let (a, b) = (thermo(&one.log), thermo(&two.log));
    assert_eq!((a.len(), b.len()), (3, 3));
    for (p, q) in a.iter().zip(&b) {
        assert_close(p[1], q[1], 1e-13, "fluid mass");
        for (k, (x, y)) in p[2..].iter().zip(&q[2..]).enumerate() {
            let scale = if k % 3 < 2 { 1.0 } else { x.abs().max(1e-3) };
            assert!((x - y).abs() <= 1e-10 * scale, "column {k} at step {}: {x} vs {y}", p[0]);
        }
    }
    assert!(a[2][4].abs() > 1e-2, "sphere 1 spun up");

    let dir = scratch(&format!("single_{arithmetic}_restart"));
    let first = single(lb_input(6.0, &atoms, -0.41, "", &spec, 300)) + "write_restart state.restart\n";
    let run1 = run_lammps(&dir, 0, &first, &[]);
    assert!(run1.ok, "{}", run1.text);
    let second = format!(
        "read_restart state.restart\ncomm_modify vel yes cutoff 1.5\npair_style zero 1.0\npair_coeff * *\n\
         fix nve all nve/sphere\n\
         fix hydro all lb/spinner dx 0.25 density 1.0 viscosity 1.0 {keywords} 0 0 -0.41\n\
         fix plane all setforce NULL NULL 0.0\ncompute omz all property/atom omegaz\n{spec}\n\
         thermo_modify format float %.17g\ntimestep 0.000375\nrun 300\n"
    );
    let run2 = run_lammps(&dir, 0, &second, &[]);
    assert!(run2.ok, "{}", run2.text);
    let c = thermo(&run2.log);
    let (end_a, end_c) = (&a[a.len() - 1], &c[c.len() - 1]);
    assert_eq!(end_c[0], 600.0);
    for (k, (p, q)) in end_a.iter().zip(end_c).enumerate().skip(1) {
        assert_eq!(p.to_bits(), q.to_bits(), "column {k}: {p} (one run) vs {q} (restarted)");
    }
}

/// `map_tolerance` reaches the mapping: with 0.1 dx the spinners (moving ~1e-5 dx per LB step)
/// keep their first fractions for the whole run, which changes the spin rates a little (not at
/// all would mean the keyword is ignored; more than 1e-3 relative would be more than the
/// tolerance's measured effect, docs/RESULTS.md "Mapping").
#[test]
fn map_tolerance_keeps_fractions_within_its_measured_effect() {
    let atoms = [[1.2, 3.0], [2.3, 3.2], [4.0, 4.5]];
    let spec = "variable w1 equal c_omz[1]\nvariable w3 equal c_omz[3]\nvariable x2 equal x[2]\n\
                thermo_style custom step v_w1 v_w3 v_x2\nthermo 300";
    let exact = run_lammps(&scratch("maptol_0"), 0, &lb_input(6.0, &atoms, -0.41, "", spec, 600), &[]);
    let input =
        lb_input(6.0, &atoms, -0.41, "", spec, 600).replace("nevery 10 torque", "nevery 10 map_tolerance 0.1 torque");
    let kept = run_lammps(&scratch("maptol_01"), 0, &input, &[]);
    assert!(exact.ok && kept.ok, "{}\n{}", exact.text, kept.text);
    let (a, b) = (thermo(&exact.log), thermo(&kept.log));
    let (p, q) = (&a[a.len() - 1], &b[b.len() - 1]);
    let moved = (p[3] - 2.3f64).abs();
    assert!(moved > 1e-6, "sphere 2 moved: {moved}");
    for k in 1..3 {
        let change = ((p[k] - q[k]) / p[k]).abs();
        assert!(change > 0.0 && change < 1e-3, "column {k}: {} vs {} ({change:e})", p[k], q[k]);
    }
}
