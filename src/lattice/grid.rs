//! The local lattice of one rank: `nx x ny x nz` interior nodes plus one halo layer in x and y.
//!
//! Layout (structure of arrays): node `(x, y, z)`, with `x` in `0..nx+2` and `y` in `0..ny+2`
//! counting the halo (interior `1..=nx`, `1..=ny`) and `z` in `0..nz`, has linear index
//! `(z (ny + 2) + y) (nx + 2) + x`; population `i` of node `n` is at `i * n_nodes + n`.
//! Node `(x, y, z)` sits at `lo + (offset + (x - 1, y - 1, z) + 1/2) dx` (cell-centred), so
//! half-way bounce-back puts the walls exactly at `zlo` and `zhi`.

/// The boundary of the fluid along z.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ZBoundary {
    /// No-slip walls at z = 0 and z = nz (half-way bounce-back); the top wall may move
    /// tangentially with `top_velocity` (lattice units) for Couette flow.
    Walls { top_velocity: [f64; 2] },
    /// Periodic along z (tests of periodic sphere arrays only; the fix always has walls).
    Periodic,
}

#[derive(Clone, Debug, PartialEq)]
pub struct Grid {
    /// Interior nodes of this rank along x, y, z.
    pub n: [usize; 3],
    /// Global index of this rank's first interior node along x, y, z.
    pub offset: [usize; 3],
    /// Global number of nodes along x, y, z.
    pub global: [usize; 3],
    pub z_boundary: ZBoundary,
}

impl Grid {
    /// A grid that is the whole periodic-in-x-and-y domain on one rank.
    pub fn single(n: [usize; 3], z_boundary: ZBoundary) -> Grid {
        Grid { n, offset: [0; 3], global: n, z_boundary }
    }

    /// Row length including the halo, nx + 2.
    #[inline(always)]
    pub fn sx(&self) -> usize {
        self.n[0] + 2
    }

    /// Nodes per z plane including the halo, (nx + 2)(ny + 2).
    #[inline(always)]
    pub fn sz(&self) -> usize {
        (self.n[0] + 2) * (self.n[1] + 2)
    }

    /// All nodes, halo included.
    pub fn n_nodes(&self) -> usize {
        self.sz() * self.n[2]
    }

    /// Interior nodes only.
    pub fn n_interior(&self) -> usize {
        self.n[0] * self.n[1] * self.n[2]
    }

    #[inline(always)]
    pub fn index(&self, x: usize, y: usize, z: usize) -> usize {
        (z * (self.n[1] + 2) + y) * (self.n[0] + 2) + x
    }

    /// (x, y, z) of linear index `n` (halo counting).
    #[inline(always)]
    pub fn coords(&self, n: usize) -> (usize, usize, usize) {
        // two divisions, in 32 bits where the index fits (the momentum sums call this per slot)
        let (sx, sz) = (self.sx(), self.sz());
        if let (Ok(n), Ok(sx), Ok(sz)) = (u32::try_from(n), u32::try_from(sx), u32::try_from(sz)) {
            let z = n / sz;
            let r = n - z * sz;
            let y = r / sx;
            return ((r - y * sx) as usize, y as usize, z as usize);
        }
        let z = n / sz;
        let r = n - z * sz;
        let y = r / sx;
        (r - y * sx, y, z)
    }

    /// Global (x, y) lattice indices of local node (x, y) (halo counting).
    #[inline(always)]
    pub fn global_xy(&self, x: usize, y: usize) -> (usize, usize) {
        (self.offset[0] + x - 1, self.offset[1] + y - 1)
    }

    /// Whether this grid spans the whole periodic x extent, so that its x halo columns are
    /// copies of its own interior (its x neighbour on either side is itself).
    pub fn wraps_x(&self) -> bool {
        self.n[0] == self.global[0]
    }

    /// Position of node (x, y, z) (halo counting) in lattice units from the global origin.
    #[inline(always)]
    pub fn position(&self, x: usize, y: usize, z: usize) -> [f64; 3] {
        [(self.offset[0] + x) as f64 - 0.5, (self.offset[1] + y) as f64 - 0.5, (self.offset[2] + z) as f64 + 0.5]
    }

    /// Iterate the interior nodes as (x, y, z, index).
    pub fn interior(&self) -> impl Iterator<Item = (usize, usize, usize, usize)> + '_ {
        (0..self.n[2]).flat_map(move |z| {
            (1..=self.n[1]).flat_map(move |y| (1..=self.n[0]).map(move |x| (x, y, z, self.index(x, y, z))))
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn coords_inverts_index() {
        let grid = Grid::single([7, 5, 3], ZBoundary::Periodic);
        for z in 0..3 {
            for y in 0..7 {
                for x in 0..9 {
                    assert_eq!(grid.coords(grid.index(x, y, z)), (x, y, z));
                }
            }
        }
    }
}
