//! The single-sphere checks of Fig. 1, from the runs of lammps-inputs/single_spinner.sh
//! (`<dir>/Ta<T>_h<H>/log.lammps` and `slice.<step>.csv`) and lubrication_check.sh
//! (`<dir>/{normal,sliding,rotation}_<variant>[_gap<g>].log`, `single_<mode>.log`).
//! Lengths in d = 1, viscosity eta = 1 (the inputs' values).

use super::{Figure, Index};
use crate::io::lammps_log::Log;
use crate::plot::{LinePlot, Series};
use crate::table::Table;
use plotters::prelude::SeriesLabelPosition as Legend;
use std::f64::consts::PI;
use std::path::{Path, PathBuf};

const ETA: f64 = 1.0;
const D: f64 = 1.0;

/// A single-spinner run: torque, wall gap, steady spin and its last fluid slice.
#[derive(Clone, Debug)]
pub struct SpinnerRun {
    pub name: String,
    pub ta: f64,
    pub h: f64,
    pub omega: f64,
    pub slice: Option<PathBuf>,
}

fn subdirs(dir: &Path) -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> =
        std::fs::read_dir(dir).into_iter().flatten().flatten().map(|e| e.path()).filter(|p| p.is_dir()).collect();
    v.sort();
    v
}

/// `Ta0.41_h3` -> (0.41, 3).
fn parse_name(name: &str) -> Option<(f64, f64)> {
    let (t, h) = name.strip_prefix("Ta")?.split_once("_h")?;
    Some((t.parse().ok()?, h.parse().ok()?))
}

/// The folder of single-spinner runs: `root` or `root/single_spinner`, if it holds `Ta*_h*/log.lammps`.
pub fn find_single_spinner(root: &Path) -> Option<PathBuf> {
    [root.to_path_buf(), root.join("single_spinner")].into_iter().find(|d| {
        subdirs(d).iter().any(|s| {
            s.join("log.lammps").is_file() && parse_name(&s.file_name().unwrap_or_default().to_string_lossy()).is_some()
        })
    })
}

/// Ta, h and omega from the RESULT line, else Ta and h from the folder name and omega from the
/// last row of the thermo table (`v_omega`).
pub fn read_spinner_run(dir: &Path) -> Result<SpinnerRun, String> {
    let name = dir.file_name().unwrap_or_default().to_string_lossy().to_string();
    let logp = dir.join("log.lammps");
    let log = Log::read(&logp.to_string_lossy())?;
    let named = parse_name(&name);
    let ta = log.result("Ta").or(named.map(|n| n.0));
    let h = log.result("h").or(named.map(|n| n.1));
    let omega = log.result("omega").or_else(|| log.last_thermo("v_omega"));
    let (Some(ta), Some(h), Some(omega)) = (ta, h, omega) else {
        return Err(format!(
            "{}: no RESULT line (Ta, h, omega) and no thermo column v_omega with the folder named Ta<T>_h<H>",
            logp.display()
        ));
    };
    let slice = super::find_slices(dir).pop().map(|s| s.1);
    Ok(SpinnerRun { name, ta, h, omega, slice })
}

/// alpha of Ta = alpha pi eta d^3 omega, least squares through the origin.
pub fn fit_alpha(runs: &[&SpinnerRun]) -> f64 {
    let num: f64 = runs.iter().map(|r| r.ta * r.omega.abs()).sum();
    let den: f64 = runs.iter().map(|r| r.omega * r.omega).sum();
    num / (PI * ETA * D.powi(3) * den)
}

/// <|u|> / (|omega| d) over fluid nodes (solid fraction 0) in rings of width `w` from r = 0.5 d
/// to `rmax`, about the centre of the slice.
pub fn speed_profile(s: &crate::io::slice::Slice, omega: f64, w: f64, rmax: f64) -> Vec<(f64, f64)> {
    let c = [s.origin[0] + 0.5 * (s.nx - 1) as f64 * s.dx, s.origin[1] + 0.5 * (s.ny - 1) as f64 * s.dx];
    let nb = ((rmax - 0.5 * D) / w).round().max(1.0) as usize;
    let mut sum = vec![0.0; nb];
    let mut cnt = vec![0usize; nb];
    for (i, u) in s.u.iter().enumerate() {
        if s.solid_fraction[i] != 0.0 {
            continue;
        }
        let x = s.origin[0] + (i % s.nx) as f64 * s.dx - c[0];
        let y = s.origin[1] + (i / s.nx) as f64 * s.dx - c[1];
        let r = (x * x + y * y).sqrt() / D;
        let b = ((r - 0.5) / w).floor();
        if b >= 0.0 && (b as usize) < nb {
            sum[b as usize] += (u[0] * u[0] + u[1] * u[1]).sqrt() / (omega.abs() * D);
            cnt[b as usize] += 1;
        }
    }
    (0..nb).filter(|&b| cnt[b] > 0).map(|b| (0.5 + (b as f64 + 0.5) * w, sum[b] / cnt[b] as f64)).collect()
}

pub fn single_spinner_figures(dir: &Path, out: &Path, index: &mut Index) -> Result<(), String> {
    let runs: Vec<SpinnerRun> = subdirs(dir)
        .iter()
        .filter(|s| s.join("log.lammps").is_file())
        .map(|s| read_spinner_run(s))
        .collect::<Result<_, _>>()?;
    alpha_figure(&runs, out, index)?;
    speed_profile_figure(dir, &runs, out, index)
}

/// Fig. 1e: Ta against omega at h = 3 d (every h when there is no h = 3 run), and alpha's fit.
fn alpha_figure(runs: &[SpinnerRun], out: &Path, index: &mut Index) -> Result<(), String> {
    let h3: Vec<&SpinnerRun> = runs.iter().filter(|r| (r.h - 3.0).abs() < 1e-9).collect();
    let fit_runs = if h3.is_empty() { runs.iter().collect() } else { h3 };
    let alpha = fit_alpha(&fit_runs);
    let mut t = Table::new("run,Ta,h,omega,alpha_single,alpha_fit");
    for r in runs {
        t.row(&[&r.name, &r.ta, &r.h, &r.omega.abs(), &(r.ta / (PI * ETA * D.powi(3) * r.omega.abs())), &alpha]);
    }
    let wmax = fit_runs.iter().map(|r| r.omega.abs()).fold(0.0, f64::max) * 1.1;
    let line = |a: f64| vec![(0.0, 0.0), (wmax, a * PI * ETA * D.powi(3) * wmax)];
    let hs = if fit_runs.iter().all(|r| (r.h - 3.0).abs() < 1e-9) { "h = 3 d".to_string() } else { "all h".into() };
    let series = vec![
        Series::guide("paper alpha = 1.31", line(1.31)),
        Series::line(format!("fit: alpha = {alpha:.3}"), line(alpha)),
        Series::markers("LB", fit_runs.iter().map(|r| (r.omega.abs(), r.ta)).collect()),
    ];
    let plot = LinePlot::new(
        format!("Single spinner: Ta against omega ({hs})"),
        "omega (1/time)",
        "active torque Ta (eta d^3 / time)",
        series,
    );
    let title = format!("Single spinner: Ta = alpha pi eta d^3 omega, alpha = {alpha:.3}");
    Figure { fig: "1e", stem: "alpha_fit", title: &title }.line_plot(out, &t, &plot, Legend::UpperRight, index)
}

/// Fig. 1d: the equatorial speed profile, one run per h (Ta nearest 0.41).
fn speed_profile_figure(dir: &Path, runs: &[SpinnerRun], out: &Path, index: &mut Index) -> Result<(), String> {
    let mut hs: Vec<f64> = runs.iter().filter(|r| r.slice.is_some()).map(|r| r.h).collect();
    hs.sort_by(f64::total_cmp);
    hs.dedup();
    if hs.is_empty() {
        index.notes.push(format!(
            "{}: no slice.<step>.csv in the single-spinner runs: no speed profile (Fig. 1d)",
            dir.display()
        ));
        return Ok(());
    }
    let mut t = Table::new("h,Ta,r_over_d,speed_over_omega_d,unbounded_0.125_r^-2");
    let mut s = Vec::new();
    let mut rmax_all: f64 = 1.0;
    for h in hs {
        let r = runs
            .iter()
            .filter(|r| r.h == h && r.slice.is_some())
            .min_by(|a, b| (a.ta - 0.41).abs().total_cmp(&(b.ta - 0.41).abs()))
            .expect("a run with this h");
        let sl = crate::io::slice::read_slice(&r.slice.as_ref().expect("slice").to_string_lossy())?;
        let rmax = 0.5 * (sl.nx.min(sl.ny) as f64 * sl.dx) / D;
        rmax_all = rmax_all.max(rmax);
        let p = speed_profile(&sl, r.omega, 0.25, rmax);
        for &(rr, v) in &p {
            t.row(&[&h, &r.ta, &rr, &v, &(0.125 / (rr * rr))]);
        }
        s.push(Series::line(format!("h = {h} d (Ta = {})", r.ta), p));
    }
    let guide: Vec<(f64, f64)> =
        (0..50).map(|k| 0.6 * (rmax_all / 0.6).powf(k as f64 / 49.0)).map(|r| (r, 0.125 / (r * r))).collect();
    s.push(Series::guide("unbounded rotlet 0.125 (r/d)^-2", guide));
    let plot =
        LinePlot::new("Equatorial fluid speed around a single spinner (z = 0.5 d)", "r / d", "<|v|> / (omega d)", s)
            .log(true, true);
    let f = Figure { fig: "1d", stem: "speed_profile", title: "Single spinner: equatorial speed profile" };
    f.line_plot(out, &t, &plot, Legend::UpperRight, index)
}

// ---------------------------------------------------------------- lubrication (Fig. 1f)

/// lubrication_check.sh's drive: a = d/2, normal approach U, sliding U, spin W.
const A: f64 = 0.5;
const MODES: [&str; 3] = ["normal", "sliding", "rotation"];

/// Stokes scale of the load: 6 pi eta a U (forces) or 8 pi eta a^3 W (torque).
pub fn stokes_scale(mode: &str) -> f64 {
    match mode {
        "normal" => 6.0 * PI * ETA * A * 0.02,
        "sliding" => 6.0 * PI * ETA * A * 0.005,
        _ => 8.0 * PI * ETA * A.powi(3) * 0.04,
    }
}

/// Near-contact resistance of two equal spheres (Jeffrey & Onishi 1984, Townsend 2018), xi = h/a:
/// X^A_11 (normal), Y^A_11 (sliding), Y^C_11 (rotation).
pub fn near_contact(mode: &str, xi: f64) -> f64 {
    let l = (1.0 / xi).ln();
    match mode {
        "normal" => 1.0 / (4.0 * xi) + 9.0 / 40.0 * l + 0.9954 + 3.0 / 112.0 * xi * l,
        "sliding" => l / 6.0 + 0.9983,
        _ => l / 5.0 + 0.7028 + 47.0 / 250.0 * xi * l,
    }
}

/// The far-field series of the same functions to (2 s)^-12, s = 2 + xi (a lower bound).
pub fn far_field(mode: &str, xi: f64) -> f64 {
    let c: [f64; 7] = match mode {
        "normal" => [1.0, 9.0, 93.0, 1197.0, 19821.0, 320173.0, 4918189.0],
        "sliding" => [1.0, 2.25, 29.0625, 230.390625, 2226.62890625, 32889.478, 496731.34],
        _ => [1.0, 0.0, 12.0, 283.0, 2988.75, 31984.6875, 449904.55],
    };
    let t = 1.0 / (2.0 * (2.0 + xi)).powi(2);
    c.iter().enumerate().map(|(k, c)| c * t.powi(k as i32)).sum()
}

/// The unbounded two-sphere estimate: the larger of the near-contact form and the far series.
pub fn theory(mode: &str, gap: f64) -> f64 {
    near_contact(mode, gap / A).max(far_field(mode, gap / A))
}

/// (gap, load / Stokes scale) of one run: the normal approach along its thermo table (the first
/// 0.05 d skipped, sorted by gap), or the RESULT line of a fixed-gap run (else its last thermo row).
pub fn load_curve(path: &Path, mode: &str) -> Result<Vec<(f64, f64)>, String> {
    let log = Log::read(&path.to_string_lossy())?;
    let scale = stokes_scale(mode);
    if mode == "normal" {
        let mut rows: Vec<(f64, f64)> = log.thermo_pairs("v_g", "v_fx");
        let steps = log.thermo_pairs("Step", "v_g");
        rows = rows.into_iter().zip(steps).filter(|(_, s)| s.0 > 0.0).map(|(r, _)| r).collect();
        let Some(g0) = rows.first().map(|r| r.0) else {
            return Err(format!("{}: no thermo rows with columns v_g v_fx after step 0", path.display()));
        };
        let mut v: Vec<(f64, f64)> =
            rows.into_iter().filter(|r| r.0 < g0 - 0.05).map(|r| (r.0, -r.1 / scale)).collect();
        v.sort_by(|a, b| a.0.total_cmp(&b.0));
        return Ok(v);
    }
    let key = if mode == "sliding" { "fy" } else { "tz" };
    let gap = log.result("gap").or_else(|| log.last_thermo("v_g"));
    let load = log.result(key).or_else(|| log.last_thermo(&format!("v_{key}")));
    match (gap, load) {
        (Some(g), Some(f)) => Ok(vec![(g, -f / scale)]),
        _ => Err(format!("{}: no RESULT line with gap and {key}, and no thermo columns v_g v_{key}", path.display())),
    }
}

/// The folder of the lubrication check: `root` or `root/lubrication_check`.
pub fn find_lubrication(root: &Path) -> Option<PathBuf> {
    [root.to_path_buf(), root.join("lubrication_check")].into_iter().find(|d| !lubrication_runs(d).is_empty())
}

/// (mode, variant, log) of every pair run (single-sphere runs left out).
fn lubrication_runs(dir: &Path) -> Vec<(String, String, PathBuf)> {
    let mut v = Vec::new();
    for e in std::fs::read_dir(dir).into_iter().flatten().flatten() {
        let name = e.file_name().to_string_lossy().to_string();
        let Some(stem) = name.strip_suffix(".log") else { continue };
        for m in MODES {
            let Some(rest) = stem.strip_prefix(&format!("{m}_")) else { continue };
            let variant = if m == "normal" { Some(rest) } else { rest.rsplit_once("_gap").map(|(a, _)| a) };
            if let Some(var) = variant.filter(|v| !v.is_empty()) {
                v.push((m.to_string(), var.to_string(), e.path()));
            }
        }
    }
    v.sort();
    v
}

/// The single sphere's excess over Stokes in the same box (single_<mode>.log): a function of the
/// gap for the normal approach, a constant otherwise; None without that run.
fn box_excess(dir: &Path, mode: &str) -> Result<Option<Vec<(f64, f64)>>, String> {
    let p = dir.join(format!("single_{mode}.log"));
    if !p.is_file() {
        return Ok(None);
    }
    Ok(Some(load_curve(&p, mode)?.into_iter().map(|(g, v)| (g, v - 1.0)).collect()))
}

/// Sliding: at the end of a run (8000 steps of 3.75e-4 at U) sphere 1 is 0.015 d off the line
/// of centres it started on, so a fraction n_y^2 = (0.015 / (d + gap))^2 of its velocity
/// squeezes the gap. Zero for the other modes.
pub fn squeeze_fraction(mode: &str, gap: f64) -> f64 {
    if mode == "sliding" {
        (0.005 * 8000.0 * 3.75e-4 / (2.0 * A + gap)).powi(2)
    } else {
        0.0
    }
}

/// The reference in the run's geometry: the unbounded theory plus the single sphere's excess
/// `e` over Stokes in the same box (and, sliding, the squeeze part of the motion).
pub fn reference(mode: &str, gap: f64, e: f64) -> f64 {
    let n2 = squeeze_fraction(mode, gap);
    (theory(mode, gap) + e) * (1.0 - n2) + theory("normal", gap) * n2
}

fn interp(curve: &[(f64, f64)], x: f64) -> f64 {
    if curve.len() == 1 {
        return curve[0].1;
    }
    let k = curve.partition_point(|p| p.0 < x).clamp(1, curve.len() - 1);
    let (a, b) = (curve[k - 1], curve[k]);
    let t = ((x - a.0) / (b.0 - a.0)).clamp(0.0, 1.0);
    a.1 + t * (b.1 - a.1)
}

pub fn lubrication_figures(dir: &Path, out: &Path, index: &mut Index) -> Result<(), String> {
    let runs = lubrication_runs(dir);
    for m in MODES {
        let mine: Vec<&(String, String, PathBuf)> = runs.iter().filter(|r| r.0 == m).collect();
        if mine.is_empty() {
            index.notes.push(format!("{}: no {m}_*.log: no {m} panel of Fig. 1f", dir.display()));
            continue;
        }
        lubrication_figure(dir, m, &mine, out, index)?;
    }
    Ok(())
}

/// One panel of Fig. 1f: the load of each variant of mode `m` against the gap, with the theory.
fn lubrication_figure(
    dir: &Path,
    m: &str,
    mine: &[&(String, String, PathBuf)],
    out: &Path,
    index: &mut Index,
) -> Result<(), String> {
    let mut variants: Vec<&str> = mine.iter().map(|r| r.1.as_str()).collect();
    variants.dedup();
    let excess = box_excess(dir, m)?;
    let mut t = Table::new("mode,run,gap_over_d,load_over_stokes,theory,box_excess,reference");
    let mut s = Vec::new();
    let (mut gmin, mut gmax) = (f64::INFINITY, 0.0f64);
    for var in variants {
        let mut pts = Vec::new();
        for r in mine.iter().filter(|r| r.1 == var) {
            pts.extend(load_curve(&r.2, m)?);
        }
        pts.sort_by(|a, b| a.0.total_cmp(&b.0));
        for &(g, v) in &pts {
            let th = theory(m, g);
            let (e, rf) = match &excess {
                Some(c) => {
                    let e = interp(c, g);
                    (e.to_string(), reference(m, g, e).to_string())
                }
                None => (String::new(), String::new()),
            };
            t.row(&[&m, &var, &g, &v, &th, &e, &rf]);
            gmin = gmin.min(g);
            gmax = gmax.max(g);
        }
        let label = match var {
            "lub0" => "LB only".to_string(),
            "lub1" => "LB + corrections (one cutoff dx)".to_string(),
            v => format!("LB + corrections ({v})"),
        };
        let pts: Vec<(f64, f64)> = pts.into_iter().map(|(g, v)| (g, v.abs())).collect();
        s.push(if m == "normal" { Series::line(label, pts) } else { Series::markers(label, pts) });
    }
    let (g0, g1) = ((gmin * 0.8).max(1e-4), (gmax * 1.25).max(gmin * 2.0));
    let grid: Vec<f64> = (0..100).map(|k| g0 * (g1 / g0).powf(k as f64 / 99.0)).collect();
    s.push(Series::guide(
        "theory: max(near-contact, far series), unbounded",
        grid.iter().map(|&g| (g, theory(m, g))).collect(),
    ));
    if let Some(c) = &excess {
        s.push(Series::line(
            "theory + single-sphere excess (same box)",
            grid.iter().map(|&g| (g, reference(m, g, interp(c, g)))).collect(),
        ));
    }
    let what = match m {
        "normal" => "normal approach: F / (6 pi eta a U)",
        "sliding" => "sliding: F / (6 pi eta a U)",
        _ => "rotation: T / (8 pi eta a^3 W)",
    };
    let plot = LinePlot::new(format!("Two spheres, {m}: load against gap"), "surface gap / d", what, s).log(true, true);
    let (stem, title) = (
        format!("lubrication_{m}"),
        format!("Lubrication check, {m} mode: load over the Stokes scale against the gap"),
    );
    Figure { fig: "1f", stem: &stem, title: &title }.line_plot(out, &t, &plot, Legend::UpperRight, index)
}
