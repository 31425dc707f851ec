//! Units: the map between the LAMMPS unit system of the input and lattice units, and the grid
//! size of the box. Every conversion between the two lives here.
//!
//! Lattice units: length dx, time dt_LB = nevery dt, mass rho dx^3. So a physical velocity is
//! `u_lat * dx / dt_LB`, a force `F_lat * rho dx^4 / dt_LB^2` and a torque that times dx.

use crate::error::{fmt_g, Result};
use crate::fix_error;
use crate::fluid::FluidSummary;
use crate::params::FixParams;
use crate::psm::{LatticeSphere, SphereMomentum};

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
    /// Largest active torque on a sphere (torque), as the shim evaluated it.
    pub torque_max: f64,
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
fn whole_cells(axis: &str, length: f64, dx: f64) -> Result<usize> {
    let cells = length / dx;
    let rounded = cells.round();
    if rounded < 1.0 || (cells - rounded).abs() > 1e-6 * rounded.max(1.0) {
        return Err(fix_error!(
            "needs a box that is a whole number of dx along {axis}: L{axis} = {} is {} times dx = {}",
            fmt_g(length),
            fmt_g(cells),
            fmt_g(dx)
        ));
    }
    if rounded > (1u64 << 31) as f64 {
        return Err(fix_error!("lattice of {} nodes along {axis} is too large", fmt_g(rounded)));
    }
    Ok(rounded as usize)
}

impl LatticeUnits {
    /// Derive the lattice of a run and refuse the impossible ones.
    pub fn new(params: &FixParams, dt: f64, geometry: &BoxGeometry) -> Result<LatticeUnits> {
        if !(dt.is_finite() && dt > 0.0) {
            return Err(fix_error!("needs a positive timestep, got {}", fmt_g(dt)));
        }
        for (axis, &periodic) in ["x", "y"].iter().zip(&geometry.periodic[..2]) {
            if !periodic {
                return Err(fix_error!(
                    "needs a periodic box along {axis} (boundary p); the fluid is periodic in x and y"
                ));
            }
        }
        if geometry.periodic[2] {
            return Err(fix_error!(
                "puts no-slip walls at zlo and zhi: the box must be non-periodic along z (boundary f, m or s)"
            ));
        }
        let dx = params.dx;
        let mut nodes = [0usize; 3];
        for (k, axis) in ["x", "y", "z"].iter().enumerate() {
            nodes[k] = whole_cells(axis, geometry.hi[k] - geometry.lo[k], dx)?;
        }
        let dt_lb = params.nevery as f64 * dt;
        let nu_lattice = params.kinematic_viscosity() * dt_lb / (dx * dx);
        let tau = 0.5 + 3.0 * nu_lattice;
        if tau.is_nan() || tau <= 0.5 || !tau.is_finite() {
            return Err(fix_error!(
                "relaxation time tau = {} must be > 0.5 (tau = 1/2 + 3 (viscosity/density) nevery dt / dx^2)",
                fmt_g(tau)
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

    /// A sphere in LAMMPS units (centre, radius, velocity, angular velocity) in lattice units,
    /// its centre measured from the box corner `lo`.
    pub fn sphere_to_lattice(&self, lo: [f64; 3], x: [f64; 3], radius: f64, v: [f64; 3], w: [f64; 3]) -> LatticeSphere {
        let (dx, dt) = (self.dx, self.dt_lb);
        LatticeSphere {
            centre: [0, 1, 2].map(|k| (x[k] - lo[k]) / dx),
            radius: radius / dx,
            velocity: v.map(|c| c * dt / dx),
            omega: w.map(|c| c * dt),
        }
    }

    /// Lattice force and torque to LAMMPS units: F = F_lat rho dx^4 / dt_LB^2, T = T_lat rho dx^5 / dt_LB^2.
    /// The lattice values are already the load *on the sphere* (see `psm_collide`): no sign flip.
    pub fn loads_to_lammps(&self, m: &SphereMomentum) -> ([f64; 3], [f64; 3]) {
        let (fu, tu) = (self.force_unit(), self.torque_unit());
        (m.force.map(|f| f * fu), m.torque.map(|t| t * tu))
    }

    /// Fluid totals in LAMMPS units: (kinetic energy, fastest speed, its lattice Mach number, mass).
    pub fn totals_to_lammps(&self, s: &FluidSummary) -> (f64, f64, f64, f64) {
        let mass_unit = self.density * self.dx.powi(3);
        let vu = self.velocity_unit();
        (s.kinetic_energy * mass_unit * vu * vu, s.max_speed * vu, s.max_speed / CS_LATTICE, s.mass * mass_unit)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn params() -> FixParams {
        FixParams { dx: 0.25, density: 1.0, viscosity: 1.0, nevery: 10, ..FixParams::default() }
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
    fn lever_arm_units_and_sphere_conversion() {
        let units = LatticeUnits { dx: 0.5, dt_lb: 0.1, nu_lattice: 0.1, tau: 0.8, density: 2.0, nodes: [8; 3] };
        let m = SphereMomentum { force: [0.0, 2.0, 0.0], torque: [0.0, 0.0, 2.0] };
        let (f, t) = units.loads_to_lammps(&m);
        // rho dx^4 / dt^2 = 2 * 0.0625 / 0.01 = 12.5
        assert!((f[1] - 25.0).abs() < 1e-12);
        assert!((t[2] - 12.5).abs() < 1e-12);
        let s = units.sphere_to_lattice([1.0, 0.0, 0.0], [2.0, 1.0, 0.5], 0.5, [1.0, 0.0, 0.0], [0.0, 0.0, 3.0]);
        assert_eq!(s.centre, [2.0, 2.0, 1.0]);
        assert_eq!(s.radius, 1.0);
        assert!((s.velocity[0] - 0.2).abs() < 1e-15 && (s.omega[2] - 0.3).abs() < 1e-15);
    }

    #[test]
    fn refuses_bad_boxes() {
        let err = LatticeUnits::new(&params(), 1e-3, &geometry(6.1)).unwrap_err().to_string();
        assert!(err.contains("along x") && err.contains("6.1"), "{err}");
        let mut g = geometry(6.0);
        g.periodic[1] = false;
        assert!(LatticeUnits::new(&params(), 1e-3, &g).unwrap_err().to_string().contains("periodic box along y"));
        let mut g = geometry(6.0);
        g.periodic[2] = true;
        assert!(LatticeUnits::new(&params(), 1e-3, &g).unwrap_err().to_string().contains("non-periodic along z"));
        let mut p = params();
        p.viscosity = 1e-30;
        assert!(LatticeUnits::new(&p, 1e-3, &geometry(6.0)).unwrap_err().to_string().contains("tau"));
        assert!(LatticeUnits::new(&params(), 1e-3, &geometry(1e300)).unwrap_err().to_string().contains("too large"));
    }
}
