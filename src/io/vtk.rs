//! The whole fluid as legacy VTK (STRUCTURED_POINTS, binary big-endian float32) for ParaView:
//! point data `density`, `velocity` (vector), `solid_fraction`.

use crate::error::Result;

use super::GlobalPlanes;
use std::io::Write;

pub fn write_vtk(path: &str, planes: &GlobalPlanes, lo: [f64; 3], dx: f64, step: i64) -> Result<()> {
    let file = std::fs::File::create(path).map_err(|e| crate::fix_error!("cannot open vtk file {path}: {e}"))?;
    let mut w = std::io::BufWriter::new(file);
    let io_err = |e: std::io::Error| crate::fix_error!("error writing {path}: {e}");
    let n = planes.nx * planes.ny * planes.nz;
    let header = format!(
        "# vtk DataFile Version 3.0\nfix lb/spinner fluid, step {step}\nBINARY\nDATASET STRUCTURED_POINTS\n\
         DIMENSIONS {} {} {}\nORIGIN {} {} {}\nSPACING {dx} {dx} {dx}\nPOINT_DATA {n}\n",
        planes.nx,
        planes.ny,
        planes.nz,
        lo[0] + 0.5 * dx,
        lo[1] + 0.5 * dx,
        lo[2] + (planes.z0 as f64 + 0.5) * dx
    );
    w.write_all(header.as_bytes()).map_err(io_err)?;
    let scalars = |name: &str, data: &[f64], w: &mut std::io::BufWriter<std::fs::File>| -> Result<()> {
        w.write_all(format!("SCALARS {name} float 1\nLOOKUP_TABLE default\n").as_bytes()).map_err(io_err)?;
        for v in data {
            w.write_all(&(*v as f32).to_be_bytes()).map_err(io_err)?;
        }
        w.write_all(b"\n").map_err(io_err)
    };
    scalars("density", &planes.density, &mut w)?;
    scalars("solid_fraction", &planes.solid_fraction, &mut w)?;
    w.write_all(b"VECTORS velocity float\n").map_err(io_err)?;
    for v in &planes.velocity {
        w.write_all(&(*v as f32).to_be_bytes()).map_err(io_err)?;
    }
    w.write_all(b"\n").map_err(io_err)?;
    w.flush().map_err(io_err)
}
