//! What the comparison needs from one run directory, read once: per-frame network statistics
//! and bond angles, the MSD, the turning sense of the paths, S(k) and xi, the fluid spectrum,
//! the moduli and the run's wall time.

use crate::dynamics::{msd, rotation};
use crate::io::dump::{for_each_frame, Frame};
use crate::io::run_info::RunInfo;
use crate::network::{angles, stats};
use crate::structure::sk;
use std::path::Path;

/// How a run holds its loads, or the passive reference.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Mode {
    Partial,
    Whole,
    Colloid,
}

impl Mode {
    pub fn name(self) -> &'static str {
        match self {
            Mode::Partial => "partial",
            Mode::Whole => "whole",
            Mode::Colloid => "colloidal gel",
        }
    }
}

/// One dump frame's numbers.
#[derive(Clone, Debug)]
pub struct FramePoint {
    /// omega t (spinners) or t / t_B (colloidal gel).
    pub time: f64,
    pub stats: stats::FrameStats,
    pub bonds_per_sphere: f64,
    /// Mean size of the clusters of two spheres or more (0 when there are none).
    pub mean_cluster: f64,
    /// Angle between two bonds of a sphere: density on 2-degree bins.
    pub angles: Vec<(f64, f64)>,
}

pub struct RunData {
    pub name: String,
    pub mode: Mode,
    pub re: f64,
    pub seed: String,
    pub n: usize,
    pub box_side: f64,
    pub frames: Vec<FramePoint>,
    /// (lag in the run's time unit, MSD in d^2).
    pub msd: Vec<(f64, f64)>,
    /// Fraction of spheres whose path turns clockwise (summed turning angle < 0).
    pub clockwise: f64,
    /// Fraction of clusters (2 or more, all frames) that rotate clockwise.
    pub clusters_clockwise: Option<f64>,
    /// Radial S(k) of the last frame.
    pub sk_last: Vec<(f64, f64)>,
    /// (time, xi = 2 pi / k_peak) at up to 12 frames.
    pub xi: Vec<(f64, f64)>,
    /// |<exp(2 i theta)>| over the bond directions of the last frame, and 1/sqrt(bonds).
    pub bond_order: (f64, f64),
    /// (time, k of the spectrum's peak, kinetic energy sum E(k) dk) per fluid slice.
    pub spectrum: Vec<(f64, f64, f64)>,
    /// (direction, G) from rheology/stress.csv, |gamma| < 0.01.
    pub moduli: Vec<(String, f64)>,
    pub wall_s: Option<f64>,
}

impl RunData {
    pub fn percolation(&self) -> Option<f64> {
        self.frames.iter().find(|f| f.stats.percolates).map(|f| f.time)
    }
    pub fn last(&self) -> &FramePoint {
        self.frames.last().expect("a run has frames")
    }
    /// The frame nearest to `t`, if one lies within half a frame spacing of the ends.
    pub fn at(&self, t: f64) -> Option<&FramePoint> {
        let last = self.last().time;
        if t > last * 1.0001 + 1e-9 {
            return None;
        }
        self.frames.iter().min_by(|a, b| (a.time - t).abs().total_cmp(&(b.time - t).abs()))
    }
    /// The first frame with at least `b` bonds per sphere.
    pub fn at_bonds(&self, b: f64) -> Option<&FramePoint> {
        self.frames.iter().find(|f| f.bonds_per_sphere >= b)
    }
}

/// The run's wall time: the sum of reproduce.sh's wall_seconds.txt (first column).
fn wall_seconds(dir: &Path) -> Option<f64> {
    let text = std::fs::read_to_string(dir.join("wall_seconds.txt")).ok()?;
    let s: f64 = text.lines().filter_map(|l| l.split_whitespace().next()?.parse::<f64>().ok()).sum();
    Some(s)
}

fn mode_of(info: &RunInfo) -> Mode {
    if info.values.get("protocol").map(String::as_str) == Some("colloid_gel") {
        Mode::Colloid
    } else if info.values.get("held_loads").is_some_and(|h| h.starts_with("partial")) {
        Mode::Partial
    } else {
        Mode::Whole
    }
}

/// Signed turning of each sphere's path, summed over consecutive displacements.
fn clockwise_fraction(t: &msd::Trajectories) -> f64 {
    let nf = t.pos.len();
    if nf < 3 {
        return f64::NAN;
    }
    let n = t.pos[0].len();
    let mut cw = 0usize;
    for i in 0..n {
        let mut turn = 0.0;
        for k in 1..nf - 1 {
            let a = [t.pos[k][i][0] - t.pos[k - 1][i][0], t.pos[k][i][1] - t.pos[k - 1][i][1]];
            let b = [t.pos[k + 1][i][0] - t.pos[k][i][0], t.pos[k + 1][i][1] - t.pos[k][i][1]];
            turn += (a[0] * b[1] - a[1] * b[0]).atan2(a[0] * b[0] + a[1] * b[1]);
        }
        if turn < 0.0 {
            cw += 1;
        }
    }
    cw as f64 / n.max(1) as f64
}

fn bond_order(f: &Frame, gap: f64) -> (f64, f64) {
    let g = crate::network::BondGraph::build(f, gap);
    if g.bonds.is_empty() {
        return (f64::NAN, f64::NAN);
    }
    let (mut c, mut s) = (0.0, 0.0);
    for b in &g.bonds {
        let th = b.d[1].atan2(b.d[0]);
        c += (2.0 * th).cos();
        s += (2.0 * th).sin();
    }
    let n = g.bonds.len() as f64;
    ((c * c + s * s).sqrt() / n, 1.0 / n.sqrt())
}

pub fn read(dir: &Path, bond_gap: f64) -> Result<RunData, String> {
    let name = dir.file_name().map_or("run".into(), |n| n.to_string_lossy().to_string());
    let info = RunInfo::read(&dir.join("run_info.txt").to_string_lossy())?;
    let mode = mode_of(&info);
    let dt = info.get_f64("dt").ok_or_else(|| format!("{name}: run_info.txt has no dt"))?;
    // omega t for the spinners, t / t_B for the colloidal gel
    let per_step = match mode {
        Mode::Colloid => dt / info.get_f64("tb").ok_or_else(|| format!("{name}: run_info.txt has no tb"))?,
        _ => dt * info.get_f64("omega").ok_or_else(|| format!("{name}: run_info.txt has no omega"))?,
    };
    let dump = super::super::find_dump(dir).ok_or_else(|| format!("{name}: no particles.dump"))?;
    let dump = dump.to_string_lossy().to_string();
    let mut frames = Vec::new();
    let mut traj = msd::Trajectories::new();
    let mut rot = Vec::new();
    let mut last: Option<Frame> = None;
    let mut all_steps = Vec::new();
    for_each_frame(&dump, 1, |f| {
        let net = stats::analyse(&f, bond_gap);
        let big: Vec<usize> = net.clusters.members.iter().map(Vec::len).filter(|&s| s >= 2).collect();
        let mean_cluster = if big.is_empty() { 0.0 } else { big.iter().sum::<usize>() as f64 / big.len() as f64 };
        let a = angles::bond_angles_deg(&net.graph);
        let angles = if a.is_empty() { vec![] } else { angles::angle_density(&a, 90) };
        if f.vel.is_some() && mode != Mode::Colloid {
            rot.extend(rotation::cluster_omegas(&f, &net.clusters)?);
        }
        traj.push(&f).map_err(|e| format!("{dump}: {e}"))?;
        let n = net.stats.n_atoms.max(1) as f64;
        frames.push(FramePoint {
            time: f.step as f64 * per_step,
            bonds_per_sphere: net.stats.n_bonds as f64 / n,
            stats: net.stats,
            mean_cluster,
            angles,
        });
        all_steps.push(f.step);
        last = Some(f);
        Ok(())
    })?;
    let last = last.ok_or_else(|| format!("{dump}: no frames"))?;
    let msd = match msd::msd(&traj, 100) {
        Ok(m) => m.into_iter().map(|(l, v)| (l as f64 * per_step, v)).collect(),
        Err(_) => vec![],
    };
    let d = last.mean_diameter();
    let xi = xi_points(&dump, frames.len(), d, per_step)?;
    let sk_last = sk::radial(&sk::sk_grid(&last, 10.0 / d));
    let clusters_clockwise =
        if rot.is_empty() { None } else { Some(rot.iter().filter(|r| r.1 < 0.0).count() as f64 / rot.len() as f64) };
    let spectrum = spectrum_points(dir, per_step)?;
    let moduli = moduli_of(dir)?;
    Ok(RunData {
        name,
        mode,
        re: info.get_f64("Re").unwrap_or(f64::NAN),
        seed: info.values.get("seed").cloned().unwrap_or_else(|| "-".into()),
        n: last.len(),
        box_side: last.bx.len[0],
        clockwise: clockwise_fraction(&traj),
        clusters_clockwise,
        bond_order: bond_order(&last, bond_gap),
        frames,
        msd,
        sk_last,
        xi,
        spectrum,
        moduli,
        wall_s: wall_seconds(dir),
    })
}

/// xi = 2 pi / k_peak of S(k) at up to 12 of the dump's `frames` frames, read again (the frames
/// are not kept), with their times.
fn xi_points(dump: &str, frames: usize, d: f64, per_step: f64) -> Result<Vec<(f64, f64)>, String> {
    let chosen: Vec<usize> = super::super::run::pick(frames, 12);
    let mut xi = Vec::new();
    let mut k = 0;
    for_each_frame(dump, 1, |f| {
        if chosen.contains(&k) {
            let r = sk::radial(&sk::sk_grid(&f, 10.0 / d));
            if let Some((_, x)) = sk::peak_length(&r, std::f64::consts::PI / d) {
                xi.push((f.step as f64 * per_step, x));
            }
        }
        k += 1;
        Ok(())
    })?;
    Ok(xi)
}

/// The fluid spectrum's peak wavevector and total energy at each slice of the run, with their
/// times.
fn spectrum_points(dir: &Path, per_step: f64) -> Result<Vec<(f64, f64, f64)>, String> {
    let mut spectrum = Vec::new();
    for (step, p) in super::super::find_slices(dir) {
        let sl = crate::io::slice::read_slice(&p.to_string_lossy())?;
        let e = crate::fluid::spectrum::energy_spectrum(&sl);
        let total: f64 = e.windows(2).map(|w| 0.5 * (w[0].1 + w[1].1) * (w[1].0 - w[0].0)).sum();
        if let Some(peak) = e.iter().filter(|p| p.1 > 0.0).max_by(|a, b| a.1.total_cmp(&b.1)) {
            spectrum.push((step as f64 * per_step, peak.0, total));
        }
    }
    Ok(spectrum)
}

/// The moduli of the run's rheology (direction, G), if it was sheared.
fn moduli_of(dir: &Path) -> Result<Vec<(String, f64)>, String> {
    let stress = super::super::run::rheology_dir(dir).join("stress.csv");
    Ok(if stress.is_file() {
        let pts = crate::io::stress::read_stress(&stress.to_string_lossy())?;
        crate::rheology::moduli(&pts, 0.01)?.into_iter().map(|(d, g, _)| (d, g)).collect()
    } else {
        vec![]
    })
}
