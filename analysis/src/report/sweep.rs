//! A sweep: a directory of run directories (each with run_info.txt). Each run gets its own report
//! in a sub-folder; the sweep figures show the final-frame network statistics, the percolation
//! time and the moduli against Re, one curve per phi.

use super::{find_dump, Figure, Index, Options};
use crate::io::dump::for_each_frame;
use crate::io::run_info::RunInfo;
use crate::network::stats;
use crate::plot::{LinePlot, Series};
use crate::table::Table;
use plotters::prelude::SeriesLabelPosition as Legend;
use std::path::{Path, PathBuf};

pub fn find_runs(dir: &Path) -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> = std::fs::read_dir(dir)
        .into_iter()
        .flatten()
        .flatten()
        .map(|e| e.path())
        .filter(|p| p.is_dir() && p.join("run_info.txt").is_file())
        .collect();
    v.sort();
    v
}

struct RunSummary {
    name: String,
    re: f64,
    phi: f64,
    last: Option<stats::FrameStats>,
    t_perc: Option<f64>,
    largest: Vec<(f64, f64)>,
    moduli: Vec<(String, f64)>,
}

pub fn report_sweep(runs: &[PathBuf], out: &Path, opts: &Options, index: &mut Index) -> Result<(), String> {
    let mut sums = Vec::new();
    for dir in runs {
        if let Some(s) = summarise_run(dir, out, opts, index)? {
            sums.push(s);
        }
    }
    let t = summary_table(&sums);
    t.save(&out.join("sweep.csv"))?;
    against_re_figures(&sums, &t, out, index)?;
    largest_fraction_figure(&sums, out, index)
}

/// The report of one run of the sweep in its sub-folder, its index line, and what the sweep
/// figures take from it; None (and a note) when its report fails.
fn summarise_run(dir: &Path, out: &Path, opts: &Options, index: &mut Index) -> Result<Option<RunSummary>, String> {
    let name = dir.file_name().map_or("run".into(), |n| n.to_string_lossy().to_string());
    let info = RunInfo::read(&dir.join("run_info.txt").to_string_lossy())?;
    let (re, phi) = (info.get_f64("Re").unwrap_or(f64::NAN), info.get_f64("phi").unwrap_or(f64::NAN));
    if !re.is_finite() || !phi.is_finite() {
        index.notes.push(format!("run {name}: run_info.txt gives no Re or phi, so it is not on the Re and phi axes"));
    }
    // Each run's own report.
    let sub = out.join(&name);
    std::fs::create_dir_all(&sub).map_err(|e| format!("cannot create {}: {e}", sub.display()))?;
    let mut sub_index = Index::default();
    if let Err(e) = super::run::report_run(dir, &sub, opts, &mut sub_index) {
        eprintln!("WARNING: run {name} left out of the sweep: {e}");
        index.notes.push(format!("run {name} left out: {e}"));
        return Ok(None);
    }
    std::fs::write(sub.join("index.md"), sub_index.markdown(&format!("Report: {}", dir.display())))
        .map_err(|e| format!("cannot write {}: {e}", sub.join("index.md").display()))?;
    let mut s = RunSummary { name: name.clone(), re, phi, last: None, t_perc: None, largest: vec![], moduli: vec![] };
    if let Some(d) = find_dump(dir) {
        read_timeline(&sub, &mut s)?;
        let mut last = None;
        for_each_frame(&d.to_string_lossy(), 1, |f| {
            last = Some(f);
            Ok(())
        })?;
        s.last = last.map(|f| stats::frame_stats(&f, opts.bond_gap));
    }
    // rheology.sh writes RUNDIR/rheology/stress.csv
    let stress = super::run::rheology_dir(dir).join("stress.csv");
    if stress.is_file() {
        let pts = crate::io::stress::read_stress(&stress.to_string_lossy())?;
        match crate::rheology::moduli(&pts, 0.01) {
            Ok(m) => s.moduli = m.into_iter().map(|(d, g, _)| (d, g)).collect(),
            Err(e) => index.notes.push(format!("run {name}: no modulus from {}: {e}", stress.display())),
        }
    }
    index.entries.push(super::Entry {
        figure: "run".into(),
        title: format!("Run {name} (Re = {re}, phi = {phi}): see {name}/index.md"),
        png: format!("{name}/largest_fraction.png"),
        csv: format!("{name}/frames.csv"),
    });
    Ok(Some(s))
}

/// N_lc / N over time and the percolation time from the run report's frames.csv in `sub`.
fn read_timeline(sub: &Path, s: &mut RunSummary) -> Result<(), String> {
    let csv = std::fs::read_to_string(sub.join("frames.csv"))
        .map_err(|e| format!("cannot read frames.csv of {}: {e}", s.name))?;
    // frames.csv: step,time,... as written by the run report.
    for (k, line) in csv.lines().enumerate().skip(1) {
        let w: Vec<&str> = line.split(',').collect();
        let bad = || format!("{}/frames.csv line {}: not a frames row: '{line}'", sub.display(), k + 1);
        let num = |i: usize| w.get(i).and_then(|v| v.parse::<f64>().ok()).ok_or_else(bad);
        let (t, lf, p) = (num(1)?, num(5)?, w.get(6).ok_or_else(bad)? == &"1");
        s.largest.push((t, lf));
        if p && s.t_perc.is_none() {
            s.t_perc = Some(t);
        }
    }
    Ok(())
}

/// sweep.csv: each run's last-frame statistics, percolation time and moduli.
fn summary_table(sums: &[RunSummary]) -> Table {
    let mut t = Table::new("run,Re,phi,mean_z,monomer_fraction,branching_fraction,cycle_rank,largest_fraction,t_percolation,G_plus_x,G_minus_x");
    let g_of =
        |s: &RunSummary, d: &str| s.moduli.iter().find(|m| m.0 == d).map_or("NA".to_string(), |m| m.1.to_string());
    for s in sums {
        let l = s.last.as_ref();
        let f = |v: Option<f64>| v.map_or("NA".to_string(), |x| x.to_string());
        t.row(&[
            &s.name,
            &s.re,
            &s.phi,
            &f(l.map(|l| l.mean_z)),
            &f(l.map(|l| l.monomer_fraction)),
            &f(l.map(|l| l.branching_fraction)),
            &f(l.map(|l| l.cycle_rank)),
            &f(l.map(|l| l.largest_fraction)),
            &f(s.t_perc),
            &g_of(s, "+x"),
            &g_of(s, "-x"),
        ]);
    }
    t
}

/// `f` of each run against its Re, one series per phi; the runs without a finite Re and phi (noted
/// when read) are on no axis.
fn by_phi(sums: &[RunSummary], f: &dyn Fn(&RunSummary) -> Option<f64>) -> Vec<Series> {
    let on_axes: Vec<&RunSummary> = sums.iter().filter(|s| s.re.is_finite() && s.phi.is_finite()).collect();
    let mut phis: Vec<f64> = on_axes.iter().map(|s| s.phi).collect();
    phis.sort_by(f64::total_cmp);
    phis.dedup();
    phis.iter()
        .map(|&phi| {
            let mut pts: Vec<(f64, f64)> =
                on_axes.iter().filter(|s| s.phi == phi).filter_map(|s| Some((s.re, f(s)?))).collect();
            pts.sort_by(|a, b| a.0.total_cmp(&b.0));
            Series::markers(format!("phi = {phi}"), pts)
        })
        .filter(|s| !s.points.is_empty())
        .collect()
}

/// The sweep's numbers against Re, one series per phi, each figure with sweep.csv beside it.
fn against_re_figures(sums: &[RunSummary], t: &Table, out: &Path, index: &mut Index) -> Result<(), String> {
    let by_phi = |f: &dyn Fn(&RunSummary) -> Option<f64>| by_phi(sums, f);
    let last = |v: fn(&stats::FrameStats) -> f64| move |s: &RunSummary| s.last.as_ref().map(v);
    let plots: Vec<(&str, &str, &str, &str, Vec<Series>)> = vec![
        ("3d inset", "Mean coordination number against Re", "sweep_mean_z", "<Z>", by_phi(&last(|l| l.mean_z))),
        (
            "3d",
            "Monomer fraction against Re",
            "sweep_monomers",
            "fraction with Z = 0",
            by_phi(&last(|l| l.monomer_fraction)),
        ),
        (
            "3d",
            "Branching-point fraction against Re",
            "sweep_branching",
            "fraction with Z >= 3",
            by_phi(&last(|l| l.branching_fraction)),
        ),
        ("4d", "Cycle rank against Re", "sweep_cycle_rank", "loops / N", by_phi(&last(|l| l.cycle_rank))),
        ("3c", "Percolation time against Re", "sweep_percolation", "t_percolation (omega t)", by_phi(&|s| s.t_perc)),
        (
            "4c",
            "Shear modulus (+x) against Re",
            "sweep_modulus",
            "G (stress units)",
            by_phi(&|s| s.moduli.iter().find(|m| m.0 == "+x").map(|m| m.1)),
        ),
    ];
    for (fig, title, stem, yl, series) in plots {
        if series.iter().all(|s| s.points.is_empty()) {
            index.notes.push(format!("{title}: no data in the runs"));
            continue;
        }
        let plot = LinePlot::new(title, "Re", yl, series).log(true, false);
        Figure { fig, stem, title }.line_plot(out, t, &plot, Legend::UpperRight, index)?;
    }
    Ok(())
}

/// N_lc / N against time for every run of the sweep (3c).
fn largest_fraction_figure(sums: &[RunSummary], out: &Path, index: &mut Index) -> Result<(), String> {
    let curves: Vec<Series> = sums
        .iter()
        .filter(|s| !s.largest.is_empty())
        .map(|s| Series::line(format!("Re = {}, phi = {}", s.re, s.phi), s.largest.clone()))
        .collect();
    if curves.is_empty() {
        return Ok(());
    }
    let mut t = Table::new("run,Re,phi,time,largest_fraction");
    for s in sums {
        for p in &s.largest {
            t.row(&[&s.name, &s.re, &s.phi, &p.0, &p.1]);
        }
    }
    let plot = LinePlot::new("Largest cluster fraction", "time (omega t)", "N_lc / N", curves);
    let f = Figure { fig: "3c", stem: "sweep_largest_fraction", title: "Largest cluster fraction for each run" };
    f.line_plot(out, &t, &plot, Legend::UpperRight, index)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn run(name: &str, re: f64, phi: f64) -> RunSummary {
        RunSummary { name: name.into(), re, phi, last: None, t_perc: Some(re), largest: vec![], moduli: vec![] }
    }

    #[test]
    fn runs_without_re_or_phi_are_on_no_axis() {
        let sums = [
            run("a", 0.1, 0.3),
            run("b", 1.0, 0.3),
            run("c", f64::NAN, 0.3),
            run("d", 0.5, f64::NAN),
            run("e", 2.0, 0.4),
        ];
        let series = by_phi(&sums, &|s| s.t_perc);
        let got: Vec<(&str, &[(f64, f64)])> = series.iter().map(|s| (s.label.as_str(), s.points.as_slice())).collect();
        assert_eq!(got, [("phi = 0.3", &[(0.1, 0.1), (1.0, 1.0)][..]), ("phi = 0.4", &[(2.0, 2.0)][..])]);
    }
}
