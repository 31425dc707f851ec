//! Fluid output, a stage around the kernels: gather the fields of all ranks onto rank 0, which
//! writes the in-plane slice (CSV), the whole field (legacy VTK) or the restart record.

mod gather;
pub mod restart;
mod slice;
mod vtk;

pub use gather::{gather_planes, interpolate_plane, GlobalPlanes};
pub use slice::{write_slice_csv, SLICE_COLUMNS};
pub use vtk::write_vtk;
