//! The solver behind the fix: validated parameters, the lattice of the current run, the
//! hydrodynamic model, when to couple, and the restart record. It knows nothing of the bridge;
//! `bridge.rs` converts the shim's structs into the types used here.

use crate::coupling::{Drag, HydroCoupling, LbCoupling, SphereLoads, Spheres};
use crate::decomposition::{local_grid, LocalTransport, MpiTransport, Subdomain, Transport};
use crate::error::{fmt_g, warning, Error, Result};
use crate::fix_error;
use crate::io::restart::{Checksum, FluidConstants, RecordHeader};
use crate::lubrication::{LubricationCutoffs, NearPairs};
use crate::params::{FixParams, Model};
use crate::setup::{admit, setup_report, BoxChecks, SetupReport};
use crate::timing::{timed, RunTimes};
use crate::units::{BoxGeometry, LatticeUnits, SphereStats};
use std::cell::{Cell, RefCell};

/// The box, this rank's part of it and what MPI needs, at setup (or at a restart read).
#[derive(Clone, Copy, Debug)]
pub struct RunContext {
    pub geometry: BoxGeometry,
    pub subdomain: Subdomain,
    pub checks: BoxChecks,
    /// LAMMPS's `comm->procneigh`: ranks of the minus/plus neighbours along x, y, z.
    pub procneigh: [i32; 6],
    /// `MPI_Comm_c2f(world)`: LAMMPS's communicator, for the fluid's halo exchange.
    pub comm_fortran: i64,
    pub nprocs: i32,
    /// The DEM timestep.
    pub dt: f64,
}

pub struct Solver {
    params: FixParams,
    model: Option<Box<dyn HydroCoupling>>,
    /// The box the model was built for; a different box is refused, never followed silently.
    built_box: Option<BoxGeometry>,
    /// This rank's sub-domain (sublo, subhi) when the lattice was split over the ranks: a
    /// different one (balance, fix balance) is refused, never followed silently.
    built_subdomain: Option<([f64; 3], [f64; 3])>,
    /// Timestep of the last coupling call, carried through restarts.
    last_coupled: Option<i64>,
    /// A sphere overlapping a wall is reported once.
    warned_wall: bool,
    /// Checksum of a restart record being written, chunk by chunk.
    restart_sum: Checksum,
    /// A note on the fluid read from a restart file (its viscosity changed), for the next setup.
    restart_note: Option<String>,
    /// Phase times: cumulative ones of the fix outside the model, and a snapshot at setup.
    output_seconds: f64,
    lubrication_seconds: Cell<f64>,
    updates: u64,
    lubrication_steps: Cell<u64>,
    run_start: RunTimes,
    /// The Verlet list of near pairs, kept across DEM steps (its content never changes a result).
    near_pairs: RefCell<NearPairs>,
    /// The lubrication cutoffs of `params` (lubrication on).
    cutoffs: Option<LubricationCutoffs>,
}

impl Solver {
    pub fn new(params: FixParams) -> Solver {
        Solver {
            cutoffs: LubricationCutoffs::of(&params),
            params,
            model: None,
            built_box: None,
            built_subdomain: None,
            last_coupled: None,
            warned_wall: false,
            restart_sum: Checksum::default(),
            restart_note: None,
            output_seconds: 0.0,
            lubrication_seconds: Cell::new(0.0),
            updates: 0,
            lubrication_steps: Cell::new(0),
            run_start: RunTimes::default(),
            near_pairs: RefCell::new(NearPairs::new()),
        }
    }

    /// Phase times accumulated since the fix was made.
    fn times_so_far(&self) -> RunTimes {
        let mut t = RunTimes {
            updates: self.updates,
            lubrication_steps: self.lubrication_steps.get(),
            lubrication_builds: self.near_pairs.borrow().builds(),
            output: self.output_seconds,
            lubrication: self.lubrication_seconds.get(),
            ..RunTimes::default()
        };
        if let Some(model) = &self.model {
            model.add_phase_times(&mut t);
        }
        t
    }

    /// The timing table of the run since the last setup (collective for model lb), given the
    /// shim's own seconds and the run's length in DEM steps.
    pub fn run_report(&self, shim_seconds: f64, steps: i64) -> String {
        let (now, start) = (self.times_so_far(), self.run_start);
        let run = RunTimes {
            updates: now.updates - start.updates,
            lubrication_steps: now.lubrication_steps - start.lubrication_steps,
            lubrication_builds: now.lubrication_builds - start.lubrication_builds,
            full_maps: now.full_maps - start.full_maps,
            full_map: now.full_map - start.full_map,
            ..RunTimes::default()
        };
        let phases: [f64; 6] = std::array::from_fn(|k| now.phases()[k] - start.phases()[k]);
        let (slowest, average) = match &self.model {
            Some(model) => model.slowest_and_average(phases),
            None => (phases, phases),
        };
        run.report(&slowest, &average, shim_seconds, steps, self.params.nevery)
    }

    /// The model, once built.
    fn model(&self) -> Result<&dyn HydroCoupling> {
        self.model.as_deref().ok_or_else(|| Error::Internal("the fix's model asked for before setup".into()))
    }

    pub fn params(&self) -> &FixParams {
        &self.params
    }

    fn build_model(&self, run: &RunContext, units: &LatticeUnits) -> Result<Box<dyn HydroCoupling>> {
        Ok(match self.params.model {
            Model::Drag { gamma, gamma_r } => Box::new(Drag { gamma, gamma_r }),
            Model::LatticeBoltzmann => {
                let grid = local_grid(&run.subdomain, units.dx, units.nodes)?;
                let transport: Box<dyn Transport> = if run.nprocs == 1 {
                    Box::new(LocalTransport)
                } else {
                    let n = run.procneigh;
                    // SAFETY: the handle is LAMMPS's live world communicator.
                    Box::new(unsafe { MpiTransport::from_fortran(run.comm_fortran, [[n[0], n[1]], [n[2], n[3]]]) })
                };
                Box::new(LbCoupling::new(&self.params, *units, run.geometry.lo, grid, transport)?)
            }
        })
    }

    /// Check the run, build the model on the first setup, refuse what it cannot follow on later
    /// ones (a new box, a new LB time step), and report the dimensionless groups.
    pub fn setup(&mut self, run: &RunContext, stats: &SphereStats) -> Result<SetupReport> {
        admit(&self.params, stats, &run.checks)?;
        let units = LatticeUnits::new(&self.params, run.dt, &run.geometry)?;
        let mut report = setup_report(&self.params, &units, stats);
        report.warnings.extend(self.restart_note.take());
        match (&self.model, &self.built_box) {
            (Some(model), Some(old)) => {
                if old.lo != run.geometry.lo || old.hi != run.geometry.hi {
                    return Err(fix_error!(
                        "cannot follow a box that changed between runs (change_box, fix deform, ...): the fluid was \
                         built for {} and the box is now {}; unfix lb/spinner and define it again for a new fluid",
                        box_text(old),
                        box_text(&run.geometry)
                    ));
                }
                if let (true, Some(split)) = (model.has_fluid(), self.built_subdomain) {
                    if let Some(e) = subdomain_moved(split, (run.subdomain.sublo, run.subdomain.subhi), None) {
                        return Err(fix_error!("{e}"));
                    }
                }
                if let Some(old) = model.lb_time_step() {
                    if (old - units.dt_lb).abs() > 1e-12 * old {
                        return Err(fix_error!(
                            "LB time step nevery * dt changed from {} to {}; the fluid state cannot follow \
                             (keep nevery and the timestep, or unfix and define the fix again to start a new fluid)",
                            fmt_g(old),
                            fmt_g(units.dt_lb)
                        ));
                    }
                }
            }
            _ => {
                self.model = Some(self.build_model(run, &units)?);
                self.built_box = Some(run.geometry);
                self.built_subdomain = Some((run.subdomain.sublo, run.subdomain.subhi));
            }
        }
        self.run_start = self.times_so_far();
        Ok(report)
    }

    /// Whether the fix couples at `step`: every nevery steps, once; at a setup only when it
    /// never has (the held loads of the last coupling stay valid across runs and restarts, so
    /// `run 5` sixty times takes the same LB steps as `run 300`).
    pub fn coupling_due(&self, step: i64, in_setup: bool) -> bool {
        match self.last_coupled {
            None => true,
            Some(last) => !in_setup && step % self.params.nevery as i64 == 0 && last != step,
        }
    }

    /// One coupling interval at `step`: kinematics in, loads out. `box_now` is the box at this
    /// step: a box that moved during the run is refused. Returns warnings for rank 0 to print.
    pub fn couple(
        &mut self,
        step: i64,
        box_now: ([f64; 3], [f64; 3]),
        subdomain_now: ([f64; 3], [f64; 3]),
        spheres: &Spheres,
        loads: &mut SphereLoads,
    ) -> Result<Vec<String>> {
        let built = self.built_box.ok_or_else(|| Error::Internal("couple called before setup".into()))?;
        if built.lo != box_now.0 || built.hi != box_now.1 {
            let now = BoxGeometry { lo: box_now.0, hi: box_now.1, periodic: built.periodic };
            return Err(Error::Run(format!(
                "cannot follow a box that changes during a run (fix deform, fix box/relax, ...): at step {step} \
                 the box is {}, the fluid was built for {}",
                box_text(&now),
                box_text(&built)
            )));
        }
        let mut warnings = Vec::new();
        let model = self.model.as_mut().ok_or_else(|| Error::Internal("couple called before setup".into()))?;
        if model.has_fluid() {
            // a re-balance during the run (fix balance) moves the sub-domains under the
            // lattice's split: every rank stops, with the first moved rank's message
            let split = self.built_subdomain.ok_or_else(|| Error::Internal("couple called before setup".into()))?;
            if let Some(e) = model.first_of_ranks(subdomain_moved(split, subdomain_now, Some(step))) {
                return Err(Error::Run(e));
            }
            // once over all ranks: the first rank's warning, printed by rank 0
            if !self.warned_wall {
                if let Some(w) = model.first_of_ranks(wall_overlap(spheres, &built)) {
                    if model.is_root() {
                        warnings.push(w);
                    }
                    self.warned_wall = true;
                }
            }
        }
        model.couple(step, spheres, loads)?;
        timed(&mut self.output_seconds, || model.write_outputs(step, &self.params))?;
        self.updates += 1;
        self.last_coupled = Some(step);
        Ok(warnings)
    }

    /// The held part of each entry's load from the last coupling call (`held_loads partial`;
    /// see `LbCoupling::held_part`).
    pub fn held_part(&self, force: &mut [f64], torque: &mut [f64]) -> Result<()> {
        self.model()?.held_part(force, torque)
    }

    /// Lubrication corrections of one DEM step (see `crate::lubrication`), from the list of near
    /// pairs kept across steps.
    pub fn lubricate(&self, spheres: &Spheres, loads: &mut SphereLoads) -> Result<()> {
        let cut = self.cutoffs.ok_or_else(|| Error::Internal("lubrication is off".into()))?;
        let mut seconds = self.lubrication_seconds.get();
        let result = timed(&mut seconds, || -> Result<()> {
            self.near_pairs.borrow_mut().lubricate(spheres, self.params.viscosity, cut, loads)?;
            if self.params.lubrication_wall {
                let b = self.built_box.ok_or_else(|| Error::Internal("lubricate called before setup".into()))?;
                if b.periodic[2] {
                    return Err(fix_error!("lubrication/wall yes needs walls in z, but the z boundary is periodic"));
                }
                crate::lubrication::lubricate_walls(spheres, self.params.viscosity, cut, [b.lo[2], b.hi[2]], loads)?;
            }
            Ok(())
        });
        self.lubrication_seconds.set(seconds);
        self.lubrication_steps.set(self.lubrication_steps.get() + 1);
        result
    }

    /// Kinetic energy, fastest speed, its lattice Mach number and mass of the fluid, LAMMPS
    /// units (collective for model lb; zeros for model drag, which has no fluid).
    pub fn fluid_totals(&self) -> (f64, f64, f64, f64) {
        self.model.as_ref().map_or((0.0, 0.0, 0.0, 0.0), |m| m.fluid_totals())
    }

    /// Bytes of the fluid on this rank.
    pub fn memory_bytes(&self) -> usize {
        self.model.as_ref().map_or(0, |m| m.memory_bytes())
    }

    /// The restart record's header; starts the record's checksum.
    pub fn restart_header(&mut self) -> Result<RecordHeader> {
        self.restart_sum = Checksum::default();
        let header = match &self.model {
            Some(model) => model.restart_header(self.last_coupled),
            None => RecordHeader::without_fluid(self.last_coupled),
        };
        header.bytes()?;
        Ok(header)
    }

    /// Chunk `c` of the record after the header (collective): planes 0..nz of the fluid, then
    /// the checksum. Empty on ranks other than 0.
    pub fn restart_chunk(&mut self, c: usize) -> Result<Vec<f64>> {
        let model = self.model()?;
        let nz = model.restart_planes();
        if c < nz {
            let plane = model.restart_plane(c).unwrap_or_default();
            self.restart_sum.add(&plane);
            Ok(plane)
        } else if c == nz {
            Ok(self.restart_sum.encode().to_vec())
        } else {
            let constants = model.restart_constants();
            Ok(constants
                .ok_or_else(|| Error::Internal("restart chunk of a fix without fluid".into()))?
                .encode()
                .to_vec())
        }
    }

    /// Number of chunks after the header: the planes, the checksum and the fluid's constants
    /// (0 without fluid).
    pub fn restart_chunks(&self) -> usize {
        match &self.model {
            Some(model) if model.has_fluid() => model.restart_planes() + 2,
            _ => 0,
        }
    }

    /// Read a restart record's header, refuse it unless it fits this fix and the box read from
    /// the same file, and return the record's full length (values) for the shim to hand over.
    pub fn restart_length(&self, run: &RunContext, head: &[f64]) -> Result<usize> {
        Ok(self.restart_header_of(run, head)?.1.total())
    }

    /// The lattice of the box read from the restart file and the record's checked header.
    fn restart_header_of(&self, run: &RunContext, head: &[f64]) -> Result<(LatticeUnits, RecordHeader)> {
        let units = LatticeUnits::new(&self.params, run.dt, &run.geometry)?;
        let header = RecordHeader::decode(head, units.nodes)?;
        match (header.has_fluid, self.params.has_fluid()) {
            (true, false) => {
                return Err(fix_error!("restart: the restart file holds a fluid but this fix has model drag"))
            }
            // written before the fix ever ran: nothing to load
            (false, true) if header.last_coupled.is_some() => {
                return Err(fix_error!(
                "restart: the restart file holds no fluid (it was written with model drag) but this fix has model lb"
            ))
            }
            _ => {}
        }
        Ok((units, header))
    }

    /// Take a whole restart record (checked again, with its checksum): build the model for the
    /// box read from the file and load this rank's part of the fluid.
    pub fn read_restart(&mut self, run: &RunContext, record: &[f64]) -> Result<()> {
        let (units, header) = self.restart_header_of(run, record)?;
        let total = header.total();
        if record.len() != total {
            return Err(Error::Internal(format!("restart record of {} values, expected {total}", record.len())));
        }
        self.last_coupled = header.last_coupled;
        if !header.has_fluid {
            return Ok(());
        }
        if (header.dt_lb - units.dt_lb).abs() > 1e-12 * header.dt_lb {
            return Err(fix_error!(
                "restart: the fluid was written with an LB time step of {} but this fix has nevery * dt = {} \
                 ({} x {}): keep nevery and the timestep of the run that wrote it",
                fmt_g(header.dt_lb),
                fmt_g(units.dt_lb),
                self.params.nevery,
                fmt_g(run.dt)
            ));
        }
        let mut model = self.build_model(run, &units)?;
        if let Some(written) = model.restore(&header, record)? {
            self.restart_note = self.fluid_change(&written, &units)?;
        }
        self.model = Some(model);
        self.built_box = Some(run.geometry);
        self.built_subdomain = Some((run.subdomain.sublo, run.subdomain.subhi));
        Ok(())
    }
}

impl Solver {
    /// A restart into another fluid density is refused (the populations' mass would be
    /// rescaled); another viscosity (another tau) is a legitimate change between runs, noted.
    fn fluid_change(&self, written: &FluidConstants, units: &LatticeUnits) -> Result<Option<String>> {
        if (written.density - units.density).abs() > 1e-12 * written.density {
            return Err(fix_error!(
                "restart: the fluid was written with density {} but this fix has density {}: a restarted fluid \
                 keeps its density (unfix and define the fix again to start a new fluid)",
                written.density,
                units.density
            ));
        }
        Ok(((written.tau - units.tau).abs() > 1e-12 * written.tau).then(|| {
            warning(format!(
                "restart: the viscosity changed: tau {} when the fluid was written, {} now",
                fmt_g(written.tau),
                fmt_g(units.tau)
            ))
        }))
    }
}

fn box_text(b: &BoxGeometry) -> String {
    format!(
        "({}, {}, {}) to ({}, {}, {})",
        fmt_g(b.lo[0]),
        fmt_g(b.lo[1]),
        fmt_g(b.lo[2]),
        fmt_g(b.hi[0]),
        fmt_g(b.hi[1]),
        fmt_g(b.hi[2])
    )
}

/// The first owned sphere that reaches through a wall, as a warning.
fn wall_overlap(spheres: &Spheres, b: &BoxGeometry) -> Option<String> {
    (0..spheres.n_owned).find_map(|j| {
        let (z, r) = (spheres.position(j)[2], spheres.radius[j]);
        let wall = if z - r < b.lo[2] {
            format!("zlo = {}", fmt_g(b.lo[2]))
        } else if z + r > b.hi[2] {
            format!("zhi = {}", fmt_g(b.hi[2]))
        } else {
            return None;
        };
        Some(warning(format!(
            "sphere {} overlaps the wall at {wall} (centre z = {}, radius {}): the fluid beyond the \
             wall is not modelled and its hydrodynamic load is wrong (reported once)",
            spheres.tag[j],
            fmt_g(z),
            fmt_g(r)
        )))
    })
}

/// The message for a sub-domain that is not the one the lattice was split for, if it moved.
fn subdomain_moved(split: ([f64; 3], [f64; 3]), now: ([f64; 3], [f64; 3]), step: Option<i64>) -> Option<String> {
    if split == now {
        return None;
    }
    let when = step.map_or("since the fluid was built".to_string(), |s| format!("at step {s}"));
    let show = |b: ([f64; 3], [f64; 3])| {
        format!("[{}, {}) x [{}, {})", fmt_g(b.0[0]), fmt_g(b.1[0]), fmt_g(b.0[1]), fmt_g(b.1[1]))
    };
    Some(format!(
        "cannot follow sub-domains that moved {when} (balance, fix balance): this rank's part of the box was {} \
         when the lattice was split over the ranks and is now {}; balance before the fix's first run (its lattice \
         follows the sub-domains then), or not at all",
        show(split),
        show(now)
    ))
}
