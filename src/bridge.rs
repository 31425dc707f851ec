//! The one cxx bridge between the C++ fix (`cpp/fix_lb_spinner.cpp`) and the Rust solver, and
//! the only module that sees the shared structs: each call converts them into the crate's own
//! types here. Every function returns `Result`; the shim turns an `Err` into a LAMMPS error, and
//! a panic is caught here and returned as an error, so nothing unwinds across the boundary.

use crate::coupling::{SphereLoads, Spheres};
use crate::decomposition::Subdomain;
use crate::error::{Error, Result};
use crate::params::FixParams;
use crate::setup::BoxChecks;
use crate::solver::{RunContext, Solver};
use crate::units::{BoxGeometry, SphereStats};

#[cxx::bridge(namespace = "lbspinner")]
pub mod ffi {
    /// What the shim needs to know of the parsed keywords.
    #[derive(Clone, Debug)]
    struct FixInterface {
        /// LB update interval (LAMMPS's `Fix::nevery`).
        nevery: i32,
        /// Active torque added to every sphere of the group, every step.
        active_torque: [f64; 3],
        /// Per component, the equal- or atom-style variable that gives it instead ("": none).
        torque_variables: Vec<String>,
        /// Whether lubrication corrections run every step.
        lubrication: bool,
        /// `held_loads partial`: after each LB step's whole loads are applied, the spheres hold
        /// only the part `held_part` gives until the next LB step.
        held_partial: bool,
        /// LAMMPS's `extlist` of the thermo vector: 1 for extensive entries.
        thermo_extensive: [i32; 9],
        /// Columns of the per-atom array: hydrodynamic force and torque (held from the last LB
        /// update), lubrication force and torque (this step).
        peratom_columns: i32,
    }

    /// The box and this rank's part of it, from LAMMPS's Domain and Comm.
    #[derive(Clone, Debug)]
    struct BoxInfo {
        lo: [f64; 3],
        hi: [f64; 3],
        periodic: [bool; 3],
        triclinic: bool,
        sublo: [f64; 3],
        subhi: [f64; 3],
        procgrid: [i32; 3],
        /// LAMMPS's `comm->procneigh`: ranks of the minus/plus neighbours along x, y, z.
        procneigh: [i32; 6],
        /// `MPI_Comm_c2f(world)`: LAMMPS's communicator, for the fluid's halo exchange.
        comm_fortran: i64,
        nprocs: i32,
        dt: f64,
        /// The smallest of `comm->cutghost`.
        cutghost: f64,
    }

    /// Extrema over the group's spheres, reduced over all ranks.
    #[derive(Clone, Debug)]
    struct SphereSummary {
        count: u64,
        d_min: f64,
        d_max: f64,
        m_min: f64,
        speed_max: f64,
        omega_max: f64,
        /// Largest |active torque| on a sphere of the group.
        torque_max: f64,
    }

    /// The spheres one rank sees, owned (the first `n_owned`) then ghosts, as flat arrays in
    /// LAMMPS units: 3 values per sphere for x, v, omega and the loads filled in by Rust.
    struct SphereData<'a> {
        n_owned: usize,
        x: &'a [f64],
        v: &'a [f64],
        omega: &'a [f64],
        radius: &'a [f64],
        tag: &'a [i64],
        force: &'a mut [f64],
        torque: &'a mut [f64],
    }

    /// What setup has to say: the table (printed on rank 0) and warnings.
    struct SetupOutput {
        table: String,
        warnings: Vec<String>,
    }

    /// The outcome of one coupling call: warnings to print, and, when non-empty, a fault that
    /// every rank found at once (`stop`), to end the run on all ranks together.
    struct CoupleOutput {
        warnings: Vec<String>,
        stop: String,
    }

    /// The fix's restart record header and the record's size in bytes.
    struct RestartHeader {
        values: Vec<f64>,
        bytes: i32,
    }

    /// Totals over the whole fluid, in LAMMPS units (zero for model drag, which has no fluid).
    #[derive(Clone, Debug, Default)]
    struct FluidTotals {
        kinetic_energy: f64,
        max_speed: f64,
        mach: f64,
        mass: f64,
    }

    extern "Rust" {
        type FixSolver;

        /// Parse and validate the fix's arguments (the words after the style name).
        fn new_solver(args: &[String]) -> Result<Box<FixSolver>>;

        /// The parsed keywords the shim acts on.
        fn interface(self: &FixSolver) -> FixInterface;

        /// Check the run, derive the lattice and build (or keep) the hydrodynamic model.
        fn setup(self: &mut FixSolver, geometry: &BoxInfo, summary: &SphereSummary) -> Result<SetupOutput>;

        /// Whether to couple at `step` (in a setup or in a step).
        fn coupling_due(self: &FixSolver, step: i64, in_setup: bool) -> bool;

        /// One coupling interval at `step`: the spheres' kinematics in, force and torque per
        /// entry out; fluid output of this step, if due, written by rank 0.
        fn couple(
            self: &mut FixSolver,
            step: i64,
            box_lo: [f64; 3],
            box_hi: [f64; 3],
            sub_lo: [f64; 3],
            sub_hi: [f64; 3],
            spheres: SphereData,
        ) -> Result<CoupleOutput>;

        /// The held part of each entry's load from the last `couple` (`held_loads partial`),
        /// 3 values per entry as `couple`'s loads; the ghosts' parts are for their owners.
        fn held_part(self: &FixSolver, force: &mut [f64], torque: &mut [f64]) -> Result<()>;

        /// Lubrication corrections of this step: the pair loads into `force` and `torque`
        /// (zeroed first), each pair once over all ranks.
        fn lubricate(self: &FixSolver, spheres: SphereData) -> Result<()>;

        /// The restart record: header, then `restart_chunks` chunks (collective; rank 0 writes).
        fn restart_header(self: &mut FixSolver) -> Result<RestartHeader>;
        fn restart_chunks(self: &FixSolver) -> usize;
        fn restart_chunk(self: &mut FixSolver, chunk: usize) -> Result<Vec<f64>>;

        /// Check the header of a record read back (`head`: its first values) and return the
        /// record's length in values.
        fn restart_length(self: &FixSolver, geometry: &BoxInfo, head: &[f64]) -> Result<usize>;

        /// Take the whole record read back by LAMMPS (every rank gets all of it).
        fn read_restart(self: &mut FixSolver, geometry: &BoxInfo, record: &[f64]) -> Result<()>;

        /// The length of the header `restart_length` needs.
        fn restart_header_length() -> usize;

        /// Fluid totals (collective over the ranks for model lb).
        fn fluid_totals(self: &FixSolver) -> Result<FluidTotals>;

        /// Bytes of the fluid on this rank.
        fn memory_bytes(self: &FixSolver) -> f64;

        /// The timing table of the run just ended (collective for model lb), with the shim's
        /// seconds for the held loads and the run's length in steps.
        fn run_report(self: &FixSolver, shim_seconds: f64, steps: i64) -> Result<String>;
    }
}

use ffi::*;

/// The solver as the shim holds it.
pub struct FixSolver(Solver);

/// Run `f`, turning a panic into an error so it cannot cross into C++.
fn guard<T>(f: impl FnOnce() -> Result<T>) -> Result<T> {
    match std::panic::catch_unwind(std::panic::AssertUnwindSafe(f)) {
        Ok(result) => result,
        Err(payload) => {
            let what = payload
                .downcast_ref::<&str>()
                .map(|s| s.to_string())
                .or_else(|| payload.downcast_ref::<String>().cloned())
                .unwrap_or_else(|| "unknown panic".into());
            Err(Error::Internal(what))
        }
    }
}

fn new_solver(args: &[String]) -> Result<Box<FixSolver>> {
    guard(|| Ok(Box::new(FixSolver(Solver::new(FixParams::parse(args)?)))))
}

fn restart_header_length() -> usize {
    crate::io::restart::HEADER_LEN
}

fn run_context(b: &BoxInfo) -> RunContext {
    RunContext {
        geometry: BoxGeometry { lo: b.lo, hi: b.hi, periodic: b.periodic },
        subdomain: Subdomain { lo: b.lo, hi: b.hi, sublo: b.sublo, subhi: b.subhi, procgrid: b.procgrid },
        checks: BoxChecks { lo: b.lo, hi: b.hi, triclinic: b.triclinic, cutghost: b.cutghost },
        procneigh: b.procneigh,
        comm_fortran: b.comm_fortran,
        nprocs: b.nprocs,
        dt: b.dt,
    }
}

fn sphere_stats(s: &SphereSummary) -> SphereStats {
    SphereStats {
        count: s.count,
        d_min: s.d_min,
        d_max: s.d_max,
        m_min: s.m_min,
        speed_max: s.speed_max,
        omega_max: s.omega_max,
        torque_max: s.torque_max,
    }
}

/// The bridge's sphere arrays as checked views: kinematics and the loads to fill.
fn unpack(data: SphereData<'_>) -> Result<(Spheres<'_>, SphereLoads<'_>)> {
    let spheres = Spheres::new(data.n_owned, data.x, data.v, data.omega, data.radius, data.tag)?;
    let loads = SphereLoads::new(spheres.len(), data.force, data.torque)?;
    Ok((spheres, loads))
}

impl FixSolver {
    fn interface(&self) -> FixInterface {
        let p = self.0.params();
        // force xyz and torque xyz (summed over spheres), fastest speed, its Mach number, mass
        let thermo_extensive = [1, 1, 1, 1, 1, 1, 0, 0, 1];
        FixInterface {
            nevery: p.nevery as i32,
            active_torque: p.active_torque,
            torque_variables: p.torque_variables.iter().map(|v| v.clone().unwrap_or_default()).collect(),
            lubrication: p.lubrication.is_some(),
            held_partial: matches!(p.held_loads, crate::params::HeldLoads::Partial(_)),
            thermo_extensive,
            peratom_columns: 12,
        }
    }

    fn setup(&mut self, geometry: &BoxInfo, summary: &SphereSummary) -> Result<SetupOutput> {
        guard(|| {
            let report = self.0.setup(&run_context(geometry), &sphere_stats(summary))?;
            Ok(SetupOutput { table: report.table, warnings: report.warnings })
        })
    }

    fn coupling_due(&self, step: i64, in_setup: bool) -> bool {
        self.0.coupling_due(step, in_setup)
    }

    fn couple(
        &mut self,
        step: i64,
        box_lo: [f64; 3],
        box_hi: [f64; 3],
        sub_lo: [f64; 3],
        sub_hi: [f64; 3],
        data: SphereData,
    ) -> Result<CoupleOutput> {
        guard(|| {
            let (spheres, mut loads) = unpack(data)?;
            match self.0.couple(step, (box_lo, box_hi), (sub_lo, sub_hi), &spheres, &mut loads) {
                Ok(warnings) => Ok(CoupleOutput { warnings, stop: String::new() }),
                Err(e @ Error::Run(_)) => Ok(CoupleOutput { warnings: Vec::new(), stop: e.to_string() }),
                Err(e) => Err(e),
            }
        })
    }

    fn held_part(&self, force: &mut [f64], torque: &mut [f64]) -> Result<()> {
        guard(|| self.0.held_part(force, torque))
    }

    fn lubricate(&self, data: SphereData) -> Result<()> {
        guard(|| {
            let (spheres, mut loads) = unpack(data)?;
            self.0.lubricate(&spheres, &mut loads)
        })
    }

    fn restart_header(&mut self) -> Result<RestartHeader> {
        guard(|| {
            let header = self.0.restart_header()?;
            Ok(RestartHeader { values: header.encode().to_vec(), bytes: header.bytes()? as i32 })
        })
    }

    fn restart_chunks(&self) -> usize {
        self.0.restart_chunks()
    }

    fn restart_chunk(&mut self, chunk: usize) -> Result<Vec<f64>> {
        guard(|| self.0.restart_chunk(chunk))
    }

    fn restart_length(&self, geometry: &BoxInfo, head: &[f64]) -> Result<usize> {
        guard(|| self.0.restart_length(&run_context(geometry), head))
    }

    fn read_restart(&mut self, geometry: &BoxInfo, record: &[f64]) -> Result<()> {
        guard(|| self.0.read_restart(&run_context(geometry), record))
    }

    fn fluid_totals(&self) -> Result<FluidTotals> {
        guard(|| {
            let (kinetic_energy, max_speed, mach, mass) = self.0.fluid_totals();
            Ok(FluidTotals { kinetic_energy, max_speed, mach, mass })
        })
    }

    fn memory_bytes(&self) -> f64 {
        self.0.memory_bytes() as f64
    }

    fn run_report(&self, shim_seconds: f64, steps: i64) -> Result<String> {
        guard(|| Ok(self.0.run_report(shim_seconds, steps)))
    }
}
