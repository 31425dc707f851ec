//! The solver object behind the bridge: validated parameters, the lattice of the current run
//! and the hydrodynamic model.

use crate::bridge::ffi::{BoxInfo, FixArgs, SetupOutput, SphereSummary};
use crate::bridge::guard;
use crate::coupling::{Drag, HydroCoupling, SphereLoads, Spheres};
use crate::params::{FixParams, Model};
use crate::units::{setup_report, BoxGeometry, LatticeUnits, SphereStats};

pub struct Solver {
    params: FixParams,
    units: Option<LatticeUnits>,
    model: Option<Box<dyn HydroCoupling>>,
}

impl Solver {
    pub fn new(args: &FixArgs) -> Result<Solver, String> {
        let params = FixParams::from_args(args)?;
        if params.model == Model::LatticeBoltzmann {
            return Err("fix lb/spinner model lb (the lattice-Boltzmann fluid) is not implemented in this version; use model drag".into());
        }
        Ok(Solver { params, units: None, model: None })
    }

    pub fn params(&self) -> &FixParams {
        &self.params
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
        if self.model.is_none() || self.units.map(|u| u.nodes) != Some(units.nodes) {
            self.model = Some(match self.params.model {
                Model::Drag { gamma, gamma_r } => Box::new(Drag { gamma, gamma_r }),
                Model::LatticeBoltzmann => unreachable!("refused in Solver::new"),
            });
        }
        self.units = Some(units);
        Ok(SetupOutput { table: report.table, warnings: report.warnings })
    }

    pub fn setup(&mut self, geometry: &BoxInfo, summary: &SphereSummary) -> Result<SetupOutput, String> {
        guard(|| self.setup_inner(geometry, summary))
    }

    #[allow(clippy::too_many_arguments)]
    pub fn couple(
        &mut self,
        n_owned: usize,
        x: &[f64],
        v: &[f64],
        omega: &[f64],
        radius: &[f64],
        tag: &[i64],
        force: &mut [f64],
        torque: &mut [f64],
    ) -> Result<(), String> {
        guard(|| {
            let spheres = Spheres::new(n_owned, x, v, omega, radius, tag)?;
            let mut loads = SphereLoads::new(spheres.len(), force, torque)?;
            let model = self.model.as_mut().ok_or("fix lb/spinner: couple called before setup")?;
            model.couple(&spheres, &mut loads)
        })
    }
}
