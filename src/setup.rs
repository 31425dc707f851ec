//! What the fix checks and prints at setup: the spheres and the box it admits, and the table of
//! dimensionless groups with the warnings it raises.

use crate::error::{exact, fmt_g, sig, warning, Result};
use crate::fix_error;
use crate::params::{FixParams, HeldLoads, Model, SolidOperator, Weighting};
use crate::tau_error::{accurate_range, measured_error, measured_range, ACCURATE, MEASURED_AT};
use crate::units::{LatticeUnits, SphereStats};
use std::f64::consts::PI;

/// The box and the ghost reach of this rank, as far as the checks need them.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BoxChecks {
    pub lo: [f64; 3],
    pub hi: [f64; 3],
    pub triclinic: bool,
    /// LAMMPS's ghost cutoff (the smallest of `comm->cutghost`).
    pub cutghost: f64,
}

/// The reach ghosts must have: one diameter (a ghost's nodes) plus the lubrication cutoff.
pub fn ghost_reach(params: &FixParams, stats: &SphereStats) -> f64 {
    stats.d_max + params.lubrication.map_or(0.0, |[_, outer]| outer)
}

/// Refuse what the lattice and the ranks cannot represent.
pub fn admit(params: &FixParams, stats: &SphereStats, run: &BoxChecks) -> Result<()> {
    if run.triclinic {
        return Err(fix_error!("requires an orthogonal box"));
    }
    if stats.count > 0 && params.model == Model::LatticeBoltzmann && stats.d_min < 2.0 * params.dx {
        // every digit: %g would print "diameter 0.5 < 2 dx = 0.5" for 0.4999999
        return Err(fix_error!(
            "needs spheres of at least 2 dx across: diameter {} < 2 dx = {}",
            exact(stats.d_min),
            exact(2.0 * params.dx)
        ));
    }
    let side = [0, 1, 2].map(|k| run.hi[k] - run.lo[k]);
    if stats.count > 0 && stats.d_max >= side[0].min(side[1]).min(side[2]) {
        return Err(fix_error!(
            "a sphere of diameter {} does not fit the box ({} x {} x {}): it would overlap its own periodic \
             image or both walls",
            exact(stats.d_max),
            exact(side[0]),
            exact(side[1]),
            exact(side[2])
        ));
    }
    if params.lubrication.is_some() && stats.count > 0 && (stats.d_max - stats.d_min) > 1e-9 * stats.d_max {
        return Err(fix_error!(
            "lubrication supports equal spheres only: diameters range from {} to {}",
            exact(stats.d_min),
            exact(stats.d_max)
        ));
    }
    let reach = ghost_reach(params, stats);
    if stats.count > 0 && run.cutghost < reach {
        return Err(fix_error!(
            "needs ghost atoms out to one diameter plus the lubrication cutoff ({}), but the ghost cutoff is {}: \
             add 'comm_modify cutoff {}' (or larger)",
            fmt_g(reach),
            fmt_g(run.cutghost),
            fmt_g(reach)
        ));
    }
    if let Some(out) = &params.output {
        if !(out.z >= run.lo[2] && out.z <= run.hi[2]) {
            return Err(fix_error!(
                "output height Z = {} is outside the box (zlo {} to zhi {})",
                fmt_g(out.z),
                fmt_g(run.lo[2]),
                fmt_g(run.hi[2])
            ));
        }
    }
    Ok(())
}

/// Worker threads of the LB sweep on this rank.
fn threads_per_rank() -> usize {
    #[cfg(feature = "parallel")]
    return rayon::current_num_threads();
    #[cfg(not(feature = "parallel"))]
    return 1;
}

/// Cores this process may run on (its CPU affinity: `mpirun` binds each rank to one core when
/// there are at most two ranks).
fn cores_allowed() -> usize {
    std::thread::available_parallelism().map_or(1, |n| n.get())
}

/// A warning when the threads of this rank outnumber the cores it may use.
pub fn thread_warning(threads: usize, cores: usize) -> Option<String> {
    (threads > cores).then(|| {
        warning(format!(
            "{threads} threads per rank (RAYON_NUM_THREADS) but this rank may run on {cores} core(s) \
             only (CPU affinity: mpirun binds ranks to cores); the threads share them and run slower. \
             Use 'mpirun --bind-to none' or '--map-by slot:PE={threads}', or RAYON_NUM_THREADS={cores}"
        ))
    })
}

/// The tau the fix suggests when the loads are off: the paper's, inside the accurate range.
const SUGGESTED_TAU: f64 = 0.68;

/// The setup table's value for the measured load error at this run's tau (`tau_error`), and
/// the warning when it is 5% or more: outside the range of tau where the loads are within 5%
/// of the continuum, with the LB time step that gives the paper's tau. `nodes_per_d` is the
/// smallest sphere's d / dx (the table is for d = 4 dx).
pub fn tau_accuracy(
    solid: SolidOperator,
    weighting: Weighting,
    units: &LatticeUnits,
    nodes_per_d: f64,
) -> (String, Option<String>) {
    if solid != SolidOperator::Superposition {
        return ("not measured for solid nebb (docs/RESULTS.md: +25% torque at tau 0.68)".into(), None);
    }
    let tau = units.tau;
    let name = match weighting {
        Weighting::SolidFraction => "eps",
        Weighting::NobleTorczynski => "nt",
    };
    let (first, last) = measured_range();
    let error = measured_error(weighting, tau);
    let here =
        |e: &crate::tau_error::LoadError| format!("torque {:+.1}%, drag {:+.1}%", 100.0 * e.torque, 100.0 * e.drag);
    let mut value = match &error {
        Some(e) => format!("{} ({MEASURED_AT})", here(e)),
        None => format!("not measured: tau outside {} to {} ({MEASURED_AT})", fmt_g(first), fmt_g(last)),
    };
    let other_d = (nodes_per_d / 4.0 - 1.0).abs() > 0.05;
    if other_d {
        value += &format!("; this run has d = {} dx", sig(nodes_per_d, 3));
    }
    if error.is_some_and(|e| e.worst() < ACCURATE) {
        return (value, None);
    }
    let measured = match &error {
        Some(e) => format!("measured here: {}", here(e)),
        None => format!("this tau is outside the measured {} to {}", fmt_g(first), fmt_g(last)),
    };
    let resolution = if other_d {
        format!(
            " (measured at d = 4 dx; this run's smallest sphere has d = {} dx; at 8 dx the change with tau is about half as large)",
            sig(nodes_per_d, 3)
        )
    } else {
        String::new()
    };
    let dt_lb = units.dt_lb * (SUGGESTED_TAU - 0.5) / (tau - 0.5);
    let remedy = format!(
        "at fixed d / dx the loads change with tau; nevery * dt = {} gives tau = {SUGGESTED_TAU} (the paper's)",
        fmt_g(dt_lb)
    );
    let text = match accurate_range(weighting, ACCURATE) {
        Some((lo, hi)) => format!(
            "tau = {} is outside {lo:.3} to {hi:.3}, where the sphere loads are within 5% of the continuum with \
             weighting {name} at d = 4 dx{resolution}; {measured} (examples/tau_scan.rs, docs/RESULTS.md); {remedy}",
            fmt_g(tau)
        ),
        None => {
            let eps = accurate_range(Weighting::SolidFraction, ACCURATE)
                .map_or(String::new(), |(lo, hi)| format!("; weighting eps is within 5% for tau {lo:.3} to {hi:.3}"));
            format!(
                "weighting {name}: the sphere loads are 5% or more off the continuum at every tau from {} to {} at d = \
                 4 dx{resolution}; {measured} (examples/tau_scan.rs, docs/RESULTS.md){eps}",
                fmt_g(first),
                fmt_g(last)
            )
        }
    };
    (value, Some(warning(text)))
}

/// The setup report: a printable table and the warnings it raises.
#[derive(Debug)]
pub struct SetupReport {
    pub table: String,
    pub warnings: Vec<String>,
}

/// The table of dimensionless groups, and warnings for the values that spoil a run.
///
/// `alpha` in the expected spinning rate `|T_a| / (alpha pi eta d^3)` is the wall factor this
/// lattice gives (1.256, the protocol inputs' value; the paper's is 1.31); it only sets the Mach
/// and Reynolds estimates before anything spins.
pub fn setup_report(params: &FixParams, units: &LatticeUnits, stats: &SphereStats) -> SetupReport {
    // the wall factor this lattice gives a spinner between nodes (tests/lb_lammps.rs)
    const ALPHA_WALL: f64 = 1.256;
    let mut warnings = Vec::new();
    // whether the load error at this tau was warned of (which covers tau > 2)
    let mut tau_warned = false;
    let eta = params.viscosity;
    let rho = params.density;
    let torque = stats.torque_max;
    let (d, m) = (stats.d_min, stats.m_min);
    let omega_active = if stats.count > 0 { torque / (ALPHA_WALL * PI * eta * d.powi(3)) } else { 0.0 };
    let omega = stats.omega_max.max(omega_active);
    let surface_speed = stats.speed_max + omega * 0.5 * stats.d_max;
    let mach = surface_speed / units.sound_speed();
    let reynolds = omega * rho * d * d / eta;
    let damping_time = m / (3.0 * PI * eta * d);
    let stokes = damping_time * omega;
    let sound_crossing = d / units.sound_speed();

    let mut t = Rows::default();
    t.row("lattice nodes (x y z)", format!("{} {} {}", units.nodes[0], units.nodes[1], units.nodes[2]));
    t.row("lattice spacing dx", sig(units.dx, 6));
    t.row("LB time step dt_LB = nevery dt", sig(units.dt_lb, 6));
    t.row("lattice viscosity nu dt_LB / dx^2", sig(units.nu_lattice, 6));
    t.row("relaxation time tau", sig(units.tau, 6));
    t.row("sound speed c_s", sig(units.sound_speed(), 6));
    if params.has_fluid() {
        warnings.extend(storage_rows(params, &mut t));
    }
    let (threads, cores) = (threads_per_rank(), cores_allowed());
    t.row("threads per rank (RAYON_NUM_THREADS), cores allowed", format!("{threads}, {cores}"));
    warnings.extend(thread_warning(threads, cores));
    if stats.count > 0 {
        t.row("spheres in group", format!("{}", stats.count));
        t.row("nodes per diameter d/dx (smallest sphere)", sig(d / units.dx, 4));
        t.row("spin rate estimate omega (max of now, T/(1.256 pi eta d^3))", sig(omega, 6));
        t.row("Mach number of fastest surface u/c_s", sig(mach, 4));
        t.row("Reynolds number omega rho d^2 / eta", sig(reynolds, 4));
        t.row("Stokes number omega m / (3 pi eta d)", sig(stokes, 4));
        t.row("damping time m / (3 pi eta d)", sig(damping_time, 6));
        t.row("sound-crossing time d / c_s", sig(sound_crossing, 6));
        if params.has_fluid() {
            let (value, warned) = tau_accuracy(params.solid, params.weighting, units, d / units.dx);
            t.row("measured load error at this tau", value);
            tau_warned = warned.is_some();
            warnings.extend(warned);
        }
        contact_rows(params.stiffness, m, (damping_time, sound_crossing, omega), &mut t);
    }
    let table = format!("fix lb/spinner lattice and dimensionless groups:\n{}", t.0);
    if stats.count == 0 {
        warnings.push(warning("the fix's group has no spheres: the fluid runs alone (is the group right?)"));
    }
    if mach > 0.1 {
        warnings.push(warning(format!(
            "lattice Mach number {} > 0.1; compressibility errors grow (reduce nevery or dt)",
            sig(mach, 3)
        )));
    }
    if units.tau > 2.0 && !tau_warned {
        warnings.push(warning(format!(
            "tau = {} > 2; half-way bounce-back walls lose accuracy (increase dx or reduce nevery)",
            sig(units.tau, 3)
        )));
    }
    if units.tau < 0.55 {
        warnings.push(warning(format!("tau = {} is close to 1/2; BGK may be unstable", sig(units.tau, 4))));
    }
    SetupReport { table, warnings }
}

/// The setup table's rows, a name and a value each.
#[derive(Default)]
struct Rows(String);

impl Rows {
    fn row(&mut self, name: &str, value: String) {
        self.0.push_str(&format!("  {name:<52} {value}\n"));
    }
}

/// The rows of a fluid's storage and held loads; the warning of `held_loads partial`.
fn storage_rows(params: &FixParams, t: &mut Rows) -> Option<String> {
    let storage = match params.precision {
        crate::lattice::Precision::Double => "double (f_i as f64)",
        crate::lattice::Precision::Single => "single (f_i - w_i as f32; keyword precision)",
    };
    t.row("population storage", storage.into());
    let arithmetic = match params.arithmetic {
        crate::lattice::Arithmetic::Double => "double (keyword arithmetic)",
        crate::lattice::Arithmetic::Single => "single: f32, 2x the nodes per vector (keyword arithmetic)",
    };
    t.row("sweep arithmetic", arithmetic.into());
    let held = match params.held_loads {
        HeldLoads::Whole => "whole (keyword held_loads)".to_string(),
        HeldLoads::Partial(None) => "partial: the ranks' sub-domains (keyword held_loads)".to_string(),
        HeldLoads::Partial(Some([px, py])) => format!("partial: a virtual {px} x {py} grid (keyword held_loads)"),
    };
    t.row("loads held between LB updates", held);
    (params.held_loads != HeldLoads::Whole).then(|| {
        warning(
            "held_loads partial: between LB updates spheres cut by a sub-domain or periodic boundary keep only \
             part of their load (LAMMPS-LBM-PSM's held loads as released): a control, not physics",
        )
    })
}

/// The rows of the contact time against the damping time, the sound crossing and the spin
/// (keyword stiffness).
fn contact_rows(stiffness: Option<f64>, m: f64, (damping_time, sound_crossing, omega): (f64, f64, f64), t: &mut Rows) {
    match stiffness {
        Some(k) => {
            let contact = (m / k).sqrt();
            t.row("contact time sqrt(m/k) (keyword stiffness)", sig(contact, 6));
            let yes = |c: bool| if c { "yes" } else { "no (relaxed)" }.to_string();
            t.row("  damping time < contact time", yes(damping_time < contact));
            t.row("  both >= 10 d/c_s", yes(damping_time.min(contact) >= 10.0 * sound_crossing));
            if omega > 0.0 {
                t.row("  1/omega longer than both", yes(1.0 / omega > damping_time.max(contact)));
            }
        }
        None => t.row("contact time sqrt(m/k)", "unknown: give the pair stiffness with keyword stiffness".into()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::units::BoxGeometry;

    fn params() -> FixParams {
        FixParams { dx: 0.25, density: 1.0, viscosity: 1.0, nevery: 10, ..FixParams::default() }
    }

    fn run() -> BoxChecks {
        BoxChecks { lo: [0.0; 3], hi: [6.0, 6.0, 3.0], triclinic: false, cutghost: 1.5 }
    }

    fn units() -> LatticeUnits {
        units_dt(6e-4)
    }

    /// The test box's units at time step `dt` (tau = 0.5 + 0.288 dt / 6e-4).
    fn units_dt(dt: f64) -> LatticeUnits {
        let geometry = BoxGeometry { lo: [0.0; 3], hi: [6.0, 6.0, 3.0], periodic: [true, true, false] };
        LatticeUnits::new(&params(), dt, &geometry).unwrap()
    }

    fn stats(d_min: f64, speed: f64) -> SphereStats {
        SphereStats { count: 1, d_min, d_max: 1.0, m_min: 1.0, speed_max: speed, omega_max: 0.0, torque_max: 1.0 }
    }

    #[test]
    fn refuses_small_spheres_short_ghosts_and_slices_outside() {
        let err = |p: &FixParams, s: &SphereStats, r: &BoxChecks| admit(p, s, r).unwrap_err().to_string();
        assert!(err(&params(), &stats(0.4, 0.0), &run()).contains("diameter 0.4"));
        assert!(err(&params(), &stats(0.49999999, 0.0), &run()).contains("diameter 0.49999999 < 2 dx = 0.5"));
        let wide = SphereStats { d_max: 3.0, ..stats(1.0, 0.0) };
        assert!(err(&params(), &wide, &run()).contains("a sphere of diameter 3 does not fit the box (6 x 6 x 3)"));
        let mut lub = params();
        lub.lubrication = Some([0.001, 0.25]);
        let unequal = SphereStats { d_max: 1.0000001, ..stats(1.0, 0.0) };
        assert!(err(&lub, &unequal, &run()).contains("diameters range from 1 to 1.0000001"));
        let short = BoxChecks { cutghost: 0.9, ..run() };
        assert!(err(&params(), &stats(1.0, 0.0), &short).contains("comm_modify cutoff 1"));
        let mut p = params();
        p.output = Some(crate::params::SliceOutput { every: 10, prefix: "s".into(), z: 5.0 });
        assert!(err(&p, &stats(1.0, 0.0), &run()).contains("output height Z = 5 is outside the box"));
        let tri = BoxChecks { triclinic: true, ..run() };
        assert!(err(&params(), &stats(1.0, 0.0), &tri).contains("orthogonal"));
        assert!(admit(&params(), &stats(1.0, 0.0), &run()).is_ok());
    }

    #[test]
    fn more_threads_than_cores_is_warned() {
        assert!(thread_warning(2, 2).is_none());
        let w = thread_warning(2, 1).unwrap();
        assert!(w.contains("2 threads per rank") && w.contains("1 core(s)") && w.contains("--bind-to none"), "{w}");
    }

    #[test]
    fn table_and_warnings() {
        let report = setup_report(&params(), &units(), &stats(1.0, 100.0));
        assert!(report.warnings.iter().any(|w| w.contains("Mach")));
        assert!(report.table.contains("relaxation time tau"));
        assert!(report.table.contains("give the pair stiffness"));
        let mut p = params();
        p.stiffness = Some(100.0);
        let report = setup_report(&p, &units(), &stats(1.0, 0.0));
        let row = report.table.lines().find(|l| l.contains("contact time sqrt(m/k) (keyword stiffness)")).unwrap();
        assert!(row.ends_with(" 0.100000"), "{row}");
        let none = SphereStats { count: 0, ..stats(1.0, 0.0) };
        assert!(setup_report(&params(), &units(), &none).warnings.iter().any(|w| w.contains("group has no spheres")));
        assert!(!report.warnings.iter().any(|w| w.contains("group has no spheres")));
    }

    #[test]
    fn the_load_error_at_this_tau_and_the_range_warning() {
        let (sup, eps, nt) = (SolidOperator::Superposition, Weighting::SolidFraction, Weighting::NobleTorczynski);
        // tau 0.68, the paper's: a row of the table, inside the range, no warning
        let paper = units_dt(3.75e-4);
        assert!((paper.tau - 0.68).abs() < 1e-12);
        let (value, warned) = tau_accuracy(sup, eps, &paper, 4.0);
        assert_eq!(value, "torque +4.6%, drag -0.6% (d = 4 dx, examples/tau_scan.rs 2026-12-22)");
        assert!(warned.is_none(), "{warned:?}");
        // tau 0.788 (dt 6e-4): between the rows 0.75 and 0.8, interpolated in ln(tau - 1/2)
        let (value, warned) = tau_accuracy(sup, eps, &units(), 4.0);
        let f = (0.288f64.ln() - 0.25f64.ln()) / (0.3f64.ln() - 0.25f64.ln());
        let torque = -0.0919 + f * (-0.1658 + 0.0919);
        assert!(value.starts_with(&format!("torque {:+.1}%, ", 100.0 * torque)), "{value} ({torque})");
        let w = warned.unwrap();
        assert!(
            w.starts_with(
                "fix lb/spinner: tau = 0.788 is outside 0.678 to 0.726, where the sphere loads are within 5%"
            ) && w.contains(&format!("measured here: torque {:+.1}%", 100.0 * torque))
                && w.contains("nevery * dt = 0.00375 gives tau = 0.68"),
            "{w}"
        );
        // another resolution is named in the row and the warning
        let (value, warned) = tau_accuracy(sup, eps, &units(), 8.0);
        assert!(value.ends_with("; this run has d = 8.00 dx"), "{value}");
        assert!(warned.unwrap().contains("this run's smallest sphere has d = 8.00 dx"));
        // weighting nt: off by 5% or more everywhere, even at tau 0.68
        let w = tau_accuracy(sup, nt, &paper, 4.0).1.unwrap();
        assert!(
            w.contains("weighting nt: the sphere loads are 5% or more off the continuum at every tau from 0.51 to 2.5")
        );
        assert!(
            w.contains("torque -36.1%, drag -20.6%")
                && w.ends_with("weighting eps is within 5% for tau 0.678 to 0.726")
        );
        // outside the measured range; the other solid operator is not measured
        let (value, warned) = tau_accuracy(sup, eps, &units_dt(0.05), 4.0);
        assert!(value.starts_with("not measured: tau outside 0.51 to 2.5"), "{value}");
        assert!(warned.unwrap().contains("this tau is outside the measured 0.51 to 2.5"));
        let (value, warned) = tau_accuracy(SolidOperator::NonEquilibriumBounceBack, eps, &paper, 4.0);
        assert!(value.starts_with("not measured for solid nebb") && warned.is_none());
        // in the report: the row; above tau 2 the load warning replaces the walls' one, which
        // stays for a fluid without spheres
        let high = units_dt(4e-3); // tau 2.42
        let report = setup_report(&params(), &high, &stats(1.0, 0.0));
        assert!(report.table.contains("measured load error at this tau"), "{}", report.table);
        assert!(
            report.warnings.iter().any(|w| w.contains("tau = 2.42 is outside 0.678 to 0.726")),
            "{:?}",
            report.warnings
        );
        assert!(!report.warnings.iter().any(|w| w.contains("half-way bounce-back")));
        let none = SphereStats { count: 0, ..stats(1.0, 0.0) };
        assert!(setup_report(&params(), &high, &none).warnings.iter().any(|w| w.contains("half-way bounce-back")));
        let report = setup_report(&params(), &paper, &stats(1.0, 0.0));
        assert!(!report.warnings.iter().any(|w| w.contains("within 5%")), "{:?}", report.warnings);
    }
}
