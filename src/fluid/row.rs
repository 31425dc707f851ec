//! The row kernel of the sweep: one row of nodes along x between the walls, without forcing.
//!
//! Each direction's streamed-in populations of a row are one contiguous slice of the source
//! (the row shifted by c_i), or, through a wall, the opposite direction's slice of the row
//! itself (half-way bounce-back). The kernel copies the 19 slices into a scratch block, then
//! computes density, velocity, equilibrium and BGK relaxation with loops over x that the
//! compiler vectorises. Every expression is the one of `Sweep::collide_node`, in the same
//! order, so the fluid nodes come out bitwise the same as node by node; covered nodes are
//! then redone node by node, with the PSM operators.

use super::sweep::Sweep;
use crate::lattice::{ZBoundary, C, OPPOSITE, Q, W};

/// Per-thread scratch of the row kernel.
pub struct RowScratch {
    nx: usize,
    /// Streamed-in populations, direction-major: `f[i * nx + x]`.
    f: Vec<f64>,
    rho: Vec<f64>,
    u: [Vec<f64>; 3],
    usq: Vec<f64>,
}

impl RowScratch {
    pub fn new(nx: usize) -> RowScratch {
        RowScratch {
            nx,
            f: vec![0.0; Q * nx],
            rho: vec![0.0; nx],
            u: [vec![0.0; nx], vec![0.0; nx], vec![0.0; nx]],
            usq: vec![0.0; nx],
        }
    }
}

/// Stream and collide row (y, z); returns whether every node is sound.
pub fn row_kernel(sweep: &Sweep, y: usize, z: usize, s: &mut RowScratch) -> bool {
    let grid = sweep.grid;
    let nx = grid.n[0];
    debug_assert_eq!(nx, s.nx);
    let nz = grid.n[2] as isize;
    let stride = sweep.src.n_nodes;
    let start = grid.index(1, y, z);
    let data = &sweep.src.data;
    let ZBoundary::Walls { top_velocity } = grid.z_boundary else {
        unreachable!("the row kernel runs between walls only");
    };

    // stream: the 19 slices of this row
    for i in 0..Q {
        let zs = z as isize - C[i][2] as isize;
        let dst = &mut s.f[i * nx..(i + 1) * nx];
        if zs >= 0 && zs < nz {
            let from = ((i * stride + start) as isize - sweep.offsets[i]) as usize;
            dst.copy_from_slice(&data[from..from + nx]);
        } else {
            let from = OPPOSITE[i] * stride + start;
            let bounced = &data[from..from + nx];
            if zs >= nz {
                let cu = C[i][0] as f64 * top_velocity[0] + C[i][1] as f64 * top_velocity[1];
                let wall = 6.0 * W[i] * cu;
                for (d, v) in dst.iter_mut().zip(bounced) {
                    *d = *v + wall;
                }
            } else {
                dst.copy_from_slice(bounced);
            }
        }
    }

    // moments, as `moments`: rho = sum f_i, j = sum c_i f_i, in direction order
    let RowScratch { f, rho, u, usq, .. } = s;
    let [ux, uy, uz] = u;
    rho.fill(0.0);
    ux.fill(0.0);
    uy.fill(0.0);
    uz.fill(0.0);
    for i in 0..Q {
        let (cx, cy, cz) = (C[i][0] as f64, C[i][1] as f64, C[i][2] as f64);
        let fi = &f[i * nx..(i + 1) * nx];
        for ((((r, jx), jy), jz), v) in rho.iter_mut().zip(ux.iter_mut()).zip(uy.iter_mut()).zip(uz.iter_mut()).zip(fi)
        {
            *r += *v;
            *jx += cx * *v;
            *jy += cy * *v;
            *jz += cz * *v;
        }
    }
    let mut sound = true;
    for ((((r, vx), vy), vz), q) in
        rho.iter().zip(ux.iter_mut()).zip(uy.iter_mut()).zip(uz.iter_mut()).zip(usq.iter_mut())
    {
        *vx /= *r;
        *vy /= *r;
        *vz /= *r;
        let u2 = *vx * *vx + *vy * *vy + *vz * *vz;
        sound &= *r > 0.0 && u2 <= sweep.max_u2;
        *q = 1.5 * (*vx * *vx + *vy * *vy + *vz * *vz);
    }

    // equilibrium and BGK relaxation, as `equilibrium` and `collide_node`
    let omega = sweep.omega;
    for i in 0..Q {
        let (cx, cy, cz, w) = (C[i][0] as f64, C[i][1] as f64, C[i][2] as f64, W[i]);
        let fi = &f[i * nx..(i + 1) * nx];
        // SAFETY: this row's nodes are written by this row only.
        let out = unsafe { sweep.out.slice_mut(i * stride + start, nx) };
        for (((((o, v), r), vx), vy), (vz, q)) in
            out.iter_mut().zip(fi).zip(rho.iter()).zip(ux.iter()).zip(uy.iter()).zip(uz.iter().zip(usq.iter()))
        {
            let cu = cx * *vx + cy * *vy + cz * *vz;
            let feq = w * *r * (1.0 + 3.0 * cu + 4.5 * cu * cu - *q);
            *o = *v - omega * (*v - feq);
        }
    }

    // covered nodes: the PSM path, node by node, over what the loops above wrote
    let mut fnode = [0.0; Q];
    for x in 0..nx {
        let n = start + x;
        if sweep.solids.cover_of(n).is_some() {
            for i in 0..Q {
                fnode[i] = f[i * nx + x];
            }
            sound &= sweep.collide_node(x + 1, y, z, n, &fnode);
        }
    }
    sound
}
