//! Reduced versions of the long scripts behind the paper's Fig. 1d-f, through the real inputs:
//! - lammps-inputs/single_spinner.in (what single_spinner.sh runs, in a 12 d box for 800 LB
//!   steps): the fit of alpha through the origin over three torques and the equatorial speed
//!   profile of Fig. 1d, against docs/RESULTS.md's numbers (measured at L = 16 d, 3000 LB steps);
//! - lammps-inputs/lubrication_check.in (what lubrication_check.sh runs, with fewer gaps and a
//!   shorter normal approach): lattice plus lubrication with `lubrication/tangential 0.075 0.05`
//!   against the two-sphere functions plus the single sphere's excess in the same box (the
//!   analysis of lammps-inputs/analysis/lubrication_check.py), within the README's 5% and at
//!   docs/LUBRICATION.md's deviations.
//!
//! The tolerances are from what these reduced runs measure against the documented full runs
//! (each test's comment gives the measured difference).

mod common;
use common::*;

use std::f64::consts::PI;

/// The RESULT line the inputs print at their end, as name -> number.
fn result(text: &str) -> std::collections::HashMap<String, f64> {
    let line = text.lines().find(|l| l.starts_with("RESULT ")).unwrap_or_else(|| panic!("no RESULT line in\n{text}"));
    let w: Vec<&str> = line.split_whitespace().collect();
    w[1..].chunks(2).filter_map(|p| Some((p[0].to_string(), p.get(1)?.parse().ok()?))).collect()
}

/// Run `lammps-inputs/<input>` on one rank with `vars`; its screen output.
fn run_ok(input: &str, vars: &[(&str, String)]) -> String {
    let r = run_input_on_screen(input, vars);
    assert!(r.ok, "{input} {vars:?} failed:\n{}", r.text);
    r.text
}

// ---- Fig. 1d-e: single_spinner.in ---------------------------------------------------------------

/// <|v|> / (omega d) over the fluid nodes of a slice (x,y,z,ux,uy,uz,speed,vorticity_z,
/// solid_fraction), binned by the distance r from (c, c) in bins of d / 4 from 0.5 d, and
/// interpolated linearly between the bins' middles at `at` (single_spinner.py's profile).
fn speed_profile(slice: &str, c: f64, omega: f64, at: &[f64]) -> Vec<f64> {
    let (lo, width, bins) = (0.5, 0.25, 30);
    let (mut sum, mut count) = (vec![0.0; bins], vec![0usize; bins]);
    for line in slice.lines().filter(|l| !l.starts_with('#') && !l.starts_with('x')) {
        let r: Vec<f64> = line.split(',').map(|v| v.parse().unwrap()).collect();
        let dist = (r[0] - c).hypot(r[1] - c);
        let k = ((dist - lo) / width).floor();
        if r[8] == 0.0 && k >= 0.0 && (k as usize) < bins {
            sum[k as usize] += r[3].hypot(r[4]) / omega.abs();
            count[k as usize] += 1;
        }
    }
    let mids: Vec<(f64, f64)> = (0..bins)
        .filter(|&k| count[k] > 0)
        .map(|k| (lo + (k as f64 + 0.5) * width, sum[k] / count[k] as f64))
        .collect();
    at.iter()
        .map(|&x| {
            let j = mids.iter().position(|m| m.0 > x).expect("r beyond the profile");
            let ((x0, y0), (x1, y1)) = (mids[j - 1], mids[j]);
            y0 + (y1 - y0) * (x - x0) / (x1 - x0)
        })
        .collect()
}

/// Fig. 1e and 1d through single_spinner.in at h = 3 d, L = 12 d, 8000 DEM steps (800 LB
/// steps), Ta = 0.1, 0.41, 0.8:
/// - alpha, the fit of Ta = alpha pi eta d^3 omega through the origin: measured 1.255866 here,
///   1.255816 at the documented L = 16 d, 3000 LB steps (docs/RESULTS.md: 1.2558), 6.6e-5 from
///   the documented value; tolerance 1.5e-4. Each torque's own alpha within 2e-7 of the fit
///   (measured 6e-8; docs: "linear in Ta to 1e-7").
/// - the equatorial speed <|v|>/(omega d) at Ta = 0.41 against the table of docs/RESULTS.md
///   (four decimals) at r = 1, 1.5, 2, 3, 4 d: measured within 7.6e-5 of it (the table's
///   rounding and the smaller box: 5.3e-5 at most from the L = 16 d run's own values);
///   tolerance 1.5e-4 absolute. And the decay is faster than the unbounded rotlet's r^-2: the
///   local slope between 1 and 3 d is -3.433 here and -3.408 at L = 16 d (docs/RESULTS.md: -3.4);
///   asserted between -3.5 and -3.35.
#[test]
fn single_spinner_gives_the_documented_alpha_and_speed_profile() {
    let (l, steps) = (12.0, 8000);
    let base = scratch("paper_single_spinner");
    let mut fit = (0.0, 0.0);
    let mut alphas = Vec::new();
    let mut profile = Vec::new();
    let radii = [1.0, 1.5, 2.0, 3.0, 4.0];
    for ta in [0.1, 0.41, 0.8] {
        // two levels the input makes itself (mkdir -p)
        let dir = base.join(format!("Ta{ta}")).join("run");
        let vars = [v("Ta", ta), v("h", 3), v("L", l), v("steps", steps), v("outdir", path(&dir))];
        let r = result(&run_ok("single_spinner.in", &vars));
        let omega = r["omega"];
        assert!(omega < 0.0, "the spinner turns with its torque (-z): omega = {omega}");
        alphas.push(r["alpha"]);
        fit = (fit.0 + ta * omega.abs(), fit.1 + omega * omega);
        if ta == 0.41 {
            let slice = std::fs::read_to_string(dir.join(format!("slice.{steps}.csv"))).expect("the slice");
            profile = speed_profile(&slice, l / 2.0, omega, &radii);
        }
    }
    let alpha = fit.0 / (PI * fit.1);
    println!("alpha (fit) = {alpha:.6}, each torque: {alphas:?}");
    println!("profile at r = {radii:?}: {profile:?}");
    assert!((alpha - 1.2558).abs() < 1.5e-4, "alpha {alpha:.6}, documented 1.2558 (L = 16 d)");
    for a in &alphas {
        assert!((a / alpha - 1.0).abs() < 2e-7, "not linear in Ta: alpha {a} against the fit {alpha}");
    }
    let documented = [0.0857, 0.0271, 0.0096, 0.0020, 0.0005];
    for ((r, got), want) in radii.iter().zip(&profile).zip(documented) {
        assert!((got - want).abs() < 1.5e-4, "<|v|>/(omega d) at r = {r} d: {got:.5}, documented {want}");
    }
    let slope = (profile[3] / profile[0]).ln() / 3f64.ln();
    println!("local slope between 1 and 3 d: {slope:.3}");
    assert!((-3.5..-3.35).contains(&slope), "decay slope {slope:.3} between r = 1 and 3 d (measured -3.43)");
}

// ---- Fig. 1f: lubrication_check.in ---------------------------------------------------------------

const A: f64 = 0.5;
const DT: f64 = 3.75e-4;
const U_NORMAL: f64 = 0.02;
const U_SLIDE: f64 = 0.005;
const W_SPIN: f64 = 0.04;
/// Steps of the fixed-gap runs (t = 3 d^2 / nu, as lubrication_check.sh).
const FIXED_STEPS: usize = 8000;

#[derive(Clone, Copy, Debug, PartialEq)]
enum Mode {
    Normal,
    Sliding,
    Rotation,
}

impl Mode {
    fn name(self) -> &'static str {
        match self {
            Mode::Normal => "normal",
            Mode::Sliding => "sliding",
            Mode::Rotation => "rotation",
        }
    }

    /// The Stokes scale of the load: 6 pi eta a U, or 8 pi eta a^3 W (eta = 1).
    fn stokes(self) -> f64 {
        match self {
            Mode::Normal => 6.0 * PI * A * U_NORMAL,
            Mode::Sliding => 6.0 * PI * A * U_SLIDE,
            Mode::Rotation => 8.0 * PI * A.powi(3) * W_SPIN,
        }
    }

    /// The near-contact forms X^A_11, Y^A_11, Y^C_11 (Jeffrey & Onishi 1984, Townsend 2018),
    /// xi = h / a.
    fn near(self, xi: f64) -> f64 {
        let l = (1.0 / xi).ln();
        match self {
            Mode::Normal => 1.0 / (4.0 * xi) + 9.0 / 40.0 * l + 0.9954 + 3.0 / 112.0 * xi * l,
            Mode::Sliding => l / 6.0 + 0.9983,
            Mode::Rotation => l / 5.0 + 0.7028 + 47.0 / 250.0 * xi * l,
        }
    }

    /// The far-field partial sum to (2s)^-12, s = 2 + xi (equal spheres; a lower bound).
    fn far(self, xi: f64) -> f64 {
        let c: [f64; 7] = match self {
            Mode::Normal => [1.0, 9.0, 93.0, 1197.0, 19821.0, 320173.0, 4918189.0],
            Mode::Sliding => [1.0, 2.25, 29.0625, 230.390625, 2226.62890625, 32889.478, 496731.34],
            Mode::Rotation => [1.0, 0.0, 12.0, 283.0, 2988.75, 31984.6875, 449904.55],
        };
        let t = 1.0 / (2.0 * (2.0 + xi)).powi(2);
        c.iter().rev().fold(0.0, |acc, &ck| acc * t + ck)
    }

    /// The unbounded two-sphere function: the larger of the near form and the far series.
    fn theory(self, gap: f64) -> f64 {
        self.near(gap / A).max(self.far(gap / A))
    }
}

/// The reference of lubrication_check.py at `gap`: theory plus the single sphere's excess `e`;
/// for sliding, sphere 1 ends its run 0.015 d off the line of centres, so a part
/// (0.015 / (d + h))^2 of the load is the squeeze mode's.
fn reference(mode: Mode, gap: f64, e: f64) -> f64 {
    let ny2 = match mode {
        Mode::Sliding => (U_SLIDE * FIXED_STEPS as f64 * DT / (2.0 * A + gap)).powi(2),
        _ => 0.0,
    };
    (mode.theory(gap) + e) * (1.0 - ny2) + Mode::Normal.theory(gap) * ny2
}

/// The load over its Stokes scale of a fixed-gap run (gap at the end of the run, load).
fn fixed_gap_load(mode: Mode, gap: f64, l: f64, lub: &[(&str, String)], single: bool) -> (f64, f64) {
    let mut vars = vec![
        v("mode", mode.name()),
        v("gap", gap),
        v("L", l),
        v("steps", FIXED_STEPS),
        v("every", FIXED_STEPS),
        v("single", single as u8),
        match mode {
            Mode::Sliding => v("U", U_SLIDE),
            _ => v("W", W_SPIN),
        },
    ];
    vars.extend_from_slice(lub);
    let r = result(&run_ok("lubrication_check.in", &vars));
    let load = match mode {
        Mode::Sliding => -r["fy"],
        _ => -r["tz"],
    };
    (r["gap"], load / mode.stokes())
}

/// The normal approach from `gap0` over `steps`: (gap, load / Stokes) along it, sorted by the
/// gap, the first 0.05 d (the start-up) left out.
fn approach(gap0: f64, steps: usize, l: f64, lub: &[(&str, String)], single: bool) -> Vec<(f64, f64)> {
    let mut vars = vec![
        v("mode", "normal"),
        v("U", U_NORMAL),
        v("gap", gap0),
        v("L", l),
        v("steps", steps),
        v("every", 100),
        v("single", single as u8),
    ];
    vars.extend_from_slice(lub);
    let text = run_ok("lubrication_check.in", &vars);
    let mut pts: Vec<(f64, f64)> = thermo(&text)
        .iter()
        .filter(|row| row[0] > 0.0 && row[1] < gap0 - 0.05)
        .map(|row| (row[1], -row[2] / Mode::Normal.stokes()))
        .collect();
    pts.sort_by(|a, b| a.0.total_cmp(&b.0));
    pts
}

/// Linear interpolation in ln(gap) (lubrication_check.py's `at`).
fn at_gap(pts: &[(f64, f64)], gap: f64) -> f64 {
    let j =
        pts.iter().position(|p| p.0 > gap).filter(|&j| j > 0).unwrap_or_else(|| panic!("gap {gap} outside the run"));
    let ((g0, v0), (g1, v1)) = (pts[j - 1], pts[j]);
    v0 + (v1 - v0) * (gap / g0).ln() / (g1 / g0).ln()
}

/// Paper Fig. 1f, reduced: lubrication_check.in at the documented lattice (d = 4 dx,
/// tau = 0.68, the pair mid-way between walls 8 d apart in an 8 d periodic box), with the
/// README's per-mode cutoffs `lubrication/tangential 0.075 0.05` only (the script also runs the
/// lattice alone and the paper's one cutoff): sliding and rotation at three of the script's
/// eight gaps (3e-3, 3e-2, 0.2 d), the normal approach from 0.5 d instead of 1 d (66400 steps
/// instead of 133000), read at 3e-3 to 0.2 d. Reference: the two-sphere functions plus the
/// single sphere's excess in the same box and motion (the same runs with `-var single 1`).
/// - The README's claim: every mode within 5% of the reference.
/// - docs/LUBRICATION.md's deviations (its "tangential" column, one decimal): the fixed-gap
///   runs are the script's own and come within 0.05 points of the table (its rounding),
///   tolerance 0.15 points; the shorter approach starts up later, measured 0.11 points off at
///   0.1 d (tolerance 0.3) and 0.48 points at 0.2 d, 0.3 d after its start (tolerance 1.0), 0.07
///   or less below. A 6 d box was tried and left: its excess E is not the 8 d box's (sliding
///   +2.0% at 3e-3 d, the squeeze +5.1% at 0.1 d, over the 5%).
#[test]
fn lattice_plus_lubrication_is_within_the_documented_deviation_of_the_two_sphere_functions() {
    let l = 8.0;
    let (gap0, steps) = (0.5, 66400);
    let tangential = [v("lub", 2), v("lubopt", "lubrication/tangential 0.075 0.05")];
    let bare = [v("lub", 0)];
    // (mode, gap / d, documented deviation from the reference and the tolerance, in points of %)
    let documented = [
        (Mode::Normal, 0.003, 0.0, 0.15),
        (Mode::Normal, 0.01, -0.4, 0.15),
        (Mode::Normal, 0.03, 1.8, 0.15),
        (Mode::Normal, 0.1, 4.3, 0.3),
        (Mode::Normal, 0.2, -0.5, 1.0),
        (Mode::Sliding, 0.003, 1.2, 0.15),
        (Mode::Sliding, 0.03, -0.0, 0.15),
        (Mode::Sliding, 0.2, -4.0, 0.15),
        (Mode::Rotation, 0.003, 1.0, 0.15),
        (Mode::Rotation, 0.03, -1.6, 0.15),
        (Mode::Rotation, 0.2, 0.1, 0.15),
    ];
    let single_normal = approach(gap0, steps, l, &bare, true);
    let pair_normal = approach(gap0, steps, l, &tangential, false);
    let mut excess = std::collections::HashMap::new();
    for mode in [Mode::Sliding, Mode::Rotation] {
        excess.insert(mode.name(), fixed_gap_load(mode, 1.0, l, &bare, true).1 - 1.0);
    }
    for (mode, gap, want, tol) in documented {
        let (g, load, e) = match mode {
            Mode::Normal => (gap, at_gap(&pair_normal, gap), at_gap(&single_normal, gap) - 1.0),
            _ => {
                let (g, load) = fixed_gap_load(mode, gap, l, &tangential, false);
                (g, load, excess[mode.name()])
            }
        };
        let reference = reference(mode, g, e);
        let dev = 100.0 * (load / reference - 1.0);
        println!("{:8} gap {g:.4}: load {load:.4}, reference {reference:.4} (E = {e:+.4}), {dev:+.2}% (documented {want:+.1}%)", mode.name());
        assert!(dev.abs() < 5.0, "{} at gap {g}: {dev:+.2}% from the reference (README: within 5%)", mode.name());
        assert!(
            (dev - want).abs() < tol,
            "{} at gap {g}: {dev:+.2}%, documented {want:+.1}% (tolerance {tol})",
            mode.name()
        );
    }
}
