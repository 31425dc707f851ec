//! `report RUNDIR`: find what a run directory holds (particles.dump[.gz], slice.<step>.csv,
//! run_info.txt, stress.csv) and draw every figure it allows, each PNG with its numbers as CSV
//! beside it, listed in index.md. A directory of run directories is a sweep: the Re and phi
//! dependences are drawn as well.

pub mod calibration;
pub mod force_chains;
pub mod reproduction;
mod run;
mod sweep;
pub mod tau_scan;
pub mod timelines;

use crate::plot::{line_plot_with_legend, LinePlot};
use crate::table::Table;
use plotters::prelude::SeriesLabelPosition;
use std::path::{Path, PathBuf};

#[derive(Clone, Debug)]
pub struct Options {
    pub bond_gap: f64,
    /// Number of frames shown in the evolution figures and snapshots.
    pub snapshots: usize,
}

/// One figure of the report.
pub struct Entry {
    pub figure: String,
    pub title: String,
    pub png: String,
    pub csv: String,
}

/// What a report wrote: its figures and the notes on what could not be drawn.
#[derive(Default)]
pub struct Index {
    pub entries: Vec<Entry>,
    pub notes: Vec<String>,
}

impl Index {
    pub fn add(&mut self, figure: &str, title: &str, stem: &str) {
        self.entries.push(Entry {
            figure: figure.into(),
            title: title.into(),
            png: format!("{stem}.png"),
            csv: format!("{stem}.csv"),
        });
    }
    fn markdown(&self, title: &str) -> String {
        let mut s = format!("# {title}\n\nEach figure's numbers are in the CSV file beside its PNG.\n\n");
        for e in &self.entries {
            s += &format!(
                "## {} ({})\n\n![{}]({})\n\nData: [{}]({})\n\n",
                e.title, e.figure, e.title, e.png, e.csv, e.csv
            );
        }
        if !self.notes.is_empty() {
            s += "## Not drawn\n\n";
            for n in &self.notes {
                s += &format!("- {n}\n");
            }
        }
        s
    }
}

/// One figure of the report as it is listed in index.md: its panel in the paper, the stem of its
/// files (STEM.png, STEM.csv) and its title.
pub struct Figure<'a> {
    pub fig: &'a str,
    pub stem: &'a str,
    pub title: &'a str,
}

impl Figure<'_> {
    /// The figure's numbers as STEM.csv, the PNG drawn by `draw` as STEM.png, and its index line.
    pub fn write(
        &self,
        out: &Path,
        csv: &str,
        index: &mut Index,
        draw: impl FnOnce(&Path) -> Result<(), String>,
    ) -> Result<(), String> {
        let path = out.join(format!("{}.csv", self.stem));
        std::fs::write(&path, csv).map_err(|e| format!("cannot write {}: {e}", path.display()))?;
        draw(&out.join(format!("{}.png", self.stem)))?;
        index.add(self.fig, self.title, self.stem);
        Ok(())
    }

    /// `write` with a line plot, its legend at `legend`.
    pub fn line_plot(
        &self,
        out: &Path,
        table: &Table,
        plot: &LinePlot,
        legend: SeriesLabelPosition,
        index: &mut Index,
    ) -> Result<(), String> {
        self.write(out, &table.text, index, |png| line_plot_with_legend(png, plot, legend))
    }
}

/// The dump of a run directory, if it has one.
pub fn find_dump(dir: &Path) -> Option<PathBuf> {
    ["particles.dump", "particles.dump.gz"].iter().map(|n| dir.join(n)).find(|p| p.is_file())
}

/// The slices of a run directory, sorted by step.
pub fn find_slices(dir: &Path) -> Vec<(i64, PathBuf)> {
    let mut v: Vec<(i64, PathBuf)> = std::fs::read_dir(dir)
        .into_iter()
        .flatten()
        .flatten()
        .filter_map(|e| {
            let name = e.file_name().to_string_lossy().to_string();
            let step = name.strip_prefix("slice.")?.strip_suffix(".csv")?.parse().ok()?;
            Some((step, e.path()))
        })
        .collect();
    v.sort();
    v
}

/// The runs of a sweep grouped by mode (held loads partial, whole, the colloidal gel) and Re:
/// the paper's figures with the groups overlaid, and comparison.md.
fn comparison(runs: &[PathBuf], out: &Path, opts: &Options, index: &mut Index) -> Result<(), String> {
    let mut data = Vec::new();
    for d in runs {
        match reproduction::read(d, opts.bond_gap) {
            Ok(r) => data.push(r),
            Err(e) => index.notes.push(format!("{} left out of comparison.md: {e}", d.display())),
        }
    }
    if data.is_empty() {
        return Ok(());
    }
    let groups = reproduction::group(&data);
    reproduction::draw(&groups, out, index)?;
    let path = out.join("comparison.md");
    std::fs::write(&path, reproduction::comparison_markdown(&groups))
        .map_err(|e| format!("cannot write {}: {e}", path.display()))?;
    index.notes.push("comparison.md: the paper's numbers beside each group's (mean and range over seeds)".into());
    Ok(())
}

/// Write the report of `rundir` into `out`; returns the path of index.md.
pub fn report(rundir: &Path, out: &Path, opts: &Options) -> Result<PathBuf, String> {
    if !rundir.is_dir() {
        return Err(format!("report: {} is not a directory", rundir.display()));
    }
    std::fs::create_dir_all(out).map_err(|e| format!("cannot create {}: {e}", out.display()))?;
    crate::plot::init_font()?;
    let mut index = Index::default();
    // The single-sphere checks (Figs. 1d-f), in RUNDIR or its single_spinner/, lubrication_check/.
    let spinner = calibration::find_single_spinner(rundir);
    if let Some(d) = &spinner {
        calibration::single_spinner_figures(d, out, &mut index)?;
    }
    let lub = calibration::find_lubrication(rundir);
    if let Some(d) = &lub {
        calibration::lubrication_figures(d, out, &mut index)?;
    }
    let is_run = find_dump(rundir).is_some()
        || !find_slices(rundir).is_empty()
        || ["stress.csv", "bonds.plus_x.dump", "bonds.minus_x.dump"]
            .iter()
            .any(|f| run::rheology_dir(rundir).join(f).is_file());
    let calibrated = spinner.is_some() || lub.is_some();
    if is_run {
        run::report_run(rundir, out, opts, &mut index)?;
    } else {
        let runs = sweep::find_runs(rundir);
        if runs.is_empty() && !calibrated {
            return Err(format!(
                "report: {} holds no particles.dump[.gz], slice.<step>.csv, stress.csv or bonds.<plus_x|minus_x>.dump (here or in rheology/), no run directories with run_info.txt, and no single_spinner (Ta<T>_h<H>/log.lammps) or lubrication_check (<mode>_<variant>*.log) runs",
                rundir.display()
            ));
        }
        if !runs.is_empty() {
            sweep::report_sweep(&runs, out, opts, &mut index)?;
            comparison(&runs, out, opts, &mut index)?;
        }
    }
    if !calibrated {
        index.notes.push(
            "no single_spinner or lubrication_check runs here (lammps-inputs/single_spinner.sh, lubrication_check.sh): no Figs. 1d-f"
                .into(),
        );
    }
    let path = out.join("index.md");
    std::fs::write(&path, index.markdown(&format!("Report: {}", rundir.display())))
        .map_err(|e| format!("cannot write {}: {e}", path.display()))?;
    Ok(path)
}
