//! One-layer halo exchange of the populations in x, then y (so the y layers carry the x halo
//! columns and the corners are filled). Only the populations that stream across a face travel:
//! those with c = +1 along the axis from the last interior layer to the plus neighbour's first
//! halo layer, and those with c = -1 the other way. The stored values travel as they are
//! (widened to f64 for the transport, exactly), whatever the storage precision. Where the
//! sweep that wrote the populations already filled the x halo (a grid periodic along x on one
//! rank, `Populations::x_halo_filled`), x is skipped: those columns are one value per row in
//! each of 19 planes, a cache miss each, and the sweep writes them while the row is at hand.

use crate::error::Result;

use super::Transport;
use crate::lattice::{Grid, Populations, Stored};
use crate::lattice::{C, Q};
use crate::with_storage;

fn crossing(axis: usize, sign: i32) -> Vec<usize> {
    (0..Q).filter(|&i| C[i][axis] == sign).collect()
}

/// Node indices of layer `layer` normal to `axis` (x: interior y only; y: every x incl. halo).
fn layer_nodes(grid: &Grid, axis: usize, layer: usize) -> Vec<usize> {
    let mut nodes = Vec::new();
    for z in 0..grid.n[2] {
        if axis == 0 {
            for y in 1..=grid.n[1] {
                nodes.push(grid.index(layer, y, z));
            }
        } else {
            for x in 0..grid.n[0] + 2 {
                nodes.push(grid.index(x, layer, z));
            }
        }
    }
    nodes
}

/// Fill the halo of `f` from the neighbouring sub-grids (or this one, periodically).
pub fn exchange_halo(grid: &Grid, f: &mut Populations, transport: &mut dyn Transport) -> Result<()> {
    let stride = f.stride;
    let first = if f.x_halo_filled && grid.wraps_x() { 1 } else { 0 };
    with_storage!(&mut f.data, data => exchange_stored(grid, data, stride, first, transport))
}

/// The exchange along the axes `first..2`.
fn exchange_stored<T: Stored>(
    grid: &Grid,
    data: &mut [T],
    stride: usize,
    first: usize,
    transport: &mut dyn Transport,
) -> Result<()> {
    for axis in first..2 {
        let last = grid.n[axis];
        // (side, sign of c, source layer, destination layer)
        for (side, sign, from, to) in [(1usize, 1i32, last, 0usize), (0, -1, 1, last + 1)] {
            let dirs = crossing(axis, sign);
            let src_nodes = layer_nodes(grid, axis, from);
            let dst_nodes = layer_nodes(grid, axis, to);
            let mut send = Vec::with_capacity(dirs.len() * src_nodes.len());
            for &i in &dirs {
                send.extend(src_nodes.iter().map(|&n| data[i * stride + n].raw()));
            }
            let mut recv = vec![0.0; send.len()];
            transport.shift(axis, side, &send, &mut recv)?;
            let mut k = 0;
            for &i in &dirs {
                for &n in &dst_nodes {
                    data[i * stride + n] = T::from_raw(recv[k]);
                    k += 1;
                }
            }
        }
    }
    Ok(())
}
