//! comparison.md: one row per number the paper states, one column per group of runs (mean
//! and range over seeds), and where a mode did not gel, the same structure at equal bonds per
//! sphere.

use super::data::{FramePoint, Mode, RunData};
use super::groups::{stat, Group};
use crate::dynamics::msd::loglog_slope;

/// The angle (deg) of the largest bond-angle density above 90 degrees.
fn open_angle_peak(f: &FramePoint) -> f64 {
    f.angles.iter().filter(|p| p.0 > 90.0).max_by(|a, b| a.1.total_cmp(&b.1)).map_or(f64::NAN, |p| p.0)
}

/// MSD exponents over the first, middle and last third of the log-lag range.
fn msd_slopes(r: &RunData) -> [f64; 3] {
    let pts: Vec<(f64, f64)> = r.msd.iter().cloned().filter(|p| p.0 > 0.0 && p.1 > 0.0).collect();
    if pts.len() < 6 {
        return [f64::NAN; 3];
    }
    let (lo, hi) = (pts[0].0.ln(), pts[pts.len() - 1].0.ln());
    let third = |k: f64| -> f64 {
        let (a, b) = (lo + k * (hi - lo) / 3.0, lo + (k + 1.0) * (hi - lo) / 3.0);
        let sel: Vec<(f64, f64)> =
            pts.iter().cloned().filter(|p| p.0.ln() >= a - 1e-12 && p.0.ln() <= b + 1e-12).collect();
        loglog_slope(&sel)
    };
    [third(0.0), third(1.0), third(2.0)]
}

/// Values of `value` over the group's runs.
fn each(g: &Group, value: impl Fn(&RunData) -> f64) -> Vec<f64> {
    g.runs.iter().map(|r| value(r)).collect()
}

fn at_or_nan(r: &RunData, t: f64, value: impl Fn(&FramePoint) -> f64) -> f64 {
    r.at(t).map_or(f64::NAN, value)
}

fn percolation_cell(g: &Group) -> String {
    let unit = if g.mode == Mode::Colloid { "t / t_B" } else { "omega t" };
    let t: Vec<f64> = g.runs.iter().filter_map(|r| r.percolation()).collect();
    let n = g.runs.len();
    let not = n - t.len();
    let far = |what: &str| {
        format!(
            "{what} by {unit} = {:.1}: N_lc/N {}, bonds per sphere {}",
            g.common_end(),
            stat(&each(g, |r| r.last().stats.largest_fraction), 3),
            stat(&each(g, |r| r.last().bonds_per_sphere), 3)
        )
    };
    match (t.len(), not) {
        (0, _) => far("none"),
        (_, 0) => stat(&t, 1),
        _ => format!("{} in {} of {n} runs; {}", stat(&t, 1), t.len(), far("the others not")),
    }
}

/// The chirality of largest magnitude of each run, when, and its last value.
fn chirality_peak_cell(g: &Group) -> String {
    let peak = |r: &RunData| {
        r.frames.iter().max_by(|a, b| a.stats.chirality.abs().total_cmp(&b.stats.chirality.abs())).cloned()
    };
    format!(
        "{} at omega t {}; end {}",
        stat(&each(g, |r| peak(r).map_or(f64::NAN, |f| f.stats.chirality)), 3),
        stat(&each(g, |r| peak(r).map_or(f64::NAN, |f| f.time)), 1),
        stat(&each(g, |r| r.last().stats.chirality), 3)
    )
}

/// The fluid spectrum's peak wavevector and energy, first (after the start) and last slice.
fn spectrum_cell(g: &Group) -> String {
    let first = |r: &RunData, k: usize| {
        r.spectrum.get(1).or(r.spectrum.first()).map_or(f64::NAN, |s| if k == 1 { s.1 } else { s.2 })
    };
    let last = |r: &RunData, k: usize| r.spectrum.last().map_or(f64::NAN, |s| if k == 1 { s.1 } else { s.2 });
    format!(
        "{} -> {} 1/d; {} -> {}",
        stat(&each(g, |r| first(r, 1)), 2),
        stat(&each(g, |r| last(r, 1)), 2),
        stat(&each(g, |r| first(r, 2)), 5),
        stat(&each(g, |r| last(r, 2)), 5)
    )
}

/// The structure length xi over a run's frames: its mean and relative spread.
fn xi_cell(g: &Group) -> String {
    let cv = |r: &RunData| {
        let v: Vec<f64> = r.xi.iter().map(|p| p.1).collect();
        let m = v.iter().sum::<f64>() / v.len().max(1) as f64;
        let sd = (v.iter().map(|x| (x - m).powi(2)).sum::<f64>() / v.len().max(1) as f64).sqrt();
        (m, sd / m)
    };
    // a peak at the smallest wavevectors is the box, not a structure
    let boxed = g.runs.iter().all(|r| r.xi.iter().all(|p| p.1 >= 0.45 * r.box_side));
    let note = if boxed { " (at the box scale in every frame: no structure length)" } else { "" };
    format!("{} d, spread {}{note}", stat(&each(g, |r| cv(r).0), 2), stat(&each(g, |r| cv(r).1), 2))
}

/// The groups' cells of one row.
type Cell = fn(&Group, Option<&Group>) -> String;

fn rows() -> Vec<(&'static str, &'static str, Cell)> {
    [figure_2_rows(), figure_3_4_rows()].concat()
}

/// The rows of Fig. 2: clusters, chirality, bond angles, paths, MSD, percolation, fluid.
fn figure_2_rows() -> Vec<(&'static str, &'static str, Cell)> {
    vec![
        (
            "Clusters by omega t = 20 (Fig. 2a): mean size of clusters of 2 or more; largest",
            "about ten spinners",
            |g, _| {
                if g.mode == Mode::Colloid {
                    return "(no spin: no omega t)".into();
                }
                format!(
                    "{}; largest {}",
                    stat(&each(g, |r| at_or_nan(r, 20.0, |f| f.mean_cluster)), 1),
                    stat(&each(g, |r| at_or_nan(r, 20.0, |f| f.stats.largest_fraction * f.stats.n_atoms as f64)), 0)
                )
            },
        ),
        ("Chirality <sin 2a> at omega t = 20 (Fig. 2a)", "S-shaped, chiral clusters", |g, _| {
            if g.mode == Mode::Colloid {
                return "(no spin: no omega t)".into();
            }
            stat(&each(g, |r| at_or_nan(r, 20.0, |f| f.stats.chirality)), 3)
        }),
        (
            "Chirality: its value of largest magnitude, when, and at the end (Fig. 2a)",
            "rises, vanishes by omega t ~ 40",
            |g, _| chirality_peak_cell(g),
        ),
        ("Bond-angle peak above 90 deg, last frame (Fig. 2c)", "near 140 deg", |g, _| {
            format!("{} deg", stat(&each(g, |r| open_angle_peak(r.last())), 0))
        }),
        ("Paths turning clockwise; clusters rotating clockwise (Fig. 2d, Eq. 1)", "clockwise circles", |g, _| {
            if g.mode == Mode::Colloid {
                return "(no spin)".into();
            }
            let cl = each(g, |r| r.clusters_clockwise.unwrap_or(f64::NAN));
            format!("{} of spheres; {} of clusters", stat(&each(g, |r| r.clockwise), 2), stat(&cl, 2))
        }),
        (
            "MSD exponent, early / middle / late thirds of the lags (Fig. 2e)",
            "2 (ballistic), then 1-2, then arrested (< 1)",
            |g, _| {
                let s: Vec<[f64; 3]> = g.runs.iter().map(|r| msd_slopes(r)).collect();
                (0..3).map(|k| stat(&s.iter().map(|v| v[k]).collect::<Vec<_>>(), 2)).collect::<Vec<_>>().join(" / ")
            },
        ),
        (
            "Percolation omega t (Figs. 2a, 3c)",
            "about 60 at Re 0.1; earlier at higher Re, no collapse in omega t",
            |g, _| percolation_cell(g),
        ),
        ("Monomers (Z = 0) at the end (Figs. 2f, 3d)", "about 5% after percolation at Re 0.1", |g, _| {
            stat(&each(g, |r| r.last().stats.monomer_fraction), 3)
        }),
        (
            "Fluid spectrum: k_peak first -> last slice; energy first -> last (Fig. 2g)",
            "peak moves to lower k, decays at percolation",
            |g, _| spectrum_cell(g),
        ),
        ("xi = 2 pi / k_peak of S(k): mean over frames and its relative spread (Fig. 2h)", "time-invariant", |g, _| {
            xi_cell(g)
        }),
    ]
}

/// The rows of Figs. 3 and 4: order, structure, coordination, moduli, cycle rank, run length.
fn figure_3_4_rows() -> Vec<(&'static str, &'static str, Cell)> {
    vec![
        ("Bond order, the modulus of <exp 2i theta> over the last frame's bonds (isotropic: about 1/sqrt(bonds)) (Fig. 3a)", "isotropic g(r), S(k)", |g, _| {
            format!("{} (1/sqrt(bonds) {})", stat(&each(g, |r| r.bond_order.0), 3), stat(&each(g, |r| r.bond_order.1), 3))
        }),
        ("S(k) against the colloidal gel's: rms of ln(S / S_colloid), k = 0.3-3 /d, last frames (Fig. 3b)", "close to the colloidal gel's", |g, c| {
            let Some(c) = c else { return "- (no colloidal gel run)".into() };
            if g.mode == Mode::Colloid {
                return "(the reference)".into();
            }
            let cs = &c.runs[0].sk_last;
            stat(
                &each(g, |r| {
                    let v: Vec<f64> = r
                        .sk_last
                        .iter()
                        .zip(cs)
                        .filter(|(a, b)| a.0 >= 0.3 && a.0 <= 3.0 && a.1 > 0.0 && b.1 > 0.0 && (a.0 - b.0).abs() < 1e-9)
                        .map(|(a, b)| (a.1 / b.1).ln().powi(2))
                        .collect();
                    (v.iter().sum::<f64>() / v.len().max(1) as f64).sqrt()
                }),
                2,
            )
        }),
        ("<Z>; branching (Z >= 3), at the end (Fig. 3d)", "both rise with Re", |g, _| {
            format!(
                "{}; {}",
                stat(&each(g, |r| r.last().stats.mean_z), 2),
                stat(&each(g, |r| r.last().stats.branching_fraction), 3)
            )
        }),
        ("Shear modulus G+ / G- of the gel, fitted for strains below 0.01 (Fig. 4b)", "G+ = G- within the scatter", |g, _| {
            let of = |d: &str| each(g, |r| r.moduli.iter().find(|m| m.0 == d).map_or(f64::NAN, |m| m.1));
            let (p, m) = (of("+x"), of("-x")); // rheology.in's directions
            if p.iter().chain(&m).all(|x| !x.is_finite()) {
                "no gel sheared (no percolated run)".into()
            } else {
                format!("{} / {}", stat(&p, 4), stat(&m, 4))
            }
        }),
        ("Cycle rank at the end (Fig. 4d)", "G follows the cycle rank", |g, _| {
            stat(&each(g, |r| r.last().stats.cycle_rank), 4)
        }),
        ("Run length reached (omega t, colloidal gel t / t_B); wall time per run", "-", |g, _| {
            format!(
                "{}; {} s",
                stat(&each(g, |r| r.last().time), 1),
                stat(&each(g, |r| r.wall_s.unwrap_or(f64::NAN)), 0)
            )
        }),
    ]
}

/// G against Re over the partial groups with moduli: the exponent of a power-law fit.
fn modulus_exponent(groups: &[Group]) -> String {
    let pts: Vec<(f64, f64)> = groups
        .iter()
        .filter(|g| g.mode == Mode::Partial)
        .flat_map(|g| g.runs.iter().flat_map(move |r| r.moduli.iter().map(move |m| (g.re, m.1))))
        .filter(|p| p.1 > 0.0)
        .collect();
    let res: Vec<f64> = pts.iter().map(|p| p.0).collect();
    let distinct = res.iter().fold(Vec::<f64>::new(), |mut v, &x| {
        if !v.contains(&x) {
            v.push(x);
        }
        v
    });
    if distinct.len() < 2 {
        format!(
            "not measured: moduli at {} Re value(s) (partial runs that percolated and were sheared)",
            distinct.len()
        )
    } else {
        format!("{:.2} over Re = {distinct:?}", loglog_slope(&pts))
    }
}

/// Structure of each whole-load group's last frame against the partial group (same Re) at the
/// same bonds per sphere.
fn equal_bonds(groups: &[Group]) -> String {
    let mut s = String::new();
    for w in groups.iter().filter(|g| g.mode == Mode::Whole) {
        let Some(p) = groups.iter().find(|g| g.mode == Mode::Partial && g.re == w.re) else { continue };
        let b = each(w, |r| r.last().bonds_per_sphere);
        let bm = b.iter().sum::<f64>() / b.len().max(1) as f64;
        if bm <= 0.0 {
            s += &format!(
                "\n{} formed no bond by its end: no structure to compare at equal bonds per sphere.\n",
                w.label()
            );
            continue;
        }
        let frames_w: Vec<&FramePoint> = w.runs.iter().map(|r| r.last()).collect();
        let frames_p: Vec<&FramePoint> = p.runs.iter().filter_map(|r| r.at_bonds(bm)).collect();
        let col = |fs: &[&FramePoint], value: fn(&FramePoint) -> f64, d: usize| {
            stat(&fs.iter().map(|f| value(f)).collect::<Vec<_>>(), d)
        };
        s += &format!(
            "\n### At equal bonds per sphere: {} at its end ({bm:.3} bonds per sphere) and {} when it first had as many\n\n",
            w.label(),
            p.label()
        );
        s += "| | omega t | N_lc/N | mean cluster (2 or more) | <Z> | monomers | branching | chirality | bond-angle peak above 90 deg |\n|---|---|---|---|---|---|---|---|---|\n";
        for (label, fs) in [(w.label(), &frames_w), (p.label(), &frames_p)] {
            if fs.is_empty() {
                s += &format!("| {label} | never reached | | | | | | | |\n");
                continue;
            }
            s += &format!(
                "| {label} | {} | {} | {} | {} | {} | {} | {} | {} |\n",
                col(fs, |f| f.time, 1),
                col(fs, |f| f.stats.largest_fraction, 3),
                col(fs, |f| f.mean_cluster, 2),
                col(fs, |f| f.stats.mean_z, 2),
                col(fs, |f| f.stats.monomer_fraction, 3),
                col(fs, |f| f.stats.branching_fraction, 3),
                col(fs, |f| f.stats.chirality, 3),
                col(fs, open_angle_peak, 0)
            );
        }
    }
    s
}

/// comparison.md for the groups.
pub fn comparison_markdown(groups: &[Group]) -> String {
    let colloid = groups.iter().find(|g| g.mode == Mode::Colloid);
    let cols: Vec<&Group> = groups.iter().collect();
    let runs0 = groups.iter().flat_map(|g| g.runs.iter()).next();
    let mut s = String::from("# Comparison with the paper\n\n");
    if let Some(r) = runs0 {
        s += &format!(
            "Runs: L = {:.0} d, N = {}; each cell is the mean over the group's seeds with their range in brackets; \
             times are omega t (the colloidal gel's t / t_B). Bonds: surface gap below the bond gap. \
             partial = held loads partial (the released LAMMPS-LBM-PSM's), whole = the paper's stated model.\n\n",
            r.box_side, r.n
        );
    }
    s += "| observable (figure) | paper |";
    for g in &cols {
        s += &format!(" {} |", g.label());
    }
    s += "\n|---|---|";
    s += &"---|".repeat(cols.len());
    s += "\n";
    for (what, paper, cell) in rows() {
        s += &format!("| {what} | {paper} |");
        for g in &cols {
            s += &format!(" {} |", cell(g, colloid));
        }
        s += "\n";
    }
    s += &format!("\nG against Re (Fig. 4c; paper: exponent about 0.5): {}\n", modulus_exponent(groups));
    s += &equal_bonds(groups);
    s
}
