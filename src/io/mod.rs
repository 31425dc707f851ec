//! Fluid output, a stage around the kernels: gather the fields of all ranks, then rank 0 writes
//! the in-plane slice (CSV) or the whole field (legacy VTK).

mod gather;
mod slice;
mod vtk;

pub use gather::{gather_planes, interpolate_plane, GlobalPlanes};
pub use slice::{write_slice_csv, SLICE_COLUMNS};
pub use vtk::write_vtk;
