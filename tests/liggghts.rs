//! The DEM side against LIGGGHTS 3.8 (`/usr/bin/liggghts`, installed by scripts/setup.sh): the
//! two-sphere contact tests of lammps-inputs/liggghts/two_sphere.in run through both codes.
//! LIGGGHTS's closest model to the project's adhesion is pair gran (hooke/stiffness 2k, tangential
//! history, rolling epsd2) overlaid with pair soft A < 0 (the attraction over zeta_a beyond
//! contact); see docs/LIGGGHTS.md. Checked here:
//! - the same construction in both codes gives the same forces (to 1e-9 k zeta_a) and the formula;
//! - against the project's lammps-inputs/adhesion.lmp: the contact branch differs by exactly soft's
//!   sin x vs x, pull-off k zeta_a and range zeta_a agree, sliding to mu (F_n + k zeta_a) and rolling
//!   to R_eff mu_r (F_n + k zeta_a) agree to 1e-6 (sliding) and 1e-9 (rolling) of k zeta_a or the limit.

mod common;
use common::*;
use std::path::{Path, PathBuf};
use std::process::Command;

const LIGGGHTS: &str = "/usr/bin/liggghts";
const K: f64 = 1e5;
const ZA: f64 = 0.01;
const MU: f64 = 1.0;
const R_EFF: f64 = 0.25;

// thermo columns of two_sphere.in
const STEP: usize = 0;
const DX: usize = 1;
const DY: usize = 2;
const FX2: usize = 3;
const FY2: usize = 4;
const TZ1: usize = 5;

#[derive(Clone, Copy, PartialEq, Debug)]
enum Code {
    Liggghts,
    LammpsSoft,
    Adhesion,
}

fn repo() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// Run two_sphere.in for one code, case and load; the thermo rows (normal: sorted by gap).
fn run(code: Code, case: &str, load: f64) -> Vec<Vec<f64>> {
    assert!(
        Path::new(LIGGGHTS).exists(),
        "{LIGGGHTS} not found: install Debian's LIGGGHTS 3.8 (`apt-get install -y liggghts`, done by scripts/setup.sh)"
    );
    let tag = format!("liggghts_{code:?}_{case}_{load}");
    let dir = scratch(&tag);
    let (exe, vars) = match code {
        Code::Liggghts => (LIGGGHTS, ["liggghts", "soft"]),
        Code::LammpsSoft => (lmp(), ["lammps", "soft"]),
        Code::Adhesion => (lmp(), ["lammps", "adhesion"]),
    };
    let log = dir.join("log.test");
    let out = Command::new(exe)
        .current_dir(repo())
        .env("OMPI_ALLOW_RUN_AS_ROOT", "1")
        .env("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1")
        .env("RAYON_NUM_THREADS", "1")
        .args(["-in", "lammps-inputs/liggghts/two_sphere.in", "-screen", "none", "-log"])
        .arg(&log)
        .args(["-var", "code", vars[0], "-var", "model", vars[1], "-var", "case", case])
        .args(["-var", "load", &load.to_string(), "-var", "k", &K.to_string(), "-var", "zeta_a", &ZA.to_string()])
        .args(["-var", "mu", &MU.to_string(), "-var", "outdir"])
        .arg(&dir)
        .output()
        .unwrap_or_else(|e| panic!("{tag}: cannot start {exe}: {e}"));
    let text = std::fs::read_to_string(&log).unwrap_or_default();
    assert!(out.status.success(), "{tag}: {exe} failed\n{}\n{text}", String::from_utf8_lossy(&out.stderr));
    let mut rows = thermo(&text);
    assert!(!rows.is_empty(), "{tag}: no thermo rows\n{text}");
    if case == "normal" {
        rows.sort_by(|a, b| a[DX].partial_cmp(&b[DX]).unwrap());
    }
    rows
}

#[test]
fn normal_force_of_liggghts_gran_plus_soft_matches_lammps_and_the_projects_contact_branch() {
    let lig = run(Code::Liggghts, "normal", 0.0);
    let soft = run(Code::LammpsSoft, "normal", 0.0);
    let adh = run(Code::Adhesion, "normal", 0.0);
    assert_eq!(lig.len(), 105);
    assert_eq!(lig.len(), soft.len());
    assert_eq!(lig.len(), adh.len());
    let fpo = K * ZA;
    let rc = 1.0 + ZA;
    let a = -K * rc * rc / std::f64::consts::PI.powi(2);
    let (mut pull_lig, mut pull_adh, mut worst_branch): (f64, f64, f64) = (0.0, 0.0, 0.0);
    let mut range_lig: f64 = 0.0;
    for ((l, s), d) in lig.iter().zip(&soft).zip(&adh) {
        let g = l[DX] - 1.0;
        assert!((s[DX] - l[DX]).abs() < 1e-12 && (d[DX] - l[DX]).abs() < 1e-12, "gaps differ");
        let r = l[DX];
        // LIGGGHTS's formula: hooke 2k delta in overlap + pair soft (A pi / rc) sin(pi r / rc)
        let want = if r < rc {
            2.0 * K * (-g).max(0.0) + a * std::f64::consts::PI / rc * (std::f64::consts::PI * r / rc).sin()
        } else {
            0.0
        };
        assert!((l[FX2] - want).abs() <= 1e-9 * fpo, "g = {g}: LIGGGHTS F = {} vs formula {want}", l[FX2]);
        assert!((l[FX2] - s[FX2]).abs() <= 1e-9 * fpo, "g = {g}: LIGGGHTS {} vs lmp_spinner soft {}", l[FX2], s[FX2]);
        if g < -1e-12 {
            // contact branch: the project's k (delta - zeta_a) plus soft's sin x vs x, x = pi (zeta_a - g) / rc
            let x = std::f64::consts::PI * (ZA - g) / rc;
            let dev = K * (ZA - g) * (1.0 - x.sin() / x);
            worst_branch = worst_branch.max((l[FX2] - d[FX2] - dev).abs() / fpo);
            assert!(
                (l[FX2] - d[FX2] - dev).abs() <= 1e-6 * fpo,
                "g = {g}: LIGGGHTS {} - adhesion.lmp {} vs sin x - x deviation {dev}",
                l[FX2],
                d[FX2]
            );
        }
        if l[FX2].abs() > 1e-9 * fpo {
            range_lig = range_lig.max(g);
        }
        pull_lig = pull_lig.max(-l[FX2]);
        pull_adh = pull_adh.max(-d[FX2]);
    }
    eprintln!(
        "normal: LIGGGHTS - adhesion.lmp in contact = sin x - x term to {worst_branch:.1e} k zeta_a; pull-off {:.6} \
         (LIGGGHTS) vs {:.6} (adhesion.lmp) k zeta_a; range {:.4} zeta_a (sampled to 0.999)",
        pull_lig / fpo,
        pull_adh / fpo,
        range_lig / ZA
    );
    assert!((pull_lig - fpo).abs() <= 1e-3 * fpo, "LIGGGHTS pull-off {pull_lig} vs k zeta_a");
    assert!((pull_adh - fpo).abs() <= 1e-6 * fpo, "adhesion.lmp pull-off {pull_adh} vs k zeta_a");
    assert!(
        (range_lig - 0.999 * ZA).abs() < 1e-12,
        "LIGGGHTS range {range_lig}: nonzero at 0.999 zeta_a, zero at 1.001"
    );
}

/// Tangential force magnitude on sphere 2 along each row, and its tangential path length.
fn sliding_curve(rows: &[Vec<f64>], delta0: f64) -> Vec<(f64, f64, f64)> {
    rows[1..]
        .iter()
        .map(|row| {
            let (dx, dy) = (row[DX], row[DY]);
            let r = (dx * dx + dy * dy).sqrt();
            let (nx, ny) = (dx / r, dy / r);
            let fn_ = row[FX2] * nx + row[FY2] * ny;
            let ft = ((row[FX2] - fn_ * nx).powi(2) + (row[FY2] - fn_ * ny).powi(2)).sqrt();
            let x0 = 1.0 - delta0;
            (x0 * (dy / x0).asinh(), ft, r)
        })
        .collect()
}

#[test]
fn sliding_in_liggghts_reaches_the_projects_coulomb_limit_mu_fn_plus_k_zeta_a_at_three_loads() {
    let fpo = K * ZA;
    for load in [0.0, 0.5, -0.5] {
        let delta0 = ZA * (1.0 + load);
        let lig = sliding_curve(&run(Code::Liggghts, "slide", load), delta0);
        let adh = sliding_curve(&run(Code::Adhesion, "slide", load), delta0);
        assert_eq!(lig.len(), adh.len());
        let (mut worst, mut slipped): (f64, bool) = (0.0, false);
        for ((xi, ft, r), (_, ft_adh, _)) in lig.iter().zip(&adh) {
            // the project's limit: mu (F_n + k zeta_a) = mu k delta with F_n = k (delta - zeta_a)
            let want = (MU * K * (1.0 - r)).min(K * xi);
            assert!((ft - want).abs() <= 1e-6 * fpo, "load {load}: LIGGGHTS F_t = {ft} vs {want}");
            worst = worst.max((ft - ft_adh).abs() / fpo);
            assert!((ft - ft_adh).abs() <= 1e-6 * fpo, "load {load}: LIGGGHTS F_t {ft} vs adhesion.lmp {ft_adh}");
            slipped |= K * xi > 1.05 * MU * K * (1.0 - r);
        }
        assert!(slipped, "load {load}: the run never reached the Coulomb limit");
        eprintln!("sliding, load {load} k zeta_a: max |F_t(LIGGGHTS) - F_t(adhesion.lmp)| = {worst:.1e} k zeta_a");
    }
}

#[test]
fn rolling_in_liggghts_epsd2_reaches_the_projects_rolling_limit_at_two_loads() {
    let w = 0.06;
    let dt = 1e-4;
    for load in [0.0, 0.5] {
        let limit = R_EFF * MU * K * ZA * (1.0 + load);
        let lig = run(Code::Liggghts, "roll", load);
        let adh = run(Code::Adhesion, "roll", load);
        assert_eq!(lig.len(), adh.len());
        let (mut worst, mut rolled): (f64, bool) = (0.0, false);
        for (l, d) in lig.iter().zip(&adh) {
            let theta = 2.0 * w * dt * l[STEP];
            let want = limit.min(K * R_EFF * R_EFF * theta);
            assert!((-l[TZ1] - want).abs() <= 1e-9 * limit, "load {load}: LIGGGHTS torque {} vs {want}", -l[TZ1]);
            worst = worst.max((l[TZ1] - d[TZ1]).abs() / limit);
            assert!((l[TZ1] - d[TZ1]).abs() <= 1e-9 * limit, "load {load}: {} vs adhesion.lmp {}", l[TZ1], d[TZ1]);
            assert!(l[FY2].abs() <= 1e-9 * K * ZA, "load {load}: rolling made a sliding force {}", l[FY2]);
            rolled |= K * R_EFF * R_EFF * theta > 1.05 * limit;
        }
        assert!(rolled, "load {load}: never reached the rolling limit");
        eprintln!("rolling, load {load} k zeta_a: max |T(LIGGGHTS) - T(adhesion.lmp)| = {worst:.1e} of the limit");
    }
}

/// A start both codes read: n x n spheres on a jittered square grid (spacing 1.15, all gaps > 0.05)
/// at z = 0.5 with pseudo-random in-plane velocities (a fixed linear congruential sequence).
fn jittered_start(path: &Path, n: usize) {
    let mut state: u64 = 12345;
    let mut uniform = move || {
        state = state.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        (state >> 11) as f64 / (1u64 << 53) as f64
    };
    let (spacing, l) = (1.15, 1.15 * n as f64);
    let mut s = format!(
        "jittered start (tests/liggghts.rs)\n\n{} atoms\n1 atom types\n\n0 {l} xlo xhi\n0 {l} ylo yhi\n0 3 zlo zhi\n\nAtoms\n\n",
        n * n
    );
    let mut vel = String::from("\nVelocities\n\n");
    for i in 0..n * n {
        let x = ((i % n) as f64 + 0.5) * spacing + 0.1 * (uniform() - 0.5);
        let y = ((i / n) as f64 + 0.5) * spacing + 0.1 * (uniform() - 0.5);
        s.push_str(&format!("{} 1 1 10 {x:.17} {y:.17} 0.5\n", i + 1));
        vel.push_str(&format!("{} {:.17} {:.17} 0 0 0 0\n", i + 1, 2.0 * (uniform() - 0.5), 2.0 * (uniform() - 0.5)));
    }
    s.push_str(&vel);
    std::fs::write(path, s).unwrap();
}

/// Kinetic energy at each thermo step of aggregate.in run by one code on a start file.
fn aggregate_ke(code: Code, start: &Path, dir: &Path, extra: &[&str]) -> Vec<f64> {
    let (exe, vars) = match code {
        Code::Liggghts => (LIGGGHTS, ["liggghts", "soft"]),
        Code::LammpsSoft => (lmp(), ["lammps", "soft"]),
        Code::Adhesion => (lmp(), ["lammps", "adhesion"]),
    };
    let log = dir.join(format!("{code:?}.log"));
    let out = Command::new(exe)
        .current_dir(repo())
        .env("RAYON_NUM_THREADS", "1")
        .args(["-in", "lammps-inputs/liggghts/aggregate.in", "-screen", "none", "-log"])
        .arg(&log)
        .args(extra)
        .args(["-var", "code", vars[0], "-var", "model", vars[1], "-var", "start"])
        .arg(start)
        .args(["-var", "outdir"])
        .arg(dir)
        .args(["-var", "tag", &format!("{code:?}"), "-var", "steps", "1000", "-var", "dump_every", "100"])
        .output()
        .unwrap_or_else(|e| panic!("cannot start {exe}: {e}"));
    let text = std::fs::read_to_string(&log).unwrap_or_default();
    assert!(out.status.success(), "{code:?} aggregate.in failed\n{}\n{text}", String::from_utf8_lossy(&out.stderr));
    thermo(&text).iter().map(|r| r[2]).collect()
}

#[test]
fn many_spheres_without_friction_follow_the_same_trajectory_in_liggghts_and_lmp_spinner() {
    // the same model (gran/granular hooke 2k + soft) and start in both codes: with mu = mu_roll = 0
    // the runs agree step for step (round-off only); with friction they part at the first contacts
    // (the codes' tangential kinematics differ at O(delta / d), docs/LIGGGHTS.md)
    let dir = scratch("liggghts_aggregate");
    let start = dir.join("start.data");
    jittered_start(&start, 12);
    let frictionless = ["-var", "mu", "0", "-var", "mu_roll", "0"];
    let lig = aggregate_ke(Code::Liggghts, &start, &dir, &frictionless);
    let lmp = aggregate_ke(Code::LammpsSoft, &start, &dir, &frictionless);
    assert_eq!(lig.len(), 11);
    assert_eq!(lig.len(), lmp.len());
    let worst = lig.iter().zip(&lmp).map(|(a, b)| (a - b).abs() / a).fold(0.0, f64::max);
    eprintln!("frictionless aggregation, 144 spheres, 1000 steps: largest relative KE difference {worst:.1e}");
    assert!(worst <= 1e-9, "LIGGGHTS {lig:?} vs lmp_spinner {lmp:?}");
    // not vacuous: with friction (mu = 1) the same start differs, so contacts did happen
    let lig_f = aggregate_ke(Code::Liggghts, &start, &dir, &[]);
    let lmp_f = aggregate_ke(Code::LammpsSoft, &start, &dir, &[]);
    let parted = lig_f.iter().zip(&lmp_f).map(|(a, b)| (a - b).abs() / a).fold(0.0, f64::max);
    eprintln!("with friction: largest relative KE difference {parted:.1e}");
    assert!(parted > 1e3 * worst.max(1e-15), "no contact with sliding in the run: {parted:e}");
}
