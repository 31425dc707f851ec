//! The paper's other protocols (lammps-inputs/colloid_gel.in, counter_spinners.in, rheology.in,
//! sweep.sh) run through lmp_spinner at tiny sizes on 1 and 2 ranks: their run directories, the
//! counter-spinner torques against the single-spinner rate omega = T_a / (alpha pi eta d^3), the
//! rheology's sigma_xy(gamma) in both shear directions from a gel made by each gel input, the
//! gravity variant, and the inputs' errors on bad values.

mod common;
use common::*;

use std::path::{Path, PathBuf};
use std::process::Command;

fn read(p: &Path) -> String {
    std::fs::read_to_string(p).unwrap_or_else(|e| panic!("cannot read {}: {e}", p.display()))
}

/// run_info.txt as key -> value.
fn run_info(dir: &Path) -> std::collections::HashMap<String, String> {
    read(&dir.join("run_info.txt"))
        .lines()
        .filter_map(|l| l.split_once(' ').map(|(k, v)| (k.to_string(), v.trim().to_string())))
        .collect()
}

fn info_f64(info: &std::collections::HashMap<String, String>, key: &str) -> f64 {
    info.get(key).unwrap_or_else(|| panic!("run_info.txt has no {key}")).parse().unwrap()
}

/// Run and check it ended well; the log's thermo rows.
fn run_ok(input: &str, np: usize, dir: &Path, vars: &[(&str, String)]) -> Vec<Vec<f64>> {
    let mut all = vars.to_vec();
    all.push(v("outdir", path(dir)));
    let r = run_input(input, np, &all);
    let log = std::fs::read_to_string(dir.join("log.lammps")).unwrap_or_default();
    assert!(r.ok, "{input} on {np} ranks failed\n{}\n{log}", r.text);
    thermo(&log)
}

/// The last frame of a dump: column names and rows.
fn last_frame(dump: &Path) -> (Vec<String>, Vec<Vec<f64>>) {
    let text = read(dump);
    let mut cols = Vec::new();
    let mut rows = Vec::new();
    let mut lines = text.lines().peekable();
    while let Some(l) = lines.next() {
        if let Some(c) = l.strip_prefix("ITEM: ATOMS ") {
            cols = c.split_whitespace().map(String::from).collect();
            rows.clear();
            while let Some(n) = lines.peek() {
                if n.starts_with("ITEM:") {
                    break;
                }
                rows.push(n.split_whitespace().map(|x| x.parse().unwrap()).collect());
                lines.next();
            }
        }
    }
    assert!(!rows.is_empty(), "{}: no atoms", dump.display());
    (cols, rows)
}

fn col(cols: &[String], name: &str) -> usize {
    cols.iter().position(|c| c == name).unwrap_or_else(|| panic!("no column {name} in {cols:?}"))
}

/// stress.csv rows (direction, strain, sigma_xy), checking the header.
fn stress(dir: &Path) -> Vec<(String, f64, f64)> {
    let text = read(&dir.join("stress.csv"));
    let mut lines = text.lines();
    assert_eq!(lines.next(), Some("direction,strain,sigma_xy"), "stress.csv header");
    lines
        .map(|l| {
            let p: Vec<&str> = l.split(',').collect();
            assert_eq!(p.len(), 3, "stress.csv line '{l}'");
            (p[0].to_string(), p[1].parse().unwrap(), p[2].parse().unwrap())
        })
        .collect()
}

/// Least-squares slope of sigma against strain.
fn slope(points: &[(f64, f64)]) -> f64 {
    let n = points.len() as f64;
    let mx = points.iter().map(|p| p.0).sum::<f64>() / n;
    let my = points.iter().map(|p| p.1).sum::<f64>() / n;
    let sxy: f64 = points.iter().map(|p| (p.0 - mx) * (p.1 - my)).sum();
    let sxx: f64 = points.iter().map(|p| (p.0 - mx).powi(2)).sum();
    sxy / sxx
}

/// Checks both shear directions in stress.csv: each starts at strain 0, is monotone in the
/// direction's sense and reaches +-gamma_max (to 1%), every sigma finite. Returns the slopes
/// (G_plus, G_minus) of sigma_xy against strain over each whole curve.
fn check_both_directions(dir: &Path, gamma_max: f64) -> (f64, f64) {
    let rows = stress(dir);
    let mut g = [0.0; 2];
    for (i, (name, sign)) in [("+x", 1.0), ("-x", -1.0)].iter().enumerate() {
        let pts: Vec<(f64, f64)> = rows.iter().filter(|r| r.0 == *name).map(|r| (r.1, r.2)).collect();
        assert!(pts.len() >= 3, "{name}: {} rows", pts.len());
        assert_eq!(pts[0].0, 0.0, "{name} starts at strain 0");
        assert!(pts.windows(2).all(|w| sign * (w[1].0 - w[0].0) > 0.0), "{name}: strain not monotone: {pts:?}");
        let last = pts.last().unwrap().0;
        assert!((last - sign * gamma_max).abs() < 0.01 * gamma_max, "{name}: last strain {last}");
        assert!(pts.iter().all(|p| p.1.is_finite()), "{name}: {pts:?}");
        g[i] = slope(&pts);
    }
    assert_eq!(rows.len(), rows.iter().filter(|r| r.0 == "+x" || r.0 == "-x").count(), "directions other than +-x");
    (g[0], g[1])
}

/// Affine upper bound on the shear modulus of a network of contacts with normal and tangential
/// stiffness k (2D, per area): G_aff = (k / A) sum over contacts of r^2 (n_x^2 n_y^2 + n_y^4),
/// the energy of the affine shear u = gamma y x with the spheres not rotating (any trial field
/// bounds the relaxed, energy-minimising response from above). Contacts: centre distance below
/// d + zeta_a in a data file of equal spheres.
fn affine_modulus_bound(data: &Path, k: f64, zeta_a: f64) -> f64 {
    let text = read(data);
    let mut lo = [0.0; 3];
    let mut hi = [0.0; 3];
    for l in text.lines() {
        let p: Vec<&str> = l.split_whitespace().collect();
        for (i, tag) in ["xlo", "ylo", "zlo"].iter().enumerate() {
            if p.len() >= 4 && p[2] == *tag {
                lo[i] = p[0].parse().unwrap();
                hi[i] = p[1].parse().unwrap();
            }
        }
    }
    let start = text.find("Atoms").expect("data file: no Atoms section");
    let mut xy = Vec::new();
    for l in text[start..].lines().skip(1) {
        let p: Vec<f64> = l.split_whitespace().filter_map(|x| x.parse().ok()).collect();
        if p.len() >= 7 {
            xy.push([p[4], p[5]]);
        } else if !xy.is_empty() && !l.trim().is_empty() {
            break;
        }
    }
    let (lx, ly) = (hi[0] - lo[0], hi[1] - lo[1]);
    let mut sum = 0.0;
    for i in 0..xy.len() {
        for j in i + 1..xy.len() {
            let mut dx = xy[j][0] - xy[i][0];
            let mut dy = xy[j][1] - xy[i][1];
            dx -= lx * (dx / lx).round();
            dy -= ly * (dy / ly).round();
            let r2 = dx * dx + dy * dy;
            if r2 < (1.0 + zeta_a) * (1.0 + zeta_a) {
                let (nx2, ny2) = (dx * dx / r2, dy * dy / r2);
                sum += r2 * (nx2 * ny2 + ny2 * ny2);
            }
        }
    }
    k * sum / (lx * ly)
}

fn scratch_dir(name: &str) -> PathBuf {
    scratch(&format!("protocols_{name}"))
}

// ------------------------------------------------------------------------------------ colloid gel

#[test]
fn colloid_gel_runs_on_one_and_two_ranks_and_writes_its_run_directory_in_brownian_time() {
    let base = scratch_dir("colloid");
    for np in [0, 2] {
        let dir = base.join(format!("np{np}"));
        // 419 steps: 0.01 t_B
        let rows = run_ok(
            "colloid_gel.in",
            np,
            &dir,
            &[v("L", 6), v("phi", 0.4), v("tb_run", 0.01), v("dump_tb", 0.005), v("thermo_tb", 0.005), v("seed", 7)],
        );
        let info = run_info(&dir);
        assert_eq!(info["protocol"], "colloid_gel");
        assert!(!info.contains_key("omega"), "colloid_gel has no omega");
        let kt = info_f64(&info, "kT");
        // t_B = pi eta d^3 / (2 kT), eta = d = 1
        assert_close(info_f64(&info, "tb"), std::f64::consts::PI / (2.0 * kt), 1e-9, "tb");
        let spt = info_f64(&info, "steps_per_tb");
        assert_close(spt, (info_f64(&info, "tb") / info_f64(&info, "dt")).round(), 1e-12, "steps_per_tb");
        let n = info_f64(&info, "N");
        assert_eq!(n, (0.4 * 4.0 * 36.0 / std::f64::consts::PI).round());
        // the last thermo row: t/t_B = 0.01
        let last = rows.last().unwrap();
        assert!((last[1] - 0.01).abs() < 1.0 / spt, "t/t_B at the end: {}", last[1]);
        let (cols, atoms) = last_frame(&dir.join("particles.dump"));
        for c in ["id", "type", "x", "y", "z", "xu", "yu", "vx", "vy", "omegaz", "radius"] {
            col(&cols, c);
        }
        assert_eq!(atoms.len() as f64, n);
        let z = col(&cols, "z");
        assert!(atoms.iter().all(|a| (a[z] - 0.5).abs() < 1e-12), "confined to z = 0.5 d");
        let frames = read(&dir.join("particles.dump")).matches("ITEM: TIMESTEP").count();
        assert_eq!(frames, 3, "frames at 0, 0.005 and 0.01 t_B");
        assert!(dir.join("gel.data").is_file());
    }
}

#[test]
fn colloid_gel_gravity_variant_rests_the_spheres_on_the_wall_at_z_half_d() {
    let dir = scratch_dir("colloid_gravity");
    let g = 2.0;
    run_ok(
        "colloid_gel.in",
        0,
        &dir,
        &[v("L", 6), v("phi", 0.3), v("tb_run", 0.01), v("dump_tb", 0.01), v("gravity", g), v("seed", 3)],
    );
    let info = run_info(&dir);
    assert_eq!(info_f64(&info, "gravity"), g);
    let (cols, atoms) = last_frame(&dir.join("particles.dump"));
    let z = col(&cols, "z");
    let m = 10.0 * std::f64::consts::PI / 6.0;
    // static overlap with the wall m g / k = 1e-4 d (more while bonds snap in and under the
    // thermal kicks, measured 1.3e-4 d on average); thermal height kT / (m g) = 0.0095 d
    let mean = atoms.iter().map(|a| a[z]).sum::<f64>() / atoms.len() as f64;
    assert!(atoms.iter().all(|a| a[z] > 0.5 - 10.0 * m * g / 1e5), "a sphere through the wall: {atoms:?}");
    assert!(mean > 0.5 - 3.0 * m * g / 1e5 && mean < 0.5 + 0.05, "mean height {mean}");
    assert!(atoms.iter().any(|a| a[z] != 0.5), "gravity variant not free in z");
}

// ------------------------------------------------------------------------------ counter-spinners

/// Two spinners 6 d apart (seed 10) in a 12 d box, one per sense, at Re = 0.1: after spin-up
/// (omega t = 0.19, 20 times the rotational relaxation time I / (alpha pi eta d^3)) each spins
/// its own way at the single spinner's rate. The tolerance is the lattice's own: a single spinner
/// spins at 1.000 of T_a / (alpha pi eta d^3) with its centre between lattice nodes (where alpha
/// = 1.256 was measured) and at 0.921 with its centre on a node (measured, docs/PROTOCOLS.md),
/// so each rate must lie in [0.91, 1.01]; the pair's hydrodynamic coupling at 6 d between walls
/// 3 d apart is far smaller.
#[test]
fn counter_spinners_dilute_each_sense_spins_its_own_way_at_the_single_spinner_rate() {
    let dir = scratch_dir("counter_dilute");
    let rows = run_ok(
        "counter_spinners.in",
        0,
        &dir,
        &[
            v("L", 12),
            v("phi", 0.011),
            v("Re", 0.1),
            v("laps", 0.03),
            v("thermo_laps", 0.01),
            v("dump_laps", 0.03),
            v("seed", 10),
        ],
    );
    let info = run_info(&dir);
    assert_eq!(info["protocol"], "counter_spinners");
    assert_eq!((info_f64(&info, "N"), info_f64(&info, "N_plus")), (2.0, 1.0));
    let omega = info_f64(&info, "omega");
    let ta = info_f64(&info, "Ta");
    assert_close(ta, 1.256 * std::f64::consts::PI * omega, 1e-12, "T_a = alpha pi eta d^3 omega");
    let (cols, atoms) = last_frame(&dir.join("particles.dump"));
    let (x, y, t, w) = (col(&cols, "x"), col(&cols, "y"), col(&cols, "type"), col(&cols, "omegaz"));
    let mut dx = atoms[0][x] - atoms[1][x];
    let mut dy = atoms[0][y] - atoms[1][y];
    dx -= 12.0 * (dx / 12.0).round();
    dy -= 12.0 * (dy / 12.0).round();
    assert!((dx * dx + dy * dy).sqrt() > 5.0, "not dilute: spheres {} d apart", (dx * dx + dy * dy).sqrt());
    // the last frame: type 1 turns clockwise (omega_z < 0), type 2 counter-clockwise
    for a in &atoms {
        let sense = if a[t] == 1.0 { -1.0 } else { 1.0 };
        let s = sense * a[w] / omega;
        assert!((0.91..=1.01).contains(&s), "type {} sphere: omega_z / omega = {}", a[t], a[w] / omega);
    }
    let last = rows.last().unwrap();
    let (spin_cw, spin_ccw) = (last[5], last[6]);
    for (name, s) in [("type 1 (-z torque), -omega_z/omega", spin_cw), ("type 2 (+z torque), +omega_z/omega", spin_ccw)]
    {
        assert!((0.91..=1.01).contains(&s), "{name} = {s}, expected 1 within [-0.09, +0.01]");
    }
    // spun up: the rate changed by less than 0.5% over the last 0.01 laps
    let before = &rows[rows.len() - 2];
    assert!(
        (before[5] - spin_cw).abs() < 0.005 && (before[6] - spin_ccw).abs() < 0.005,
        "not steady: {before:?} {last:?}"
    );
}

#[test]
fn counter_spinners_run_on_two_ranks_with_half_each_way_and_the_gravity_variant() {
    let dir = scratch_dir("counter_np2");
    let rows = run_ok(
        "counter_spinners.in",
        2,
        &dir,
        &[v("L", 6), v("phi", 0.4), v("laps", 0.002), v("thermo_laps", 0.001), v("gravity", 2), v("seed", 5)],
    );
    let info = run_info(&dir);
    let n = info_f64(&info, "N");
    assert_eq!(info_f64(&info, "N_plus"), (n / 2.0).round(), "half spin +z");
    let last = rows.last().unwrap();
    // both senses spin up their own way (a few hundred steps: past a few rotational relaxation times)
    assert!(last[5] > 0.2 && last[6] > 0.2, "spins {last:?}");
    let (cols, atoms) = last_frame(&dir.join("particles.dump"));
    let z = col(&cols, "z");
    assert!(atoms.iter().all(|a| (a[z] - 0.5).abs() < 0.01), "gravity: spheres stay on the floor");
    assert!(dir.join("slice.0.csv").is_file() && dir.join("gel.data").is_file());
}

// ------------------------------------------------------------------------------------- rheology

/// A dense (phi = 0.78) colloid gel of 36 spheres bonded from a tight start (push-off 1.005 d),
/// relaxed, sheared to +-0.005 on 1 rank: sigma_xy(gamma) in both directions with a positive
/// slope in both, below the affine bound of its contact network.
#[test]
fn rheology_of_a_colloid_gel_gives_sigma_of_gamma_both_ways_with_positive_slope_below_the_affine_bound() {
    let base = scratch_dir("rheology_colloid");
    let gel = base.join("gel");
    run_ok(
        "colloid_gel.in",
        0,
        &gel,
        &[v("L", 6), v("phi", 0.78), v("start_d", 1.005), v("tb_run", 0.1), v("dump_tb", 0.05), v("seed", 12345)],
    );
    let rh = base.join("rheology");
    let gamma_max = 0.005;
    run_ok(
        "rheology.in",
        0,
        &rh,
        &[
            v("gel", path(&gel.join("gel.data"))),
            v("gdot", 0.01),
            v("gamma_max", gamma_max),
            v("n_points", 5),
            v("relax_steps", 2000),
            v("relax_max", 6),
            v("ke_tol", 1e-6),
        ],
    );
    assert_eq!(run_info(&rh)["protocol"], "rheology");
    let (gp, gm) = check_both_directions(&rh, gamma_max);
    let bound = affine_modulus_bound(&gel.join("gel.data"), 1e5, 0.01);
    assert!(gp > 0.0 && gm > 0.0, "G+ = {gp}, G- = {gm}");
    assert!(gp < bound && gm < bound, "G+ = {gp}, G- = {gm} above the affine bound {bound}");
    // per-bond forces at gamma = +-gamma_max
    for d in ["plus_x", "minus_x"] {
        let b = read(&rh.join(format!("bonds.{d}.dump")));
        let n: usize =
            b.lines().skip_while(|l| !l.starts_with("ITEM: NUMBER OF ENTRIES")).nth(1).unwrap().trim().parse().unwrap();
        assert!(n >= 36, "{d}: {n} contacts");
        assert!(rh.join(format!("particles.{d}.dump")).is_file());
    }
}

/// A spinner gel made by spinner_gel.in (no data file of its own: its last dump frame through
/// lammps-inputs/analysis/dump_to_data.py, through lammps-inputs/rheology.sh), sheared on 2 ranks:
/// both directions written.
#[test]
fn rheology_of_a_spinner_gel_on_two_ranks_from_its_dump() {
    let base = scratch_dir("rheology_spinner");
    let gel = base.join("gel");
    run_ok(
        "spinner_gel.in",
        0,
        &gel,
        &[v("L", 6), v("phi", 0.78), v("start_d", 1.005), v("laps", 0.004), v("dump_laps", 0.004), v("seed", 12345)],
    );
    // lammps-inputs/rheology.sh: gel.data from the dump (dump_to_data.py), rheology into gel/rheology
    let gamma_max = 0.002;
    let mut args: Vec<String> = vec!["lammps-inputs/rheology.sh".into(), path(&gel), "2".into()];
    for (k, val) in [
        ("gdot", "0.01"),
        ("gamma_max", "0.002"),
        ("n_points", "4"),
        ("relax_steps", "500"),
        ("relax_max", "2"),
        ("ke_tol", "1e-6"),
    ] {
        args.extend(["-var".into(), k.into(), val.into()]);
    }
    let st = Command::new("sh").current_dir(ROOT).env("LMP", lmp()).args(&args).output().unwrap();
    let rh = gel.join("rheology");
    let log = std::fs::read_to_string(rh.join("log.lammps")).unwrap_or_default();
    assert!(
        st.status.success(),
        "rheology.sh: {}{}\n{log}",
        String::from_utf8_lossy(&st.stdout),
        String::from_utf8_lossy(&st.stderr)
    );
    assert!(String::from_utf8_lossy(&st.stdout).contains("spheres from step 670"), "gel.data from the last frame");
    check_both_directions(&rh, gamma_max);
}

// ---------------------------------------------------------------------------- sweep and errors

#[test]
fn sweep_lists_one_case_per_re_and_phi_with_its_own_run_directory() {
    let out = Command::new("sh")
        .current_dir(ROOT)
        .args(["lammps-inputs/sweep.sh", "-d", "-o", "out/x", "-r", "0.05 1.0", "-p", "0.3 0.5", "-L", "48", "-l", "3"])
        .output()
        .unwrap();
    assert!(out.status.success());
    let text = String::from_utf8_lossy(&out.stdout);
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines.len(), 4, "{text}");
    for re in ["0.05", "1.0"] {
        for phi in ["0.3", "0.5"] {
            let want = format!("-var phi {phi} -var Re {re} ");
            let line = lines.iter().find(|l| l.contains(&want)).unwrap_or_else(|| panic!("no case {re} {phi}: {text}"));
            assert!(line.contains(&format!("-var outdir out/x/Re_{re}_phi_{phi} ")) && line.contains("-var L 48 -var"));
            assert!(line.contains("-var laps 3 ") && line.contains("lammps-inputs/spinner_gel.in"));
        }
    }
    let bad =
        Command::new("sh").current_dir(ROOT).args(["lammps-inputs/sweep.sh", "-d", "-i", "nope.in"]).output().unwrap();
    assert!(!bad.status.success() && String::from_utf8_lossy(&bad.stderr).contains("no input file nope.in"));
}

/// An input, its `-var` settings and the message the run must stop with.
type BadCase<'a> = (&'a str, Vec<(&'a str, String)>, &'a str);

#[test]
fn bad_protocol_variables_stop_the_run_with_a_message_naming_them() {
    let base = scratch_dir("bad");
    let need = "ERROR: spinner_gel.in: need L >= 4, 0 < phi < 0.9 with at least 2 spheres";
    let cases: [BadCase; 30] = [
        ("spinner_gel.in", vec![v("L", 1)], "(L = 1, phi = 0.4"),
        ("spinner_gel.in", vec![v("L", 2)], "(L = 2, phi = 0.4"),
        ("spinner_gel.in", vec![v("phi", 0.95)], "phi = 0.95, Re"),
        ("spinner_gel.in", vec![v("phi", -1)], "phi = -1, Re"),
        ("spinner_gel.in", vec![v("seed", 0)], "seed = 0, h"),
        ("spinner_gel.in", vec![v("seed", 1.5)], "seed = 1.5, h"),
        ("spinner_gel.in", vec![v("Re", 0)], "Re = 0, laps"),
        ("spinner_gel.in", vec![v("Re", -0.1)], "Re = -0.1, laps"),
        ("spinner_gel.in", vec![v("laps", -1)], "laps = -1, nevery"),
        ("spinner_gel.in", vec![v("nevery", 0)], need),
        ("colloid_gel.in", vec![v("kT", 0)], "ERROR: colloid_gel.in: need kT > 0"),
        ("counter_spinners.in", vec![v("x_plus", 1.5)], "x_plus = 1.5"),
        (
            "rheology.in",
            vec![v("gel_format", "xyz")],
            "ERROR: rheology.in: gel_format must be data or restart, not xyz",
        ),
        ("rheology.in", vec![v("gdot", -1)], "gdot = -1"),
        ("spinner_gel.in", vec![v("restart_laps", -1)], "restart_laps = -1)"),
        ("colloid_gel.in", vec![v("restart_tb", -1)], "restart_tb = -1"),
        ("colloid_gel.in", vec![v("restart_laps", 1)], "a colloidal gel has none: give restart_tb, in t_B"),
        ("counter_spinners.in", vec![v("L", 1)], "L = 1, h = 3"),
        ("counter_spinners.in", vec![v("nevery", 0)], "nevery = 0)"),
        ("spinner_pair.in", vec![v("gap", -1)], "ERROR: spinner_pair.in: need L >= 4"),
        ("spinner_pair.in", vec![v("nevery", 2.5)], "nevery = 2.5"),
        ("single_spinner.in", vec![v("steps", 0)], "ERROR: single_spinner.in: need L >= 2"),
        ("single_spinner.in", vec![v("h", 1)], "h = 1, steps"),
        ("single_spinner.in", vec![v("L", 4), v("dx0", 1.6)], "dx0 = 1.6, dy0 = 0)"),
        ("lubrication_check.in", vec![v("mode", "spin")], "mode must be normal, sliding or rotation, not spin"),
        ("lubrication_check.in", vec![v("lub", 3)], "(lub = 3, gap"),
        ("lubrication_check.in", vec![v("gap", 0)], "gap = 0, steps"),
        ("lubrication_check.in", vec![v("L", 3)], "L >= 4, 0 < gap < L/2 - 1, steps and every whole numbers >= 1, single 0 or 1 (lub = 1, gap = 1.0, steps = 20000, every = 200, single = 0, L = 3)"),
        ("dem_cost.in", vec![v("nrun", 0)], "ERROR: dem_cost.in: need nrun a whole number >= 1 (nrun = 0)"),
        ("plain_fluid.in", vec![v("steps", 2.5)], "ERROR: plain_fluid.in: need L >= 1, h >= 1, steps a whole number >= 1 (L = 120, h = 3, steps = 2.5)"),
    ];
    for (i, (input, vars, msg)) in cases.iter().enumerate() {
        let mut vars = vars.clone();
        vars.push(v("outdir", path(&base.join(i.to_string()))));
        // the inputs without a log of their own print their errors to the screen
        let screen = ["single_spinner.in", "lubrication_check.in", "dem_cost.in", "plain_fluid.in"].contains(input);
        let r = if screen { run_input_on_screen(input, &vars) } else { run_input(input, 0, &vars) };
        let log = std::fs::read_to_string(base.join(i.to_string()).join("log.lammps")).unwrap_or_default();
        let r = Out { text: format!("{}\n{log}", r.text), ..r };
        assert!(!r.ok && r.code == Some(1), "{input} {vars:?}: status {:?}\n{}", r.code, r.text);
        assert!(r.text.contains(msg), "{input}: no '{msg}' in\n{}", r.text);
    }
}

/// plain_fluid.in (the sweep's speed through LAMMPS, docs/RESULTS.md) runs the fluid without
/// spheres, says so, and prints the fix's timing table for its LB updates.
#[test]
fn the_plain_fluid_input_runs_the_fluid_alone() {
    let r = run_input_on_screen("plain_fluid.in", &[v("L", 4), v("steps", 20)]);
    assert!(r.ok, "plain_fluid.in failed:\n{}", r.text);
    assert!(r.text.contains("the fix's group has no spheres: the fluid runs alone"), "{}", r.text);
    assert!(r.text.contains("fix lb/spinner timing of this run (20 steps, 21 LB updates at nevery 1"), "{}", r.text);
}

/// spinner_gel.in writes its start to start.data; a run from that file (`-var start_file`,
/// no push-off) is the run that wrote it, to the bit, and says so in run_info.txt; a start of
/// another size is refused with the sizes, and a start_file that is no file stops the run.
/// colloid_gel.in takes the same file.
#[test]
fn a_run_from_its_own_start_file_is_the_same_run() {
    let base = scratch_dir("start_file");
    let vars = [v("L", 6), v("Re", 0.5), v("laps", 0.05), v("dump_laps", 0.01), v("lubrication", "off")];
    let (made, read_back) = (base.join("made"), base.join("read"));
    run_ok("spinner_gel.in", 0, &made, &vars);
    let start = path(&made.join("start.data"));
    let mut from_file = vars.to_vec();
    from_file.push(v("start_file", &start));
    run_ok("spinner_gel.in", 0, &read_back, &from_file);
    assert_eq!(read(&made.join("particles.dump")), read(&read_back.join("particles.dump")));
    assert_eq!(run_info(&made)["start_file"], "none");
    assert_eq!(run_info(&read_back)["start_file"], start);
    assert_eq!(run_info(&read_back)["held_loads"], "whole");
    let colloid = base.join("colloid");
    run_ok("colloid_gel.in", 0, &colloid, &[v("L", 6), v("tb_run", 0.01), v("start_file", &start)]);
    assert_eq!(run_info(&colloid)["start_file"], start);
    for (i, (value, msg)) in [
        (start.clone(), format!("start_file {start} holds 18 atoms in a 6 x 6 x 3 box; with L = 7, h = 3")),
        (path(&base.join("nonesuch")), format!("start_file {} is not a file", path(&base.join("nonesuch")))),
    ]
    .iter()
    .enumerate()
    {
        let dir = base.join(format!("bad{i}"));
        let r = run_input("spinner_gel.in", 0, &[v("L", 7), v("start_file", value), v("outdir", path(&dir))]);
        let log = std::fs::read_to_string(dir.join("log.lammps")).unwrap_or_default();
        assert!(!r.ok, "start_file {value} was accepted");
        assert!(format!("{}{log}", r.text).contains(msg.as_str()), "no '{msg}' in\n{}\n{log}", r.text);
    }
}

/// spinner_gel.in and colloid_gel.in write last.restart every restart_laps (restart_tb) and
/// continue from it with `-var resume`: a run killed mid-way and resumed writes the same
/// particles.dump, to the bit, as the run left alone (the frames the killed run wrote after its
/// last restart are dropped, then written again), with bonds and friction history in it; the
/// resumed run's run_info.txt says so. A resume that is no file stops the run.
#[test]
fn a_run_killed_mid_way_and_resumed_is_the_uninterrupted_run() {
    let base = scratch_dir("resume");
    let spinner = [
        v("L", 6),
        v("Re", 0.5),
        v("laps", 1.0),
        v("restart_laps", 0.1),
        v("dump_laps", 0.02),
        v("phi", 0.6),
        v("start_d", 1.02),
        v("lubrication", "off"),
        v("held_loads", "partial"),
    ];
    let colloid = [v("L", 8), v("tb_run", 4), v("restart_tb", 0.4), v("dump_tb", 0.02), v("start_d", 1.02)];
    for (input, vars) in [("spinner_gel.in", &spinner[..]), ("colloid_gel.in", &colloid[..])] {
        let whole = base.join(format!("{input}_whole"));
        let rows = run_ok(input, 0, &whole, vars);
        let bonds = rows.last().expect("thermo rows")[if input == "spinner_gel.in" { 3 } else { 2 }];
        assert!(bonds >= 1.0, "{input}: no bond formed ({bonds}), so friction history is not exercised");

        // the same run, killed once its first restart file is there and the dump has grown past
        // it (the first of ten chunks: nine are left to kill it in)
        let cut = base.join(format!("{input}_cut"));
        let mut all = vars.to_vec();
        all.push(v("outdir", path(&cut)));
        let mut child = input_command(input, 0, &all, false).spawn().expect("failed to start lmp_spinner");
        let restart = cut.join("last.restart");
        let t0 = std::time::Instant::now();
        while !restart.is_file() && t0.elapsed().as_secs() < 60 {
            std::thread::sleep(std::time::Duration::from_millis(5));
        }
        let dump = cut.join("particles.dump");
        let at_restart = std::fs::metadata(&dump).map_or(0, |m| m.len());
        while std::fs::metadata(&dump).map_or(0, |m| m.len()) <= at_restart && t0.elapsed().as_secs() < 60 {
            std::thread::sleep(std::time::Duration::from_millis(2));
        }
        child.kill().expect("kill");
        child.wait().expect("wait");
        let log = read(&cut.join("log.lammps"));
        assert!(!log.contains(": done,"), "{input}: the run finished before it was killed; kill it sooner");
        let mut resumed = vars.to_vec();
        resumed.push(v("resume", path(&restart)));
        run_ok(input, 0, &cut, &resumed);
        assert!(
            read(&whole.join("particles.dump")) == read(&cut.join("particles.dump")),
            "{input}: the resumed run's particles.dump differs from the uninterrupted run's"
        );
        assert!(read(&cut.join("run_info.txt")).contains("resumed resume "), "{input}: run_info.txt");
    }
    let dir = base.join("bad");
    let nonesuch = path(&base.join("nonesuch"));
    let r = run_input("spinner_gel.in", 0, &[v("L", 6), v("resume", &nonesuch), v("outdir", path(&dir))]);
    assert!(!r.ok, "resume {nonesuch} was accepted");
    let log = read(&dir.join("log.lammps"));
    assert!(log.contains(&format!("resume {nonesuch} is not a file")) && log.contains("Label wasn't found"), "{log}");
}

/// lammps-inputs/reproduce.sh end to end at a tiny size: one start per seed shared by the
/// modes, every run complete with its wall time, a second invocation skips them all, a longer
/// target resumes a run from its restart file, and the report over the tree writes
/// comparison.md with a column per group. paper_run.sh's dry run prints the paper's command.
#[test]
fn the_reproduction_driver_runs_skips_and_resumes() {
    let out = scratch_dir("reproduce");
    let drive = |wt_scan: &str| {
        let o = Command::new("bash")
            .current_dir(ROOT)
            .arg("lammps-inputs/reproduce.sh")
            .env("OUT", &out)
            .env("LMP", lmp())
            .env("ANALYSIS", Path::new(lmp()).with_file_name("spinner-analysis"))
            .envs([("L", "6"), ("SEEDS", "1 2"), ("WT_MAIN", "0.5"), ("RE_SCAN", "1.0"), ("TB_COLLOID", "0.01")])
            .envs([("WT_SCAN", wt_scan), ("RHEOLOGY", "no")])
            .output()
            .expect("bash");
        let text = format!("{}{}", String::from_utf8_lossy(&o.stdout), String::from_utf8_lossy(&o.stderr));
        assert!(o.status.success(), "reproduce.sh failed:\n{text}");
        text
    };
    let first = drive("0.5");
    assert!(first.contains("reproduce: 6 runs, 2 at a time"), "{first}");
    for run in
        ["partial_Re0.5_phi0.4_seed1", "whole_Re0.5_phi0.4_seed2", "partial_Re1.0_phi0.4_seed1", "colloid_phi0.4_seed1"]
    {
        let dir = out.join(run);
        assert!(read(&dir.join("complete.txt")).contains("wall_s "), "{run}");
        assert!(first.contains(&format!("reproduce: {run}: ")), "{run}: no progress line in\n{first}");
    }
    let seed1 = out.join("starts/seed_1/start.data");
    assert_eq!(run_info(&out.join("whole_Re0.5_phi0.4_seed1"))["start_file"], path(&seed1));
    assert_eq!(run_info(&out.join("partial_Re0.5_phi0.4_seed1"))["held_loads"], "partial 1 1");
    let again = drive("0.5");
    assert_eq!(again.matches(": complete (").count(), 6, "{again}");
    // a longer target: the Re 1 run goes on from its restart file to 2 laps (omega t 12.6)
    let longer = drive("7");
    let re1 = out.join("partial_Re1.0_phi0.4_seed1");
    assert!(read(&re1.join("run_info.txt")).contains("resumed resume "), "{longer}");
    assert!(read(&re1.join("complete.txt")).starts_with("omega_t 12.6 "), "{}", read(&re1.join("complete.txt")));
    let md = read(&out.join("report/comparison.md"));
    for col in ["partial Re 0.5 (2 seeds)", "whole Re 0.5 (2 seeds)", "partial Re 1 (1 seed)", "colloidal gel (1 seed)"]
    {
        assert!(md.contains(col), "comparison.md has no column {col}:\n{md}");
    }
    assert!(read(&out.join("runs.csv")).lines().count() == 7);
    let publish = out.join("published");
    let o = Command::new("bash")
        .current_dir(ROOT)
        .args(["lammps-inputs/reproduce.sh", "--publish", &path(&publish)])
        .env("OUT", &out)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    for f in [
        "comparison.md",
        "runs.csv",
        "largest_fraction.png",
        "largest_fraction.csv",
        "frames_whole_Re0.5_phi0.4_seed2.csv",
    ] {
        assert!(publish.join(f).is_file(), "--publish wrote no {f}");
    }
    let dry = Command::new("bash")
        .current_dir(ROOT)
        .arg("lammps-inputs/paper_run.sh")
        .envs([("NP", "64"), ("DRY", "1"), ("MODE", "partial")])
        .output()
        .expect("bash");
    let text = String::from_utf8_lossy(&dry.stdout);
    assert!(dry.status.success() && text.contains("mpirun -np 64") && text.contains("-var L 120"), "{text}");
    assert!(text.contains("-var held_loads partial") && text.contains("16755 LB steps per lap"), "{text}");
    let bad =
        Command::new("bash").current_dir(ROOT).arg("lammps-inputs/paper_run.sh").env("MODE", "half").output().unwrap();
    assert!(
        !bad.status.success()
            && String::from_utf8_lossy(&bad.stderr).contains("MODE must be whole or partial, not half")
    );
}
