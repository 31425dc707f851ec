//! The one cxx bridge between the C++ fix (`cpp/fix_lb_spinner.cpp`) and the Rust solver.
//! Every Rust function returns `Result`; the shim turns an `Err` into a LAMMPS error, and a
//! panic is caught here and returned as an error, so nothing unwinds across the boundary.

use crate::solver::Solver;

#[cxx::bridge(namespace = "lbspinner")]
pub mod ffi {
    /// The fix's arguments as the shim split them; ranges are checked in `FixParams::from_args`.
    /// A `has_*` flag says whether the keyword was given; an empty string means "not given".
    #[derive(Clone, Debug)]
    struct FixArgs {
        has_dx: bool,
        dx: f64,
        has_density: bool,
        density: f64,
        has_viscosity: bool,
        viscosity: f64,
        nevery: i32,
        torque: [f64; 3],
        solid: String,
        weighting: String,
        has_lubrication: bool,
        lub_inner: f64,
        lub_outer: f64,
        has_output: bool,
        output_every: i32,
        output_file: String,
        output_z: f64,
        has_vtk: bool,
        vtk_every: i32,
        vtk_file: String,
        model: String,
        drag_gamma: f64,
        drag_gamma_r: f64,
    }

    /// The box and this rank's part of it, from LAMMPS's Domain and Comm.
    #[derive(Clone, Debug)]
    struct BoxInfo {
        lo: [f64; 3],
        hi: [f64; 3],
        periodic: [bool; 3],
        sublo: [f64; 3],
        subhi: [f64; 3],
        procgrid: [i32; 3],
        myloc: [i32; 3],
        /// LAMMPS's `comm->procneigh`: ranks of the minus/plus neighbours along x, y, z.
        procneigh: [i32; 6],
        /// `MPI_Comm_c2f(world)`: LAMMPS's communicator, for the fluid's halo exchange.
        comm_fortran: i64,
        nprocs: i32,
        dt: f64,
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

    /// Totals over the whole fluid, in LAMMPS units (zero for model drag, which has no fluid).
    #[derive(Clone, Debug, Default)]
    struct FluidTotals {
        kinetic_energy: f64,
        max_speed: f64,
        mach: f64,
        mass: f64,
    }

    extern "Rust" {
        type Solver;

        /// Validate the fix arguments and make a solver.
        fn new_solver(args: &FixArgs) -> Result<Box<Solver>>;

        /// Derive the lattice for this run and build (or keep) the hydrodynamic model.
        fn setup(self: &mut Solver, geometry: &BoxInfo, summary: &SphereSummary) -> Result<SetupOutput>;

        /// One coupling interval at timestep `step`: the spheres' kinematics in, force and
        /// torque per entry out; fluid output of this step, if due, written by rank 0.
        fn couple(self: &mut Solver, step: i64, spheres: SphereData) -> Result<()>;

        /// Lubrication corrections of this step: the pair loads into `force` and `torque`
        /// (zeroed first), each pair once over all ranks.
        fn lubricate(self: &Solver, spheres: SphereData) -> Result<()>;

        /// The fix's global restart state (collective over the ranks); rank 0 writes it.
        fn restart_blob(self: &Solver) -> Result<Vec<f64>>;

        /// Take the restart state read back by LAMMPS (every rank gets the whole blob).
        fn read_restart(self: &mut Solver, blob: &[f64]) -> Result<()>;

        /// Fluid totals (collective over the ranks for model lb).
        fn fluid_totals(self: &Solver) -> Result<FluidTotals>;
    }
}

fn new_solver(args: &ffi::FixArgs) -> Result<Box<Solver>, String> {
    guard(|| Solver::new(args).map(Box::new))
}

/// Run `f`, turning a panic into an error message so it cannot cross into C++.
pub(crate) fn guard<T>(f: impl FnOnce() -> Result<T, String>) -> Result<T, String> {
    match std::panic::catch_unwind(std::panic::AssertUnwindSafe(f)) {
        Ok(result) => result,
        Err(payload) => {
            let what = payload
                .downcast_ref::<&str>()
                .map(|s| s.to_string())
                .or_else(|| payload.downcast_ref::<String>().cloned())
                .unwrap_or_else(|| "unknown panic".into());
            Err(format!("fix lb/spinner internal error (please report): {what}"))
        }
    }
}
