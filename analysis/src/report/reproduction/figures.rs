//! The paper's figures with every group overlaid: each group in its colour in every figure,
//! the mean over its seeds, the colloidal gel in grey where its time axis (t / t_B) is not
//! needed or is said on the axis.

use super::data::{FramePoint, Mode, RunData};
use super::groups::{mean_series, Group};
use crate::plot::{LinePlot, Series};
use crate::report::Index;
use crate::table::Table;
use plotters::prelude::SeriesLabelPosition;
use std::path::Path;

/// One figure: PNG, its numbers as CSV (series,x,y), an index entry.
struct Figure<'a> {
    fig: &'a str,
    stem: &'a str,
    title: String,
    xlabel: String,
    ylabel: String,
    logx: bool,
    logy: bool,
    legend: SeriesLabelPosition,
}

impl Figure<'_> {
    fn draw(&self, out: &Path, series: Vec<Series>, index: &mut Index) -> Result<(), String> {
        let mut t = Table::new("series,x,y");
        for s in &series {
            for p in &s.points {
                t.row(&[&format!("\"{}\"", s.label), &p.0, &p.1]);
            }
        }
        let plot = LinePlot::new(self.title.clone(), self.xlabel.clone(), self.ylabel.clone(), series)
            .log(self.logx, self.logy);
        crate::report::Figure { fig: self.fig, stem: self.stem, title: &self.title }.line_plot(
            out,
            &t,
            &plot,
            self.legend.clone(),
            index,
        )
    }
}

fn time_figure<'a>(fig: &'a str, stem: &'a str, title: &str, ylabel: &str, legend: SeriesLabelPosition) -> Figure<'a> {
    Figure {
        fig,
        stem,
        title: title.into(),
        xlabel: "omega t".into(),
        ylabel: ylabel.into(),
        logx: false,
        logy: false,
        legend,
    }
}

/// The mean over seeds of a per-frame value, one line per spinner group.
fn per_group(groups: &[Group], value: fn(&FramePoint) -> f64) -> Vec<Series> {
    groups
        .iter()
        .filter(|g| g.mode != Mode::Colloid)
        .map(|g| Series::line(g.label(), mean_series(g, value)).coloured(g.colour))
        .collect()
}

/// Mean over a group's runs of curves sampled at the same abscissae (same bins or lags).
fn mean_curve(g: &Group, curve: impl Fn(&RunData) -> Vec<(f64, f64)>) -> Vec<(f64, f64)> {
    let curves: Vec<Vec<(f64, f64)>> = g.runs.iter().map(|r| curve(r)).filter(|c| !c.is_empty()).collect();
    let Some(n) = curves.iter().map(Vec::len).min() else { return vec![] };
    (0..n).map(|i| (curves[0][i].0, curves.iter().map(|c| c[i].1).sum::<f64>() / curves.len() as f64)).collect()
}

/// One timeline figure: figure, stem, title, y label, the per-frame value, the legend's place.
type Timeline = (&'static str, &'static str, &'static str, &'static str, fn(&FramePoint) -> f64, SeriesLabelPosition);

/// A point of a moduli figure: label, x, G, colour.
type ModulusPoint = (String, f64, f64, (u8, u8, u8));

pub fn draw(groups: &[Group], out: &Path, index: &mut Index) -> Result<(), String> {
    timeline_figures(groups, out, index)?;
    curve_figures(groups, out, index)?;
    spectrum_figures(groups, out, index)?;
    re_figure(groups, out, index)?;
    moduli_figures(groups, out, index)
}

/// Each group's mean timeline of a per-frame number, one figure per number.
fn timeline_figures(groups: &[Group], out: &Path, index: &mut Index) -> Result<(), String> {
    use SeriesLabelPosition::{UpperLeft, UpperRight};
    let timelines: [Timeline; 8] = [
        ("3c", "largest_fraction", "Largest cluster N_lc / N", "N_lc / N", |f| f.stats.largest_fraction, UpperLeft),
        ("3c", "bonds_per_sphere", "Bonds per sphere", "bonds / N", |f| f.bonds_per_sphere, UpperLeft),
        ("2a", "chirality", "Structural chirality", "<sin 2a> over bonds", |f| f.stats.chirality, UpperRight),
        (
            "2f, 3d",
            "monomer_fraction",
            "Monomers (Z = 0)",
            "fraction of spheres",
            |f| f.stats.monomer_fraction,
            UpperRight,
        ),
        ("3d", "mean_z", "Mean coordination <Z>", "<Z>", |f| f.stats.mean_z, UpperLeft),
        (
            "3d",
            "branching",
            "Branching points (Z >= 3)",
            "fraction of spheres",
            |f| f.stats.branching_fraction,
            UpperLeft,
        ),
        ("4d", "cycle_rank", "Cycle rank (loops per sphere)", "loops / N", |f| f.stats.cycle_rank, UpperLeft),
        ("2a", "mean_cluster", "Mean cluster size (clusters of 2 or more)", "spheres", |f| f.mean_cluster, UpperLeft),
    ];
    for (fig, stem, title, ylabel, value, legend) in timelines {
        let mut series = per_group(groups, value);
        if stem == "largest_fraction" {
            // the paper's number beside the runs'
            series.push(Series::guide("paper: percolation near omega t = 60 (Re 0.1)", vec![(60.0, 0.0), (60.0, 1.0)]));
        }
        time_figure(fig, stem, title, ylabel, legend).draw(out, series, index)?;
    }

    Ok(())
}

/// The curves of the last frames: MSD (2e), bond angles (2c), S(k) (3b).
fn curve_figures(groups: &[Group], out: &Path, index: &mut Index) -> Result<(), String> {
    use SeriesLabelPosition::{LowerLeft, UpperLeft, UpperRight};
    // MSD (2e): the colloidal gel's lag is in t_B
    let msd: Vec<Series> = groups
        .iter()
        .map(|g| {
            let label = if g.mode == Mode::Colloid { format!("{} (lag in t_B)", g.label()) } else { g.label() };
            Series::line(label, mean_curve(g, |r| r.msd.clone())).coloured(g.colour)
        })
        .collect();
    let mut f = time_figure("2e", "msd", "Mean squared displacement", "MSD (d^2)", UpperLeft);
    (f.xlabel, f.logx, f.logy) = ("lag (omega t; colloidal gel t / t_B)".into(), true, true);
    f.draw(out, msd, index)?;

    // bond angles (2c) at each group's last common frame
    let mut angles: Vec<Series> = groups
        .iter()
        .map(|g| Series::line(g.label(), mean_curve(g, |r| r.last().angles.clone())).coloured(g.colour))
        .collect();
    let top = angles.iter().flat_map(|s| s.points.iter().map(|p| p.1)).fold(0.0, f64::max);
    angles.push(Series::guide("paper: peak near 140 deg", vec![(140.0, 0.0), (140.0, top)]));
    let mut f = time_figure("2c", "bond_angles", "Bond angles, last frame", "probability density (1/deg)", UpperRight);
    f.xlabel = "angle between two bonds of a sphere (deg)".into();
    f.draw(out, angles, index)?;

    // S(k) (3b), last frame
    let sk: Vec<Series> = groups
        .iter()
        .map(|g| Series::line(g.label(), mean_curve(g, |r| r.sk_last.clone())).coloured(g.colour))
        .collect();
    let mut f = time_figure("3b", "structure_factor", "Structure factor, last frame", "S(k)", LowerLeft);
    (f.xlabel, f.logx, f.logy) = ("k (1/d)".into(), true, true);
    f.draw(out, sk, index)?;

    Ok(())
}

/// xi (2h) and the fluid spectrum's peak and energy (2g), spinner groups only.
fn spectrum_figures(groups: &[Group], out: &Path, index: &mut Index) -> Result<(), String> {
    use SeriesLabelPosition::UpperRight;
    // xi (2h), the fluid spectrum (2g)
    let spinners = || groups.iter().filter(|g| g.mode != Mode::Colloid);
    let xi = spinners().map(|g| Series::markers(g.label(), mean_curve(g, |r| r.xi.clone())).coloured(g.colour));
    time_figure("2h", "xi", "Length xi = 2 pi / k_peak of S(k)", "xi (d)", UpperRight).draw(
        out,
        xi.collect(),
        index,
    )?;
    let kp = spinners().map(|g| {
        Series::markers(g.label(), mean_curve(g, |r| r.spectrum.iter().map(|s| (s.0, s.1)).collect()))
            .coloured(g.colour)
    });
    time_figure("2g", "spectrum_peak", "Peak of the fluid energy spectrum", "k_peak (1/d)", UpperRight).draw(
        out,
        kp.collect(),
        index,
    )?;
    let en = spinners().map(|g| {
        Series::line(g.label(), mean_curve(g, |r| r.spectrum.iter().map(|s| (s.0, s.2)).collect())).coloured(g.colour)
    });
    let mut f = time_figure(
        "2g",
        "spectrum_energy",
        "Fluid kinetic energy at z = 0.5 d (sum of E(k) dk)",
        "energy",
        UpperRight,
    );
    f.logy = true;
    f.draw(out, en.collect(), index)?;

    Ok(())
}

/// The partial groups' network against Re at the omega t they all reached (3d).
fn re_figure(groups: &[Group], out: &Path, index: &mut Index) -> Result<(), String> {
    use SeriesLabelPosition::UpperLeft;
    // Re dependence (3d) at the omega t every partial run reached
    let partial: Vec<&Group> = groups.iter().filter(|g| g.mode == Mode::Partial).collect();
    if partial.len() >= 2 {
        let t = partial.iter().map(|g| g.common_end()).fold(f64::INFINITY, f64::min);
        let at = |value: fn(&FramePoint) -> f64| -> Vec<(f64, f64)> {
            partial
                .iter()
                .filter_map(|g| {
                    let v: Vec<f64> = g.runs.iter().filter_map(|r| r.at(t).map(value)).collect();
                    (!v.is_empty()).then(|| (g.re, v.iter().sum::<f64>() / v.len() as f64))
                })
                .collect()
        };
        let series = vec![
            Series::markers("<Z>", at(|f| f.stats.mean_z)),
            Series::markers("branching (Z >= 3)", at(|f| f.stats.branching_fraction)),
            Series::markers("monomers (Z = 0)", at(|f| f.stats.monomer_fraction)),
        ];
        let mut f = time_figure(
            "3d",
            "re_dependence",
            &format!("partial: network at omega t = {t:.1} against Re"),
            "<Z> / fraction",
            UpperLeft,
        );
        (f.xlabel, f.logx) = ("Re".into(), true);
        f.draw(out, series, index)?;
    }

    Ok(())
}

/// G against Re and against the cycle rank of the gel sheared (4b-d).
fn moduli_figures(groups: &[Group], out: &Path, index: &mut Index) -> Result<(), String> {
    use SeriesLabelPosition::UpperLeft;
    // moduli (4b-d): G against Re and against the cycle rank of the gel sheared
    let mut by_re: Vec<ModulusPoint> = Vec::new();
    let mut by_loops: Vec<ModulusPoint> = Vec::new();
    for g in groups {
        for r in &g.runs {
            for (d, gm) in &r.moduli {
                let x = if g.mode == Mode::Colloid { f64::NAN } else { g.re };
                by_re.push((format!("{} {d}", g.label()), x, *gm, g.colour));
                by_loops.push((format!("{} {d}", g.label()), r.last().stats.cycle_rank, *gm, g.colour));
            }
        }
    }
    if by_re.is_empty() {
        index.notes.push(
            "no rheology/stress.csv in any run: no Figs. 4b-d (reproduce.sh shears the gels that percolated)".into(),
        );
    } else {
        let s = |v: &[ModulusPoint]| -> Vec<Series> {
            v.iter().map(|(l, x, y, c)| Series::markers(l.clone(), vec![(*x, *y)]).coloured(*c)).collect()
        };
        let mut f = time_figure("4c", "modulus_re", "Shear modulus G against Re", "G (stress units)", UpperLeft);
        f.xlabel = "Re".into();
        f.draw(out, s(&by_re), index)?;
        let mut f = time_figure(
            "4d",
            "modulus_cycle_rank",
            "Shear modulus G against the cycle rank",
            "G (stress units)",
            UpperLeft,
        );
        f.xlabel = "cycle rank of the gel (loops / N)".into();
        f.draw(out, s(&by_loops), index)?;
    }
    Ok(())
}
