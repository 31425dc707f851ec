//! The solver object behind the bridge: validated parameters, the lattice of the current run
//! and the hydrodynamic model.

use crate::bridge::ffi::{BoxInfo, FixArgs, FluidTotals, SetupOutput, SphereData, SphereSummary};
use crate::bridge::guard;
use crate::coupling::{Drag, HydroCoupling, LbCoupling, SphereLoads, Spheres};
use crate::decomposition::{local_grid, LocalTransport, MpiTransport, Subdomain, Transport};
use crate::params::{FixParams, Model};
use crate::units::{setup_report, BoxGeometry, LatticeUnits, SphereStats, CS_LATTICE};

enum Hydro {
    Drag(Drag),
    Lb(Box<LbCoupling>),
}

pub struct Solver {
    params: FixParams,
    units: Option<LatticeUnits>,
    model: Option<Hydro>,
    /// A fluid read from a restart file, loaded when setup builds the lattice.
    pending_restart: Option<Vec<f64>>,
}

/// First value of a restart blob: marks it as this fix's, with the format version.
const RESTART_MAGIC: f64 = 7_041_979.0 + 0.001;

impl Solver {
    pub fn new(args: &FixArgs) -> Result<Solver, String> {
        let params = FixParams::from_args(args)?;
        Ok(Solver { params, units: None, model: None, pending_restart: None })
    }

    fn build_model(&self, geometry: &BoxInfo, units: &LatticeUnits) -> Result<Hydro, String> {
        Ok(match self.params.model {
            Model::Drag { gamma, gamma_r } => Hydro::Drag(Drag { gamma, gamma_r }),
            Model::LatticeBoltzmann => {
                let sub = Subdomain {
                    lo: geometry.lo,
                    hi: geometry.hi,
                    sublo: geometry.sublo,
                    subhi: geometry.subhi,
                    procgrid: geometry.procgrid,
                };
                let grid = local_grid(&sub, units.dx, units.nodes)?;
                let transport: Box<dyn Transport> = if geometry.nprocs == 1 {
                    Box::new(LocalTransport)
                } else {
                    let n = geometry.procneigh;
                    // SAFETY: the handle is LAMMPS's live world communicator.
                    Box::new(unsafe { MpiTransport::from_fortran(geometry.comm_fortran, [[n[0], n[1]], [n[2], n[3]]]) })
                };
                Hydro::Lb(Box::new(LbCoupling::new(&self.params, *units, geometry.lo, grid, transport)))
            }
        })
    }

    fn setup_inner(&mut self, geometry: &BoxInfo, summary: &SphereSummary) -> Result<SetupOutput, String> {
        let box_geometry = BoxGeometry { lo: geometry.lo, hi: geometry.hi, periodic: geometry.periodic };
        let units = LatticeUnits::new(&self.params, geometry.dt, &box_geometry)?;
        let stats = SphereStats {
            count: summary.count,
            d_min: summary.d_min,
            d_max: summary.d_max,
            m_min: summary.m_min,
            speed_max: summary.speed_max,
            omega_max: summary.omega_max,
        };
        let report = setup_report(&self.params, &units, &stats)?;
        let rebuild = match (&self.model, &self.units) {
            (Some(_), Some(old)) => old.nodes != units.nodes,
            _ => true,
        };
        if rebuild {
            self.model = Some(self.build_model(geometry, &units)?);
            if let Some(blob) = self.pending_restart.take() {
                match &mut self.model {
                    Some(Hydro::Lb(lb)) => lb.restore(&blob)?,
                    _ => {
                        return Err("fix lb/spinner: the restart file holds a fluid but this fix has model drag".into())
                    }
                }
            }
        } else if let Some(Hydro::Lb(lb)) = &mut self.model {
            let old = lb.units().dt_lb;
            if (old - units.dt_lb).abs() > 1e-12 * old {
                return Err(format!(
                    "fix lb/spinner: the LB time step nevery * dt changed from {old} to {} between runs; \
                     the fluid state cannot follow (keep the timestep, or unfix and redefine the fix to restart the fluid)",
                    units.dt_lb
                ));
            }
        }
        self.units = Some(units);
        Ok(SetupOutput { table: report.table, warnings: report.warnings })
    }

    pub fn setup(&mut self, geometry: &BoxInfo, summary: &SphereSummary) -> Result<SetupOutput, String> {
        guard(|| self.setup_inner(geometry, summary))
    }

    pub fn couple(&mut self, step: i64, data: SphereData) -> Result<(), String> {
        guard(|| {
            let (spheres, mut loads) = unpack(data)?;
            match self.model.as_mut().ok_or("fix lb/spinner: couple called before setup")? {
                Hydro::Drag(d) => d.couple(&spheres, &mut loads),
                Hydro::Lb(lb) => {
                    lb.couple(&spheres, &mut loads)?;
                    lb.write_outputs(step, &self.params)
                }
            }
        })
    }

    /// Kinetic energy, fastest speed, lattice Mach number and mass of the fluid, LAMMPS units.
    pub fn fluid_totals(&self) -> Result<FluidTotals, String> {
        guard(|| {
            Ok(match &self.model {
                Some(Hydro::Lb(lb)) => {
                    let s = lb.summary();
                    let u = lb.units();
                    let mass_unit = u.density * u.dx.powi(3);
                    FluidTotals {
                        kinetic_energy: s.kinetic_energy * mass_unit * u.velocity_unit().powi(2),
                        max_speed: s.max_speed * u.velocity_unit(),
                        mach: s.max_speed / CS_LATTICE,
                        mass: s.mass * mass_unit,
                    }
                }
                _ => FluidTotals::default(),
            })
        })
    }

    /// The fix's global restart state (collective): magic, then the fluid for model lb.
    pub fn restart_blob(&self) -> Result<Vec<f64>, String> {
        guard(|| {
            let mut blob = vec![RESTART_MAGIC, if matches!(self.model, Some(Hydro::Lb(_))) { 1.0 } else { 0.0 }];
            if let Some(Hydro::Lb(lb)) = &self.model {
                blob.extend(lb.restart_blob());
            }
            Ok(blob)
        })
    }

    /// Take the state written by `restart_blob`; the fluid is loaded at the next setup.
    pub fn read_restart(&mut self, blob: &[f64]) -> Result<(), String> {
        guard(|| {
            if blob.len() < 2 || blob[0] != RESTART_MAGIC {
                return Err(
                    "fix lb/spinner: the restart file's data for this fix is not from this version of lb/spinner"
                        .into(),
                );
            }
            let has_fluid = blob[1] == 1.0;
            match (has_fluid, self.params.model) {
                (true, Model::LatticeBoltzmann) => self.pending_restart = Some(blob[2..].to_vec()),
                (false, Model::Drag { .. }) => {}
                (true, _) => return Err("fix lb/spinner: the restart file holds a fluid but this fix has model drag".into()),
                (false, _) => return Err("fix lb/spinner: the restart file holds no fluid (it was written with model drag) but this fix has model lb".into()),
            }
            Ok(())
        })
    }

    /// Lubrication corrections of one DEM step (see `crate::lubrication`).
    pub fn lubricate(&self, data: SphereData) -> Result<(), String> {
        guard(|| {
            let cut = self.params.lubrication.ok_or("fix lb/spinner: lubrication is off")?;
            let (spheres, mut loads) = unpack(data)?;
            crate::lubrication::lubricate(&spheres, self.params.viscosity, cut, &mut loads)
        })
    }
}

/// The bridge's sphere arrays as checked views: kinematics and the loads to fill.
fn unpack(data: SphereData<'_>) -> Result<(Spheres<'_>, SphereLoads<'_>), String> {
    let spheres = Spheres::new(data.n_owned, data.x, data.v, data.omega, data.radius, data.tag)?;
    let loads = SphereLoads::new(spheres.len(), data.force, data.torque)?;
    Ok((spheres, loads))
}
