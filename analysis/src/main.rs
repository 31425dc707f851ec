//! `spinner-analysis`: observables and figures of spinner-gel runs (see analysis/README.md).

use clap::{Parser, Subcommand, ValueEnum};
use spinner_analysis::io::dump::{for_each_frame, read_step};
use spinner_analysis::io::run_info::RunInfo;
use spinner_analysis::network::{angles, stats};
use spinner_analysis::table::Table;
use spinner_analysis::{dynamics, fluid, io, plot, report, rheology, structure};

#[derive(Parser)]
#[command(name = "spinner-analysis", version, about = "Analysis of spinner-gel runs: LAMMPS dumps and lb/spinner fluid slices in, CSV tables and PNG figures out", long_about = None)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(clap::Args, Clone)]
struct Common {
    /// Bond when the surface gap |r_ij| - (a_i + a_j) is below this (length units)
    #[arg(long, default_value_t = 0.01)]
    bond_gap: f64,
    /// Write the table to FILE instead of standard output
    #[arg(long, value_name = "FILE")]
    out: Option<String>,
}

#[derive(Clone, Copy, ValueEnum)]
enum TimeUnit {
    /// omega t / 2 pi
    Laps,
    /// t / t_b (give --tb)
    Tb,
}

#[derive(clap::Args)]
struct GrArgs {
    dump: String,
    /// Timestep of the frame (default: the last frame)
    #[arg(long)]
    step: Option<i64>,
    /// Largest r (capped at half the box side)
    #[arg(long, default_value_t = 10.0)]
    rmax: f64,
    /// Bin width in r
    #[arg(long, default_value_t = 0.02)]
    dr: f64,
    /// Also write the 2D map g(x, y) as CSV (x,y,g) to FILE and as PNG beside it
    #[arg(long, value_name = "FILE")]
    map: Option<String>,
    /// Bin side of the 2D map
    #[arg(long, default_value_t = 0.05)]
    map_bin: f64,
    /// Half width of the 2D map
    #[arg(long, default_value_t = 5.0)]
    map_rmax: f64,
    #[arg(long, value_name = "FILE")]
    out: Option<String>,
}

#[derive(clap::Args)]
struct SkArgs {
    dump: String,
    /// Timestep of the frame (default: the last frame)
    #[arg(long)]
    step: Option<i64>,
    /// Largest |k|
    #[arg(long, default_value_t = 10.0)]
    kmax: f64,
    /// Also write the 2D map S(kx, ky) as CSV (kx,ky,S) to FILE and as PNG beside it
    #[arg(long, value_name = "FILE")]
    map: Option<String>,
    /// Write the peak length xi = 2 pi / k_peak of every frame to FILE (step,k_peak,xi)
    #[arg(long, value_name = "FILE")]
    xi: Option<String>,
    /// The peak for xi is sought at k up to this (default pi / d: lengths above 2 d)
    #[arg(long)]
    xi_kmax: Option<f64>,
    #[arg(long, value_name = "FILE")]
    out: Option<String>,
}

#[derive(clap::Args)]
struct MsdArgs {
    dump: String,
    /// Time unit of the lag
    #[arg(long, value_enum)]
    time_unit: Option<TimeUnit>,
    /// Spin rate omega (default: run_info.txt beside the dump); with no omega or no dt known, the lag is in steps
    #[arg(long)]
    omega: Option<f64>,
    /// Time step dt (default: run_info.txt beside the dump); with no omega or no dt known, the lag is in steps
    #[arg(long)]
    dt: Option<f64>,
    /// Time unit t_b for --time-unit tb (in the units of dt)
    #[arg(long)]
    tb: Option<f64>,
    /// Most time origins per lag
    #[arg(long, default_value_t = 100)]
    origins: usize,
    #[arg(long, value_name = "FILE")]
    out: Option<String>,
}

#[derive(Subcommand)]
enum Command {
    /// Network statistics per frame: step,n_atoms,n_bonds,n_clusters,largest_fraction,percolates,mean_z,monomer_fraction,branching_fraction,loops,cycle_rank,chirality
    Frames {
        dump: String,
        #[command(flatten)]
        common: Common,
        /// Use every N-th frame
        #[arg(long, default_value_t = 1)]
        every: usize,
    },
    /// Surface gaps per frame: step,min_gap,median_nearest_gap,pairs_closer (the smallest gap of any pair, the median of each sphere's gap to its nearest neighbour, the pairs closer than --close)
    Gaps {
        dump: String,
        /// Count the pairs whose surface gap is below this (length units)
        #[arg(long, default_value_t = 0.05)]
        close: f64,
        /// Look for neighbours this far from a sphere's surface (a sphere with none has no nearest gap)
        #[arg(long, default_value_t = 1.0)]
        reach: f64,
        /// Use every N-th frame
        #[arg(long, default_value_t = 1)]
        every: usize,
        /// Write the table to FILE instead of standard output
        #[arg(long, value_name = "FILE")]
        out: Option<String>,
    },
    /// Cluster size distribution per frame: step,size,count
    ClusterSizes {
        dump: String,
        #[command(flatten)]
        common: Common,
        #[arg(long, default_value_t = 1)]
        every: usize,
    },
    /// Density of the angle between two bonds of one sphere: theta_deg,density
    BondAngles {
        dump: String,
        /// Timestep of the frame (default: the last frame)
        #[arg(long)]
        step: Option<i64>,
        /// Number of bins over 0-180 degrees
        #[arg(long, default_value_t = 90)]
        bins: usize,
        #[command(flatten)]
        common: Common,
    },
    /// Radial pair distribution function: r,g
    Gr(GrArgs),
    /// Static structure factor, radially averaged, k from 2 pi / L: k,S
    Sk(SkArgs),
    /// Mean squared displacement from unwrapped positions: lag,msd (lag in omega t when omega and dt are known, from the options or run_info.txt beside the dump, else steps)
    Msd(MsdArgs),
    /// Cluster angular velocity against cluster size (clusters of 2 or more, over all frames): size,omega_clu,count
    ClusterRotation {
        dump: String,
        #[command(flatten)]
        common: Common,
        #[arg(long, default_value_t = 1)]
        every: usize,
    },
    /// Energy spectrum of the in-plane velocity over fluid nodes only: k,E (step,k,E for several slices)
    Spectrum {
        #[arg(required = true)]
        slices: Vec<String>,
        #[arg(long, value_name = "FILE")]
        out: Option<String>,
    },
    /// Shear modulus from a linear fit of sigma_xy against strain, per direction: direction,G,points
    Modulus {
        stress_csv: String,
        /// Fit only |strain| below this
        #[arg(long, default_value_t = 0.01)]
        max_strain: f64,
        #[arg(long, value_name = "FILE")]
        out: Option<String>,
    },
    /// Shear modulus from the thermo table of LAMMPS or LIGGGHTS logs (e.g. lammps-inputs/liggghts/shear.in), a row per log: run,G,intercept,points,peak_sigma,strain_at_peak
    ShearLog {
        #[arg(required = true)]
        logs: Vec<String>,
        /// Thermo column of the shear strain
        #[arg(long, default_value = "v_strain_now")]
        strain: String,
        /// Thermo column of the shear stress
        #[arg(long, default_value = "v_sigma")]
        stress: String,
        /// Fit only strains above this
        #[arg(long, default_value_t = 0.002)]
        min_strain: f64,
        /// Fit only strains below this
        #[arg(long, default_value_t = 0.012)]
        max_strain: f64,
        #[arg(long, value_name = "FILE")]
        out: Option<String>,
    },
    /// Every figure the run directory (or a sweep of run directories) allows: PNG + CSV + index.md
    Report {
        rundir: String,
        /// Output directory (default RUNDIR/report)
        #[arg(long, value_name = "DIR")]
        out: Option<String>,
        #[arg(long, default_value_t = 0.01)]
        bond_gap: f64,
        /// Frames for S(k), g(r), bond angles and snapshots
        #[arg(long, default_value_t = 6)]
        snapshots: usize,
    },
    /// Gelation timelines of several runs side by side, grouped into modes by run_info.txt keys and averaged over each mode's runs: timelines.csv, timelines_mean.csv, bonds_per_sphere.png, largest_fraction.png, timelines.md
    Timelines {
        #[arg(required = true)]
        rundirs: Vec<String>,
        /// Output directory
        #[arg(long, value_name = "DIR")]
        out: String,
        #[arg(long, default_value_t = 0.01)]
        bond_gap: f64,
        /// The run_info.txt keys that name a mode (comma-separated; a run without `code` is lbspinner's)
        #[arg(long, default_value = report::timelines::DEFAULT_GROUP)]
        group: String,
    },
    /// The figure of the solver's examples/tau_scan.rs: spinner torque and drag error against tau, both weightings (one CSV per resolution)
    TauScan {
        #[arg(required = true)]
        csvs: Vec<String>,
        /// The PNG to write
        #[arg(long, value_name = "FILE")]
        out: String,
    },
}

fn main() {
    let cli = Cli::parse();
    if let Err(e) = run(cli.command) {
        eprintln!("ERROR: {e}");
        std::process::exit(1);
    }
}

fn check_positive(name: &str, v: f64) -> Result<(), String> {
    if v > 0.0 && v.is_finite() {
        Ok(())
    } else {
        Err(format!("{name} {v} must be positive"))
    }
}

fn check_at_least_one(name: &str, v: usize) -> Result<(), String> {
    if v >= 1 {
        Ok(())
    } else {
        Err(format!("{name} {v} must be at least 1"))
    }
}

/// The most bins or grid cells a table or map may have (8 bytes each: 800 MB).
const MAX_CELLS: f64 = 1e8;

/// Refuse a grid of `cells` cells before it is allocated, naming the options that set it.
fn check_cells(cells: f64, what: &str, options: &str) -> Result<(), String> {
    if cells <= MAX_CELLS {
        Ok(())
    } else {
        Err(format!("{options} make {what} of {cells:.3e} cells; at most {MAX_CELLS:e} are allowed"))
    }
}

/// A 2D map as CSV (columns `names`) to `csv` and as a heat map to the PNG beside it.
fn write_map(
    csv: &str,
    map: &structure::gr::Map2,
    names: [&str; 3],
    title: &str,
    labels: [&str; 3],
    vmax: Option<f64>,
) -> Result<(), String> {
    std::fs::write(csv, map.to_csv(names)).map_err(|e| format!("cannot write {csv}: {e}"))?;
    plot::heat_map(&std::path::Path::new(csv).with_extension("png"), title, labels, map, vmax)
}

fn run(cmd: Command) -> Result<(), String> {
    match cmd {
        Command::Frames { dump, common, every } => {
            check_nonneg_gap(common.bond_gap)?;
            check_at_least_one("--every", every)?;
            let mut t = Table::new(stats::FRAMES_HEADER);
            for_each_frame(&dump, every, |f| {
                t.text += &stats::frame_stats(&f, common.bond_gap).csv_row();
                t.text.push('\n');
                Ok(())
            })?;
            t.write_to(common.out.as_deref())
        }
        Command::Gaps { dump, close, reach, every, out } => {
            check_positive("--close", close)?;
            check_positive("--reach", reach)?;
            check_at_least_one("--every", every)?;
            let mut t = Table::new(structure::gaps::GAPS_HEADER);
            for_each_frame(&dump, every, |f| {
                t.text += &structure::gaps::frame_gaps(&f, close, reach).csv_row();
                t.text.push('\n');
                Ok(())
            })?;
            t.write_to(out.as_deref())
        }
        Command::ClusterSizes { dump, common, every } => {
            check_nonneg_gap(common.bond_gap)?;
            check_at_least_one("--every", every)?;
            let mut t = Table::new("step,size,count");
            for_each_frame(&dump, every, |f| {
                let net = stats::analyse(&f, common.bond_gap);
                for (s, c) in net.clusters.size_histogram() {
                    t.row(&[&f.step, &s, &c]);
                }
                Ok(())
            })?;
            t.write_to(common.out.as_deref())
        }
        Command::BondAngles { dump, step, bins, common } => {
            check_nonneg_gap(common.bond_gap)?;
            check_at_least_one("--bins", bins)?;
            check_cells(bins as f64, "a histogram", &format!("--bins {bins}"))?;
            let f = read_step(&dump, step)?;
            let net = stats::analyse(&f, common.bond_gap);
            let mut t = Table::new("theta_deg,density");
            for (a, d) in angles::angle_density(&angles::bond_angles_deg(&net.graph), bins) {
                t.row(&[&a, &d]);
            }
            t.write_to(common.out.as_deref())
        }
        Command::Gr(a) => gr(a),
        Command::Sk(a) => sk(a),
        Command::Msd(a) => msd(a),
        Command::ClusterRotation { dump, common, every } => cluster_rotation(dump, common, every),
        Command::Spectrum { slices, out } => spectrum(slices, out),
        Command::Modulus { stress_csv, max_strain, out } => {
            check_positive("--max-strain", max_strain)?;
            let pts = io::stress::read_stress(&stress_csv)?;
            let mut t = Table::new("direction,G,points");
            for (d, g, n) in rheology::moduli(&pts, max_strain).map_err(|e| format!("{stress_csv}: {e}"))? {
                t.row(&[&d, &g, &n]);
            }
            t.write_to(out.as_deref())
        }
        Command::ShearLog { logs, strain, stress, min_strain, max_strain, out } => {
            shear_log(&logs, &strain, &stress, [min_strain, max_strain], out)
        }
        Command::Report { rundir, out, bond_gap, snapshots } => report_cmd(rundir, out, bond_gap, snapshots),
        Command::Timelines { rundirs, out, bond_gap, group } => {
            check_nonneg_gap(bond_gap)?;
            let dirs: Vec<std::path::PathBuf> = rundirs.iter().map(std::path::PathBuf::from).collect();
            report::timelines::compare_timelines(&dirs, std::path::Path::new(&out), bond_gap, &group)?;
            eprintln!("timelines: {out}/timelines.md");
            Ok(())
        }
        Command::TauScan { csvs, out } => {
            report::tau_scan::tau_scan_figure(&csvs, std::path::Path::new(&out))?;
            eprintln!("tau-scan: {out}");
            Ok(())
        }
    }
}

/// `cluster-rotation`: the mean cluster spin against the cluster size over the frames.
fn cluster_rotation(dump: String, common: Common, every: usize) -> Result<(), String> {
    check_nonneg_gap(common.bond_gap)?;
    check_at_least_one("--every", every)?;
    let mut samples = Vec::new();
    for_each_frame(&dump, every, |f| {
        let net = stats::analyse(&f, common.bond_gap);
        samples.extend(dynamics::rotation::cluster_omegas(&f, &net.clusters).map_err(|e| format!("{dump}: {e}"))?);
        Ok(())
    })?;
    let mut t = Table::new("size,omega_clu,count");
    for (s, w, c) in dynamics::rotation::by_size(&samples) {
        t.row(&[&s, &w, &c]);
    }
    t.write_to(common.out.as_deref())
}

/// `spectrum`: E(k) of each slice (with its step when there are several).
fn spectrum(slices: Vec<String>, out: Option<String>) -> Result<(), String> {
    let several = slices.len() > 1;
    let mut t = Table::new(if several { "step,k,E" } else { "k,E" });
    for p in &slices {
        let s = io::slice::read_slice(p)?;
        let step = s.step.map_or("NA".to_string(), |v| v.to_string());
        for (k, e) in fluid::spectrum::energy_spectrum(&s) {
            if several {
                t.row(&[&step, &k, &e]);
            } else {
                t.row(&[&k, &e]);
            }
        }
    }
    t.write_to(out.as_deref())
}

/// `shear-log`: the modulus and peak stress of each log's stress-strain curve.
fn shear_log(logs: &[String], strain: &str, stress: &str, window: [f64; 2], out: Option<String>) -> Result<(), String> {
    let [min_strain, max_strain] = window;
    if !(min_strain.is_finite() && min_strain < max_strain && max_strain.is_finite()) {
        return Err(format!("--min-strain {min_strain} must be below --max-strain {max_strain}"));
    }
    let mut t = Table::new("run,G,intercept,points,peak_sigma,strain_at_peak");
    for log in logs {
        let curve = io::lammps_log::Log::read(log)?.thermo_pairs(strain, stress);
        if curve.is_empty() {
            return Err(format!("{log}: no thermo table with columns {strain} and {stress}"));
        }
        let f = rheology::shear_fit(&curve, min_strain, max_strain).map_err(|e| format!("{log}: {e}"))?;
        let run = std::path::Path::new(log).file_stem().map_or(log.clone(), |s| s.to_string_lossy().into());
        t.row(&[&run, &f.g, &f.intercept, &f.points, &f.peak_sigma, &f.strain_at_peak]);
    }
    t.write_to(out.as_deref())
}

/// `gr`: g(r) of one frame, and its 2D map when asked.
fn gr(a: GrArgs) -> Result<(), String> {
    let GrArgs { dump, step, rmax, dr, map, map_bin, map_rmax, out } = a;
    for (n, v) in [("--rmax", rmax), ("--dr", dr), ("--map-bin", map_bin), ("--map-rmax", map_rmax)] {
        check_positive(n, v)?;
    }
    check_cells(rmax / dr, "a histogram", &format!("--rmax {rmax} and --dr {dr}"))?;
    if map.is_some() {
        check_cells(
            (2.0 * map_rmax / map_bin).powi(2),
            "a map",
            &format!("--map-rmax {map_rmax} and --map-bin {map_bin}"),
        )?;
    }
    let f = read_step(&dump, step)?;
    let mut t = Table::new("r,g");
    for (r, g) in structure::gr::radial(&f, rmax, dr) {
        t.row(&[&r, &g]);
    }
    if let Some(m) = map {
        let gm = structure::gr::map(&f, map_rmax, map_bin);
        write_map(
            &m,
            &gm,
            ["x", "y", "g"],
            &format!("g(x, y), step {}", f.step),
            ["x (d)", "y (d)", "g(x, y)"],
            Some(3.0),
        )?;
    }
    t.write_to(out.as_deref())
}

/// `sk`: S(k) of one frame, its 2D map and the peak length of every frame when asked.
fn sk(a: SkArgs) -> Result<(), String> {
    let SkArgs { dump, step, kmax, map, xi, xi_kmax, out } = a;
    check_positive("--kmax", kmax)?;
    if let Some(x) = xi_kmax {
        check_positive("--xi-kmax", x)?;
    }
    let f = read_step(&dump, step)?;
    let d = f.mean_diameter();
    // the grid has (2 mx + 1)(my + 1) wavevectors, m = kmax L / (2 pi) along each side
    let m = |l: f64| (kmax * l / (2.0 * std::f64::consts::PI)).floor();
    let cells = (2.0 * m(f.bx.len[0]) + 1.0) * (m(f.bx.len[1]) + 1.0);
    // each wavevector costs a pass over the spheres: a tenth of the table limit
    if cells > MAX_CELLS / 10.0 {
        return Err(format!(
            "--kmax {kmax} in a {} x {} box makes a grid of {cells:.3e} wavevectors; at most {:e} are allowed (kmax up to {:.4})",
            f.bx.len[0],
            f.bx.len[1],
            MAX_CELLS / 10.0,
            kmax * (MAX_CELLS / 10.0 / cells).sqrt()
        ));
    }
    let g = structure::sk::sk_grid(&f, kmax);
    let mut t = Table::new("k,S");
    for (k, s) in structure::sk::radial(&g) {
        t.row(&[&k, &s]);
    }
    if let Some(m) = map {
        let sm = structure::sk::map(&g);
        let labels = ["kx (1/d)", "ky (1/d)", "S(kx, ky)"];
        write_map(&m, &sm, ["kx", "ky", "S"], &format!("S(kx, ky), step {}", f.step), labels, None)?;
    }
    if let Some(xf) = xi {
        let kcut = xi_kmax.unwrap_or(std::f64::consts::PI / d).min(kmax);
        let mut x = Table::new("step,k_peak,xi");
        for_each_frame(&dump, 1, |fr| {
            let r = structure::sk::radial(&structure::sk::sk_grid(&fr, kcut));
            if let Some((k, l)) = structure::sk::peak_length(&r, kcut) {
                x.row(&[&fr.step, &k, &l]);
            }
            Ok(())
        })?;
        x.save(std::path::Path::new(&xf))?;
    }
    t.write_to(out.as_deref())
}

/// `msd`: the mean squared displacement against the lag in the time unit asked for.
fn msd(a: MsdArgs) -> Result<(), String> {
    let MsdArgs { dump, time_unit, omega, dt, tb, origins, out } = a;
    check_at_least_one("--origins", origins)?;
    for (n, v) in [("--omega", omega), ("--dt", dt), ("--tb", tb)] {
        if let Some(v) = v {
            check_positive(n, v)?;
        }
    }
    let info = RunInfo::beside(&dump)?;
    let mut traj = dynamics::msd::Trajectories::new();
    for_each_frame(&dump, 1, |f| traj.push(&f))?;
    let m = dynamics::msd::msd(&traj, origins).map_err(|e| format!("{dump}: {e}"))?;
    let dt = dt.or(info.as_ref().and_then(|i| i.get_f64("dt")));
    let omega = omega.or(info.as_ref().and_then(|i| i.get_f64("omega")));
    let (scale, unit) = match time_unit {
        Some(TimeUnit::Laps) => {
            let w = omega.ok_or("--time-unit laps needs --omega (or omega in run_info.txt beside the dump)")?;
            let dt = dt.ok_or("--time-unit laps needs --dt (or dt in run_info.txt beside the dump)")?;
            (w * dt / (2.0 * std::f64::consts::PI), "laps")
        }
        Some(TimeUnit::Tb) => {
            let tb = tb.ok_or("--time-unit tb needs --tb T")?;
            let dt = dt.ok_or("--time-unit tb needs --dt (or dt in run_info.txt beside the dump)")?;
            (dt / tb, "t/t_b")
        }
        None => match (omega, dt) {
            (Some(w), Some(dt)) => (w * dt, "omega t"),
            _ => (1.0, "steps (no omega and dt: give --omega and --dt, or run_info.txt beside the dump)"),
        },
    };
    eprintln!("msd: lag in {unit}");
    let mut t = Table::new("lag,msd");
    for (lag, v) in m {
        t.row(&[&(lag as f64 * scale), &v]);
    }
    t.write_to(out.as_deref())
}

/// `report`: every figure of a run directory or sweep.
fn report_cmd(rundir: String, out: Option<String>, bond_gap: f64, snapshots: usize) -> Result<(), String> {
    check_nonneg_gap(bond_gap)?;
    check_at_least_one("--snapshots", snapshots)?;
    if snapshots > 100 {
        return Err(format!("--snapshots {snapshots} must be at most 100 (each is a set of figures)"));
    }
    let out = out.unwrap_or_else(|| format!("{}/report", rundir.trim_end_matches('/')));
    let opts = report::Options { bond_gap, snapshots };
    let index = report::report(std::path::Path::new(&rundir), std::path::Path::new(&out), &opts)?;
    eprintln!("report: {}", index.display());
    Ok(())
}

/// A surface gap from 0 to below one diameter (d = 1 in the inputs' units).
fn check_nonneg_gap(gap: f64) -> Result<(), String> {
    if (0.0..1.0).contains(&gap) {
        Ok(())
    } else {
        Err(format!("--bond-gap {gap} must be at least 0 and below 1 (a surface gap, in units of the diameter d = 1)"))
    }
}
