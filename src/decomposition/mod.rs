//! Splitting the lattice over MPI ranks exactly as LAMMPS splits the box, and the one-layer halo
//! exchange between neighbouring sub-grids. The transport (MPI or a local periodic copy) is a
//! small trait so the fluid runs alone in tests.

mod halo;
mod split;
mod transport;

pub use halo::exchange_halo;
pub use split::{local_grid, Subdomain};
pub use transport::{LocalTransport, MpiTransport, Transport};
