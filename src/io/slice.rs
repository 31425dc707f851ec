//! The in-plane fluid slice as CSV: one line per node of the plane, x fastest.
//!
//! Columns (LAMMPS units): `x y z ux uy uz speed vorticity_z solid_fraction`, x and y of the
//! node centres, z the requested height (the fields are interpolated linearly between the two
//! lattice planes around it), vorticity_z = d uy/dx - d ux/dy by periodic central differences.
//! Lines starting with `#` are comments (step, time, lattice size); the second line names the
//! columns.

use crate::error::Result;

use super::GlobalPlanes;
use std::io::Write;

pub const SLICE_COLUMNS: &str = "x y z ux uy uz speed vorticity_z solid_fraction";

/// Write the first plane of `planes`, taken at height `z`, to `path`.
pub fn write_slice_csv(
    path: &str,
    planes: &GlobalPlanes,
    lo: [f64; 3],
    z: f64,
    dx: f64,
    step: i64,
    time: f64,
) -> Result<()> {
    let file = std::fs::File::create(path).map_err(|e| crate::fix_error!("cannot open output file {path}: {e}"))?;
    let mut w = std::io::BufWriter::new(file);
    let (nx, ny, k) = (planes.nx, planes.ny, planes.z0);
    let u = |x: usize, y: usize, c: usize| planes.velocity[3 * planes.index(x, y, k) + c];
    let io_err = |e: std::io::Error| crate::fix_error!("error writing {path}: {e}");
    writeln!(w, "# fix lb/spinner fluid slice: step {step} time {time} nodes {nx} {ny} dx {dx}").map_err(io_err)?;
    writeln!(w, "{}", SLICE_COLUMNS.replace(' ', ",")).map_err(io_err)?;
    for y in 0..ny {
        for x in 0..nx {
            let (xp, xm) = ((x + 1) % nx, (x + nx - 1) % nx);
            let (yp, ym) = ((y + 1) % ny, (y + ny - 1) % ny);
            let vorticity = (u(xp, y, 1) - u(xm, y, 1) - u(x, yp, 0) + u(x, ym, 0)) / (2.0 * dx);
            let (ux, uy, uz) = (u(x, y, 0), u(x, y, 1), u(x, y, 2));
            let speed = (ux * ux + uy * uy + uz * uz).sqrt();
            let eps = planes.solid_fraction[planes.index(x, y, k)];
            writeln!(
                w,
                "{},{},{},{:e},{:e},{:e},{:e},{:e},{}",
                lo[0] + (x as f64 + 0.5) * dx,
                lo[1] + (y as f64 + 0.5) * dx,
                z,
                ux,
                uy,
                uz,
                speed,
                vorticity,
                eps
            )
            .map_err(io_err)?;
        }
    }
    w.flush().map_err(io_err)
}
