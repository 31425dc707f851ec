//! Units: the map between the LAMMPS unit system of the input and lattice units, the grid size
//! of the box, and the table of dimensionless groups the fix prints at setup (DESIGN section 3).
//!
//! Lattice units: length dx, time dt_LB = nevery dt, mass rho dx^3. So a physical velocity is
//! `u_lat * dx / dt_LB`, a force `F_lat * rho dx^4 / dt_LB^2` and a torque that times dx.

use crate::params::FixParams;
use std::f64::consts::PI;

/// Lattice sound speed in lattice units, c_s = 1/sqrt(3).
pub const CS_LATTICE: f64 = 0.577_350_269_189_625_8;

/// The simulation box as LAMMPS sees it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BoxGeometry {
    pub lo: [f64; 3],
    pub hi: [f64; 3],
    pub periodic: [bool; 3],
}

/// Global extrema over the spheres of the fix group, reduced over all ranks by the shim.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SphereStats {
    pub count: u64,
    pub d_min: f64,
    pub d_max: f64,
    pub m_min: f64,
    pub speed_max: f64,
    pub omega_max: f64,
}

/// Derived lattice quantities of one run.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LatticeUnits {
    /// Lattice spacing (length).
    pub dx: f64,
    /// LB time step nevery * dt (time).
    pub dt_lb: f64,
    /// Kinematic viscosity in lattice units, nu dt_LB / dx^2.
    pub nu_lattice: f64,
    /// BGK relaxation time tau = 1/2 + 3 nu_lattice.
    pub tau: f64,
    /// Fluid density (mass/length^3): the unit of lattice density.
    pub density: f64,
    /// Number of lattice nodes along x, y, z.
    pub nodes: [usize; 3],
}

/// Whole number of `dx` in `length`, or an error naming the axis.
fn whole_cells(axis: &str, length: f64, dx: f64) -> Result<usize, String> {
    let cells = length / dx;
    let rounded = cells.round();
    if rounded < 1.0 || (cells - rounded).abs() > 1e-6 * rounded.max(1.0) {
        return Err(format!(
            "fix lb/spinner needs a box that is a whole number of dx along {axis}: \
             L{axis} = {length} is {cells} times dx = {dx}"
        ));
    }
    Ok(rounded as usize)
}

impl LatticeUnits {
    /// Derive the lattice of a run and refuse the impossible ones.
    pub fn new(params: &FixParams, dt: f64, geometry: &BoxGeometry) -> Result<LatticeUnits, String> {
        if !(dt.is_finite() && dt > 0.0) {
            return Err(format!("fix lb/spinner needs a positive timestep, got {dt}"));
        }
        for (axis, &periodic) in ["x", "y"].iter().zip(&geometry.periodic[..2]) {
            if !periodic {
                return Err(format!(
                    "fix lb/spinner needs a periodic box along {axis} (boundary p); the fluid is periodic in x and y"
                ));
            }
        }
        if geometry.periodic[2] {
            return Err(
                "fix lb/spinner puts no-slip walls at zlo and zhi: the box must be non-periodic along z (boundary f, m or s)"
                    .into(),
            );
        }
        let dx = params.dx;
        let mut nodes = [0usize; 3];
        for (k, axis) in ["x", "y", "z"].iter().enumerate() {
            nodes[k] = whole_cells(axis, geometry.hi[k] - geometry.lo[k], dx)?;
        }
        let dt_lb = params.nevery as f64 * dt;
        let nu_lattice = params.kinematic_viscosity() * dt_lb / (dx * dx);
        let tau = 0.5 + 3.0 * nu_lattice;
        if !(tau > 0.5) || !tau.is_finite() {
            return Err(format!(
                "fix lb/spinner relaxation time tau = {tau} must be > 0.5 (tau = 1/2 + 3 (viscosity/density) nevery dt / dx^2)"
            ));
        }
        Ok(LatticeUnits { dx, dt_lb, nu_lattice, tau, density: params.density, nodes })
    }

    /// Physical speed of one lattice unit of velocity, dx / dt_LB.
    pub fn velocity_unit(&self) -> f64 {
        self.dx / self.dt_lb
    }

    /// Physical force of one lattice unit of force, rho dx^4 / dt_LB^2.
    pub fn force_unit(&self) -> f64 {
        self.density * self.dx.powi(4) / (self.dt_lb * self.dt_lb)
    }

    /// Physical torque of one lattice unit of torque, rho dx^5 / dt_LB^2.
    pub fn torque_unit(&self) -> f64 {
        self.force_unit() * self.dx
    }

    /// Physical speed of sound c_s = dx / (sqrt(3) dt_LB).
    pub fn sound_speed(&self) -> f64 {
        CS_LATTICE * self.velocity_unit()
    }
}

/// `x` with `digits` significant digits, in plain or exponent notation as C's `%g` chooses.
pub fn sig(x: f64, digits: usize) -> String {
    if x == 0.0 || !x.is_finite() {
        return format!("{x}");
    }
    let exponent = x.abs().log10().floor() as i32;
    if exponent < -4 || exponent >= digits as i32 {
        format!("{:.*e}", digits.saturating_sub(1), x)
    } else {
        let decimals = (digits as i32 - 1 - exponent).max(0) as usize;
        format!("{:.*}", decimals, x)
    }
}

/// Worker threads of the LB sweep on this rank.
fn threads_per_rank() -> usize {
    #[cfg(feature = "parallel")]
    return rayon::current_num_threads();
    #[cfg(not(feature = "parallel"))]
    return 1;
}

/// The setup report: a printable table and the warnings it raises.
#[derive(Debug)]
pub struct SetupReport {
    pub table: String,
    pub warnings: Vec<String>,
}

/// Refuse spheres the lattice cannot represent and build the table of dimensionless groups.
///
/// `alpha` in the expected spinning rate `|T_a| / (alpha pi eta d^3)` is the paper's wall
/// factor 1.31; it only sets the Mach and Reynolds estimates before anything spins.
pub fn setup_report(params: &FixParams, units: &LatticeUnits, stats: &SphereStats) -> Result<SetupReport, String> {
    const ALPHA_WALL: f64 = 1.31;
    let mut warnings = Vec::new();
    if stats.count > 0 && params.model == crate::params::Model::LatticeBoltzmann && stats.d_min < 2.0 * params.dx {
        return Err(format!(
            "fix lb/spinner needs spheres of at least 2 dx across: diameter {} < 2 dx = {}",
            stats.d_min,
            2.0 * params.dx
        ));
    }
    if params.lubrication.is_some() && stats.count > 0 && (stats.d_max - stats.d_min) > 1e-9 * stats.d_max {
        return Err(format!(
            "fix lb/spinner lubrication supports equal spheres only: diameters range from {} to {}",
            stats.d_min, stats.d_max
        ));
    }
    let eta = params.viscosity;
    let rho = params.density;
    let torque = params.active_torque.iter().map(|t| t * t).sum::<f64>().sqrt();
    let (d, m) = (stats.d_min, stats.m_min);
    let omega_active = if stats.count > 0 { torque / (ALPHA_WALL * PI * eta * d.powi(3)) } else { 0.0 };
    let omega = stats.omega_max.max(omega_active);
    let surface_speed = stats.speed_max + omega * 0.5 * stats.d_max;
    let mach = surface_speed / units.sound_speed();
    let reynolds = omega * rho * d * d / eta;
    let damping_time = m / (3.0 * PI * eta * d);
    let stokes = damping_time * omega;
    let sound_crossing = d / units.sound_speed();

    let mut t = String::new();
    let mut row = |name: &str, value: String| t.push_str(&format!("  {name:<44} {value}\n"));
    row("lattice nodes (x y z)", format!("{} {} {}", units.nodes[0], units.nodes[1], units.nodes[2]));
    row("lattice spacing dx", sig(units.dx, 6));
    row("LB time step dt_LB = nevery dt", sig(units.dt_lb, 6));
    row("lattice viscosity nu dt_LB / dx^2", sig(units.nu_lattice, 6));
    row("relaxation time tau", sig(units.tau, 6));
    row("sound speed c_s", sig(units.sound_speed(), 6));
    row("threads per rank (RAYON_NUM_THREADS)", format!("{}", threads_per_rank()));
    if stats.count > 0 {
        row("spheres in group", format!("{}", stats.count));
        row("nodes per diameter d/dx (smallest sphere)", sig(d / units.dx, 4));
        row("spin rate estimate omega (max of now, T/(1.31 pi eta d^3))", sig(omega, 6));
        row("Mach number of fastest surface u/c_s", sig(mach, 4));
        row("Reynolds number omega rho d^2 / eta", sig(reynolds, 4));
        row("Stokes number omega m / (3 pi eta d)", sig(stokes, 4));
        row("damping time m / (3 pi eta d)", sig(damping_time, 6));
        row("contact time sqrt(m/k)", "set by the pair style: keep it above the damping time".into());
        row("sound-crossing time d / c_s", sig(sound_crossing, 6));
    }
    let table = format!("fix lb/spinner lattice and dimensionless groups:\n{t}");
    if mach > 0.1 {
        warnings.push(format!(
            "fix lb/spinner: lattice Mach number {} > 0.1; compressibility errors grow (reduce nevery or dt)",
            sig(mach, 3)
        ));
    }
    if units.tau > 2.0 {
        warnings.push(format!(
            "fix lb/spinner: tau = {} > 2; half-way bounce-back walls lose accuracy (increase dx or reduce nevery)",
            sig(units.tau, 3)
        ));
    }
    if units.tau < 0.55 {
        warnings.push(format!("fix lb/spinner: tau = {} is close to 1/2; BGK may be unstable", sig(units.tau, 4)));
    }
    Ok(SetupReport { table, warnings })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::params::{FixParams, Model, SolidOperator, Weighting};

    fn params() -> FixParams {
        FixParams {
            dx: 0.25,
            density: 1.0,
            viscosity: 1.0,
            nevery: 10,
            active_torque: [0.0, 0.0, -1.0],
            solid: SolidOperator::Superposition,
            weighting: Weighting::NobleTorczynski,
            lubrication: None,
            output: None,
            vtk: None,
            model: Model::LatticeBoltzmann,
        }
    }

    fn geometry(lx: f64) -> BoxGeometry {
        BoxGeometry { lo: [0.0; 3], hi: [lx, 6.0, 3.0], periodic: [true, true, false] }
    }

    #[test]
    fn tau_follows_viscosity_and_nevery() {
        // nu_lat = 1 * (10 * 0.0006) / 0.0625 = 0.096, tau = 0.788
        let u = LatticeUnits::new(&params(), 6e-4, &geometry(6.0)).unwrap();
        assert!((u.nu_lattice - 0.096).abs() < 1e-12);
        assert!((u.tau - 0.788).abs() < 1e-12);
        assert_eq!(u.nodes, [24, 24, 12]);
        // a lattice velocity of 1 is dx/dt_LB
        assert!((u.velocity_unit() - 0.25 / 6e-3).abs() < 1e-12);
        assert!((u.force_unit() - 0.25f64.powi(4) / 36e-6).abs() < 1e-9);
    }

    #[test]
    fn refuses_bad_boxes() {
        let err = LatticeUnits::new(&params(), 1e-3, &geometry(6.1)).unwrap_err();
        assert!(err.contains("along x") && err.contains("6.1"), "{err}");
        let mut g = geometry(6.0);
        g.periodic[1] = false;
        assert!(LatticeUnits::new(&params(), 1e-3, &g).unwrap_err().contains("periodic box along y"));
        let mut g = geometry(6.0);
        g.periodic[2] = true;
        assert!(LatticeUnits::new(&params(), 1e-3, &g).unwrap_err().contains("non-periodic along z"));
        let mut p = params();
        p.viscosity = 1e-30;
        assert!(LatticeUnits::new(&p, 1e-3, &geometry(6.0)).unwrap_err().contains("tau"));
    }

    #[test]
    fn refuses_small_spheres_and_warns_on_mach() {
        let p = params();
        let u = LatticeUnits::new(&p, 6e-4, &geometry(6.0)).unwrap();
        let small = SphereStats { count: 1, d_min: 0.4, d_max: 1.0, m_min: 1.0, speed_max: 0.0, omega_max: 0.0 };
        assert!(setup_report(&p, &u, &small).unwrap_err().contains("diameter 0.4"));
        let fast = SphereStats { count: 1, d_min: 1.0, d_max: 1.0, m_min: 1.0, speed_max: 100.0, omega_max: 0.0 };
        let report = setup_report(&p, &u, &fast).unwrap();
        assert!(report.warnings.iter().any(|w| w.contains("Mach")));
        assert!(report.table.contains("relaxation time tau"));
    }
}
