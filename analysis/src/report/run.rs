//! The figures of one run directory.

use super::Figure;
use super::{find_dump, find_slices, Index, Options};
use crate::dynamics::{msd, rotation};
use crate::geometry::PeriodicBox;
use crate::io::dump::{for_each_frame, Frame};
use crate::io::run_info::{RunInfo, TimeAxis};
use crate::network::{angles, stats};
use crate::plot::{heat_map, snapshot, LinePlot, Series};
use crate::structure::{gr, sk};
use crate::table::Table;
use plotters::prelude::SeriesLabelPosition as Legend;
use std::path::Path;

/// Evenly spaced frame indices (first and last included), at most `n`.
pub fn pick(nframes: usize, n: usize) -> Vec<usize> {
    if nframes == 0 {
        return vec![];
    }
    let n = n.min(nframes).max(1);
    let mut v: Vec<usize> =
        (0..n).map(|k| if n == 1 { nframes - 1 } else { (k * (nframes - 1) + (n - 1) / 2) / (n - 1) }).collect();
    v.dedup();
    v
}

fn fmt_t(t: f64) -> String {
    if (t - t.round()).abs() < 1e-6 {
        format!("{}", t.round())
    } else {
        format!("{t:.3}")
    }
}

pub fn report_run(dir: &Path, out: &Path, opts: &Options, index: &mut Index) -> Result<(), String> {
    let info = match RunInfo::beside(&dir.join("x").to_string_lossy())? {
        Some(i) => Some(i),
        None => {
            index.notes.push("no run_info.txt: time axes are in steps".into());
            None
        }
    };
    let axis = TimeAxis::from_info(info.as_ref());
    let tl = axis.label();
    match find_dump(dir) {
        Some(d) => dump_figures(&d.to_string_lossy(), out, opts, &axis, index)?,
        None => index.notes.push("no particles.dump: no particle figures (Figs. 2a-f, 2h, 3, 4d)".into()),
    }
    let slices = find_slices(dir);
    if slices.is_empty() {
        index.notes.push("no slice.<step>.csv: no energy spectrum (Fig. 2g)".into());
    } else {
        spectrum_figure(&slices, out, opts, &axis, index)?;
    }
    // rheology.sh writes RUNDIR/rheology/; rheology.in run by hand writes its own outdir.
    let rheo = rheology_dir(dir);
    let stress = rheo.join("stress.csv");
    if stress.is_file() {
        stress_figure(&stress.to_string_lossy(), out, index)?;
    } else {
        index.notes.push("no stress.csv: no stress-strain curve or modulus (Figs. 4b-c)".into());
    }
    for direction in ["plus_x", "minus_x"] {
        super::force_chains::figure(&rheo, direction, out, index)?;
    }
    index.notes.push(format!("time unit here: {tl}"));
    Ok(())
}

/// Where the rheology outputs are: `dir` when it holds them, else `dir/rheology` when that does.
pub fn rheology_dir(dir: &Path) -> std::path::PathBuf {
    let has = |d: &Path| ["stress.csv", "bonds.plus_x.dump", "bonds.minus_x.dump"].iter().any(|f| d.join(f).is_file());
    if !has(dir) && has(&dir.join("rheology")) {
        dir.join("rheology")
    } else {
        dir.to_path_buf()
    }
}

/// What the first pass over the dump gathers: every frame's statistics and cluster sizes, the
/// trajectories, the cluster rotation samples (while every frame has velocities), the first box.
struct FirstPass {
    rows: Vec<stats::FrameStats>,
    sizes: Vec<(i64, Vec<(usize, usize)>)>,
    traj: msd::Trajectories,
    rot: Vec<(usize, f64)>,
    has_vel: bool,
    first_box: PeriodicBox,
}

fn first_pass(dump: &str, bond_gap: f64) -> Result<FirstPass, String> {
    let mut rows: Vec<stats::FrameStats> = Vec::new();
    let mut sizes = Vec::new();
    let mut traj = msd::Trajectories::new();
    let mut rot = Vec::new();
    let mut has_vel = true;
    let mut first_box = None;
    for_each_frame(dump, 1, |f| {
        first_box.get_or_insert(f.bx);
        let net = stats::analyse(&f, bond_gap);
        sizes.push((f.step, net.clusters.size_histogram()));
        if has_vel && f.vel.is_some() {
            rot.extend(rotation::cluster_omegas(&f, &net.clusters)?);
        } else {
            has_vel = false;
        }
        traj.push(&f).map_err(|e| format!("{dump}: {e}"))?;
        rows.push(net.stats);
        Ok(())
    })?;
    let first_box = first_box.ok_or_else(|| format!("{dump}: no frames"))?;
    Ok(FirstPass { rows, sizes, traj, rot, has_vel, first_box })
}

/// "omega t = 12" for the frame at `step`.
fn label_of(axis: &TimeAxis, step: i64) -> String {
    format!("{} = {}", axis.label(), fmt_t(axis.time(step)))
}

fn dump_figures(dump: &str, out: &Path, opts: &Options, axis: &TimeAxis, index: &mut Index) -> Result<(), String> {
    let p = first_pass(dump, opts.bond_gap)?;
    let nf = p.rows.len();
    let chosen = pick(nf, opts.snapshots);
    time_series_figures(&p.rows, out, axis, index)?;
    cluster_size_figure(&p.sizes, &chosen, out, axis, index)?;
    if nf >= 2 {
        msd_figure(&p.traj, out, axis, index)?;
        trajectories_figure(&p.traj, &p.first_box, out, axis, index)?;
    }
    if p.has_vel && !p.rot.is_empty() {
        rotation_figure(&p.rot, out, axis, index)?;
    } else if !p.has_vel {
        index.notes.push("dump has no vx vy: no cluster rotation".into());
    }
    // Pass 2: the chosen frames.
    let mut frames: Vec<Frame> = Vec::new();
    let mut k = 0;
    for_each_frame(dump, 1, |f| {
        if chosen.contains(&k) {
            frames.push(f);
        }
        k += 1;
        Ok(())
    })?;
    chosen_frame_figures(&frames, out, opts, axis, index)
}

/// frames.csv and the time series drawn from it (3c, 3d, 4d, 2a-b), each with a copy of it.
fn time_series_figures(
    rows: &[stats::FrameStats],
    out: &Path,
    axis: &TimeAxis,
    index: &mut Index,
) -> Result<(), String> {
    let tl = axis.label();
    let mut t = Table::new(&format!("step,time,{}", &stats::FRAMES_HEADER["step,".len()..]));
    for r in rows {
        let row = r.csv_row();
        t.text += &format!("{},{},{}\n", r.step, axis.time(r.step), &row[row.find(',').map_or(0, |i| i + 1)..]);
    }
    t.save(&out.join("frames.csv"))?;
    let series =
        |f: &dyn Fn(&stats::FrameStats) -> f64| rows.iter().map(|r| (axis.time(r.step), f(r))).collect::<Vec<_>>();
    let perc = rows.iter().find(|r| r.percolates).map(|r| axis.time(r.step));
    let mut lc = vec![Series::line("N_lc / N", series(&|r| r.largest_fraction))];
    if let Some(tp) = perc {
        lc.push(Series::guide(format!("percolation, {tl} = {}", fmt_t(tp)), vec![(tp, 0.0), (tp, 1.0)]));
    }
    let xl = format!("time ({tl})");
    // (figure, title, stem, y label, series, where the legend leaves the data free)
    type TimePlot<'a> = (&'a str, &'a str, &'a str, &'a str, Vec<Series>, Legend);
    let time_plots: Vec<TimePlot> = vec![
        ("3c", "Largest cluster fraction", "largest_fraction", "N_lc / N", lc, Legend::UpperLeft),
        (
            "3d",
            "Coordination statistics",
            "coordination",
            "fraction of spheres / <Z>",
            vec![
                Series::line("<Z>", series(&|r| r.mean_z)),
                Series::line("Z = 0 (monomers)", series(&|r| r.monomer_fraction)),
                Series::line("Z >= 3 (branching points)", series(&|r| r.branching_fraction)),
            ],
            Legend::MiddleRight,
        ),
        (
            "4d",
            "Cycle rank (loops per sphere)",
            "cycle_rank",
            "loops / N",
            vec![Series::line("cycle rank", series(&|r| r.cycle_rank))],
            Legend::UpperLeft,
        ),
        (
            "2a-b",
            "Structural chirality",
            "chirality",
            "<sin 2a> over bonds (signed)",
            vec![Series::line("chirality", series(&|r| r.chirality)), Series::guide("", series(&|_| 0.0))],
            Legend::UpperRight,
        ),
    ];
    for (fig, title, stem, yl, s, legend) in time_plots {
        // a quantity that is zero in every frame is said, not drawn
        if s.iter().filter(|s| !s.guide).all(|s| s.points.iter().all(|p| p.1.abs() < 1e-12)) {
            index.notes.push(format!("{title} ({stem}): zero in every frame, so no figure"));
            continue;
        }
        Figure { fig, stem, title }.line_plot(out, &t, &LinePlot::new(title, xl.clone(), yl, s), legend, index)?;
    }
    Ok(())
}

/// The cluster size distribution at the chosen frames (2f).
fn cluster_size_figure(
    sizes: &[(i64, Vec<(usize, usize)>)],
    chosen: &[usize],
    out: &Path,
    axis: &TimeAxis,
    index: &mut Index,
) -> Result<(), String> {
    let mut t = Table::new("step,time,size,count");
    let mut s = Vec::new();
    for &k in chosen {
        let (step, h) = &sizes[k];
        for &(size, count) in h {
            t.row(&[step, &axis.time(*step), &size, &count]);
        }
        s.push(Series::markers(label_of(axis, *step), h.iter().map(|&(a, b)| (a as f64, b as f64)).collect()));
    }
    let biggest = sizes.iter().flat_map(|(_, h)| h.iter().map(|p| p.0)).max().unwrap_or(1);
    let title = "Cluster size distribution";
    // a log axis shows its ticks at powers of ten: only over two decades or more
    let plot = LinePlot::new(title, "cluster size N_clu (spheres)", "number of clusters", s).log(biggest >= 100, true);
    Figure { fig: "2f", stem: "cluster_sizes", title }.line_plot(out, &t, &plot, Legend::UpperRight, index)
}

/// The mean squared displacement (2e), with the slope 2 and slope 1 guides.
fn msd_figure(traj: &msd::Trajectories, out: &Path, axis: &TimeAxis, index: &mut Index) -> Result<(), String> {
    let m = match msd::msd(traj, 100) {
        Ok(m) => m,
        Err(e) => {
            index.notes.push(format!("no MSD: {e}"));
            return Ok(());
        }
    };
    let scale = axis.omega_dt.unwrap_or(1.0);
    let pts: Vec<(f64, f64)> = m.iter().map(|&(l, v)| (l as f64 * scale, v)).collect();
    let mut t = Table::new("lag,msd");
    for p in &pts {
        t.row(&[&p.0, &p.1]);
    }
    let mut s = vec![Series::line("MSD", pts.clone())];
    let positive: Vec<(f64, f64)> = pts.iter().cloned().filter(|p| p.0 > 0.0 && p.1 > 0.0).collect();
    if let (Some(&(l0, m0)), Some(&(l1, m1))) = (positive.first(), positive.last()) {
        // slope 2 through the first lag, slope 1 through the last: each where it applies
        s.push(Series::guide("slope 2 (ballistic)", vec![(l0, m0), (l1, m0 * (l1 / l0).powi(2))]));
        s.push(Series::guide("slope 1 (diffusive)", vec![(l0, m1 * (l0 / l1)), (l1, m1)]).coloured((200, 60, 40)));
    }
    let title = "Mean squared displacement";
    let plot = LinePlot::new(title, format!("lag ({})", axis.label()), "MSD (d^2)", s).log(true, true);
    Figure { fig: "2e", stem: "msd", title }.line_plot(out, &t, &plot, Legend::UpperRight, index)
}

/// Trajectories of up to 1000 spheres (2d), unwrapped from their start in the box.
fn trajectories_figure(
    traj: &msd::Trajectories,
    first_box: &PeriodicBox,
    out: &Path,
    axis: &TimeAxis,
    index: &mut Index,
) -> Result<(), String> {
    let nf = traj.pos.len();
    let n = traj.pos[0].len();
    let stride = n.div_ceil(1000).max(1);
    let mut t = Table::new("index,step,time,x,y");
    let mut lines = Vec::new();
    for i in (0..n).step_by(stride) {
        let start = first_box.wrap(traj.pos[0][i]);
        let shift = [start[0] - traj.pos[0][i][0], start[1] - traj.pos[0][i][1]];
        // At most about 500 points per path.
        let every = nf.div_ceil(500).max(1);
        let ks: Vec<usize> = (0..nf).step_by(every).collect();
        let l: Vec<(f64, f64)> =
            ks.iter().map(|&k| (traj.pos[k][i][0] + shift[0], traj.pos[k][i][1] + shift[1])).collect();
        for (q, &k) in l.iter().zip(&ks) {
            t.row(&[&i, &traj.steps[k], &axis.time(traj.steps[k]), &q.0, &q.1]);
        }
        lines.push(l);
    }
    let title = format!("Trajectories of {} spheres (unwrapped)", lines.len());
    Figure { fig: "2d", stem: "trajectories", title: "Sphere trajectories" }
        .write(out, &t.text, index, |png| crate::plot::paths(png, &title, first_box, &lines))
}

/// The cluster rotation rate against the cluster size (Eq. 1), over omega when it is known.
fn rotation_figure(rot: &[(usize, f64)], out: &Path, axis: &TimeAxis, index: &mut Index) -> Result<(), String> {
    let b = rotation::by_size(rot);
    let mut t = Table::new("size,omega_clu,count");
    for (s, w, c) in &b {
        t.row(&[s, w, c]);
    }
    let (scale, ylabel) = match axis.omega {
        Some(w) if w > 0.0 => (1.0 / w, "|omega_clu| / omega (omega: the spin rate)"),
        _ => (1.0, "|omega_clu| (1/time unit of the dump)"),
    };
    let pts: Vec<(f64, f64)> = b.iter().map(|&(s, w, _)| (s as f64, w.abs() * scale)).collect();
    let biggest = b.iter().map(|p| p.0).max().unwrap_or(2);
    let series = vec![Series::markers("mean over clusters and frames", pts)];
    let plot = LinePlot::new("Cluster rotation rate (Eq. 1)", "cluster size N_clu (spheres)", ylabel, series)
        .log(biggest >= 100, true);
    let f = Figure { fig: "Eq. 1", stem: "cluster_rotation", title: "Cluster rotation rate against size" };
    f.line_plot(out, &t, &plot, Legend::UpperRight, index)
}

/// The tables and series the chosen frames add up to: bond angles, S(k) and xi.
#[derive(Default)]
struct Chosen {
    ang_s: Vec<Series>,
    sk_s: Vec<Series>,
    xi_pts: Vec<(f64, f64)>,
}

fn chosen_frame_figures(
    frames: &[Frame],
    out: &Path,
    opts: &Options,
    axis: &TimeAxis,
    index: &mut Index,
) -> Result<(), String> {
    let mut ang_t = Table::new("step,time,theta_deg,density");
    let mut sk_t = Table::new("step,time,k,S");
    let mut xi_t = Table::new("step,time,k_peak,xi");
    let mut c = Chosen::default();
    // one colour scale for every snapshot: cluster size over the largest in any of them
    let nets: Vec<stats::Network> = frames.iter().map(|f| stats::analyse(f, opts.bond_gap)).collect();
    let lc = nets.iter().map(|n| n.clusters.largest()).max().unwrap_or(1).max(1);
    for (n, (f, net)) in frames.iter().zip(nets).enumerate() {
        snapshot_figure(f, &net, n, lc, out, axis, index)?;
        let (step, time, label) = (f.step, axis.time(f.step), label_of(axis, f.step));
        let a = angles::bond_angles_deg(&net.graph);
        if !a.is_empty() {
            let d = angles::angle_density(&a, 90);
            for &(th, v) in &d {
                ang_t.row(&[&step, &time, &th, &v]);
            }
            c.ang_s.push(Series::line(label.clone(), d));
        }
        let d = f.mean_diameter();
        let g = sk::sk_grid(f, 10.0 / d);
        let r = sk::radial(&g);
        for &(k, s) in &r {
            sk_t.row(&[&step, &time, &k, &s]);
        }
        if let Some((kp, xi)) = sk::peak_length(&r, std::f64::consts::PI / d) {
            xi_t.row(&[&step, &time, &kp, &xi]);
            c.xi_pts.push((time, xi));
        }
        c.sk_s.push(Series::line(label.clone(), r));
        if n + 1 == frames.len() {
            final_structure(f, &g, opts.bond_gap, out, index, &label)?;
        }
    }
    if !c.ang_s.is_empty() {
        let title = "Bond angle distribution";
        let plot = LinePlot::new(title, "bond angle theta (deg)", "probability density (1/deg)", c.ang_s);
        Figure { fig: "2c", stem: "bond_angles", title }.line_plot(out, &ang_t, &plot, Legend::UpperRight, index)?;
    }
    let plot = LinePlot::new("Structure factor", "k (1/d)", "S(k)", c.sk_s).log(true, true);
    Figure { fig: "2h, 3b", stem: "structure_factor", title: "Structure factor S(k)" }.line_plot(
        out,
        &sk_t,
        &plot,
        Legend::LowerRight,
        index,
    )?;
    let half_box = frames.last().map_or(f64::INFINITY, |f| 0.5 * f.bx.len[0].min(f.bx.len[1]));
    if !c.xi_pts.is_empty() && c.xi_pts.iter().all(|p| p.1 >= half_box) {
        xi_t.save(&out.join("xi.csv"))?;
        index.notes.push(format!(
            "xi (xi.csv): the S(k) peak sits at the box scale in every snapshot (xi >= {half_box} d, half the box): no structure length to draw"
        ));
    } else if !c.xi_pts.is_empty() {
        let xl = format!("time ({})", axis.label());
        let plot = LinePlot::new("Peak length xi = 2 pi / k_peak", xl, "xi (d)", vec![Series::markers("xi", c.xi_pts)]);
        Figure { fig: "2h", stem: "xi", title: "Characteristic length xi" }.line_plot(
            out,
            &xi_t,
            &plot,
            Legend::UpperRight,
            index,
        )?;
    }
    Ok(())
}

/// Snapshot `n` (2a): the spheres coloured by their cluster size over `lc`.
fn snapshot_figure(
    f: &Frame,
    net: &stats::Network,
    n: usize,
    lc: usize,
    out: &Path,
    axis: &TimeAxis,
    index: &mut Index,
) -> Result<(), String> {
    let size = net.clusters.size_of_each();
    let value: Vec<f64> = size.iter().map(|&s| s as f64 / lc as f64).collect();
    let mut t = Table::new("id,x,y,radius,cluster_size,normalised_size");
    for i in 0..f.len() {
        let p = f.bx.wrap(f.pos[i]);
        t.row(&[&f.id[i], &p[0], &p[1], &f.radius[i], &size[i], &value[i]]);
    }
    let (stem, when) = (format!("snapshot_{n}"), label_of(axis, f.step));
    let title = format!("Snapshot at {when}, coloured by cluster size");
    Figure { fig: "2a", stem: &stem, title: &title }.write(out, &t.text, index, |png| {
        let scale = format!("cluster size / {lc} (the largest in the snapshots)");
        snapshot(png, &format!("Spheres at {when}"), &f.bx, &f.pos, &f.radius, &value, &scale)
    })
}

/// The structure of the last chosen frame: g(r), g(x, y), S(kx, ky) (3a) and P(Z) (3d).
fn final_structure(
    f: &Frame,
    g: &sk::SkGrid,
    bond_gap: f64,
    out: &Path,
    index: &mut Index,
    when: &str,
) -> Result<(), String> {
    let r = gr::radial(f, 10.0, 0.02);
    let mut t = Table::new("r,g");
    for &(a, b) in &r {
        t.row(&[&a, &b]);
    }
    let plot = LinePlot::new(format!("Pair distribution at {when}"), "r (d)", "g(r)", vec![Series::line("g(r)", r)]);
    Figure { fig: "3a", stem: "gr", title: "Pair distribution function g(r)" }.line_plot(
        out,
        &t,
        &plot,
        Legend::UpperRight,
        index,
    )?;
    let m = gr::map(f, 5.0, 0.1);
    Figure { fig: "3a", stem: "gr_map", title: "Pair distribution g(x, y)" }.write(
        out,
        &m.to_csv(["x", "y", "g"]),
        index,
        |png| heat_map(png, &format!("g(x, y) at {when}"), ["x (d)", "y (d)", "g(x, y)"], &m, Some(3.0)),
    )?;
    let m = sk::map(g);
    let cap = {
        let mut v = m.value.clone();
        v.sort_by(f64::total_cmp);
        v.get(v.len() * 99 / 100).cloned()
    };
    Figure { fig: "3a", stem: "sk_map", title: "Structure factor S(kx, ky)" }.write(
        out,
        &m.to_csv(["kx", "ky", "S"]),
        index,
        |png| heat_map(png, &format!("S(kx, ky) at {when}"), ["kx (1/d)", "ky (1/d)", "S(kx, ky)"], &m, cap),
    )?;
    coordination_figure(f, bond_gap, out, index, when)
}

/// The coordination number distribution P(Z) of frame `f` (3d).
fn coordination_figure(f: &Frame, bond_gap: f64, out: &Path, index: &mut Index, when: &str) -> Result<(), String> {
    let net = stats::analyse(f, bond_gap);
    let zmax = (0..net.graph.n).map(|i| net.graph.z(i)).max().unwrap_or(0).max(6);
    let mut h = vec![0usize; zmax + 1];
    for i in 0..net.graph.n {
        h[net.graph.z(i)] += 1;
    }
    let mut t = Table::new("z,fraction");
    let n = f.len().max(1) as f64;
    let pts: Vec<(f64, f64)> = h.iter().enumerate().map(|(z, &c)| (z as f64, c as f64 / n)).collect();
    for p in &pts {
        t.row(&[&p.0, &p.1]);
    }
    let plot = LinePlot::new(
        format!("Coordination number at {when}"),
        "Z (bonds per sphere)",
        "fraction of spheres",
        vec![Series::markers("P(Z)", pts)],
    );
    Figure { fig: "3d", stem: "z_distribution", title: "Coordination number distribution" }.line_plot(
        out,
        &t,
        &plot,
        Legend::UpperRight,
        index,
    )
}

fn spectrum_figure(
    slices: &[(i64, std::path::PathBuf)],
    out: &Path,
    opts: &Options,
    axis: &TimeAxis,
    index: &mut Index,
) -> Result<(), String> {
    let tl = axis.label();
    let mut t = Table::new("step,time,k,E");
    let mut s = Vec::new();
    for k in pick(slices.len(), opts.snapshots) {
        let (step, p) = &slices[k];
        let sl = crate::io::slice::read_slice(&p.to_string_lossy())?;
        let e = crate::fluid::spectrum::energy_spectrum(&sl);
        for &(kk, ee) in &e {
            t.row(&[step, &axis.time(*step), &kk, &ee]);
        }
        if e.iter().all(|p| p.1 <= 0.0) {
            // a fluid at rest (the slice at step 0): nothing for a log axis, and no legend entry
            index
                .notes
                .push(format!("spectrum at {tl} = {}: the fluid is at rest, so not drawn", fmt_t(axis.time(*step))));
            continue;
        }
        s.push(Series::line(label_of(axis, *step), e));
    }
    let plot =
        LinePlot::new("Energy spectrum of the fluid at z = 0.5 d", "k (1/length)", "E(k) (velocity^2 x length)", s)
            .log(true, true);
    Figure { fig: "2g", stem: "spectrum", title: "Fluid energy spectrum" }.line_plot(
        out,
        &t,
        &plot,
        Legend::LowerLeft,
        index,
    )
}

fn stress_figure(path: &str, out: &Path, index: &mut Index) -> Result<(), String> {
    let pts = crate::io::stress::read_stress(path)?;
    let mut s = Vec::new();
    let mut t = Table::new("direction,G,points");
    let fits = crate::rheology::moduli(&pts, 0.01).map_err(|e| format!("{path}: {e}"))?;
    for (d, g, n) in &fits {
        t.row(&[d, g, n]);
        let curve: Vec<(f64, f64)> = pts.iter().filter(|p| &p.direction == d).map(|p| (p.strain, p.sigma_xy)).collect();
        s.push(Series::markers(format!("{d}: G = {g:.4}"), curve));
    }
    t.save(&out.join("modulus.csv"))?;
    let mut c = Table::new("direction,strain,sigma_xy");
    for p in &pts {
        c.row(&[&p.direction, &p.strain, &p.sigma_xy]);
    }
    let plot = LinePlot::new("Shear stress against strain", "strain gamma", "sigma_xy (stress units)", s);
    Figure { fig: "4b", stem: "stress_strain", title: "Stress-strain curves (G in modulus.csv)" }.line_plot(
        out,
        &c,
        &plot,
        Legend::UpperRight,
        index,
    )
}
