//! Moving halo layers and reducing totals between ranks.

use crate::error::Result;

use mpi::topology::{Communicator, SimpleCommunicator};
use mpi::traits::*;

/// What the halo exchange and the reductions need from the ranks.
pub trait Transport: Send {
    /// Send `send` to the neighbour on side `side` (0 = minus, 1 = plus) along `axis` (0 = x,
    /// 1 = y) and receive into `recv` what the opposite neighbour sends to this side.
    fn shift(&mut self, axis: usize, side: usize, send: &[f64], recv: &mut [f64]) -> Result<()>;
    /// Sum `values` over all ranks, in place.
    fn sum(&self, values: &mut [f64]);
    /// Maximum of `values` over all ranks, in place.
    fn max(&self, values: &mut [f64]);
    /// Sum `values` over all ranks onto rank 0 (other ranks' `values` are left unspecified).
    fn sum_to_root(&self, values: &mut [f64]);
    /// `text` of rank `root` on every rank.
    fn broadcast_text(&self, root: i32, text: &mut String);
    /// This rank's number.
    fn rank(&self) -> i32;
    /// Number of ranks.
    fn size(&self) -> i32;

    /// The fault of the lowest rank that has one, on every rank (collective), so that all ranks
    /// stop together with the same message.
    fn agree_on_fault(&self, local: Option<String>) -> Option<String> {
        let mut first = [-(if local.is_some() { self.rank() } else { self.size() } as f64)];
        self.max(&mut first);
        let root = (-first[0]) as i32;
        if root == self.size() {
            return None;
        }
        let mut text = local.unwrap_or_default();
        self.broadcast_text(root, &mut text);
        Some(text)
    }
}

/// One rank owning the whole periodic x-y domain: every neighbour is itself.
#[derive(Clone, Copy, Debug, Default)]
pub struct LocalTransport;

impl Transport for LocalTransport {
    fn shift(&mut self, _axis: usize, _side: usize, send: &[f64], recv: &mut [f64]) -> Result<()> {
        recv.copy_from_slice(send);
        Ok(())
    }
    fn sum(&self, _values: &mut [f64]) {}
    fn max(&self, _values: &mut [f64]) {}
    fn sum_to_root(&self, _values: &mut [f64]) {}
    fn broadcast_text(&self, _root: i32, _text: &mut String) {}
    fn rank(&self) -> i32 {
        0
    }
    fn size(&self) -> i32 {
        1
    }
}

/// Halo exchange over MPI on a duplicate of LAMMPS's communicator.
pub struct MpiTransport {
    comm: SimpleCommunicator,
    /// Rank of the neighbour on side [minus, plus] along x and y (LAMMPS's `procneigh`).
    neighbours: [[i32; 2]; 2],
}

impl MpiTransport {
    /// Wrap the Fortran handle of LAMMPS's `world` (from `MPI_Comm_c2f`); the communicator is
    /// duplicated, so the fluid's messages never mix with LAMMPS's.
    ///
    /// # Safety
    /// `fortran_handle` must be a live intra-communicator's handle, MPI initialised.
    pub unsafe fn from_fortran(fortran_handle: i64, neighbours: [[i32; 2]; 2]) -> MpiTransport {
        use mpi::ffi;
        use mpi::raw::FromRaw;
        let raw = ffi::MPI_Comm_f2c(fortran_handle as std::os::raw::c_int);
        let mut dup: ffi::MPI_Comm = std::mem::zeroed();
        ffi::MPI_Comm_dup(raw, &mut dup);
        MpiTransport { comm: SimpleCommunicator::from_raw(dup), neighbours }
    }
}

// SAFETY: the communicator is used from the thread that drives the fix only; the halo exchange
// and the reductions run outside the rayon sweeps.
unsafe impl Send for MpiTransport {}

impl Transport for MpiTransport {
    fn shift(&mut self, axis: usize, side: usize, send: &[f64], recv: &mut [f64]) -> Result<()> {
        let to = self.neighbours[axis][side];
        let from = self.neighbours[axis][1 - side];
        let me = self.comm.rank();
        if to == me && from == me {
            recv.copy_from_slice(send);
            return Ok(());
        }
        let status = mpi::point_to_point::send_receive_into(
            send,
            &self.comm.process_at_rank(to),
            recv,
            &self.comm.process_at_rank(from),
        );
        let got = status.count(f64::equivalent_datatype()) as usize;
        if got != recv.len() {
            return Err(crate::fix_error!(
                "halo exchange: received {got} values from rank {from}, expected {}",
                recv.len()
            ));
        }
        Ok(())
    }

    fn sum(&self, values: &mut [f64]) {
        let local = values.to_vec();
        self.comm.all_reduce_into(&local[..], values, mpi::collective::SystemOperation::sum());
    }

    fn max(&self, values: &mut [f64]) {
        let local = values.to_vec();
        self.comm.all_reduce_into(&local[..], values, mpi::collective::SystemOperation::max());
    }

    fn sum_to_root(&self, values: &mut [f64]) {
        let root = self.comm.process_at_rank(0);
        if self.comm.rank() == 0 {
            let local = values.to_vec();
            root.reduce_into_root(&local[..], values, mpi::collective::SystemOperation::sum());
        } else {
            root.reduce_into(&values[..], mpi::collective::SystemOperation::sum());
        }
    }

    fn broadcast_text(&self, root: i32, text: &mut String) {
        let sender = self.comm.process_at_rank(root);
        let mut length = [text.len() as u64];
        sender.broadcast_into(&mut length[..]);
        let mut bytes = if self.comm.rank() == root { text.as_bytes().to_vec() } else { vec![0u8; length[0] as usize] };
        sender.broadcast_into(&mut bytes[..]);
        *text = String::from_utf8_lossy(&bytes).into_owned();
    }

    fn rank(&self) -> i32 {
        self.comm.rank()
    }

    fn size(&self) -> i32 {
        self.comm.size()
    }
}
