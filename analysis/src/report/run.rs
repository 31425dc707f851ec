//! The figures of one run directory.

use super::{find_dump, find_slices, Index, Options};
use crate::dynamics::{msd, rotation};
use crate::io::dump::{for_each_frame, Frame};
use crate::io::run_info::{RunInfo, TimeAxis};
use crate::network::{angles, stats};
use crate::plot::{heat_map, line_plot, line_plot_with_legend, snapshot, LinePlot, Series};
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

fn dump_figures(dump: &str, out: &Path, opts: &Options, axis: &TimeAxis, index: &mut Index) -> Result<(), String> {
    let tl = axis.label();
    // Pass 1: statistics of every frame, cluster sizes, trajectories, cluster rotation.
    let mut rows: Vec<stats::FrameStats> = Vec::new();
    let mut sizes: Vec<(i64, Vec<(usize, usize)>)> = Vec::new();
    let mut traj = msd::Trajectories::new();
    let mut rot = Vec::new();
    let mut has_vel = true;
    let mut first_box = None;
    for_each_frame(dump, 1, |f| {
        first_box.get_or_insert(f.bx);
        let net = stats::analyse(&f, opts.bond_gap);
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
    let nf = rows.len();
    let first_box = first_box.ok_or_else(|| format!("{dump}: no frames"))?;
    let chosen = pick(nf, opts.snapshots);
    let label_of = |step: i64| format!("{tl} = {}", fmt_t(axis.time(step)));

    // Time series: frames table.
    let mut t = Table::new(&format!("step,time,{}", &stats::FRAMES_HEADER["step,".len()..]));
    for r in &rows {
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
        line_plot_with_legend(
            &out.join(format!("{stem}.png")),
            &LinePlot { title: title.into(), xlabel: xl.clone(), ylabel: yl.into(), series: s, ..Default::default() },
            legend,
        )?;
        std::fs::copy(out.join("frames.csv"), out.join(format!("{stem}.csv")))
            .map_err(|e| format!("cannot write {stem}.csv: {e}"))?;
        index.add(fig, title, stem);
    }

    // Cluster size distribution at the chosen frames (2f).
    let mut t = Table::new("step,time,size,count");
    let mut s = Vec::new();
    for &k in &chosen {
        let (step, h) = &sizes[k];
        for &(size, count) in h {
            t.row(&[step, &axis.time(*step), &size, &count]);
        }
        s.push(Series::markers(label_of(*step), h.iter().map(|&(a, b)| (a as f64, b as f64)).collect()));
    }
    t.save(&out.join("cluster_sizes.csv"))?;
    let biggest = sizes.iter().flat_map(|(_, h)| h.iter().map(|p| p.0)).max().unwrap_or(1);
    line_plot(
        &out.join("cluster_sizes.png"),
        &LinePlot {
            title: "Cluster size distribution".into(),
            xlabel: "cluster size N_clu (spheres)".into(),
            ylabel: "number of clusters".into(),
            series: s,
            // a log axis shows its ticks at powers of ten: only over two decades or more
            logx: biggest >= 100,
            logy: true,
        },
    )?;
    index.add("2f", "Cluster size distribution", "cluster_sizes");

    // MSD (2e).
    if nf >= 2 {
        match msd::msd(&traj, 100) {
            Ok(m) => {
                let scale = axis.omega_dt.unwrap_or(1.0);
                let pts: Vec<(f64, f64)> = m.iter().map(|&(l, v)| (l as f64 * scale, v)).collect();
                let mut t = Table::new("lag,msd");
                for p in &pts {
                    t.row(&[&p.0, &p.1]);
                }
                t.save(&out.join("msd.csv"))?;
                let mut s = vec![Series::line("MSD", pts.clone())];
                let positive: Vec<(f64, f64)> = pts.iter().cloned().filter(|p| p.0 > 0.0 && p.1 > 0.0).collect();
                if let (Some(&(l0, m0)), Some(&(l1, m1))) = (positive.first(), positive.last()) {
                    // slope 2 through the first lag, slope 1 through the last: each where it applies
                    s.push(Series::guide("slope 2 (ballistic)", vec![(l0, m0), (l1, m0 * (l1 / l0).powi(2))]));
                    s.push(
                        Series::guide("slope 1 (diffusive)", vec![(l0, m1 * (l0 / l1)), (l1, m1)])
                            .coloured((200, 60, 40)),
                    );
                }
                line_plot(
                    &out.join("msd.png"),
                    &LinePlot {
                        title: "Mean squared displacement".into(),
                        xlabel: format!("lag ({tl})"),
                        ylabel: "MSD (d^2)".into(),
                        series: s,
                        logx: true,
                        logy: true,
                    },
                )?;
                index.add("2e", "Mean squared displacement", "msd");
            }
            Err(e) => index.notes.push(format!("no MSD: {e}")),
        }
    }

    // Trajectories of up to 1000 spheres (2d), unwrapped from their start in the box.
    if nf >= 2 {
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
        t.save(&out.join("trajectories.csv"))?;
        crate::plot::paths(
            &out.join("trajectories.png"),
            &format!("Trajectories of {} spheres (unwrapped)", lines.len()),
            &first_box,
            &lines,
        )?;
        index.add("2d", "Sphere trajectories", "trajectories");
    }

    // Cluster rotation (Eq. 1).
    if has_vel && !rot.is_empty() {
        let b = rotation::by_size(&rot);
        let mut t = Table::new("size,omega_clu,count");
        for (s, w, c) in &b {
            t.row(&[s, w, c]);
        }
        t.save(&out.join("cluster_rotation.csv"))?;
        let (scale, ylabel) = match axis.omega {
            Some(w) if w > 0.0 => (1.0 / w, "|omega_clu| / omega (omega: the spin rate)"),
            _ => (1.0, "|omega_clu| (1/time unit of the dump)"),
        };
        let pts: Vec<(f64, f64)> = b.iter().map(|&(s, w, _)| (s as f64, w.abs() * scale)).collect();
        let biggest = b.iter().map(|p| p.0).max().unwrap_or(2);
        line_plot(
            &out.join("cluster_rotation.png"),
            &LinePlot {
                title: "Cluster rotation rate (Eq. 1)".into(),
                xlabel: "cluster size N_clu (spheres)".into(),
                ylabel: ylabel.into(),
                series: vec![Series::markers("mean over clusters and frames", pts)],
                logx: biggest >= 100,
                logy: true,
            },
        )?;
        index.add("Eq. 1", "Cluster rotation rate against size", "cluster_rotation");
    } else if !has_vel {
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

fn chosen_frame_figures(
    frames: &[Frame],
    out: &Path,
    opts: &Options,
    axis: &TimeAxis,
    index: &mut Index,
) -> Result<(), String> {
    let tl = axis.label();
    let label_of = |step: i64| format!("{tl} = {}", fmt_t(axis.time(step)));
    let mut ang_t = Table::new("step,time,theta_deg,density");
    let mut ang_s = Vec::new();
    let mut sk_t = Table::new("step,time,k,S");
    let mut sk_s = Vec::new();
    let mut xi_t = Table::new("step,time,k_peak,xi");
    let mut xi_pts = Vec::new();
    // one colour scale for every snapshot: cluster size over the largest in any of them
    let nets: Vec<stats::Network> = frames.iter().map(|f| stats::analyse(f, opts.bond_gap)).collect();
    let lc = nets.iter().map(|n| n.clusters.largest()).max().unwrap_or(1).max(1);
    for (n, (f, net)) in frames.iter().zip(nets).enumerate() {
        let value: Vec<f64> = net.clusters.size_of_each().iter().map(|&s| s as f64 / lc as f64).collect();
        let stem = format!("snapshot_{n}");
        snapshot(
            &out.join(format!("{stem}.png")),
            &format!("Spheres at {}", label_of(f.step)),
            &f.bx,
            &f.pos,
            &f.radius,
            &value,
            &format!("cluster size / {lc} (the largest in the snapshots)"),
        )?;
        let mut t = Table::new("id,x,y,radius,cluster_size,normalised_size");
        let size = net.clusters.size_of_each();
        for i in 0..f.len() {
            let p = f.bx.wrap(f.pos[i]);
            t.row(&[&f.id[i], &p[0], &p[1], &f.radius[i], &size[i], &value[i]]);
        }
        t.save(&out.join(format!("{stem}.csv")))?;
        index.add("2a", &format!("Snapshot at {}, coloured by cluster size", label_of(f.step)), &stem);

        let a = angles::bond_angles_deg(&net.graph);
        if !a.is_empty() {
            let d = angles::angle_density(&a, 90);
            for &(th, v) in &d {
                ang_t.row(&[&f.step, &axis.time(f.step), &th, &v]);
            }
            ang_s.push(Series::line(label_of(f.step), d));
        }
        let d = f.mean_diameter();
        let g = sk::sk_grid(f, 10.0 / d);
        let r = sk::radial(&g);
        for &(k, s) in &r {
            sk_t.row(&[&f.step, &axis.time(f.step), &k, &s]);
        }
        if let Some((kp, xi)) = sk::peak_length(&r, std::f64::consts::PI / d) {
            xi_t.row(&[&f.step, &axis.time(f.step), &kp, &xi]);
            xi_pts.push((axis.time(f.step), xi));
        }
        sk_s.push(Series::line(label_of(f.step), r));
        if n + 1 == frames.len() {
            final_structure(f, &g, opts.bond_gap, out, index, &label_of(f.step))?;
        }
    }
    if !ang_s.is_empty() {
        ang_t.save(&out.join("bond_angles.csv"))?;
        line_plot(
            &out.join("bond_angles.png"),
            &LinePlot {
                title: "Bond angle distribution".into(),
                xlabel: "bond angle theta (deg)".into(),
                ylabel: "probability density (1/deg)".into(),
                series: ang_s,
                ..Default::default()
            },
        )?;
        index.add("2c", "Bond angle distribution", "bond_angles");
    }
    sk_t.save(&out.join("structure_factor.csv"))?;
    line_plot_with_legend(
        &out.join("structure_factor.png"),
        &LinePlot {
            title: "Structure factor".into(),
            xlabel: "k (1/d)".into(),
            ylabel: "S(k)".into(),
            series: sk_s,
            logx: true,
            logy: true,
        },
        Legend::LowerRight,
    )?;
    index.add("2h, 3b", "Structure factor S(k)", "structure_factor");
    let half_box = frames.last().map_or(f64::INFINITY, |f| 0.5 * f.bx.len[0].min(f.bx.len[1]));
    if !xi_pts.is_empty() && xi_pts.iter().all(|p| p.1 >= half_box) {
        xi_t.save(&out.join("xi.csv"))?;
        index.notes.push(format!(
            "xi (xi.csv): the S(k) peak sits at the box scale in every snapshot (xi >= {half_box} d, half the box): no structure length to draw"
        ));
    } else if !xi_pts.is_empty() {
        xi_t.save(&out.join("xi.csv"))?;
        line_plot(
            &out.join("xi.png"),
            &LinePlot {
                title: "Peak length xi = 2 pi / k_peak".into(),
                xlabel: format!("time ({tl})"),
                ylabel: "xi (d)".into(),
                series: vec![Series::markers("xi", xi_pts)],
                ..Default::default()
            },
        )?;
        index.add("2h", "Characteristic length xi", "xi");
    }
    Ok(())
}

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
    t.save(&out.join("gr.csv"))?;
    line_plot(
        &out.join("gr.png"),
        &LinePlot {
            title: format!("Pair distribution at {when}"),
            xlabel: "r (d)".into(),
            ylabel: "g(r)".into(),
            series: vec![Series::line("g(r)", r)],
            ..Default::default()
        },
    )?;
    index.add("3a", "Pair distribution function g(r)", "gr");
    let m = gr::map(f, 5.0, 0.1);
    std::fs::write(out.join("gr_map.csv"), m.to_csv(["x", "y", "g"]))
        .map_err(|e| format!("cannot write gr_map.csv: {e}"))?;
    heat_map(&out.join("gr_map.png"), &format!("g(x, y) at {when}"), ["x (d)", "y (d)", "g(x, y)"], &m, Some(3.0))?;
    index.add("3a", "Pair distribution g(x, y)", "gr_map");
    let m = sk::map(g);
    std::fs::write(out.join("sk_map.csv"), m.to_csv(["kx", "ky", "S"]))
        .map_err(|e| format!("cannot write sk_map.csv: {e}"))?;
    let cap = {
        let mut v = m.value.clone();
        v.sort_by(f64::total_cmp);
        v.get(v.len() * 99 / 100).cloned()
    };
    heat_map(&out.join("sk_map.png"), &format!("S(kx, ky) at {when}"), ["kx (1/d)", "ky (1/d)", "S(kx, ky)"], &m, cap)?;
    index.add("3a", "Structure factor S(kx, ky)", "sk_map");
    // Coordination number distribution (3d).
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
    t.save(&out.join("z_distribution.csv"))?;
    line_plot(
        &out.join("z_distribution.png"),
        &LinePlot {
            title: format!("Coordination number at {when}"),
            xlabel: "Z (bonds per sphere)".into(),
            ylabel: "fraction of spheres".into(),
            series: vec![Series::markers("P(Z)", pts)],
            ..Default::default()
        },
    )?;
    index.add("3d", "Coordination number distribution", "z_distribution");
    Ok(())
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
        s.push(Series::line(format!("{tl} = {}", fmt_t(axis.time(*step))), e));
    }
    t.save(&out.join("spectrum.csv"))?;
    line_plot_with_legend(
        &out.join("spectrum.png"),
        &LinePlot {
            title: "Energy spectrum of the fluid at z = 0.5 d".into(),
            xlabel: "k (1/length)".into(),
            ylabel: "E(k) (velocity^2 x length)".into(),
            series: s,
            logx: true,
            logy: true,
        },
        Legend::LowerLeft,
    )?;
    index.add("2g", "Fluid energy spectrum", "spectrum");
    Ok(())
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
    c.save(&out.join("stress_strain.csv"))?;
    line_plot(
        &out.join("stress_strain.png"),
        &LinePlot {
            title: "Shear stress against strain".into(),
            xlabel: "strain gamma".into(),
            ylabel: "sigma_xy (stress units)".into(),
            series: s,
            ..Default::default()
        },
    )?;
    index.add("4b", "Stress-strain curves (G in modulus.csv)", "stress_strain");
    Ok(())
}
