//! The seam between the solver and a hydrodynamic model: one trait, which the solver holds as a
//! trait object. Its default methods are those of a model without fluid (`Drag`): no outputs,
//! no restart planes, zero totals, one rank's view of everything.

use crate::error::{Error, Result};
use crate::io::restart::{FluidConstants, RecordHeader};
use crate::params::FixParams;
use crate::spheres::{SphereLoads, Spheres};
use crate::timing::RunTimes;

/// A hydrodynamic model: sphere kinematics in, force and torque on every sphere entry out, and
/// what the fix reports, writes and restarts from.
pub trait HydroCoupling: Send {
    /// Advance the model by one coupling interval and return the force and torque on each entry
    /// of `spheres` (owned and ghost), in LAMMPS units. Contributions landing on ghost entries
    /// are summed onto their owners by the caller. `step` is LAMMPS's timestep, for messages.
    fn couple(&mut self, step: i64, spheres: &Spheres, loads: &mut SphereLoads) -> Result<()>;

    /// Whether the model is a fluid on a lattice split over the ranks' sub-domains (which must
    /// then stay where they were when it was split).
    fn has_fluid(&self) -> bool {
        false
    }

    /// The LB time step the fluid was built for (none without fluid).
    fn lb_time_step(&self) -> Option<f64> {
        None
    }

    /// Write the outputs due at `step` (collective; rank 0 writes).
    fn write_outputs(&self, _step: i64, _params: &FixParams) -> Result<()> {
        Ok(())
    }

    /// The held part of each entry's load from the last coupling call (`held_loads partial`).
    fn held_part(&self, _force: &mut [f64], _torque: &mut [f64]) -> Result<()> {
        Err(Error::Internal("held loads asked of a model without fluid".into()))
    }

    /// Add the model's phase times (mapping, halo, sweep, forces) to `times`.
    fn add_phase_times(&self, _times: &mut RunTimes) {}

    /// The slowest rank's and the average of `values` (collective).
    fn slowest_and_average(&self, values: [f64; 6]) -> ([f64; 6], [f64; 6]) {
        (values, values)
    }

    /// The message of the lowest rank that has one, on every rank (collective).
    fn first_of_ranks(&self, local: Option<String>) -> Option<String> {
        local
    }

    /// Whether this rank prints (rank 0).
    fn is_root(&self) -> bool {
        true
    }

    /// Kinetic energy, fastest speed, its lattice Mach number and mass of the fluid, LAMMPS
    /// units (collective).
    fn fluid_totals(&self) -> (f64, f64, f64, f64) {
        (0.0, 0.0, 0.0, 0.0)
    }

    /// Bytes of the model's state on this rank.
    fn memory_bytes(&self) -> usize {
        0
    }

    /// The restart record's header.
    fn restart_header(&self, last_coupled: Option<i64>) -> RecordHeader {
        RecordHeader::without_fluid(last_coupled)
    }

    /// Number of fluid planes in the restart record.
    fn restart_planes(&self) -> usize {
        0
    }

    /// The stored populations of global plane `z` on rank 0 (collective; `None` elsewhere).
    fn restart_plane(&self, _z: usize) -> Option<Vec<f64>> {
        None
    }

    /// The fluid's constants for the restart record.
    fn restart_constants(&self) -> Option<FluidConstants> {
        None
    }

    /// Load this rank's part of the model from a whole restart record; the constants of the
    /// fluid that wrote it, where the record holds them.
    fn restore(&mut self, _header: &RecordHeader, _record: &[f64]) -> Result<Option<FluidConstants>> {
        Ok(None)
    }
}
