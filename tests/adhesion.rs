//! The paper's adhesion (Methods "DEM") as set by lammps-inputs/adhesion.lmp, on two spheres
//! through lmp_spinner without the fluid: the radial force across the well, the sliding force up
//! to the Coulomb limit mu (F_n + k zeta_a) at three normal loads, the rolling torque up to its
//! limit at two loads, and the pull-off force under a steady pull, each against the paper's
//! formula with a stated tolerance (see docs/ADHESION.md for the one deliberate difference: the
//! contact branch is the paper's law shifted inward by zeta_a, so a bond rests at overlap zeta_a).

mod common;
use common::*;

const D: f64 = 1.0;
const RHO_S: f64 = 10.0;
const X1: f64 = 3.0;

fn include_path() -> String {
    format!("{}/lammps-inputs/adhesion.lmp", env!("CARGO_MANIFEST_DIR"))
}

/// Two spheres of diameter 1, density 10, along x at height 0.5 (atom 1 at x = 3), the
/// adhesion with the given variables, and `rest` appended.
fn two_spheres(x2: f64, vars: &[(&str, f64)], rest: &str) -> String {
    two_spheres_at("", X1, x2, vars, rest)
}

/// The same with a `processors` line (or "") and atom 1 at x1.
fn two_spheres_at(procs: &str, x1: f64, x2: f64, vars: &[(&str, f64)], rest: &str) -> String {
    let mut s = format!(
        "units lj\natom_style sphere\natom_modify map array\nboundary p p f\ncomm_modify vel yes cutoff 1.5\n\
         {procs}\nregion box block 0 8 0 8 0 3\ncreate_box 1 box\ncreate_atoms 1 single {x1:.17} 4 0.5\n",
    );
    s.push_str(&format!("create_atoms 1 single {x2:.17} 4 0.5\nset type 1 diameter {D} density {RHO_S}\n"));
    for (name, value) in vars {
        s.push_str(&format!("variable {name} index {value:e}\n"));
    }
    s.push_str(&format!("include {}\n", include_path()));
    s.push_str(
        "compute tq all property/atom tqx tqy tqz\nvariable fx2 equal fx[2]\nvariable fy2 equal fy[2]\n\
         variable tz1 equal c_tq[1][3]\nvariable tz2 equal c_tq[2][3]\nvariable ty2 equal c_tq[2][2]\n\
         variable dx equal x[2]-x[1]\nvariable dy equal y[2]-y[1]\n\
         thermo_style custom step pe v_dx v_dy v_fx2 v_fy2 v_tz1 v_tz2 v_ty2\n\
         thermo_modify norm no format float %.17g\n",
    );
    s.push_str(rest);
    s
}

fn run(name: &str, input: &str) -> Vec<Vec<f64>> {
    run_np(name, 0, input)
}

fn run_np(name: &str, np: usize, input: &str) -> Vec<Vec<f64>> {
    let dir = scratch(name);
    let r = run_lammps(&dir, np, input, &["-screen", "none"]);
    assert!(r.ok, "{name}: lmp_spinner failed\n{}", r.text);
    let rows = thermo(&r.log);
    assert!(!rows.is_empty(), "{name}: no thermo rows\n{}", r.text);
    rows
}

// thermo columns
const PE: usize = 1;
const DX: usize = 2;
const DY: usize = 3;
const FX2: usize = 4;
const FY2: usize = 5;
const TZ1: usize = 6;
const TZ2: usize = 7;

/// The paper's net normal force on sphere 2 along n (positive: repulsive) at surface gap g.
fn paper_normal(k: f64, za: f64, g: f64) -> f64 {
    if g <= za {
        -k * g
    } else {
        0.0
    }
}

#[test]
fn radial_force_across_the_well_has_the_papers_pull_off_range_and_stiffness() {
    // non-default parameters, to check the mapping of k and zeta_a
    let (k, za) = (2e4, 0.02);
    let vars = [("k", k), ("zeta_a", za)];
    let gaps: Vec<f64> = [
        -3.0, -2.5, -2.0, -1.5, -1.0, -0.75, -0.5, -0.25, -0.01, 0.0, 0.005, 0.05, 0.25, 0.5, 0.75, 0.9, 0.999, 1.001,
        1.5, 2.0,
    ]
    .iter()
    .map(|x| x * za)
    .collect();
    let mut rest = String::new();
    for g in &gaps {
        rest.push_str(&format!("set atom 2 x {:.17}\nrun 0 post no\n", 3.0 + D + g));
    }
    let rows = run("adhesion_radial", &two_spheres(3.0 + D + 5.0 * za, &vars, &rest));
    assert_eq!(rows.len(), gaps.len());
    let fpo = k * za;
    let dzone = za / 100.0; // one table interval (adh_nout = 100) beyond contact: the step is smeared over it
    let mut max_pull: f64 = 0.0;
    let (mut worst_capture, mut worst_contact): (f64, f64) = (0.0, 0.0);
    for (g, row) in gaps.iter().zip(&rows) {
        let f = row[FX2];
        assert!((row[DX] - (D + g)).abs() < 1e-12, "separation {} vs {}", row[DX], D + g);
        max_pull = max_pull.max(-f);
        if *g > za {
            assert_eq!(f, 0.0, "g = {g}: no force beyond zeta_a");
        } else if *g > dzone {
            // capture range: the paper's -k g, to 1e-5 of the pull-off
            let want = paper_normal(k, za, *g);
            worst_capture = worst_capture.max((f - want).abs() / fpo);
            assert!((f - want).abs() <= 1e-5 * fpo, "g = {g}: F = {f} vs paper {want}");
        } else if *g > 0.0 {
            assert!(f <= -k * g && f >= -fpo, "g = {g}: F = {f} outside the smeared step [-k zeta_a, -k g]");
        } else {
            // in contact: the paper's law shifted inward by zeta_a, to 1e-6 of the pull-off
            let want = paper_normal(k, za, g + za);
            worst_contact = worst_contact.max((f - want).abs() / fpo);
            assert!((f - want).abs() <= 1e-6 * fpo, "g = {g}: F = {f} vs shifted paper {want}");
        }
    }
    eprintln!(
        "radial: largest deviation {worst_capture:.2e} k zeta_a from -k g in the capture range, \
         {worst_contact:.2e} k zeta_a from -k (g + zeta_a) in contact; F(g = zeta_a/200) = {:.4} k zeta_a",
        rows[gaps.iter().position(|g| (g / za - 0.005).abs() < 1e-9).unwrap()][FX2] / fpo
    );
    // pull-off k zeta_a (reached at contact), equilibrium at overlap zeta_a, stiffness k
    assert!((max_pull - fpo).abs() <= 1e-6 * fpo, "pull-off {max_pull} vs k zeta_a = {fpo}");
    let at = |x: f64| rows[gaps.iter().position(|g| (g / za - x).abs() < 1e-9).unwrap()].clone();
    assert!(at(-1.0)[FX2].abs() <= 1e-6 * fpo, "rest force at overlap zeta_a: {}", at(-1.0)[FX2]);
    assert!(at(-0.5)[FX2] < 0.0 && at(-1.5)[FX2] > 0.0, "not a stable rest at overlap zeta_a");
    let stiffness = (at(-2.0)[FX2] - at(-0.5)[FX2]) / (1.5 * za);
    assert!((stiffness - k).abs() <= 1e-6 * k, "contact stiffness {stiffness} vs k = {k}");
    // well depth: k zeta_a^2 here, twice the paper's U_adh = k zeta_a^2 / 2 (docs/ADHESION.md).
    // pe holds the table's part only: pair granular tallies no energy, so its k delta^2 / 2 is added.
    let u_rest = at(-1.0)[PE] + 0.5 * k * za * za;
    assert!((u_rest + k * za * za).abs() <= 1e-6 * k * za * za, "depth {u_rest} vs -k zeta_a^2");
    assert!((at(0.0)[PE] + 0.5 * k * za * za).abs() <= 1e-6 * k * za * za, "energy at contact");
}

/// Slide sphere 2 along +y at speed v past sphere 1 (at x1, held at rest) from a normal overlap
/// delta0, on np ranks (np = 2: the pair straddles the rank boundary at x = 4); thermo rows every 20 steps.
fn slide(name: &str, np: usize, x1: f64, vars: &[(&str, f64)], delta0: f64, v: f64, steps: usize) -> Vec<Vec<f64>> {
    let rest = format!("timestep 1e-4\ngroup two id 2\nfix slide two move linear 0 {v} 0\nthermo 20\nrun {steps}\n");
    let procs = if np == 2 { "processors 2 1 1" } else { "" };
    run_np(name, np, &two_spheres_at(procs, x1, x1 + D - delta0, vars, &rest))
}

/// Checks a sliding run against the paper's F_t = min[mu (F_n + k zeta_a), k xi] with F_n the net
/// normal force at the current separation; returns the largest deviation over k zeta_a.
fn check_sliding(tag: &str, rows: &[Vec<f64>], k: f64, za: f64, mu: f64, delta0: f64) -> f64 {
    let fpo = k * za;
    let x0 = D - delta0;
    let mut slipped = false;
    let mut worst: f64 = 0.0;
    for row in &rows[1..] {
        let (dx, dy) = (row[DX], row[DY]);
        let r = (dx * dx + dy * dy).sqrt();
        let (nx, ny) = (dx / r, dy / r);
        let (fx, fy) = (row[FX2], row[FY2]);
        let fn_ = fx * nx + fy * ny;
        let (tx, ty) = (fx - fn_ * nx, fy - fn_ * ny);
        let ft = (tx * tx + ty * ty).sqrt();
        assert!(ty < 0.0, "{tag}: friction does not oppose the sliding: {tx} {ty}");
        // the net normal force at this separation (contact branch k (delta - zeta_a)), and the
        // paper's limit with it
        let fn_net = k * (D - r - za);
        assert!((fn_ - fn_net).abs() <= 1e-6 * fpo, "{tag}: normal force {fn_} vs {fn_net}");
        let limit = mu * (fn_net + fpo);
        // tangential spring displacement: the tangential path length, x0 asinh(dy / x0)
        let xi = x0 * (dy / x0).asinh();
        let want = limit.min(k * xi);
        worst = worst.max((ft - want).abs() / fpo);
        assert!((ft - want).abs() <= 1e-6 * fpo, "{tag}: F_t = {ft} vs min(mu (F_n + k zeta_a), k xi) = {want}");
        slipped |= k * xi > 1.05 * limit;
    }
    assert!(slipped, "{tag}: the run never reached the Coulomb limit");
    worst
}

#[test]
fn sliding_force_rises_as_k_delta_t_up_to_mu_times_fn_plus_k_zeta_a_at_three_loads() {
    let (k, za, mu) = (5e4, 0.01, 0.6);
    let vars = [("k", k), ("zeta_a", za), ("mu", mu)];
    let fpo = k * za;
    // normal loads F_n (net, compressive positive): at rest, pressed, pulled
    for (tag, load) in [("rest", 0.0), ("pressed", 0.5 * fpo), ("pulled", -0.5 * fpo)] {
        let delta0 = za + load / k; // overlap under this load (the contact branch F = k (delta - zeta_a))
        let v: f64 = 0.05;
        let steps = ((2.5 * mu * (load + fpo) / k) / (v * 1e-4)).ceil() as usize;
        let rows = slide(&format!("adhesion_slide_{tag}"), 0, X1, &vars, delta0, v, steps);
        let worst = check_sliding(tag, &rows, k, za, mu, delta0);
        eprintln!("sliding {tag}: largest |F_t - paper| = {worst:.2e} k zeta_a");
    }
}

#[test]
fn sliding_across_the_rank_boundary_on_two_ranks_matches_one_rank() {
    let (k, za, mu): (f64, f64, f64) = (1e5, 0.01, 1.0);
    let vars = [("k", k), ("zeta_a", za), ("mu", mu)];
    let delta0 = za;
    let steps = ((2.5 * mu * za) / (0.05 * 1e-4_f64)).ceil() as usize;
    let one = slide("adhesion_slide_np1", 0, 3.5, &vars, delta0, 0.05, steps);
    let two = slide("adhesion_slide_np2", 2, 3.5, &vars, delta0, 0.05, steps);
    assert_eq!(one.len(), two.len());
    for (a, b) in one.iter().zip(&two) {
        for (x, y) in a.iter().zip(b) {
            assert!((x - y).abs() <= 1e-9 * (k * za), "1 rank {a:?} vs 2 ranks {b:?}");
        }
    }
    check_sliding("two ranks", &two, k, za, mu, delta0);
}

#[test]
fn rolling_torque_rises_as_k_reff_squared_theta_up_to_reff_mu_roll_times_fn_plus_k_zeta_a() {
    let (k, za, mu, mu_roll) = (5e4, 0.01, 0.6, 0.3);
    let vars = [("k", k), ("zeta_a", za), ("mu", mu), ("mu_roll", mu_roll)];
    let fpo = k * za;
    let reff = D / 4.0;
    for (tag, load) in [("rest", 0.0), ("pressed", 0.5 * fpo)] {
        let delta0 = za + load / k;
        let limit = reff * mu_roll * (load + fpo); // torque limit
                                                   // rotate the spheres about z in opposite senses: relative rolling, no sliding
        let w = 0.06;
        let dt = 1e-4;
        let theta_c = limit / (k * reff * reff);
        let steps = ((2.5 * theta_c / (2.0 * w)) / dt).ceil() as usize;
        let period = 2.0 * std::f64::consts::PI / w;
        let x2 = 3.0 + D - delta0;
        let rest = format!(
            "timestep {dt}\ngroup one id 1\ngroup two id 2\n\
             fix spin1 one move rotate 3 4 0.5 0 0 1 {period:.17}\n\
             fix spin2 two move rotate {x2:.17} 4 0.5 0 0 -1 {period:.17}\nthermo 20\nrun {steps}\n"
        );
        let rows = run(&format!("adhesion_roll_{tag}"), &two_spheres(x2, &vars, &rest));
        let mut rolled = false;
        let mut worst: f64 = 0.0;
        for row in &rows[1..] {
            let theta = 2.0 * w * dt * row[0]; // relative rolling angle
            let want = limit.min(k * reff * reff * theta);
            let (t1, t2) = (row[TZ1], row[TZ2]);
            assert!(t1 < 0.0 && t2 > 0.0, "{tag}: rolling torques do not oppose the rolling: {t1} {t2}");
            assert!((t1 + t2).abs() <= 1e-9 * limit, "{tag}: torques not equal and opposite: {t1} {t2}");
            worst = worst.max((-t1 - want).abs() / limit);
            assert!(
                (-t1 - want).abs() <= 1e-6 * limit,
                "{tag}: torque {t1} vs -min(R mu_r (F_n + k za), k R^2 theta) = {want}"
            );
            assert!(row[FY2].abs() <= 1e-9 * fpo, "{tag}: rolling made a sliding force {}", row[FY2]);
            rolled |= k * reff * reff * theta > 1.05 * limit;
        }
        assert!(rolled, "{tag}: the run never reached the rolling limit");
        eprintln!("rolling {tag}: largest |T - paper| = {worst:.2e} of the limit");
    }
}

#[test]
fn a_steady_pull_below_k_zeta_a_holds_the_bond_and_one_above_breaks_it() {
    let (k, za) = (1e4, 0.01);
    let vars = [("k", k), ("zeta_a", za)];
    let fpo = k * za;
    for (frac, holds) in [(0.97, true), (1.03, false)] {
        let pull = frac * fpo;
        // start at rest in the bond, damp the motion, pull the spheres apart along x with a force
        // ramped up over 10000 steps (a sudden step would overshoot the static extension), then held
        let rest = format!(
            "timestep 1e-4\nfix nve all nve/sphere\nfix damp all viscous 300\n\
             group one id 1\ngroup two id 2\nvariable pull equal {pull:.17}*(step/10000*(step<10000)+(step>=10000))\nvariable push equal -v_pull\n\
             fix pull1 one addforce v_push 0 0\nfix pull2 two addforce v_pull 0 0\n\
             fix plane all setforce NULL 0 0\nthermo 1000\nrun 20000\n"
        );
        let rows = run(&format!("adhesion_pull_{frac}"), &two_spheres(3.0 + D - za, &vars, &rest));
        let g = rows.last().unwrap()[DX] - D;
        if holds {
            // held at the shifted branch: F = k (delta - zeta_a) = -pull
            let want = -(za - pull / k);
            assert!((g - want).abs() <= 1e-3 * za, "pull {frac} k zeta_a: gap {g} vs {want}");
        } else {
            assert!(g > 2.0 * za, "pull {frac} k zeta_a: still bonded at gap {g}");
        }
    }
}

#[test]
fn a_pair_pushed_through_the_lubrication_barrier_bonds_and_stays_at_overlap_zeta_a() {
    // With lubrication (model drag 0 0: no fluid, only the pair corrections, the gap held at
    // 1e-3 below it) a push of 1 (of the order of the active loads T_a / d) brings sphere 2 from a
    // gap of 0.05 into the well; once the push is removed the pair rests at overlap zeta_a.
    let (k, za) = (1e5, 0.01);
    let vars = [("k", k), ("zeta_a", za)];
    let rest = "timestep 1e-4\nfix nve all nve/sphere\n\
                fix hydro all lb/spinner dx 0.25 density 1.0 viscosity 1.0 model drag 0 0 lubrication 0.001 0.25\n\
                group two id 2\nfix push two addforce -1 0 0\nfix plane all setforce NULL 0 0\n\
                thermo 1000\nrun 40000\nunfix push\nrun 20000\n";
    let rows = run("adhesion_lubricated_capture", &two_spheres(X1 + D + 0.05, &vars, rest));
    let g = rows.last().unwrap()[DX] - D;
    eprintln!("lubricated capture: final gap {g:.6e} (want -zeta_a = {:.1e})", -za);
    assert!((g + za).abs() <= 1e-3 * za, "final gap {g} vs -zeta_a");
}

#[test]
fn bad_adhesion_variables_stop_the_run_with_a_message_naming_them() {
    for (name, value, named) in
        [("zeta_a", -0.01, "zeta_a = -1e-2"), ("k", 0.0, "k = 0e0"), ("adh_shift", 2.0, "adh_shift = 2e0")]
    {
        let dir = scratch(&format!("adhesion_bad_{name}"));
        let input = two_spheres(X1 + D, &[(name, value)], "run 0\n");
        let r = run_lammps(&dir, 0, &input, &[]);
        assert!(!r.ok, "{name} = {value}: the run went on");
        assert!(
            r.stdout.contains("ERROR: lammps-inputs/adhesion.lmp") && r.stdout.contains(named),
            "{name} = {value}: no message naming it\n{}",
            r.stdout
        );
    }
}
