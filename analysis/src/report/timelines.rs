//! `timelines RUNDIR...`: the gelation timelines of several runs side by side. Runs are grouped
//! into modes by run_info.txt keys (by default code, held_loads, nevery and lubrication; the
//! seed is what varies within a mode); each mode's bonds per sphere and N_lc/N against omega t
//! are averaged over its runs at equal times, drawn in one figure per quantity, and tabulated
//! once per lap with the seed-to-seed range.

use crate::io::dump::for_each_frame;
use crate::io::run_info::{RunInfo, TimeAxis};
use crate::network::stats;
use crate::plot::{line_plot_with_legend, LinePlot, Series};
use crate::table::Table;
use plotters::prelude::SeriesLabelPosition;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// The keys that name a mode unless `--group` says otherwise.
pub const DEFAULT_GROUP: &str = "code,held_loads,nevery,lubrication";

/// One frame of one run: omega t, bonds per sphere, N_lc / N, percolation.
#[derive(Clone, Copy, Debug)]
struct Point {
    time: f64,
    bonds: f64,
    largest: f64,
    percolates: bool,
}

struct Run {
    name: String,
    mode: String,
    seed: String,
    points: Vec<Point>,
}

/// The value of `key` in `info`; a run without `code` is lbspinner's.
fn value_of(info: &RunInfo, key: &str) -> String {
    match info.values.get(key) {
        Some(v) => v.clone(),
        None if key == "code" => "lbspinner".into(),
        None => "-".into(),
    }
}

fn read_run(dir: &Path, group: &[&str], bond_gap: f64) -> Result<Run, String> {
    let info = RunInfo::read(&dir.join("run_info.txt").to_string_lossy())?;
    let axis = TimeAxis::from_info(Some(&info));
    if axis.omega_dt.is_none() {
        return Err(format!("{}: run_info.txt gives no omega and dt, so no omega t", dir.display()));
    }
    let dump = super::find_dump(dir).ok_or_else(|| format!("{}: no particles.dump", dir.display()))?;
    let mut points = Vec::new();
    for_each_frame(&dump.to_string_lossy(), 1, |f| {
        let s = stats::frame_stats(&f, bond_gap);
        let n = s.n_atoms.max(1) as f64;
        points.push(Point {
            time: axis.time(s.step),
            bonds: s.n_bonds as f64 / n,
            largest: s.largest_fraction,
            percolates: s.percolates,
        });
        Ok(())
    })?;
    // "lbspinner partial nevery 10 lubrication off": the code and held loads by their values
    let mode = group
        .iter()
        .map(|&k| match k {
            "code" | "held_loads" => value_of(&info, k),
            _ => format!("{k} {}", value_of(&info, k)),
        })
        .collect::<Vec<_>>()
        .join(" ");
    let name = dir.file_name().map_or("run".into(), |n| n.to_string_lossy().to_string());
    Ok(Run { name, mode, seed: value_of(&info, "seed"), points })
}

/// Times are equal when they agree to this (omega t): runs with the same dump cadence.
fn time_key(t: f64) -> i64 {
    (t * 1e6).round() as i64
}

/// Per mode, per time: the values of its runs at that time.
type Gathered = BTreeMap<String, BTreeMap<i64, Vec<Point>>>;

fn gather(runs: &[Run]) -> Gathered {
    let mut modes: Gathered = BTreeMap::new();
    for r in runs {
        let times = modes.entry(r.mode.clone()).or_default();
        for p in &r.points {
            times.entry(time_key(p.time)).or_default().push(*p);
        }
    }
    modes
}

fn mean(v: impl Iterator<Item = f64>) -> f64 {
    let (s, n) = v.fold((0.0, 0), |(s, n), x| (s + x, n + 1));
    s / n as f64
}

fn range(v: impl Iterator<Item = f64> + Clone) -> (f64, f64) {
    (v.clone().fold(f64::INFINITY, f64::min), v.fold(f64::NEG_INFINITY, f64::max))
}

/// The markdown table of one quantity: a row per mode, a column per lap (the frame nearest to
/// omega t = 2 pi k), each cell the mean over the mode's runs and their range.
fn lap_table(modes: &Gathered, what: &str, value: fn(&Point) -> f64) -> String {
    let last = modes.values().flat_map(|t| t.keys()).max().copied().unwrap_or(0) as f64 * 1e-6;
    // every lap with a frame within 0.5 of it (the nearest is taken below)
    let laps = ((last + 0.5) / std::f64::consts::TAU).floor() as usize;
    let times: Vec<f64> = (1..=laps).map(|k| k as f64 * std::f64::consts::TAU).collect();
    let mut s = format!("| {what} \\ omega t |");
    for t in &times {
        s += &format!(" {t:.1} |");
    }
    s += "\n|---|";
    s += &"---|".repeat(times.len());
    s += "\n";
    for (mode, at) in modes {
        s += &format!("| {mode} |");
        for &t in &times {
            let nearest =
                at.iter().min_by(|a, b| (*a.0 as f64 * 1e-6 - t).abs().total_cmp(&(*b.0 as f64 * 1e-6 - t).abs()));
            match nearest {
                Some((k, pts)) if (*k as f64 * 1e-6 - t).abs() < 0.5 => {
                    let (lo, hi) = range(pts.iter().map(value));
                    let m = mean(pts.iter().map(value));
                    let perc = if pts.iter().any(|p| p.percolates) { "*" } else { "" };
                    s += &if pts.len() > 1 {
                        format!(" {m:.3} ({lo:.3}-{hi:.3}){perc} |")
                    } else {
                        format!(" {m:.3}{perc} |")
                    };
                }
                _ => s += " - |",
            }
        }
        s += "\n";
    }
    s
}

/// Compare the timelines of `runs` into `out`: timelines.csv (every frame of every run),
/// timelines_mean.csv (per mode and time), bonds_per_sphere.png, largest_fraction.png and
/// timelines.md (the per-lap tables).
pub fn compare_timelines(runs: &[PathBuf], out: &Path, bond_gap: f64, group: &str) -> Result<(), String> {
    if runs.is_empty() {
        return Err("timelines: give at least one run directory".into());
    }
    let group: Vec<&str> = group.split(',').map(str::trim).filter(|k| !k.is_empty()).collect();
    if group.is_empty() {
        return Err(format!("timelines: --group names no run_info.txt key (e.g. {DEFAULT_GROUP})"));
    }
    let runs = runs.iter().map(|d| read_run(d, &group, bond_gap)).collect::<Result<Vec<_>, _>>()?;
    std::fs::create_dir_all(out).map_err(|e| format!("cannot create {}: {e}", out.display()))?;
    let mut all = Table::new("run,mode,seed,omega_t,bonds_per_sphere,largest_fraction,percolates");
    for r in &runs {
        for p in &r.points {
            all.row(&[
                &r.name,
                &format!("\"{}\"", r.mode),
                &r.seed,
                &p.time,
                &p.bonds,
                &p.largest,
                &(p.percolates as u8),
            ]);
        }
    }
    all.save(&out.join("timelines.csv"))?;
    let modes = gather(&runs);
    let mut means = Table::new(
        "mode,omega_t,runs,bonds_per_sphere,bonds_per_sphere_min,bonds_per_sphere_max,largest_fraction,largest_fraction_min,largest_fraction_max",
    );
    let mut bonds = Vec::new();
    let mut largest = Vec::new();
    for (mode, at) in &modes {
        let (mut b, mut l) = (Vec::new(), Vec::new());
        for (k, pts) in at {
            let t = *k as f64 * 1e-6;
            let (bm, lm) = (mean(pts.iter().map(|p| p.bonds)), mean(pts.iter().map(|p| p.largest)));
            let (b0, b1) = range(pts.iter().map(|p| p.bonds));
            let (l0, l1) = range(pts.iter().map(|p| p.largest));
            means.row(&[&format!("\"{mode}\""), &t, &pts.len(), &bm, &b0, &b1, &lm, &l0, &l1]);
            b.push((t, bm));
            l.push((t, lm));
        }
        let n = at.values().map(Vec::len).max().unwrap_or(0);
        let label = format!("{mode} ({n} run{})", if n == 1 { "" } else { "s" });
        bonds.push(Series::line(label.clone(), b));
        largest.push(Series::line(label, l));
    }
    means.save(&out.join("timelines_mean.csv"))?;
    let plot = |series: Vec<Series>, ylabel: &str, stem: &str| {
        // the timelines rise to the right: the legend goes top left
        let plot = LinePlot::new(format!("{ylabel}, mean over each mode's runs"), "omega t", ylabel, series);
        line_plot_with_legend(&out.join(format!("{stem}.png")), &plot, SeriesLabelPosition::UpperLeft)
    };
    plot(bonds, "bonds per sphere", "bonds_per_sphere")?;
    plot(largest, "N_lc / N", "largest_fraction")?;
    let md = format!(
        "# Timelines\n\nMean over each mode's runs at the frame nearest each lap, the range over runs in brackets \
         (* a run percolates). Modes by {}.\n\n{}\n{}",
        group.join(", "),
        lap_table(&modes, "bonds per sphere", |p| p.bonds),
        lap_table(&modes, "N_lc/N", |p| p.largest)
    );
    std::fs::write(out.join("timelines.md"), md).map_err(|e| format!("cannot write timelines.md: {e}"))
}
