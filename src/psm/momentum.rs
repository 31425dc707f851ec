//! Momentum exchange: the force and torque on each sphere from the nodes it covers (lattice
//! units; `units.rs` converts them).

use super::{SolidField, MAX_COVER};
use crate::lattice::Grid;
use nalgebra::Vector3;

/// Force and torque on one sphere entry in lattice units (torque about its centre).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct SphereMomentum {
    pub force: [f64; 3],
    pub torque: [f64; 3],
}

/// The momentum each covered node gives each of its spheres in one sweep (lattice units),
/// indexed by cover: the first sphere's dense (the only sphere at most covered nodes), the
/// further ones apart and written only where a node has them, so a sweep writes, and the sums
/// read, 24 B per cover where one sphere covers the node (not 24 B times MAX_COVER).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct MomentumExchange {
    pub first: Vec<[f64; 3]>,
    pub further: Vec<[[f64; 3]; MAX_COVER - 1]>,
}

impl MomentumExchange {
    /// Room for `covers` covers (entries are written by the sweep, not cleared here).
    pub fn resize(&mut self, covers: usize) {
        self.first.resize(covers, [0.0; 3]);
        self.further.resize(covers, [[0.0; 3]; MAX_COVER - 1]);
    }

    pub fn for_covers(covers: usize) -> MomentumExchange {
        let mut m = MomentumExchange::default();
        m.resize(covers);
        m
    }

    pub fn len(&self) -> usize {
        self.first.len()
    }

    pub fn is_empty(&self) -> bool {
        self.first.is_empty()
    }

    /// Sphere slot `slot` of cover `cover`.
    #[inline(always)]
    pub fn get(&self, cover: usize, slot: usize) -> [f64; 3] {
        if slot == 0 {
            self.first[cover]
        } else {
            self.further[cover][slot - 1]
        }
    }

    /// Bytes held.
    pub fn bytes(&self) -> usize {
        self.first.capacity() * std::mem::size_of::<[f64; 3]>()
            + self.further.capacity() * std::mem::size_of::<[[f64; 3]; MAX_COVER - 1]>()
    }
}

/// Sum the per-node momentum exchange of one sweep onto the spheres. `centres[j]` is entry j's
/// centre in lattice units. Each node contributes `F` and `(x_node - X) x F`. Runs per sphere
/// (over its own nodes, in mapping order), so the sums do not depend on the thread count.
pub fn momentum_exchange(
    grid: &Grid,
    field: &SolidField,
    exchange: &MomentumExchange,
    centres: &[[f64; 3]],
    out: &mut [SphereMomentum],
) {
    let sum_one = |j: usize, m: &mut SphereMomentum| {
        *m = SphereMomentum::default();
        let Some(slots) = field.sphere_slots.get(j) else { return };
        let c = centres[j];
        for &(cover, slot) in slots {
            let (cover, slot) = (cover as usize, slot as usize);
            if field.covers[cover].sphere[slot] as usize != j {
                continue; // evicted from a node shared by more than MAX_COVER spheres
            }
            let (x, y, z) = grid.coords(field.nodes[cover]);
            let pos = grid.position(x, y, z);
            let lever = Vector3::from(pos) - Vector3::from(c);
            let f = Vector3::from(exchange.get(cover, slot));
            let t = lever.cross(&f);
            for k in 0..3 {
                m.force[k] += f[k];
                m.torque[k] += t[k];
            }
        }
    };
    #[cfg(feature = "parallel")]
    {
        use rayon::prelude::*;
        out.par_iter_mut().enumerate().for_each(|(j, m)| sum_one(j, m));
    }
    #[cfg(not(feature = "parallel"))]
    out.iter_mut().enumerate().for_each(|(j, m)| sum_one(j, m));
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::lattice::ZBoundary;

    #[test]
    fn lever_arm() {
        let grid = Grid::single([8, 8, 8], ZBoundary::Periodic);
        let mut field = SolidField::empty(grid.n_nodes());
        let n = grid.index(3, 2, 1); // position (2.5, 1.5, 1.5)
        field.add(n, 0, 1.0);
        let exchange = MomentumExchange { first: vec![[0.0, 2.0, 0.0]], further: vec![[[0.0; 3]; MAX_COVER - 1]] };
        let mut out = [SphereMomentum::default()];
        momentum_exchange(&grid, &field, &exchange, &[[1.5, 1.5, 1.5]], &mut out);
        assert_eq!(out[0].force, [0.0, 2.0, 0.0]);
        // r = (1, 0, 0), F = (0, 2, 0): T = r x F = (0, 0, 2)
        assert_eq!(out[0].torque, [0.0, 0.0, 2.0]);
    }
}
