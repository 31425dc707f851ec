//! Bonds: surface gap |r_ij| - (a_i + a_j) below the bond gap, across periodic images.

use crate::geometry::{pairs_within, PeriodicBox};
use crate::io::dump::Frame;

/// A bond i-j; `d` is the displacement from i to the bonded image of j, `shift` the image of j
/// (in box lengths) that i touches.
#[derive(Clone, Copy, Debug)]
pub struct Bond {
    pub i: usize,
    pub j: usize,
    pub d: [f64; 2],
    pub shift: [i32; 2],
}

#[derive(Clone, Debug)]
pub struct BondGraph {
    pub n: usize,
    pub bonds: Vec<Bond>,
    /// For each sphere, the indices into `bonds` of its bonds.
    pub adjacency: Vec<Vec<usize>>,
}

impl BondGraph {
    /// Bonds between spheres whose surface gap is below `gap`.
    pub fn build(frame: &Frame, gap: f64) -> BondGraph {
        let bx: &PeriodicBox = &frame.bx;
        let rmax = frame.radius.iter().cloned().fold(0.0, f64::max);
        let cutoff = 2.0 * rmax + gap.max(0.0);
        let mut bonds = Vec::new();
        pairs_within(bx, &frame.pos, cutoff, |i, j, d, r2| {
            if r2.sqrt() - frame.radius[i] - frame.radius[j] < gap {
                bonds.push(Bond { i, j, d, shift: bx.image_shift(frame.pos[i], frame.pos[j], d) });
            }
        });
        bonds.sort_by_key(|b| (b.i, b.j));
        Self::from_bonds(frame.len(), bonds)
    }

    pub fn from_bonds(n: usize, bonds: Vec<Bond>) -> BondGraph {
        let mut adjacency = vec![Vec::new(); n];
        for (k, b) in bonds.iter().enumerate() {
            adjacency[b.i].push(k);
            adjacency[b.j].push(k);
        }
        BondGraph { n, bonds, adjacency }
    }

    /// Coordination number Z of sphere i.
    pub fn z(&self, i: usize) -> usize {
        self.adjacency[i].len()
    }

    /// The other end of bond k seen from sphere i, with the displacement and image shift from i.
    pub fn neighbour(&self, k: usize, i: usize) -> (usize, [f64; 2], [i32; 2]) {
        let b = &self.bonds[k];
        if b.i == i {
            (b.j, b.d, b.shift)
        } else {
            (b.i, [-b.d[0], -b.d[1]], [-b.shift[0], -b.shift[1]])
        }
    }
}
